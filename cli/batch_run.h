// cli/batch_run.h — what happened to each unit of a plan, and the local back end (this machine's cores).
#pragma once

#include "batch_plan.h"
#include "batch_unit.h"

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace toonalgo::cli::batch {

enum class State { pending, skipped, done, failed, blocked, notRun };
const char* stateName(State s);  // "pending", "skipped" (finished by an earlier run), "done", …

struct Outcome {
    State state = State::pending;
    nlohmann::json record;  // the done-record (times, command, error); null when there is none
};
using Outcomes = std::vector<std::vector<Outcome>>;  // [stage][unit]

// The state a unit's record (or its absence, null) says.
State stateOfRecord(const nlohmann::json& record);

// Finished units (by their records) are skipped; every other unit is pending, and so is every unit that
// depends on a pending one (its input will be written again).
Outcomes startingOutcomes(const Plan& plan, const WorkFolder& work);

// Writes the unit files of the pending units and removes their old records (so a record is always this run's).
void prepareUnits(const Plan& plan, const WorkFolder& work, const Outcomes& outcomes);

// After a run: each pending unit's state from its new record (notRun when it has none).
void collectRecords(const Plan& plan, const WorkFolder& work, Outcomes& outcomes);

// Runs the pending units on `jobs` processes at once, each as soon as the units it depends on are done;
// a unit whose dependency failed is blocked. A progress bar on a terminal; each failure on stderr.
void runLocal(const Plan& plan, const WorkFolder& work, Outcomes& outcomes, int jobs, const std::string& toonalgoExe);

// "failed: vec/3: toonalgo vectorize scans/bad.png -o out/bad.svg: error: … (exit 1)".
std::string failureLine(const Plan& plan, UnitId id, const Outcome& o);

}  // namespace toonalgo::cli::batch
