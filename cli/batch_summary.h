// cli/batch_summary.h — the summary of a batch run: WORK/summary.json and WORK/summary.html (counts per
// stage, a timeline of the units — also WORK/timeline.svg — and every unit with its state, times in
// seconds and command line).
#pragma once

#include "batch_run.h"

#include <nlohmann/json.hpp>

#include <string>

namespace toonalgo::cli::batch {

// The summary as JSON: {"plan", "backend", "wall_seconds", "counts": {state: n}, "stages": […], "units": […]}.
nlohmann::ordered_json summarize(const Plan& plan, const WorkFolder& work, const Outcomes& outcomes, const std::string& backend,
                                 double wallSeconds);

// Writes summary.json, summary.html and (when a unit ran) timeline.svg into the work folder, atomically;
// returns the HTML's path.
std::string writeSummary(const WorkFolder& work, const nlohmann::ordered_json& summary);

}  // namespace toonalgo::cli::batch
