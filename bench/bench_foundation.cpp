// bench_foundation — timings of the foundation's hot paths, run on demand (never in tests):
//   build/release/bin/bench_foundation [SAMPLES_DIR]
// Prints one line per case: median wall time over repetitions. Figures are kept in bench/README.md.
#include "toonalgo/core/build_nodes.h"
#include "toonalgo/core/resample.h"
#include "toonalgo/core/spatial_index.h"
#include "toonalgo/io/graph_file.h"
#include "toonalgo/io/json_graph.h"
#include "toonalgo/io/svg_read.h"
#include "toonalgo/io/svg_write.h"
#include "toonalgo/render/render.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <functional>
#include <random>
#include <string>

using namespace toonalgo;

namespace {

double medianMs(const std::function<void()>& work, int reps)
{
    std::vector<double> t;
    for (int r = 0; r < reps; ++r) {
        const auto t0 = std::chrono::steady_clock::now();
        work();
        t.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
    }
    std::sort(t.begin(), t.end());
    return t[t.size() / 2];
}

void report(const char* name, double ms, const std::string& note) { std::printf("%-44s %10.2f ms   %s\n", name, ms, note.c_str()); }

StrokeGraph randomStrokes(int count, int segments, double extent, unsigned seed)
{
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> pos(0, extent), step(-6, 6);
    std::vector<Stroke> strokes;
    strokes.reserve(count);
    for (int i = 0; i < count; ++i) {
        Stroke s;
        s.points.emplace_back(pos(rng), pos(rng));
        for (int k = 0; k < segments; ++k) s.points.push_back(s.points.back() + Vec2(step(rng), step(rng)));
        s.width.assign(s.points.size(), 2.0);
        strokes.push_back(std::move(s));
    }
    return graphFromStrokes(std::move(strokes), extent, extent, 1e-9);
}

}  // namespace

int main(int argc, char** argv)
{
    const std::string samples = argc > 1 ? argv[1] : TOONALGO_SAMPLES_DIR;
    volatile double sink = 0;

    const StrokeGraph big = randomStrokes(100000, 3, 4000, 1);
    report("graphFromStrokes 1e5 strokes", medianMs([&] { sink = randomStrokes(100000, 3, 4000, 1).strokeCount(); }, 3), "incl. node snapping");
    report("StrokeIndex build, 3e5 segments", medianMs([&] { sink = StrokeIndex(big).segmentCount(); }, 5), "");
    const StrokeIndex index(big);
    std::mt19937 rng(2);
    std::uniform_real_distribution<double> q(0, 4000);
    std::vector<Vec2> queries(100000);
    for (Vec2& p : queries) p = Vec2(q(rng), q(rng));
    const double queryMs = medianMs([&] {
        for (const Vec2& p : queries) sink = sink + index.nearest(p).distance;
    }, 5);
    report("StrokeIndex 1e5 nearest queries", queryMs, std::to_string(queryMs * 1000.0 / 1e5) + " us/query");
    report("resampleSpacing 1e5 strokes at 1 px", medianMs([&] {
        for (const Stroke& s : big.strokes()) sink = sink + resampleSpacing(s, 1.0).size();
    }, 3), "");

    const StrokeGraph mid = randomStrokes(10000, 20, 2000, 3);
    std::string json, svg;
    const double writeJsonMs = medianMs([&] { json = writeJsonGraph(mid); }, 5);
    report("writeJsonGraph 1e4 strokes x 21 vertices", writeJsonMs, std::to_string(json.size() / 1024) + " KiB");
    report("readJsonGraph  (same)", medianMs([&] { sink = readJsonGraph(json).strokeCount(); }, 5), "");
    const double writeSvgMs = medianMs([&] { svg = writeSvg(mid); }, 5);
    report("writeSvg       (same)", writeSvgMs, std::to_string(svg.size() / 1024) + " KiB");
    report("readSvg        (same, metadata)", medianMs([&] { sink = readSvg(svg).strokeCount(); }, 5), "");
    SvgWriteOptions plain;
    plain.metadata = false;
    const std::string plainSvg = writeSvg(mid, plain);
    report("readSvg        (same, plain geometry)", medianMs([&] { sink = readSvg(plainSvg).strokeCount(); }, 5), "");

    const StrokeGraph phone = loadGraph(samples + "/strokestrip/phone.scap");
    for (double scale : {1.0, 4.0}) {
        RenderOptions o;
        o.scale = scale;
        const cv::Size sz = outputSize(phone, scale);
        const std::string name = "render phone.scap at scale " + std::to_string(static_cast<int>(scale));
        report(name.c_str(), medianMs([&] { sink = renderGraph(phone, o).width(); }, 5),
               std::to_string(sz.width) + "x" + std::to_string(sz.height) + " px, 119 strokes");
    }
    RenderOptions o;
    o.scale = 0.25;
    report("render 1e4 strokes x 21 vertices, 500 px", medianMs([&] { sink = renderGraph(mid, o).width(); }, 3), "");
    return sink < 0;
}
