// cli/stats.h — the --stats FILE report: input/output counts and the wall time of each stage (ms).
#pragma once

#include "toonalgo/core/stroke_graph.h"

#include <chrono>
#include <string>
#include <utility>
#include <vector>

namespace toonalgo::cli {

class Stats {
public:
    explicit Stats(std::string command) : command_(std::move(command)) {}

    // Times the work between stage(name) and the next stage()/finish().
    void stage(const std::string& name);
    void count(const std::string& key, double value) { counts_.emplace_back(key, value); }
    void graphCounts(const std::string& prefix, const StrokeGraph& g);
    // Ends the current stage and writes the JSON object atomically when path is non-empty.
    void write(const std::string& path);

private:
    void closeStage();
    std::string command_;
    std::vector<std::pair<std::string, double>> stages_;
    std::vector<std::pair<std::string, double>> counts_;
    std::string open_;
    std::chrono::steady_clock::time_point started_{}, begin_ = std::chrono::steady_clock::now();
};

}  // namespace toonalgo::cli
