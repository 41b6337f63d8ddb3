// bench_segment — Smart Scribbles speed and accuracy (issue 4; figures in manuals/segmentation.md).
//
//   bench_segment speed [--repeat R] [--lazybrush no] [--param …]
//       scaling curve (segments vs precompute/solve/re-solve CPU time, median of R runs) and a 1024×1024
//       LazyBrush mask
//   bench_segment strokestrip DIR [--max N]
//       StrokeStrip sketches (ground truth: cluster ids): the largest clusters are scribbled
//   bench_segment families [--drawings N] [--half dev|test|all] [--sizes 512,1024,2048] [--only clutter,several]
//       generated hard families (segment_families.h): ours, --preset seed and nearest scribble, mean and worst
//   bench_segment sweep [--drawings N] [--rounds R] [--plot OUT.png]
//       single-parameter sweeps (Fig. 5.15) fitted on the dev half, reported on the test half
//   bench_segment groups [--drawings N] [--half dev|test|all] [--sizes …] [--seed S]
//       the containment cue alone: share of stroke length inside an outline and how often it is its own part's
//   bench_segment causes [--drawings N] [--half dev|test|all] [--sizes …] [--only clutter,…]
//       the wrong stroke length split by cause: outlines, inner strokes in their own / another outline, loose ones
//       by the part of the outline of their time run
//   bench_segment picture FAMILY SEED OUT.png [--size S] [--param …]
//       one generated drawing: truth, ours, --preset seed, nearest scribble
//   bench_segment hanzi DIR [--max N]
//       hanzi-writer-data glyphs (ground truth: radStrokes vs the rest), medians drawn as overdrawn
//       sketchy strokes, stroke order as time (DIR: …/hanzi/package, from scripts/fetch-datasets.sh)
//
// Simulated scribbles: a rough pass (jitter σ = 2 px, smoothed) along the middle 60% of a target
// stroke, drawn fast (1.5 px/ms) or slow (0.2 px/ms). The baseline gives each stroke the label of the
// nearest scribble point. Accuracy = share of strokes whose label matches the ground truth.
#include "segment_sweep.h"

#include "toonalgo/core/arc_length.h"
#include "toonalgo/core/build_nodes.h"
#include "toonalgo/core/resample.h"
#include "toonalgo/core/smooth.h"
#include "toonalgo/io/graph_file.h"
#include "toonalgo/segment/lazybrush.h"
#include "toonalgo/segment/smart_scribbles.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <random>
#include <set>

using namespace toonalgo;
namespace fs = std::filesystem;

namespace {

// CPU time of the (single-threaded) process in ms: the machine is shared, wall time is not the code's.
double ms(const std::function<void()>& f)
{
    timespec a{}, b{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &a);
    f();
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &b);
    return 1e3 * (b.tv_sec - a.tv_sec) + 1e-6 * (b.tv_nsec - a.tv_nsec);
}

// A rough pass along the middle 60 % of `target`.
Stroke simulatedScribble(const Stroke& target, std::mt19937& rng, bool fast, double t0)
{
    Stroke s = resampleSpacing(target, 3.0);
    const int n = s.size();
    const int a = static_cast<int>(0.2 * n), b = std::max(a + 2, static_cast<int>(0.8 * n));
    Stroke out;
    std::normal_distribution<double> jitter(0, 2.0);
    for (int i = a; i < std::min(b, n); ++i) out.points.push_back(s.points[i] + Vec2(jitter(rng), jitter(rng)));
    if (out.points.size() < 2) out.points = {target.points.front(), target.points.back()};
    out.fillAttributes(2);
    out = smoothTaubin(out, 3);
    const double speed = fast ? 1.5 : 0.2;  // px/ms
    const auto cum = cumulativeArcLength(out.points, false);
    for (double c : cum) out.time.push_back(t0 + c / speed);
    return out;
}

// Each stroke takes the label of the nearest scribble point.
std::vector<std::string> nearestBaseline(const StrokeGraph& g, const std::vector<std::pair<Stroke, std::string>>& scribbles)
{
    std::vector<std::string> out;
    for (const Stroke& s : g.strokes()) {
        double best = 1e300;
        std::string label;
        for (const auto& [sc, l] : scribbles)
            for (const Vec2& q : sc.points)
                for (const Vec2& p : s.points)
                    if ((p - q).squaredNorm() < best) { best = (p - q).squaredNorm(); label = l; }
        out.push_back(label);
    }
    return out;
}

struct Score {
    double ours = 0, oursNoTime = 0, seed = 0, baseline = 0, background = 0, worstOurs = 1, worstBaseline = 1;
    int cases = 0;
    void add(double a, double b, double sd, double c, double bg)
    {
        ours += a;
        seed += sd;
        oursNoTime += b;
        baseline += c;
        background += bg;
        worstOurs = std::min(worstOurs, a);
        worstBaseline = std::min(worstBaseline, c);
        ++cases;
    }
    void print(const char* name) const
    {
        if (!cases) return;
        std::printf("  %-34s %5d cases | ours %.3f (worst %.3f) | without time %.3f | --preset seed %.3f (%.3f left to background) | nearest "
                    "scribble %.3f (worst %.3f)\n",
                    name, cases, ours / cases, worstOurs, oursNoTime / cases, seed / cases, background / cases, baseline / cases, worstBaseline);
    }
};

double accuracy(const std::vector<std::string>& got, const std::vector<std::string>& truth)
{
    int ok = 0;
    for (size_t i = 0; i < truth.size(); ++i) ok += got[i] == truth[i];
    return truth.empty() ? 1.0 : double(ok) / truth.size();
}

// Ours: the calibrated default with main's --param changes.
ScribbleParams oursParams = ScribbleParams::calibrated();

// Runs one labelling case: ground truth per stroke, scribbles (stroke, label). "background" is the share
// the seed's energy leaves to the background label.
void runCase(const StrokeGraph& g, const std::vector<std::string>& truth, const std::vector<std::pair<Stroke, std::string>>& scribbles,
             Locality locality, Score& score)
{
    auto solve = [&](ScribbleParams p) {
        SmartScribbles solver(g, p);
        for (const auto& [s, l] : scribbles) solver.addScribble(s, l, locality);
        const Labeling lab = solver.solve();
        std::vector<std::string> out;
        for (int l : lab.strokeLabel) out.push_back(lab.labels[l]);
        return out;
    };
    ScribbleParams noTime = oursParams;
    noTime.useTime = false;
    const std::vector<std::string> seed = solve(ScribbleParams::seed());
    const double bg = static_cast<double>(std::count(seed.begin(), seed.end(), std::string())) / std::max<size_t>(1, seed.size());
    score.add(accuracy(solve(oursParams), truth), accuracy(solve(noTime), truth), accuracy(seed, truth),
              accuracy(nearestBaseline(g, scribbles), truth), bg);
}

StrokeGraph synthetic(int segmentsWanted, unsigned seed)
{
    // Smooth random curves (a turning random walk), 60 px long on average, on a 1200 px artboard.
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> pos(50, 1150), turn(-0.15, 0.15), len(30, 90);
    std::vector<Stroke> strokes;
    int segments = 0;
    double t = 0;
    while (segments < segmentsWanted) {
        Stroke s;
        Vec2 p(pos(rng), pos(rng));
        double a = turn(rng) * 40;
        const double L = len(rng);
        for (double d = 0; d <= L; d += 5) {
            s.points.push_back(p);
            s.time.push_back(t);
            t += 8;
            a += turn(rng);
            p += 5 * Vec2(std::cos(a), std::sin(a));
        }
        t += 300;
        s.fillAttributes(2);
        segments += std::max(1, static_cast<int>(std::lround(strokeLength(s) / 5)));
        strokes.push_back(std::move(s));
    }
    return graphFromStrokes(std::move(strokes), 1200, 1200, 1e-6);
}

int speed(const ScribbleParams& params, int repeats, bool lazyBrush)
{
    std::printf("Smart Scribbles scaling (synthetic sketch, 1200 px artboard, 4 scribbles / 2 labels, single thread, CPU time, median of %d "
                "runs)\n", repeats);
    std::printf("%10s %10s %14s %12s %16s\n", "segments", "pairs", "precompute ms", "solve ms", "+1 scribble ms");
    auto median = [](std::vector<double> v) {
        std::sort(v.begin(), v.end());
        return v[v.size() / 2];
    };
    for (int n : {2000, 5000, 10000, 20000, 40000}) {
        const StrokeGraph g = synthetic(n, 7);
        std::vector<double> pre, solve, again;
        size_t segments = 0, pairs = 0;
        for (int run = 0; run < repeats; ++run) {
            std::unique_ptr<SmartScribbles> solver;
            pre.push_back(ms([&] { solver = std::make_unique<SmartScribbles>(g, params); }));
            std::mt19937 rng(3);
            for (int k = 0; k < 4; ++k) solver->addScribble(simulatedScribble(g.stroke(k * 37 % g.strokeCount()), rng, true, 0), k % 2 ? "a" : "b");
            Labeling l;
            solve.push_back(ms([&] { l = solver->solve(); }));
            // One more scribble: its affinities and a new solve on the kept neighbour graph and max-flow structure.
            again.push_back(ms([&] {
                solver->addScribble(simulatedScribble(g.stroke(11), rng, false, 0), "c");
                l = solver->solve();
            }));
            segments = solver->segments().size();
            pairs = solver->neighbourPairs();
        }
        std::printf("%10zu %10zu %14.1f %12.1f %16.1f\n", segments, pairs, median(pre), median(solve), median(again));
        std::fflush(stdout);
    }
    if (!lazyBrush) return 0;
    // LazyBrush: a 1024×1024 mask of a large closed shape with an inner hole.
    std::vector<Stroke> shapes;
    for (int ring = 0; ring < 2; ++ring) {
        Stroke s;
        const double r = ring ? 120 : 450;
        for (int k = 0; k < 400; ++k)
            s.points.emplace_back(512 + r * std::cos(2 * M_PI * k / 400) * (1 + 0.1 * std::sin(7 * 2 * M_PI * k / 400)),
                                  512 + r * std::sin(2 * M_PI * k / 400));
        s.closed = true;
        s.fillAttributes(3);
        s.label = ring ? "hole" : "body";
        shapes.push_back(s);
    }
    const StrokeGraph lb = graphFromStrokes(shapes, 1024, 1024, 1e-6);
    cv::Mat mask;
    const double t = ms([&] { mask = lazyBrushMask(lb, "body"); });
    std::printf("LazyBrush mask, 1024x1024 canvas (the solve is cropped to the label's bounds): %.1f ms, %d px inside\n", t, cv::countNonZero(mask));
    return 0;
}

int strokestrip(const std::string& dir, int maxFiles)
{
    std::vector<fs::path> files;
    for (const auto& e : fs::recursive_directory_iterator(dir))
        if (e.path().extension() == ".scap") files.push_back(e.path());
    std::sort(files.begin(), files.end());
    if (static_cast<int>(files.size()) > maxFiles) files.resize(maxFiles);
    std::map<std::string, Score> scores;
    std::mt19937 rng(11);
    for (const fs::path& f : files) {
        const StrokeGraph g = loadGraph(f.string());
        std::map<std::string, std::vector<int>> clusters;
        for (int i = 0; i < g.strokeCount(); ++i) clusters[g.stroke(i).label].push_back(i);
        // The three largest clusters are the labels; the task is to label their strokes (the rest of
        // the sketch is left out of the score: it has no label of its own).
        std::vector<std::pair<size_t, std::string>> bySize;
        for (const auto& [l, m] : clusters) bySize.emplace_back(m.size(), l);
        std::sort(bySize.rbegin(), bySize.rend());
        if (bySize.size() < 3 || bySize[2].first < 3) continue;
        StrokeGraph sub;
        std::vector<Stroke> kept;
        std::vector<std::string> truth;
        for (int c = 0; c < 3; ++c)
            for (int i : clusters[bySize[c].second]) {
                kept.push_back(g.stroke(i));
                truth.push_back(bySize[c].second);
            }
        // Keep drawing order (time) as in the sketch.
        std::vector<size_t> order(kept.size());
        for (size_t i = 0; i < order.size(); ++i) order[i] = i;
        std::sort(order.begin(), order.end(), [&](size_t a, size_t b) { return kept[a].time.front() < kept[b].time.front(); });
        std::vector<Stroke> sorted;
        std::vector<std::string> sortedTruth;
        for (size_t i : order) { sorted.push_back(kept[i]); sortedTruth.push_back(truth[i]); }
        sub = graphFromStrokes(sorted, g.canvasWidth, g.canvasHeight, 1e-6 * std::hypot(g.canvasWidth, g.canvasHeight));
        for (int perLabel : {1, 2, 3}) {
            for (bool fast : {true, false}) {
                std::vector<std::pair<Stroke, std::string>> scribbles;
                double t = 1e7;
                for (int c = 0; c < 3; ++c) {
                    const auto& members = clusters[bySize[c].second];
                    for (int k = 0; k < perLabel; ++k) {
                        const int idx = members[(k * 7919) % members.size()];
                        scribbles.emplace_back(simulatedScribble(g.stroke(idx), rng, fast, t), bySize[c].second);
                        t += 5000;
                    }
                }
                char name[64];
                std::snprintf(name, sizeof name, "%d scribble(s)/label, %s, global", perLabel, fast ? "fast" : "slow");
                runCase(sub, sortedTruth, scribbles, Locality::Global, scores[name]);
                std::snprintf(name, sizeof name, "%d scribble(s)/label, %s, speed", perLabel, fast ? "fast" : "slow");
                runCase(sub, sortedTruth, scribbles, Locality::Speed, scores[name]);
            }
        }
        std::fprintf(stderr, ".");
    }
    std::fprintf(stderr, "\n");
    std::printf("StrokeStrip sketches: label the strokes of the 3 largest clusters\n");
    for (const auto& [name, s] : scores) s.print(name.c_str());
    return 0;
}

int hanzi(const std::string& dir, int maxGlyphs)
{
    std::vector<fs::path> files;
    for (const auto& e : fs::directory_iterator(dir))
        if (e.path().extension() == ".json" && e.path().filename() != "package.json") files.push_back(e.path());
    std::sort(files.begin(), files.end());
    std::map<std::string, Score> scores;
    std::mt19937 rng(13);
    int used = 0;
    for (const fs::path& f : files) {
        if (used >= maxGlyphs) break;
        std::ifstream in(f);
        nlohmann::json j;
        try { in >> j; } catch (...) { continue; }
        if (!j.contains("radStrokes") || !j.contains("medians")) continue;
        std::set<int> rad(j["radStrokes"].begin(), j["radStrokes"].end());
        const int n = static_cast<int>(j["medians"].size());
        if (rad.empty() || static_cast<int>(rad.size()) >= n) continue;
        // Each median drawn twice, jittered (an overdrawn sketch), in stroke order; y flipped (y up).
        std::vector<Stroke> strokes;
        std::vector<std::string> truth;
        std::vector<int> firstOf(n);
        std::normal_distribution<double> jitter(0, 4.0);
        double t = 0;
        for (int k = 0; k < n; ++k) {
            firstOf[k] = static_cast<int>(strokes.size());
            for (int pass = 0; pass < 2; ++pass) {
                Stroke s;
                for (const auto& pt : j["medians"][k]) s.points.emplace_back(pt[0].get<double>() + jitter(rng), 900.0 - pt[1].get<double>() + jitter(rng));
                if (s.points.size() < 2) continue;
                s.fillAttributes(12);
                s = subdivideAdaptive(s, 1.0);
                for (int i = 0; i < s.size(); ++i) s.time.push_back(t + 400.0 * i / std::max(1, s.size() - 1));
                t += 700;
                strokes.push_back(std::move(s));
                truth.push_back(rad.count(k) ? "radical" : "rest");
            }
        }
        const StrokeGraph g = graphFromStrokes(strokes, 1024, 1024, 1e-3);
        for (int perLabel : {1, 2}) {
            std::vector<std::pair<Stroke, std::string>> scribbles;
            std::vector<int> radList(rad.begin(), rad.end()), restList;
            for (int k = 0; k < n; ++k) if (!rad.count(k)) restList.push_back(k);
            double ts = 1e7;
            for (int k = 0; k < perLabel; ++k) {
                scribbles.emplace_back(simulatedScribble(g.stroke(firstOf[radList[k % radList.size()]]), rng, true, ts += 3000), "radical");
                scribbles.emplace_back(simulatedScribble(g.stroke(firstOf[restList[(k * 3) % restList.size()]]), rng, true, ts += 3000), "rest");
            }
            char name[64];
            std::snprintf(name, sizeof name, "%d scribble(s)/label, global", perLabel);
            runCase(g, truth, scribbles, Locality::Global, scores[name]);
        }
        if (++used % 20 == 0) std::fprintf(stderr, ".");
    }
    std::fprintf(stderr, "\n");
    std::printf("hanzi-writer-data: radical strokes vs the rest (%d glyphs, overdrawn medians)\n", used);
    for (const auto& [name, s] : scores) s.print(name.c_str());
    return 0;
}

}  // namespace

int main(int argc, char** argv)
{
    const std::string mode = argc > 1 ? argv[1] : "speed";
    int maxItems = 1000000;
    for (int i = 1; i + 1 < argc; ++i)
        if (std::string(argv[i]) == "--max") maxItems = std::atoi(argv[i + 1]);
    auto option = [&](const std::string& name, const std::string& fallback) {
        for (int i = 1; i + 1 < argc; ++i)
            if (argv[i] == name) return std::string(argv[i + 1]);
        return fallback;
    };
    // --param NAME=VALUE (repeatable) on top of the calibrated preset, for families and sweep.
    ScribbleParams ours = ScribbleParams::calibrated();
    for (int i = 1; i + 1 < argc; ++i)
        if (std::string(argv[i]) == "--param") {
            const std::string kv = argv[i + 1];
            const size_t eq = kv.find('=');
            if (eq == std::string::npos) { std::fprintf(stderr, "--param NAME=VALUE\n"); return 2; }
            ours.set(kv.substr(0, eq), std::stod(kv.substr(eq + 1)));
        }
    oursParams = ours;
    auto sizesOption = [&] {  // --sizes A,B,… (px)
        std::vector<double> sizes;
        const std::string list = option("--sizes", "512,1024,2048");
        for (size_t a = 0; a < list.size();) {
            const size_t b = std::min(list.find(',', a), list.size());
            sizes.push_back(std::stod(list.substr(a, b - a)));
            a = b + 1;
        }
        return sizes;
    };
    if (mode == "families") {
        const std::vector<double> sizes = sizesOption();
        bench::onlyFamilies(option("--only", ""));
        return bench::families(sizes, std::stoi(option("--drawings", "10")), option("--half", "test"), ours);
    }
    if (mode == "groups") {
        const std::vector<double> sizes = sizesOption();
        return bench::groups(sizes, std::stoi(option("--drawings", "6")), option("--half", "dev"), ours, std::stoi(option("--seed", "-1")));
    }
    if (mode == "causes") return bench::causes(sizesOption(), std::stoi(option("--drawings", "6")), option("--half", "dev"), ours, option("--only", ""));
    if (mode == "picture" && argc > 4) {
        for (bench::Family f : bench::allFamilies())
            if (bench::familyName(f) == argv[2])
                return bench::picture(f, std::stod(option("--size", "1024")), static_cast<unsigned>(std::stoi(argv[3])), argv[4], ours);
        std::fprintf(stderr, "unknown family '%s'\n", argv[2]);
        return 2;
    }
    if (mode == "sweep") return bench::sweep(std::stoi(option("--drawings", "8")), std::stoi(option("--rounds", "1")), option("--plot", ""), ours);
    if (mode == "speed") return speed(ours, std::stoi(option("--repeat", "5")), option("--lazybrush", "yes") != "no");
    if (mode == "strokestrip" && argc > 2) return strokestrip(argv[2], maxItems);
    if (mode == "hanzi" && argc > 2) return hanzi(argv[2], maxItems);
    std::fprintf(stderr, "usage: bench_segment speed | families [--drawings N] [--half dev|test|all] [--sizes A,B] | sweep [--drawings N]\n"
                         "       [--rounds R] [--plot OUT.png] | picture FAMILY SEED OUT.png [--size S] | strokestrip DIR [--max N] | hanzi DIR [--max N]\n");
    return 2;
}
