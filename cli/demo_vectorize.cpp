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
    if (runVectorize({(out / "lineart.png").string(), "-o", (out / "lineart.vector.svg").string(), "--preview",
                      (out / "lineart.vectorized.png").string(), "--stats", (out / "lineart.stats.json").string()}) != 0)
        return;
    const nlohmann::json st = nlohmann::json::parse(readFile((out / "lineart.stats.json").string()));
    char line[200];
    std::snprintf(line, sizeof line, "%d strokes, %d endpoints, %d junctions; clustering %.0f ms, topology %.0f ms, centerlines %.0f ms.",
                  st["counts"]["output_strokes"].get<int>(), st["counts"]["endpoints"].get<int>(), st["counts"]["junctions"].get<int>(),
                  st["stages_ms"]["clustering"].get<double>(), st["stages_ms"]["topology"].get<double>(), st["stages_ms"]["centerlines"].get<double>());
    report.section("Vectorization (base method)",
                   "An icon rendered as 6 px line art, vectorized back: gradient clustering, MST topology with loop fixing, base "
                   "centerlines (reverse drawing at junctions is not in yet). " + std::string(line));
    report.figure("lineart.png", "the line art");
    report.figure("lineart.vectorized.png", "centerlines (red) and nodes over the line art", {"lineart.vector.svg"});
}

}  // namespace toonalgo::cli
