// The local back end: the plan's units on this machine, `jobs` runner processes at a time.
#include "batch_run.h"
#include "json_file.h"
#include "progress_bar.h"

#include "toonalgo/core/error.h"

#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>

namespace fs = std::filesystem;

namespace toonalgo::cli::batch {

const char* stateName(State s)
{
    switch (s) {
    case State::pending: return "pending";
    case State::skipped: return "skipped";
    case State::done: return "done";
    case State::failed: return "failed";
    case State::blocked: return "blocked";
    case State::notRun: return "not run";
    }
    return "?";
}

State stateOfRecord(const nlohmann::json& record)
{
    if (!record.is_object()) return State::notRun;
    const std::string st = record.value("status", "");
    return st == "done" ? State::done : st == "blocked" ? State::blocked : State::failed;
}

Outcomes startingOutcomes(const Plan& plan, const WorkFolder& work)
{
    Outcomes out(plan.stages.size());
    for (size_t s = 0; s < plan.stages.size(); ++s)
        for (size_t i = 0; i < plan.stages[s].units.size(); ++i) {
            Outcome o;
            o.record = finishedRecord(plan, work, {static_cast<int>(s), static_cast<int>(i)});
            bool depPending = false;
            for (const UnitId& d : plan.stages[s].units[i].deps) depPending |= out[d.stage][d.index].state == State::pending;
            o.state = (o.record.is_null() || depPending) ? State::pending : State::skipped;
            out[s].push_back(std::move(o));
        }
    return out;
}

void prepareUnits(const Plan& plan, const WorkFolder& work, const Outcomes& outcomes)
{
    std::error_code ec;
    for (size_t s = 0; s < plan.stages.size(); ++s)
        for (size_t i = 0; i < plan.stages[s].units.size(); ++i) {
            if (outcomes[s][i].state != State::pending) continue;
            const UnitId id{static_cast<int>(s), static_cast<int>(i)};
            fs::remove(work.record(plan, id), ec);
            writeUnitFile(plan, work, id);
        }
}

void collectRecords(const Plan& plan, const WorkFolder& work, Outcomes& outcomes)
{
    for (size_t s = 0; s < plan.stages.size(); ++s)
        for (size_t i = 0; i < plan.stages[s].units.size(); ++i) {
            Outcome& o = outcomes[s][i];
            if (o.state == State::skipped) continue;
            o.record = readRecord(work.record(plan, {static_cast<int>(s), static_cast<int>(i)}));
            o.state = stateOfRecord(o.record);
        }
}

std::string failureLine(const Plan& plan, UnitId id, const Outcome& o)
{
    const std::string error = o.record.is_object() ? o.record.value("error", "")
                                                   : "no record: it never ran (Slurm cancels a task whose dependency failed) or was killed";
    return std::string(stateName(o.state)) + ": " + unitName(plan, id) + ": " + commandLine(plan.stages[id.stage].units[id.index]) + ": " + error;
}

void runLocal(const Plan& plan, const WorkFolder& work, Outcomes& outcomes, int jobs, const std::string& toonalgoExe)
{
    prepareUnits(plan, work, outcomes);
    std::vector<UnitId> waiting;
    int total = 0, finished = 0, failed = 0;
    for (size_t s = 0; s < plan.stages.size(); ++s)
        for (size_t i = 0; i < plan.stages[s].units.size(); ++i) {
            ++total;
            if (outcomes[s][i].state == State::pending) waiting.push_back({static_cast<int>(s), static_cast<int>(i)});
            else ++finished;
        }
    std::map<pid_t, UnitId> running;
    ProgressBar bar;
    auto show = [&] {
        char label[64];
        std::snprintf(label, sizeof label, "%d/%d units, %d failed", finished, total, failed);
        bar.update(total ? static_cast<double>(finished) / total : 1.0, label);
    };
    auto settle = [&](UnitId id) {
        ++finished;
        const Outcome& o = outcomes[id.stage][id.index];
        if (o.state == State::done || o.state == State::skipped) return;
        ++failed;
        bar.finish();
        std::cerr << failureLine(plan, id, o) << "\n";
    };
    show();
    while (!waiting.empty() || !running.empty()) {
        // Start every unit whose dependencies are settled, up to `jobs` at once (plan order).
        for (auto it = waiting.begin(); it != waiting.end() && static_cast<int>(running.size()) < jobs;) {
            const UnitId id = *it;
            bool ready = true, blocked = false;
            std::string why;
            for (const UnitId& d : plan.stages[id.stage].units[id.index].deps) {
                const State ds = outcomes[d.stage][d.index].state;
                if (ds == State::pending) ready = false;
                else if (ds != State::done && ds != State::skipped && !blocked) {
                    blocked = true;
                    why = "blocked: " + unitName(plan, d) + " is " + stateName(ds);
                }
            }
            if (blocked) {
                writeBlockedRecord(plan, work, id, why);
                outcomes[id.stage][id.index] = {State::blocked, {{"error", why}}};
                settle(id);
                it = waiting.erase(it);
                continue;
            }
            if (!ready) {
                ++it;
                continue;
            }
            const pid_t pid = spawnToonalgo(toonalgoExe, {"batch", "--unit", work.unitFile(plan, id)}, "/dev/null", false, "");
            if (pid <= 0) throw Error("cannot start " + toonalgoExe + " for " + unitName(plan, id));
            running.emplace(pid, id);
            it = waiting.erase(it);
        }
        if (running.empty()) {
            if (!waiting.empty()) throw Error("internal: units wait for each other");
            break;
        }
        int status = 0;
        const pid_t pid = ::waitpid(-1, &status, 0);
        const auto it = running.find(pid);
        if (it == running.end()) continue;
        const UnitId id = it->second;
        running.erase(it);
        Outcome& o = outcomes[id.stage][id.index];
        o.record = readRecord(work.record(plan, id));
        o.state = stateOfRecord(o.record);
        settle(id);
        show();
    }
    bar.finish();
}

}  // namespace toonalgo::cli::batch
