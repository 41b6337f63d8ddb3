// cli/batch_unit.h — running one unit and knowing whether it is finished. Both back ends run a unit the
// same way: `toonalgo batch --unit WORK/units/STAGE/I.json` (a separate process, here or on a Slurm node).
//
// The work folder (default PLAN_DIR/PLAN_NAME.batch/) holds
//   units/STAGE/I.json     what unit I runs: argv, inputs, output, the records of the units it waits for
//   records/STAGE/KEY.json its done-record: status, the command line, input fingerprints, times (s)
//   logs/STAGE/KEY.log     the command's stdout and stderr
// KEY is the output's file name and a hash of the command line, so a record survives re-numbering.
#pragma once

#include "batch_plan.h"

#include <nlohmann/json.hpp>

#include <string>

namespace toonalgo::cli::batch {

struct WorkFolder {
    std::string root;  // absolute
    std::string unitFile(const Plan& plan, UnitId id) const;
    std::string record(const Plan& plan, UnitId id) const;
    std::string log(const Plan& plan, UnitId id) const;
};

// "a.svg-1f2e3d4c": the unit's name in records and logs.
std::string unitKey(const Unit& unit);

// Writes units/STAGE/I.json (atomically) for the runner.
void writeUnitFile(const Plan& plan, const WorkFolder& work, UnitId id);

// The unit's record when it says "done" for this very command line and toonalgo version, every input is
// unchanged (same size and mtime, or else the same content hash) and the output exists; otherwise null.
nlohmann::json finishedRecord(const Plan& plan, const WorkFolder& work, UnitId id);

// The runner: waits for nothing (the back end did), checks that the units it depends on are done, runs
// the command in the plan folder with its output in a temporary place next to the final one, moves the
// output into place when the command succeeded, and writes the record. Returns 0 when the unit is done.
int runUnitFile(const std::string& unitFile, const std::string& toonalgoExe);

// The record of a unit whose dependencies failed: it never ran.
void writeBlockedRecord(const Plan& plan, const WorkFolder& work, UnitId id, const std::string& why);

// The path of the running toonalgo executable (what the units call).
std::string selfExecutable();

// A record file's JSON; null when it is missing or damaged.
nlohmann::json readRecord(const std::string& path);

// Starts `exe` with argv {"toonalgo", args…}, stdin from /dev/null, stdout into `output` (truncated;
// stderr too when `bothStreams`, else stderr inherited), in `folder` when not empty. The process id, or −1.
int spawnToonalgo(const std::string& exe, const std::vector<std::string>& args, const std::string& output, bool bothStreams,
                  const std::string& folder);

}  // namespace toonalgo::cli::batch
