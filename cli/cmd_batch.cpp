// toonalgo batch — a whole production as units of the existing commands, on this machine or on a Slurm
// cluster (manuals/batch.md). The plan, the units, the back ends and the summary live in batch_*.cpp.
#include "args.h"
#include "batch_plan.h"
#include "batch_run.h"
#include "batch_slurm.h"
#include "batch_summary.h"
#include "batch_unit.h"
#include "commands.h"

#include "toonalgo/core/error.h"

#include <chrono>
#include <filesystem>
#include <iostream>
#include <thread>

namespace toonalgo::cli {

int runBatch(const Argv& argv)
{
    using namespace batch;
    Args a("batch", "PLAN.json --run local|slurm [--dry-run] [--no-wait]",
           "Runs a plan: stages of units, each unit one call of a toonalgo command on its inputs (a drawing, a shot, …).\n"
           "Finished units are skipped on a re-run; a failed unit is reported and does not stop the others.\n"
           "Writes WORK/summary.json and WORK/summary.html. See manuals/batch.md.");
    a.positionals("PLAN.json", 0, 1, "the plan (its folder is where every unit runs)");
    a.option("--run", "local|slurm", "local: this machine, --jobs at once; slurm: one array job per stage, submitted with sbatch");
    a.flag("--dry-run", "print what would run (local: the units' command lines; slurm: the scripts and sbatch calls)");
    a.flag("--no-wait", "slurm: return once the jobs are submitted (collect the summary later with --status)");
    a.flag("--status", "write the summary from the units' records without running anything");
    a.option("-j,--jobs", "N", "local: units at once (default: the machine's cores)");
    a.option("--work", "DIR", "the work folder: units, records, logs, scripts, summary (default: PLAN_DIR/PLAN_NAME.batch)");
    a.option("--unit", "UNIT.json", "run one unit of a work folder (what the back ends call; not for people)");
    if (!a.parse(argv)) return 0;
    if (a.has("--unit")) return runUnitFile(a.get("--unit"), selfExecutable());
    if (a.inputs().empty()) throw UsageError{"missing PLAN.json (see 'toonalgo batch --help')"};
    const bool status = a.has("--status");
    if (!status && !a.has("--run")) throw UsageError{"missing --run local|slurm (see 'toonalgo batch --help')"};
    const std::string backend = status ? "status" : a.choice("--run", {"local", "slurm"});
    const bool dry = a.has("--dry-run");
    if (a.has("--no-wait") && backend != "slurm") throw UsageError{"--no-wait goes with --run slurm"};
    int jobs = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    if (a.has("--jobs")) jobs = a.integer("--jobs");
    if (jobs < 1) throw UsageError{"--jobs expects a count of at least 1"};

    const std::string planPath = a.inputs()[0];
    namespace fs = std::filesystem;
    std::error_code ec;
    const fs::path planAbs = fs::absolute(planPath, ec).lexically_normal();
    WorkFolder work{fs::absolute(a.has("--work") ? fs::path(a.get("--work")) : planAbs.parent_path() / (planAbs.stem().string() + ".batch"), ec)
                        .lexically_normal()
                        .string()};
    const Plan plan = loadPlan(planPath, work.root);
    Outcomes outcomes = startingOutcomes(plan, work);
    int total = 0, pending = 0;
    for (const auto& stage : outcomes)
        for (const Outcome& o : stage) {
            ++total;
            pending += o.state == State::pending;
        }
    const auto started = std::chrono::steady_clock::now();
    if (!status && !(dry && backend == "slurm"))
        std::cout << plan.name << ": " << total << " units in " << plan.stages.size() << " stage(s); " << total - pending
                  << " finished earlier (skipped), " << pending << " to run\n";
    if (backend == "local" && dry) {
        for (size_t s = 0; s < plan.stages.size(); ++s)
            for (size_t i = 0; i < plan.stages[s].units.size(); ++i)
                if (outcomes[s][i].state == State::pending) std::cout << commandLine(plan.stages[s].units[i]) << "\n";
        return 0;
    }
    const std::string exe = selfExecutable();
    if (backend == "local") {
        runLocal(plan, work, outcomes, jobs, exe);
    } else if (backend == "slurm") {
        int maxArray = 1001;  // Slurm's default, for a dry run where no Slurm answers
        try {
            if (pending > 0) maxArray = slurmMaxArraySize();  // nothing to submit: Slurm need not answer
        } catch (const Error&) {
            if (!dry) throw;
        }
        std::vector<SlurmJob> slurm = slurmJobs(plan, work, outcomes, maxArray, exe);
        if (dry) {
            std::cout << dryRun(slurm);
            return 0;
        }
        runSlurm(plan, work, outcomes, slurm, !a.has("--no-wait"));
        if (a.has("--no-wait")) {
            std::cout << "not waiting; afterwards: toonalgo batch " << shellQuote(planPath) << " --status\n";
            return 0;
        }
    }
    collectRecords(plan, work, outcomes);
    if (status)  // after a --no-wait run every finished unit is this run's
        for (auto& stage : outcomes)
            for (Outcome& o : stage)
                if (o.state == State::skipped) o.state = State::done;
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    const auto sum = summarize(plan, work, outcomes, backend, wall);
    const std::string page = writeSummary(work, sum);
    int bad = 0;
    for (size_t s = 0; s < plan.stages.size(); ++s)
        for (size_t i = 0; i < plan.stages[s].units.size(); ++i) {
            const State st = outcomes[s][i].state;
            if (st == State::done || st == State::skipped) continue;
            ++bad;
            if (backend != "local") std::cerr << failureLine(plan, {static_cast<int>(s), static_cast<int>(i)}, outcomes[s][i]) << "\n";
        }
    const auto& c = sum["counts"];
    std::cout << "done " << c["done"] << ", skipped " << c["skipped"] << ", failed " << c["failed"] << ", blocked "
              << c["blocked"].get<int>() + c["not run"].get<int>() << "; summary: " << page << "\n";
    return bad == 0 ? 0 : 1;
}

}  // namespace toonalgo::cli
