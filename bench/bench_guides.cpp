// bench_guides — guide stroke → updated frames (issue 20), the core's share of the Krita plugin's
// response: applyGuide on a session, then every inbetween of the interval evaluated and rendered to
// BGRA as the plugin writes them into the inbetween layer. Keys: a crowd of arms (samples/keys, the
// bundled arm key pair tiled COLS × ROWS at 0.3 scale: 6 strokes each), FRAMES inbetweens.
//   bench_guides [--cols 8] [--rows 6] [--frames 24] [--repeats 5]
// Prints per mode the median and minimum CPU time of this process (CLOCK_PROCESS_CPUTIME_ID) and wall
// time over the repeats (each on a fresh session), for the guide alone and guide + frames.
#include "toonalgo/core/build_nodes.h"
#include "toonalgo/core/transform.h"
#include "toonalgo/inbetween/guide_strokes.h"
#include "toonalgo/io/graph_file.h"
#include "toonalgo/render/render.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <string>
#include <vector>

using namespace toonalgo;

namespace {

double cpuSeconds()
{
    timespec ts{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
    return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

double wallSeconds() { return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count(); }

Vec2 place(int col, int row, const Vec2& p) { return Vec2(20 + 145 * col, 20 + 135 * row) + 0.3 * (p - Vec2(160, 100)); }

StrokeGraph crowd(const StrokeGraph& key, int cols, int rows)
{
    std::vector<Stroke> strokes;
    for (int row = 0; row < rows; ++row)
        for (int col = 0; col < cols; ++col) {
            StrokeGraph copy = key;
            transformGraph(copy, Eigen::Affine2d(Eigen::Translation2d(20 + 145 * col, 20 + 135 * row) * Eigen::Scaling(0.3) * Eigen::Translation2d(-160, -100)));
            for (const Stroke& s : copy.strokes()) strokes.push_back(s);
        }
    return graphFromStrokes(strokes, 20 + 145 * cols, 20 + 135 * rows, 1e-6);
}

double median(std::vector<double> v)
{
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
}

}  // namespace

int main(int argc, char** argv)
{
    int cols = 8, rows = 6, frames = 24, repeats = 5;
    for (int i = 1; i + 1 < argc; i += 2) {
        const std::string o = argv[i];
        const int v = std::atoi(argv[i + 1]);
        if (o == "--cols") cols = v;
        else if (o == "--rows") rows = v;
        else if (o == "--frames") frames = v;
        else if (o == "--repeats") repeats = v;
        else { std::fprintf(stderr, "error: unknown option %s\n", o.c_str()); return 2; }
    }
    if (cols < 1 || rows < 1 || frames < 1 || repeats < 1) { std::fprintf(stderr, "error: counts must be ≥ 1\n"); return 2; }
    const StrokeGraph armA = loadGraph(std::string(TOONALGO_SAMPLES_DIR) + "/keys/arm_a.json"), armB = loadGraph(std::string(TOONALGO_SAMPLES_DIR) + "/keys/arm_b.json");
    const StrokeGraph A = crowd(armA, cols, rows), B = crowd(armB, cols, rows);
    const int c = cols / 2, r = rows / 2;
    Polyline along, split;
    for (const Vec2& p : armA.stroke(armA.findStroke(2)).points) along.push_back(place(c, r, p) + Vec2(0.5, -0.3));
    split = {place(c, r, armA.stroke(armA.findStroke(0)).points[6]), place(c, r, armB.stroke(armB.findStroke(12)).points[6])};
    const Polyline trajectory{place(c, r, Vec2(430, 220)), place(c, r, Vec2(430, 220)) + Vec2(25, -30), place(c, r, Vec2(341.676, 110.299))};
    const Polyline occlusion{place(c, r, Vec2(205, 225)), place(c, r, Vec2(192.5, 192.5)), place(c, r, Vec2(180, 160))};
    struct Case { const char* name; GuideMode mode; Polyline guide; };
    const std::vector<Case> cases{{"correspondence (unmatch)", GuideMode::Correspondence, along}, {"salient (split)", GuideMode::Salient, split},
                                  {"trajectory", GuideMode::Trajectory, trajectory}, {"occlusion", GuideMode::Occlusion, occlusion}};
    std::printf("keys: %d strokes each (%d × %d arms), %d inbetweens rendered %d × %d px; %d repeats\n", A.strokeCount(), cols, rows, frames,
                static_cast<int>(A.canvasWidth), static_cast<int>(A.canvasHeight), repeats);
    std::vector<double> timing;
    for (int k = 1; k <= frames; ++k) timing.push_back(static_cast<double>(k) / (frames + 1));
    RenderOptions ro;
    ro.background = {0, 0, 0, 0};
    ro.colorMode = ColorMode::StrokeColor;
    ro.ink = {0, 0, 0, 1};
    std::printf("| guide | applied | guide CPU ms (median / min) | guide + %d frames CPU ms (median / min) | wall ms (median / min) |\n|---|---|---:|---:|---:|\n", frames);
    for (const Case& cs : cases) {
        std::vector<double> guideCpu, totalCpu, totalWall;
        bool applied = true;
        for (int rep = 0; rep < repeats; ++rep) {
            InbetweenSession s(A, B);
            s.setTiming(timing);
            const double c0 = cpuSeconds(), w0 = wallSeconds();
            const GuideResult res = applyGuide(s, cs.mode, cs.guide);
            const double c1 = cpuSeconds();
            size_t bytes = 0;
            for (double t : s.timing()) bytes += renderGraph(s.frame(t), ro).toBgra8().total();
            const double c2 = cpuSeconds(), w2 = wallSeconds();
            applied = applied && res.applied && bytes > 0;
            guideCpu.push_back(1000 * (c1 - c0));
            totalCpu.push_back(1000 * (c2 - c0));
            totalWall.push_back(1000 * (w2 - w0));
        }
        std::printf("| %s | %s | %.1f / %.1f | %.0f / %.0f | %.0f / %.0f |\n", cs.name, applied ? "yes" : "NO", median(guideCpu), *std::min_element(guideCpu.begin(), guideCpu.end()),
                    median(totalCpu), *std::min_element(totalCpu.begin(), totalCpu.end()), median(totalWall), *std::min_element(totalWall.begin(), totalWall.end()));
    }
    return 0;
}
