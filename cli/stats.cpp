#include "stats.h"

#include "toonalgo/core/arc_length.h"
#include "toonalgo/core/atomic_file.h"

#include <nlohmann/json.hpp>

namespace toonalgo::cli {

static double msSince(std::chrono::steady_clock::time_point t)
{
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t).count();
}

void Stats::closeStage()
{
    if (!open_.empty()) stages_.emplace_back(open_, msSince(started_));
    open_.clear();
}

void Stats::stage(const std::string& name)
{
    closeStage();
    open_ = name;
    started_ = std::chrono::steady_clock::now();
}

void Stats::graphCounts(const std::string& prefix, const StrokeGraph& g)
{
    count(prefix + "_strokes", g.strokeCount());
    count(prefix + "_nodes", g.nodeCount());
    double vertices = 0;
    for (const Stroke& s : g.strokes()) vertices += s.size();
    count(prefix + "_vertices", vertices);
}

void Stats::write(const std::string& path)
{
    closeStage();
    if (path.empty()) return;
    nlohmann::ordered_json j;
    j["command"] = command_;
    nlohmann::ordered_json counts = nlohmann::ordered_json::object();
    for (const auto& [k, v] : counts_) counts[k] = v;
    j["counts"] = counts;
    nlohmann::ordered_json stages = nlohmann::ordered_json::object();
    for (const auto& [k, v] : stages_) stages[k] = v;
    j["stages_ms"] = stages;
    j["total_ms"] = msSince(begin_);
    writeFileAtomically(path, j.dump(2) + "\n");
}

}  // namespace toonalgo::cli
