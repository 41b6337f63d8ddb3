// bench_inbetween hard and crowded (issue 14): repeated, symmetric, duplicated and crowded drawings.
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
namespace fs = std::filesystem;

namespace toonalgo::bench {

// (d) Issue 14's hard cases: drawings with repeated, symmetric and duplicated strokes, and the earlier
// icons scaled to 512 px, under large similarity motions (the first drawing of each family: the issue's
// 35°, ×1.25, (40, −25) px; the others: ±10–40°, ×0.8–1.25, shifts ≤ 40 px), key B shuffled and every
// other stroke reversed, loops included. A drawing is reproduced exactly when every vertex of the
// inbetweens at t = 0.25, 0.5, 0.75 lies within 0.05 px of the true spiral similarity and every stroke is
// matched.
struct CaseResult {
    double maxError = 0;  // px
    double matchedShare = 0;
    int strokes = 0, fallbacks = 0;
    bool exact() const { return maxError <= 0.05 && matchedShare >= 1.0; }
};

CaseResult similarityCase(KeyPair kp, const MatchParams& mp)
{
    CaseResult r;
    const int strokesA = kp.a.strokeCount(), strokesB = kp.b.strokeCount();
    const Matching m = matchWithCoverage(kp.a, kp.b, mp);
    if (std::getenv("BENCH_VERBOSE")) {
        int wrong = 0;
        for (const StrokeMatch& p : m.pairs) {
            const int bid = kp.b.stroke(p.b).id;
            if (bid >= 1000 && bid < 1000 + static_cast<int>(kp.order.size()) && kp.order[bid - 1000] != kp.a.stroke(p.a).id) ++wrong;
        }
        const GlobalMotion g = estimateGlobalMotion(kp.a, kp.b);
        std::printf("    %d strokes: %d wrong pairs, %zu unmatched A, %zu unmatched B; motion share %.2f, |z - z_true| %.2g\n", kp.a.strokeCount(), wrong,
                    m.unmatchedA.size(), m.unmatchedB.size(), g.share, std::abs(g.z - kp.z));
    }
    // Matched share: strokes of either key in a pair (a split stroke counts once, matched).
    r.strokes = strokesA;
    r.matchedShare = 1.0 - static_cast<double>(m.unmatchedA.size() + m.unmatchedB.size()) / std::max(1, strokesA + strokesB);
    const InbetweenModel model(kp.a, kp.b, m);
    const StrokeGraph f0 = model.frame(0);
    for (double t : {0.25, 0.5, 0.75}) {
        std::vector<GuardedStroke> guarded;
        const StrokeGraph ft = model.frame(t, nullptr, &guarded);
        r.fallbacks += static_cast<int>(guarded.size());
        for (const StrokeMatch& p : m.pairs) {
            const int id = kp.a.stroke(p.a).id, i0 = f0.findStroke(id), it = ft.findStroke(id);
            if (i0 < 0 || it < 0 || f0.stroke(i0).size() != ft.stroke(it).size()) { r.maxError = 1e9; continue; }
            const Stroke& s0 = f0.stroke(i0);
            for (int v = 0; v < s0.size(); ++v)
                r.maxError = std::max(r.maxError, (ft.stroke(it).points[v] - spiral(kp.z, kp.c, s0.points[v], t)).norm());
        }
    }
    return r;
}

struct FamilyReport {
    std::string name;
    int drawings = 0, exact = 0, strokes = 0, fallbacks = 0;
    double matched = 0, worstShare = 1, worstError = 0, meanError = 0;
    int worstIndex = -1;
    void add(const CaseResult& r, int index)
    {
        ++drawings;
        exact += r.exact();
        strokes += r.strokes;
        fallbacks += r.fallbacks;
        matched += r.matchedShare;
        worstShare = std::min(worstShare, r.matchedShare);
        meanError += std::min(r.maxError, 1e3);
        if (r.maxError > worstError) { worstError = r.maxError; worstIndex = index; }
    }
    void print() const
    {
        std::printf("  %-34s %4d drawings %6d strokes  exact %4d (%5.1f%%)  matched %6.2f%% (worst %6.2f%%)  max error: mean %.3g px, worst %.3g px (#%d)  fallbacks %d\n",
                    name.c_str(), drawings, strokes, exact, 100.0 * exact / std::max(1, drawings), 100.0 * matched / std::max(1, drawings), 100.0 * worstShare,
                    meanError / std::max(1, drawings), worstError, worstIndex, fallbacks);
    }
};

KeyPair issueMotion(const StrokeGraph& a, int index, std::mt19937& rng)
{
    if (index == 0) return makePairWith(a, 35 * M_PI / 180, 1.25, Vec2(40, -25), rng, true);
    std::uniform_real_distribution<double> ang(10, 40), sc(0.8, 1.25), sh(-40, 40);
    const double angle = ang(rng) * M_PI / 180 * (rng() % 2 ? 1 : -1), scale = sc(rng);
    const Vec2 shift(sh(rng), sh(rng));
    return makePairWith(a, angle, scale, shift, rng, true);
}

int hard(const std::string& iconDir, int perFamily, unsigned seed, bool plain)
{
    MatchParams mp;
    mp.globalMotion = !plain;
    std::printf("issue-14 hard cases, seed %u, %s matching\n", seed, plain ? "plain (position-blind seeds)" : "position-aware");
    std::vector<FamilyReport> all;
    FamilyReport total{"all drawings"};
    for (const bench::CaseFamily& fam : bench::hardFamilies()) {
        std::mt19937 rng(seed * 7919u + static_cast<unsigned>(fam.name.size()));
        FamilyReport rep{fam.name};
        for (int i = 0; i < perFamily; ++i) {
            const StrokeGraph a = fam.make(rng);
            const CaseResult r = similarityCase(issueMotion(a, i, rng), mp);
            rep.add(r, i);
            total.add(r, static_cast<int>(all.size()) * 1000 + i);
        }
        rep.print();
        all.push_back(rep);
    }
    if (!iconDir.empty()) {
        std::mt19937 rng(seed);
        FamilyReport rep{"tabler icons at 512 px"};
        int i = 0;
        std::vector<fs::path> files = icons(iconDir, 1000000);
        std::shuffle(files.begin(), files.end(), rng);
        for (const fs::path& f : files) {
            if (i >= perFamily * 4) break;
            StrokeGraph a;
            try { a = loadGraph(f.string()); } catch (...) { continue; }
            if (a.strokeCount() < 2) continue;
            const double k = 512 / std::max(1.0, a.canvasWidth);
            transformGraph(a, Eigen::Affine2d(Eigen::Scaling(k)));
            a.canvasWidth *= k;
            a.canvasHeight *= k;
            const CaseResult r = similarityCase(issueMotion(a, i, rng), mp);
            rep.add(r, i);
            total.add(r, 9000 + i);
            ++i;
        }
        rep.print();
    }
    total.print();
    return 0;
}

// (e) Crowded scenes: keys of 505 strokes of repeated motifs on 1024 px, key B a similarity of key A
// (±2–10°, ×0.95–1.05, shifts ≤ 20 px), shuffled, every other stroke reversed. Matched share and exactness
// over `scenes` scenes; then the timing of one scene (CPU time of this process and wall time; the
// minimum and the median of `repeats` runs): matching, model, 24 inbetweens; and one edit + the frame.
double cpuMs()
{
    timespec ts{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
    return ts.tv_sec * 1e3 + ts.tv_nsec / 1e6;
}

int crowdedScenes(int scenes, unsigned seed, int repeats, const std::string& writeKeys)
{
    std::mt19937 rng(seed);
    FamilyReport rep{"crowded scenes (505 strokes)"};
    std::vector<KeyPair> pairs;
    for (int i = 0; i < scenes; ++i) {
        const StrokeGraph a = bench::crowded(rng);
        std::uniform_real_distribution<double> ang(2, 10), sc(0.95, 1.05), sh(-20, 20);
        const double angle = ang(rng) * M_PI / 180 * (rng() % 2 ? 1 : -1), scale = sc(rng);
        const Vec2 shift(sh(rng), sh(rng));
        pairs.push_back(makePairWith(a, angle, scale, shift, rng, true));
        rep.add(similarityCase(pairs.back(), MatchParams()), i);
    }
    rep.print();
    const KeyPair& kp = pairs.front();
    if (!writeKeys.empty()) {
        fs::create_directories(writeKeys);
        saveGraph((fs::path(writeKeys) / "crowded_a.json").string(), kp.a);
        saveGraph((fs::path(writeKeys) / "crowded_b.json").string(), kp.b);
    }
    std::vector<double> cpu[4], wall[4];
    using clock = std::chrono::steady_clock;
    auto ms = [](auto d) { return std::chrono::duration<double, std::milli>(d).count(); };
    size_t shown = 0;
    for (int r = 0; r < repeats; ++r) {
        const double c0 = cpuMs();
        const auto w0 = clock::now();
        const Matching m = matchStrokes(kp.a, kp.b);
        const double c1 = cpuMs();
        const auto w1 = clock::now();
        const InbetweenModel model(kp.a, kp.b, m);
        const double c2 = cpuMs();
        const auto w2 = clock::now();
        for (double t : uniformTiming(24)) shown += model.frame(t).strokeCount();
        const double c3 = cpuMs();
        const auto w3 = clock::now();
        cpu[0].push_back(c1 - c0), cpu[1].push_back(c2 - c1), cpu[2].push_back(c3 - c2), cpu[3].push_back(c3 - c0);
        wall[0].push_back(ms(w1 - w0)), wall[1].push_back(ms(w2 - w1)), wall[2].push_back(ms(w3 - w2)), wall[3].push_back(ms(w3 - w0));
    }
    auto stat = [](std::vector<double> v) {
        std::sort(v.begin(), v.end());
        return std::pair<double, double>(v.front(), v[v.size() / 2]);
    };
    const char* names[4] = {"matching", "model", "24 inbetweens", "total"};
    std::printf("one scene, %d runs (min / median, ms):\n", repeats);
    for (int k = 0; k < 4; ++k) {
        const auto [cm, cmed] = stat(cpu[k]);
        const auto [wm, wmed] = stat(wall[k]);
        std::printf("  %-14s cpu %6.1f / %6.1f   wall %6.1f / %6.1f\n", names[k], cm, cmed, wm, wmed);
    }
    std::vector<double> edit;
    InbetweenSession session(kp.a, kp.b);
    for (int r = 0; r < repeats; ++r) {
        const Stroke target = kp.a.stroke((r * 37) % kp.a.strokeCount());
        const double c0 = cpuMs();
        session.unmatchAlong(Key::A, target.points, 1.0);
        shown += session.frame(0.5).strokeCount();
        edit.push_back(cpuMs() - c0);
        session.autoMatch();
    }
    const auto [em, emed] = stat(edit);
    std::printf("  one edit (unmatch along a stroke) + the frame on screen: cpu %.1f / %.1f ms (%zu strokes drawn in all)\n", em, emed, shown);
    return 0;
}

}  // namespace toonalgo::bench
