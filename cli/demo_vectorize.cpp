// The vectorization part of `toonalgo demo`: a bundled icon rendered as clean line art, then vectorized
// back through the `vectorize` command itself.
#include "commands.h"
#include "demo_sections.h"

#include "toonalgo/core/atomic_file.h"
#include "toonalgo/core/transform.h"
#include "toonalgo/io/graph_file.h"
#include "toonalgo/render/render.h"

#include <nlohmann/json.hpp>

#include <cstdio>

namespace toonalgo::cli {

void demoVectorization(const std::filesystem::path& samples, const std::filesystem::path& out, DemoReport& report)
{
    const auto icon = samples / "tabler" / "building-bridge.svg";
    if (!std::filesystem::exists(icon)) return;
    StrokeGraph g = loadGraph(icon.string());
    transformGraph(g, Eigen::Affine2d(Eigen::Scaling(10.0)), false);  // 240 px, lines stay thin: 2 px × 3
    g.canvasWidth = g.canvasHeight = 240;
    for (int i = 0; i < g.strokeCount(); ++i)
        for (double& w : g.stroke(i).width) w = 6;
    RenderOptions o;
    o.ink = {0, 0, 0, 1};
    writePng((out / "lineart.png").string(), renderGraph(g, o));
    const std::string art = (out / "lineart.png").string();
    if (runVectorize({art, "-o", (out / "lineart.vector.svg").string(), "--preview", (out / "lineart.vectorized.png").string(), "--stats",
                      (out / "lineart.stats.json").string()}) != 0 ||
        runVectorize({art, "--base", "-o", (out / "lineart.base.svg").string(), "--preview", (out / "lineart.base.png").string()}) != 0)
        return;
    const nlohmann::json st = nlohmann::json::parse(readFile((out / "lineart.stats.json").string()));
    const nlohmann::json& c = st["counts"];
    char line[260];
    std::snprintf(line, sizeof line,
                  "%d strokes, %d ambiguous junction regions; clustering %.0f ms, topology %.0f ms, base centerlines %.0f ms, reverse drawing %.0f ms.",
                  c["output_strokes"].get<int>(), c["ambiguous_regions"].get<int>(), 1000 * c["seconds_clustering"].get<double>(),
                  1000 * c["seconds_topology"].get<double>(), 1000 * c["seconds_centerlines"].get<double>(), 1000 * c["seconds_reverse drawing"].get<double>());
    report.section("Vectorization",
                   "An icon rendered as 6 px line art, vectorized back: gradient clustering, MST topology with loop fixing, base "
                   "centerlines, then reverse drawing at the junctions (Hermite candidates, stroke-curvature, Algorithm 1 with t = 20°). " +
                       std::string(line));
    report.figure("lineart.png", "the line art");
    report.figure("lineart.vectorized.png", "with reverse drawing: centerlines (red) and nodes", {"lineart.vector.svg"});
    report.figure("lineart.base.png", "the base method (--base): centerlines bend into the junctions", {"lineart.base.svg"});
}

}  // namespace toonalgo::cli
