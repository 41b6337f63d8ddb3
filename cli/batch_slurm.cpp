// Slurm array jobs for a plan: scripts, sbatch with dependencies, and waiting through squeue.
#include "batch_slurm.h"

#include "progress_bar.h"

#include "toonalgo/core/atomic_file.h"
#include "toonalgo/core/error.h"

#include <sys/wait.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <set>
#include <sstream>
#include <thread>

namespace fs = std::filesystem;

namespace toonalgo::cli::batch {
namespace {

// Runs a shell command; its exit code and its stdout with stderr.
std::pair<int, std::string> capture(const std::string& command)
{
    FILE* p = ::popen((command + " 2>&1").c_str(), "r");
    if (!p) throw Error("cannot run " + command);
    std::string out;
    char buf[4096];
    size_t n;
    while ((n = std::fread(buf, 1, sizeof buf, p)) > 0) out.append(buf, n);
    const int status = ::pclose(p);
    return {WIFEXITED(status) ? WEXITSTATUS(status) : 128, out};
}

std::string firstLine(const std::string& s)
{
    std::string l = s.substr(0, s.find('\n'));
    return l.empty() ? "(no message)" : l;
}

// "0-3,7,9-10": Slurm's --array list of task ids.
std::string arraySpec(const std::vector<int>& ids)
{
    std::string spec;
    for (size_t i = 0; i < ids.size();) {
        size_t j = i;
        while (j + 1 < ids.size() && ids[j + 1] == ids[j] + 1) ++j;
        if (!spec.empty()) spec += ',';
        spec += std::to_string(ids[i]);
        if (j > i) spec += "-" + std::to_string(ids[j]);
        i = j + 1;
    }
    return spec;
}

std::string scriptText(const Plan& plan, const WorkFolder& work, const SlurmJob& job, const std::string& exe)
{
    const Stage& st = plan.stages[job.stage];
    std::vector<int> tasks;
    for (int u : job.units) tasks.push_back(u - job.offset);
    std::ostringstream s;
    s << "#!/bin/bash\n"
      << "# toonalgo batch " << plan.path << ": stage " << st.name << ", " << job.units.size() << " unit(s), one array task each\n"
      << "#SBATCH --job-name=" << plan.name << "-" << st.name << "\n"
      << "#SBATCH --array=" << arraySpec(tasks) << "\n"
      << "#SBATCH --ntasks=1\n#SBATCH --cpus-per-task=1\n"
      << "#SBATCH --chdir=" << plan.folder << "\n"
      << "#SBATCH --output=" << work.root << "/logs/" << st.name << "/slurm-%A_%a.out\n"
      << "#SBATCH --kill-on-invalid-dep=yes\n"
      << "# Each task runs one unit (in " << plan.folder << "); the runner stages its output, moves it into place and\n"
      << "# writes the unit's record in " << work.root << "/records/" << st.name << "/. The units:\n";
    const size_t shown = std::min<size_t>(job.units.size(), 50);
    for (size_t k = 0; k < shown; ++k)
        s << "#   " << job.units[k] - job.offset << "  " << commandLine(st.units[job.units[k]]) << "\n";
    if (shown < job.units.size()) s << "#   … " << job.units.size() - shown << " more in " << work.root << "/units/" << st.name << "/\n";
    s << "unit=$((SLURM_ARRAY_TASK_ID + " << job.offset << "))\n"
      << "exec " << shellQuote(exe) << " batch --unit " << shellQuote(work.root + "/units/" + st.name + "/") << "\"$unit.json\"\n";
    return s.str();
}

}  // namespace

int slurmMaxArraySize()
{
    const auto [rc, out] = capture("scontrol show config");
    if (rc != 0) throw Error("Slurm does not answer (scontrol show config): " + firstLine(out));
    const size_t at = out.find("MaxArraySize");
    if (at == std::string::npos) return 1001;
    const size_t eq = out.find('=', at);
    return std::max(1, std::atoi(out.c_str() + eq + 1));
}

std::vector<SlurmJob> slurmJobs(const Plan& plan, const WorkFolder& work, const Outcomes& outcomes, int maxArraySize,
                                const std::string& toonalgoExe)
{
    std::vector<SlurmJob> jobs;
    std::vector<std::map<int, int>> jobOfUnit(plan.stages.size());  // [stage] unit → job index
    std::vector<std::vector<int>> jobsOfStage(plan.stages.size());
    for (size_t s = 0; s < plan.stages.size(); ++s) {
        const Stage& st = plan.stages[s];
        // Units go together when they sit in the same array chunk and wait for the same jobs of the
        // corresponding stages (a re-run may re-run only some of an earlier stage's units).
        std::map<std::vector<int>, size_t> groupJob;
        for (size_t i = 0; i < st.units.size(); ++i) {
            if (outcomes[s][i].state != State::pending) continue;
            std::vector<int> key = {static_cast<int>(i) / maxArraySize};
            for (size_t k = 0; k < st.afterIndex.size(); ++k)
                if (st.afterCorresponds[k]) {
                    const auto it = jobOfUnit[st.afterIndex[k]].find(static_cast<int>(i));
                    key.push_back(it == jobOfUnit[st.afterIndex[k]].end() ? -1 : it->second);
                }
            auto [g, fresh] = groupJob.emplace(key, jobs.size());
            if (fresh) {
                SlurmJob job;
                job.stage = static_cast<int>(s);
                job.offset = key[0] * maxArraySize;
                for (size_t k = 1; k < key.size(); ++k)
                    if (key[k] >= 0) job.aftercorr.push_back(key[k]);
                for (size_t k = 0; k < st.afterIndex.size(); ++k)
                    if (!st.afterCorresponds[k])
                        job.afterok.insert(job.afterok.end(), jobsOfStage[st.afterIndex[k]].begin(), jobsOfStage[st.afterIndex[k]].end());
                jobs.push_back(std::move(job));
                jobsOfStage[s].push_back(static_cast<int>(jobs.size() - 1));
            }
            jobs[g->second].units.push_back(static_cast<int>(i));
            jobOfUnit[s][static_cast<int>(i)] = static_cast<int>(g->second);
        }
    }
    std::map<int, int> perStage;
    for (SlurmJob& job : jobs) {
        const int k = perStage[job.stage]++;
        const bool several = jobsOfStage[job.stage].size() > 1;
        job.scriptPath = work.root + "/slurm/" + plan.stages[job.stage].name + (several ? "-" + std::to_string(k + 1) : "") + ".sh";
        job.script = scriptText(plan, work, job, toonalgoExe);
    }
    return jobs;
}

std::string sbatchCommand(const std::vector<SlurmJob>& jobs, size_t k)
{
    auto idOf = [&](int j) { return jobs[j].id.empty() ? "$JOB_" + std::to_string(j) : jobs[j].id; };
    std::string dep;
    for (int j : jobs[k].aftercorr) dep += (dep.empty() ? "" : ",") + std::string("aftercorr:") + idOf(j);
    if (!jobs[k].afterok.empty()) {
        dep += (dep.empty() ? "" : ",") + std::string("afterok");
        for (int j : jobs[k].afterok) dep += ":" + idOf(j);
    }
    return "sbatch --parsable" + (dep.empty() ? "" : " --dependency=" + dep) + " " + shellQuote(jobs[k].scriptPath);
}

std::string dryRun(const std::vector<SlurmJob>& jobs)
{
    std::string out;
    for (size_t k = 0; k < jobs.size(); ++k)
        out += "# ---- " + jobs[k].scriptPath + "\n" + jobs[k].script + "# submitted as: JOB_" + std::to_string(k) + "=$(" + sbatchCommand(jobs, k) + ")\n\n";
    if (jobs.empty()) out = "# every unit is finished: nothing to submit\n";
    return out;
}

void runSlurm(const Plan& plan, const WorkFolder& work, Outcomes& outcomes, std::vector<SlurmJob>& jobs, bool wait)
{
    prepareUnits(plan, work, outcomes);
    std::error_code ec;
    for (const SlurmJob& job : jobs) {
        fs::create_directories(fs::path(job.scriptPath).parent_path(), ec);
        fs::create_directories(work.root + "/logs/" + plan.stages[job.stage].name, ec);
        writeFileAtomically(job.scriptPath, job.script);
    }
    std::set<std::string> ours;
    for (size_t k = 0; k < jobs.size(); ++k) {
        const std::string cmd = sbatchCommand(jobs, k);
        const auto [rc, out] = capture(cmd);
        if (rc != 0) throw Error("sbatch refused " + jobs[k].scriptPath + ": " + firstLine(out));
        jobs[k].id = firstLine(out).substr(0, firstLine(out).find(';'));
        ours.insert(jobs[k].id);
        std::cout << "submitted " << plan.stages[jobs[k].stage].name << " (" << jobs[k].units.size() << " units) as job " << jobs[k].id << "\n";
    }
    std::cout.flush();
    if (!wait || jobs.empty()) return;
    size_t total = 0;
    for (const SlurmJob& job : jobs) total += job.units.size();
    ProgressBar bar;
    int squeueFailures = 0;
    for (;;) {
        // Every job in the queue, kept when its array job is ours (squeue -j fails once a job is purged).
        const auto [rc, out] = capture("squeue -h -o '%F %i %T %r'");
        size_t queued = 0;
        std::string stuck;
        std::istringstream lines(out);
        for (std::string line; std::getline(lines, line);) {
            std::istringstream words(line);
            std::string arrayJob, task, state, reason;
            if (!(words >> arrayJob >> task >> state >> reason) || !ours.count(arrayJob)) continue;
            ++queued;
            if (reason.find("DependencyNeverSatisfied") != std::string::npos) stuck += " " + task;
        }
        size_t recorded = 0;
        for (const SlurmJob& job : jobs)
            for (int u : job.units) recorded += fs::exists(work.record(plan, {job.stage, u}), ec);
        char label[64];
        std::snprintf(label, sizeof label, "slurm: %zu/%zu units", recorded, total);
        bar.update(static_cast<double>(recorded) / static_cast<double>(total), label);
        if (rc != 0 && ++squeueFailures > 30) throw Error("squeue keeps failing: " + firstLine(out) + " (the jobs may still run)");
        if (rc == 0 && queued == 0) break;  // none of our jobs is queued or running any more
        if (!stuck.empty()) capture("scancel" + stuck);  // tasks whose dependency failed can never run
        std::this_thread::sleep_for(std::chrono::milliseconds(total > 5000 ? 5000 : 1000));
    }
    bar.finish();
}

}  // namespace toonalgo::cli::batch
