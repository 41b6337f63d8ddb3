// cli/batch_slurm.h — the Slurm back end: one array job per stage (split where Slurm's MaxArraySize or a
// re-run's partial stages demand), one array task per unit, dependencies between stages.
#pragma once

#include "batch_run.h"

#include <string>
#include <vector>

namespace toonalgo::cli::batch {

struct SlurmJob {
    int stage = 0;
    int offset = 0;                 // array task T runs unit offset + T
    std::vector<int> units;         // the stage's unit indices it runs
    std::vector<int> aftercorr;     // jobs (indices into the list) whose task T must succeed first
    std::vector<int> afterok;       // jobs that must succeed as a whole first
    std::string scriptPath, script; // WORK/slurm/STAGE[-k].sh and its text
    std::string id;                 // Slurm's job id once submitted
};

// The jobs for the pending units: aftercorr where each unit reads the same-numbered unit of an earlier
// stage, afterok where a stage needs a whole earlier stage. `maxArraySize`: Slurm's MaxArraySize.
std::vector<SlurmJob> slurmJobs(const Plan& plan, const WorkFolder& work, const Outcomes& outcomes, int maxArraySize,
                                const std::string& toonalgoExe);

// The sbatch command line of a job; dependencies on unsubmitted jobs appear as $JOB_<k>.
std::string sbatchCommand(const std::vector<SlurmJob>& jobs, size_t k);

// --dry-run: every script and the sbatch calls, as text.
std::string dryRun(const std::vector<SlurmJob>& jobs);

// Writes the scripts and unit files, submits the jobs in order and, when `wait`, polls squeue until they
// have all left the queue (a progress bar on a terminal). Throws Error when Slurm does not answer.
void runSlurm(const Plan& plan, const WorkFolder& work, Outcomes& outcomes, std::vector<SlurmJob>& jobs, bool wait);

// Slurm's MaxArraySize (scontrol show config); Error when Slurm does not answer.
int slurmMaxArraySize();

}  // namespace toonalgo::cli::batch
