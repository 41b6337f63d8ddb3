// The inbetweening part of `toonalgo demo`: BetweenIT on the bundled arm keys, through the `inbetween`
// command itself.
#include "commands.h"
#include "demo_sections.h"

#include "toonalgo/core/atomic_file.h"

#include <nlohmann/json.hpp>

#include <cstdio>

namespace toonalgo::cli {

void demoInbetweening(const std::filesystem::path& samples, const std::filesystem::path& out, DemoReport& report)
{
    const auto a = samples / "keys" / "arm_a.json", b = samples / "keys" / "arm_b.json";
    if (!std::filesystem::exists(a) || !std::filesystem::exists(b)) return;
    const auto dir = out / "arm-inbetweens";
    if (runInbetween({a.string(), b.string(), "-o", dir.string(), "--frames", "5", "--onion", (out / "arm-onion.png").string(),
                      "--trajectories", (out / "arm-trajectories.png").string(), "--stats", (out / "arm-stats.json").string()}) != 0)
        return;
    const nlohmann::json r = nlohmann::json::parse(readFile((dir / "report.json").string()));
    const nlohmann::json s = nlohmann::json::parse(readFile((out / "arm-stats.json").string()));
    char line[200];
    std::snprintf(line, sizeof line, "%zu of %zu strokes matched automatically; matching %.1f ms, 5 inbetweens %.1f ms.",
                  r["intervals"][0]["matched_pairs"].size(), r["intervals"][0]["matched_pairs"].size() + r["intervals"][0]["unmatched_a"].size(),
                  s["stages_ms"]["match"].get<double>(), s["stages_ms"]["interpolate"].get<double>());
    report.section("BetweenIT inbetweening",
                   "Two keys of an arm (the elbow bends by 50°, the shoulder by 15°; key B's strokes are in another order and "
                   "one runs the other way). Strokes are matched by correspondence tracing, nodes move on logarithmic spirals "
                   "(arcs, not chords), strokes are interpolated intrinsically and twisted to keep their junction tangents. " +
                       std::string(line));
    report.figure("arm-onion.png", "onion skin: key A red, key B green, the middle inbetween in ink",
                  {"arm-inbetweens/report.json", "arm-inbetweens/inbetween_0003.json"});
    report.figure("arm-trajectories.png", "node trajectories with the inbetween positions");
}

}  // namespace toonalgo::cli
