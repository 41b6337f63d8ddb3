// bench_inbetween — BetweenIT accuracy against inbetweens known by construction, and speed (issue 5;
// figures in manuals/inbetweening.md).
//
//   bench_inbetween similarity ICON_DIR [--max N]
//       key B = a similarity of key A (rotation 10–30°, scale 0.85–1.2, shift), strokes shuffled and every
//       other one reversed; the true inbetween is the spiral similarity at t. Ours vs per-vertex linear
//       interpolation of stroke i with stroke i (OpenToonz's scheme), at t = 0.25, 0.5, 0.75.
//   bench_inbetween speed ICON_DIR
//       keys of ~500 strokes (a grid of icons): matching + 24 inbetweens
//   bench_inbetween hard [--max N] [--seed S] [--icons ICON_DIR] [--plain]
//       issue 14: N drawings per family of repeated bars, bar charts, loops, symmetric and duplicated
//       drawings (+ 4N icons at 512 px) under large similarities; exact-similarity rate, matched share,
//       worst drawing. Seed 1 is the development set, seed 2 (default) the reported one. --plain: the
//       position-blind seeds of before.
//   bench_inbetween crowded [--max N] [--seed S] [--repeats R] [--write-keys DIR]
//       issue 14: N crowded scenes of 505 strokes (matched share, exactness), then CPU and wall timing of
//       matching + 24 inbetweens and of one edit + frame; --write-keys saves one scene's keys for the CLI.
// ICON_DIR: @tabler/icons' icons/outline (scripts/fetch-datasets.sh) or samples/tabler.
#include "toonalgo/core/build_nodes.h"
#include "toonalgo/core/resample.h"
#include "toonalgo/core/transform.h"
#include "toonalgo/inbetween/coverage.h"
#include "toonalgo/inbetween/global_motion.h"
#include "toonalgo/inbetween/session.h"
#include "toonalgo/io/graph_file.h"
#include "inbetween_cases.h"
#include "inbetween_pairs.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <complex>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <random>
#include <string>
#include <time.h>

using namespace toonalgo;
using namespace toonalgo::bench;
namespace fs = std::filesystem;

namespace {

int speed(const std::string& dir)
{
    // A grid of icons until ~500 strokes.
    std::vector<Stroke> all;
    int col = 0, row = 0;
    for (const fs::path& f : icons(dir, 100000)) {
        StrokeGraph g;
        try { g = loadGraph(f.string()); } catch (...) { continue; }
        for (Stroke s : g.strokes()) {
            for (Vec2& p : s.points) p += Vec2(col * 30.0, row * 30.0);
            all.push_back(s);
        }
        if (++col == 16) { col = 0; ++row; }
        if (all.size() >= 500) break;
    }
    const StrokeGraph a = graphFromStrokes(all, 16 * 30, (row + 1) * 30, 1e-6);
    // A tight pair: the whole grid turns by 2–4° and scales by up to 3 % (far icons still move by ~15 px,
    // half the grid spacing).
    std::mt19937 rng(5);
    const KeyPair kp = makePair(a, rng, 2, 4, 0.03);
    using clock = std::chrono::steady_clock;
    auto msOf = [](auto d) { return std::chrono::duration<double, std::milli>(d).count(); };
    const auto t0 = clock::now();
    const Matching m = matchStrokes(kp.a, kp.b);
    const auto t1 = clock::now();
    const InbetweenModel model(kp.a, kp.b, m);
    const auto t2 = clock::now();
    size_t total = 0;
    for (double t : uniformTiming(24)) total += model.frame(t).strokeCount();
    const auto t3 = clock::now();
    // The same keys with a smooth non-rigid wobble on B (every twister warp then works).
    {
        StrokeGraph wobbly = kp.b;
        for (int i = 0; i < wobbly.strokeCount(); ++i)
            for (Vec2& p : wobbly.stroke(i).points) p += Vec2(1.5 * std::sin(p.y() / 23.0), 1.5 * std::cos(p.x() / 19.0));
        for (int n = 0; n < wobbly.nodeCount(); ++n) {
            Vec2& p = wobbly.node(n).pos;
            p += Vec2(1.5 * std::sin(p.y() / 23.0), 1.5 * std::cos(p.x() / 19.0));
        }
        const auto w0 = clock::now();
        const Matching wm = matchStrokes(kp.a, wobbly);
        const InbetweenModel wmodel(kp.a, wobbly, wm);
        size_t wt = 0;
        for (double t : uniformTiming(24)) wt += wmodel.frame(t).strokeCount();
        const auto w1 = clock::now();
        std::printf("non-rigid (wobbled key B): matching + model + 24 inbetweens %.1f ms (%zu pairs, %zu strokes)\n", msOf(w1 - w0), wm.pairs.size(), wt);
    }
    // An edit in a session: the model is rebuilt and the frame on screen re-evaluated.
    InbetweenSession session(kp.a, kp.b);
    const Stroke target = kp.a.stroke(kp.a.strokeCount() / 2);
    const auto e0 = clock::now();
    session.unmatchAlong(Key::A, target.points, 1.0);
    const StrokeGraph shown = session.frame(0.5);
    const auto e1 = clock::now();
    session.addSeed(target.id, kp.b.stroke(0).id);
    const StrokeGraph shown2 = session.frame(0.5);
    const auto e2 = clock::now();
    std::printf("one edit + the frame on screen: unmatch %.1f ms, seed %.1f ms (%d and %d strokes shown)\n", msOf(e1 - e0), msOf(e2 - e1),
                shown.strokeCount(), shown2.strokeCount());
    std::printf("keys of %d strokes (tight: 2-4 deg, <= 3%% scale): matching %.1f ms (%zu pairs), model %.1f ms, 24 inbetweens %.1f ms (%zu strokes); total %.1f ms\n",
                a.strokeCount(), msOf(t1 - t0), m.pairs.size(), msOf(t2 - t1), msOf(t3 - t2), total, msOf(t3 - t0));
    return 0;
}

}  // namespace

int main(int argc, char** argv)
{
    const std::string mode = argc > 1 ? argv[1] : "";
    int max = 1000000;
    for (int i = 1; i + 1 < argc; ++i)
        if (std::string(argv[i]) == "--max") max = std::atoi(argv[i + 1]);
    if (mode == "similarity" && argc > 2) return similarity(argv[2], max);
    if (mode == "speed" && argc > 2) return speed(argv[2]);
    if (mode == "articulated") return articulated(std::min(max, 200));
    if (mode == "bending" && argc > 2) return bending(argv[2], max);
    {
        unsigned seed = 2;
        int repeats = 7;
        std::string icons, keys;
        bool plain = false;
        for (int i = 2; i < argc; ++i) {
            const std::string arg = argv[i];
            if (arg == "--seed" && i + 1 < argc) seed = static_cast<unsigned>(std::atoi(argv[++i]));
            else if (arg == "--icons" && i + 1 < argc) icons = argv[++i];
            else if (arg == "--repeats" && i + 1 < argc) repeats = std::atoi(argv[++i]);
            else if (arg == "--write-keys" && i + 1 < argc) keys = argv[++i];
            else if (arg == "--plain") plain = true;
        }
        if (mode == "hard") return hard(icons, max == 1000000 ? 30 : max, seed, plain);
        if (mode == "crowded") return crowdedScenes(max == 1000000 ? 10 : max, seed, std::max(1, repeats), keys);
    }
    std::fprintf(stderr, "usage: bench_inbetween similarity ICON_DIR [--max N] | articulated [--max N] | bending ICON_DIR [--max N] | speed ICON_DIR | hard [--max N] [--seed S] [--icons DIR] [--plain] | crowded [--max N] [--seed S] [--repeats R] [--write-keys DIR]\n");
    return 2;
}
