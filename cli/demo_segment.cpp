// The segmentation part of `toonalgo demo`: Smart Scribbles on the bundled phone sketch, through the
// `segment` command itself (so the demo shows exactly what users get).
#include "commands.h"
#include "demo_sections.h"

#include "toonalgo/core/atomic_file.h"

#include <nlohmann/json.hpp>

#include <cstdio>

namespace toonalgo::cli {

void demoSegmentation(const std::filesystem::path& samples, const std::filesystem::path& out, DemoReport& report)
{
    const auto sketch = samples / "strokestrip" / "phone.scap";
    const auto scribbles = samples / "scribbles" / "phone.scribbles.json";
    if (!std::filesystem::exists(sketch) || !std::filesystem::exists(scribbles)) return;
    const auto masks = out / "phone-masks";
    const int rc = runSegment({sketch.string(), "--scribbles", scribbles.string(), "-o", (out / "phone.segmented.svg").string(),
                               "--preview", (out / "phone.segmented.png").string(), "--masks", masks.string(), "--recolor",
                               "--layers", "--stats", (out / "phone.segment-stats.json").string()});
    if (rc != 0) return;
    runSegment({sketch.string(), "--scribbles", scribbles.string(), "-o", (out / "phone.segmented.json").string()});
    const nlohmann::json stats = nlohmann::json::parse(readFile((out / "phone.segment-stats.json").string()));
    char line[256];
    std::snprintf(line, sizeof line,
                  "%d segments, %d neighbour pairs; precompute %.0f ms, scribbles %.0f ms, solve %.0f ms, LazyBrush masks %.0f ms.",
                  stats["counts"]["segments"].get<int>(), stats["counts"]["neighbour_pairs"].get<int>(),
                  stats["stages_ms"]["precompute"].get<double>(), stats["stages_ms"]["scribbles"].get<double>(),
                  stats["stages_ms"]["solve"].get<double>(), stats["stages_ms"]["masks"].get<double>());
    report.section("Smart Scribbles segmentation",
                   "Eight rough scribbles (thick, pale) label the sketch's strokes as phone (blue) or hand (red); grey strokes "
                   "stay with the background label. Parameters of the seed's Table 5.1. LazyBrush then fills the area of each "
                   "label (opaquing). " + std::string(line));
    report.figure("phone.segmented.png", "labels, with the scribbles", {"phone.segmented.svg", "phone.segmented.json", "phone.segment-stats.json"});
    report.figure("phone-masks/opaquing.png", "LazyBrush area masks (opaquing)", {"phone-masks/mask-phone.png", "phone-masks/mask-hand.png"});
}

}  // namespace toonalgo::cli
