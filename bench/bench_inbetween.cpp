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
using C = std::complex<double>;

namespace {

std::vector<fs::path> icons(const std::string& dir, int max)
{
    std::vector<fs::path> out;
    for (const auto& e : fs::directory_iterator(dir))
        if (e.path().extension() == ".svg") out.push_back(e.path());
    std::sort(out.begin(), out.end());
    if (static_cast<int>(out.size()) > max) out.resize(max);
    return out;
}

Vec2 spiral(C z, C c, const Vec2& p, double t)
{
    const C F = c / (1.0 - z);
    const C q = F + std::polar(std::pow(std::abs(z), t), std::arg(z) * t) * (C(p.x(), p.y()) - F);
    return {q.real(), q.imag()};
}

struct KeyPair {
    StrokeGraph a, b;
    C z, c;
    std::vector<int> order;  // b's stroke i comes from a's stroke order[i]
};

// Key B = key A rotated by `angle` (rad) and scaled about the canvas centre, then shifted (px); strokes
// shuffled, every other one reversed (closed ones too when reverseClosed: their start moves).
KeyPair makePairWith(const StrokeGraph& a, double angle, double scale, const Vec2& shift, std::mt19937& rng, bool reverseClosed = false)
{
    const Vec2 centre(a.canvasWidth / 2, a.canvasHeight / 2);
    const Eigen::Affine2d xf = Eigen::Translation2d(centre + shift) * Eigen::Rotation2Dd(angle) * Eigen::Scaling(scale) * Eigen::Translation2d(-centre);
    KeyPair kp;
    kp.a = a;
    StrokeGraph moved = a;
    transformGraph(moved, xf);
    kp.order.resize(a.strokeCount());
    for (int i = 0; i < a.strokeCount(); ++i) kp.order[i] = i;
    std::shuffle(kp.order.begin(), kp.order.end(), rng);
    std::vector<Stroke> strokes;
    for (size_t i = 0; i < kp.order.size(); ++i) {
        Stroke s = moved.stroke(kp.order[i]);
        s.id = static_cast<int>(1000 + i);
        if (i % 2 && (!s.closed || reverseClosed)) {
            std::reverse(s.points.begin(), s.points.end());
            std::reverse(s.width.begin(), s.width.end());
        }
        strokes.push_back(s);
    }
    kp.b = graphFromStrokes(strokes, a.canvasWidth, a.canvasHeight, 1e-6 * a.canvasDiagonal(), true);
    kp.z = std::polar(scale, angle);
    kp.c = C(xf.translation().x(), xf.translation().y());
    return kp;
}

KeyPair makePair(const StrokeGraph& a, std::mt19937& rng, double minAngle = 10, double maxAngle = 30, double maxScale = 0.2)
{
    std::uniform_real_distribution<double> ang(minAngle, maxAngle), sc(1 - 0.75 * maxScale, 1 + maxScale), sh(-0.03, 0.03);
    const double angle = ang(rng) * M_PI / 180 * (rng() % 2 ? 1 : -1), scale = sc(rng);
    const Vec2 shift = Vec2(sh(rng), sh(rng)) * a.canvasWidth;
    return makePairWith(a, angle, scale, shift, rng);
}

// Ours and the linear stroke-i-with-stroke-i baseline against a known inbetween `truth(p0, t)` of key A's
// points, for a key B whose strokes are key A's (moved) in the order `order`, every other one reversed.
struct Errors {
    double ours[3] = {0, 0, 0}, oursMax[3] = {0, 0, 0}, lin[3] = {0, 0, 0}, linMax[3] = {0, 0, 0};
    long n = 0, nl = 0;
    int strokes = 0, matched = 0, cases = 0;
    void print(const char* title) const
    {
        std::printf("%s: %d cases, %d strokes, %.1f%% matched automatically\n", title, cases, strokes, 100.0 * matched / std::max(1, strokes));
        // The seed's efficiency measure (6.5): interactions needed (one seed per stroke left unmatched)
        // against the strokes an inbetweener draws by hand for 3 inbetweens.
        std::printf("  efficiency: %d interactions vs %d strokes drawn by hand (3 inbetweens)\n", strokes - matched, 3 * strokes);
        const double ts[3] = {0.25, 0.5, 0.75};
        for (int k = 0; k < 3; ++k)
            std::printf("  t = %.2f   ours mean %.2e max %.2e   |   linear stroke i <-> i mean %.2e max %.2e\n", ts[k], ours[k] / std::max(1L, n / 3),
                        oursMax[k], lin[k] / std::max(1L, nl / 3), linMax[k]);
    }
};

void evaluate(const StrokeGraph& a, const StrokeGraph& b, const std::function<Vec2(int stroke, const Vec2&, double)>& truth, Errors& err)
{
    const Matching m = matchStrokes(a, b);
    err.strokes += a.strokeCount();
    err.matched += static_cast<int>(m.pairs.size());
    ++err.cases;
    const InbetweenModel model(a, b, m);
    const StrokeGraph f0 = model.frame(0);
    const double size = a.canvasDiagonal();
    const double ts[3] = {0.25, 0.5, 0.75};
    for (int k = 0; k < 3; ++k) {
        const StrokeGraph ft = model.frame(ts[k]);
        for (int i = 0; i < f0.strokeCount(); ++i) {
            const Stroke& s0 = f0.stroke(i);
            const int ai = a.findStroke(s0.id), j = ft.findStroke(s0.id);
            if (ai < 0 || j < 0 || ft.stroke(j).size() != s0.size()) continue;
            for (int v = 0; v < s0.size(); ++v) {
                const double e = (ft.stroke(j).points[v] - truth(ai, s0.points[v], ts[k])).norm() / size;
                err.ours[k] += e;
                err.oursMax[k] = std::max(err.oursMax[k], e);
                ++err.n;
            }
        }
        for (int i = 0; i < std::min(a.strokeCount(), b.strokeCount()); ++i) {
            const Stroke ra = resampleCount(a.stroke(i), 32), rb = resampleCount(b.stroke(i), 32);
            for (int v = 0; v < ra.size() && v < rb.size(); ++v) {
                const double e = ((1 - ts[k]) * ra.points[v] + ts[k] * rb.points[v] - truth(i, ra.points[v], ts[k])).norm() / size;
                err.lin[k] += e;
                err.linMax[k] = std::max(err.linMax[k], e);
                ++err.nl;
            }
        }
    }
}

// Key B from key A's strokes moved by `move`, shuffled, every other one reversed.
StrokeGraph shuffledKey(const StrokeGraph& a, const std::function<Vec2(int, const Vec2&)>& move, std::mt19937& rng)
{
    std::vector<int> order(a.strokeCount());
    for (int i = 0; i < a.strokeCount(); ++i) order[i] = i;
    std::shuffle(order.begin(), order.end(), rng);
    std::vector<Stroke> strokes;
    for (size_t i = 0; i < order.size(); ++i) {
        Stroke s = a.stroke(order[i]);
        for (Vec2& p : s.points) p = move(order[i], p);
        s.id = static_cast<int>(1000 + i);
        if (i % 2 && !s.closed) {
            std::reverse(s.points.begin(), s.points.end());
            std::reverse(s.width.begin(), s.width.end());
        }
        strokes.push_back(s);
    }
    return graphFromStrokes(strokes, a.canvasWidth, a.canvasHeight, 1e-6 * a.canvasDiagonal(), true);
}

// (b) Articulated chains: limbs (bent strokes) joined at joints, each joint turning by its own angle.
int articulated(int cases)
{
    std::mt19937 rng(31);
    std::uniform_real_distribution<double> u(0, 1);
    Errors err;
    for (int c = 0; c < cases; ++c) {
        struct Limb { int chain, index; };
        std::vector<Stroke> strokes;
        std::vector<Limb> limbs;
        std::vector<std::vector<Vec2>> joints;
        std::vector<std::vector<double>> angles;
        for (int ch = 0; ch < 4; ++ch) {
            std::vector<Vec2> js{Vec2(100 + 250 * (ch % 2), 100 + 250 * (ch / 2))};
            std::vector<double> an;
            double dir = u(rng) * 2 * M_PI;
            for (int l = 0; l < 3; ++l) {
                dir += (u(rng) - 0.5);
                js.push_back(js.back() + (50 + 40 * u(rng)) * Vec2(std::cos(dir), std::sin(dir)));
                an.push_back((u(rng) - 0.5) * 1.2);  // up to ±34° per joint
                Stroke s;
                const Vec2 p0 = js[l], p1 = js[l + 1], nrm = Vec2(-(p1 - p0).y(), (p1 - p0).x()).normalized();
                const double bulge = (u(rng) - 0.5) * 20;
                for (int k = 0; k <= 16; ++k) s.points.push_back(p0 + (p1 - p0) * (k / 16.0) + nrm * bulge * std::sin(M_PI * k / 16));
                s.fillAttributes(3);
                strokes.push_back(s);
                limbs.push_back({ch, l});
            }
            joints.push_back(js);
            angles.push_back(an);
        }
        const StrokeGraph a = graphFromStrokes(strokes, 600, 600, 1e-6);
        // Limb l of a chain turns by angles[0] + … + angles[l] about the chain's joints, outermost last.
        auto pose = [&](int stroke, const Vec2& p, double t) {
            const Limb& L = limbs[stroke];
            Vec2 q = p;
            for (int j = L.index; j >= 0; --j) {
                const Vec2 c = joints[L.chain][j];
                q = c + Eigen::Rotation2Dd(t * angles[L.chain][j]) * (q - c);
            }
            return q;
        };
        const StrokeGraph b = shuffledKey(a, [&](int s, const Vec2& p) { return pose(s, p, 1.0); }, rng);
        evaluate(a, b, pose, err);
    }
    err.print("articulated chains (4 chains x 3 limbs, joints turning up to 34 deg, shuffled, half reversed)");
    return 0;
}

// (c) Smooth non-rigid bending of icons: p ↦ c + R(θ·(x − c_x)/w)(p − c), θ = 40°.
int bending(const std::string& dir, int max)
{
    std::mt19937 rng(41);
    Errors err;
    for (const fs::path& f : icons(dir, max)) {
        StrokeGraph a;
        try { a = loadGraph(f.string()); } catch (...) { continue; }
        if (a.strokeCount() < 2) continue;
        const Vec2 c(a.canvasWidth / 2, a.canvasHeight / 2);
        const double w = a.canvasWidth, theta = 40 * M_PI / 180;
        auto bend = [&](int, const Vec2& p, double t) { return Vec2(c + Eigen::Rotation2Dd(t * theta * (p.x() - c.x()) / w) * (p - c)); };
        const StrokeGraph b = shuffledKey(a, [&](int s, const Vec2& p) { return bend(s, p, 1.0); }, rng);
        evaluate(a, b, bend, err);
    }
    err.print("bent icons (40 deg across the width, shuffled, half reversed)");
    return 0;
}

int similarity(const std::string& dir, int max)
{
    std::mt19937 rng(21);
    double oursMean[3] = {0, 0, 0}, oursMax[3] = {0, 0, 0}, linMean[3] = {0, 0, 0}, linMax[3] = {0, 0, 0};
    const double ts[3] = {0.25, 0.5, 0.75};
    long vertices = 0, linVertices = 0;
    int strokes = 0, matched = 0, cases = 0, exact = 0;
    for (const fs::path& f : icons(dir, max)) {
        StrokeGraph a;
        try { a = loadGraph(f.string()); } catch (...) { continue; }
        if (a.strokeCount() < 2) continue;
        const KeyPair kp = makePair(a, rng);
        const Matching m = matchStrokes(kp.a, kp.b);
        strokes += a.strokeCount();
        matched += static_cast<int>(m.pairs.size());
        ++cases;
        const InbetweenModel model(kp.a, kp.b, m);
        const StrokeGraph f0 = model.frame(0);
        const double size = a.canvasDiagonal();
        double worstHere = 0;
        for (int k = 0; k < 3; ++k) {
            const StrokeGraph ft = model.frame(ts[k]);
            for (int i = 0; i < f0.strokeCount(); ++i) {
                const Stroke& s0 = f0.stroke(i);
                const int j = ft.findStroke(s0.id);
                if (j < 0 || ft.stroke(j).size() != s0.size()) continue;
                for (int v = 0; v < s0.size(); ++v) {
                    const double e = (ft.stroke(j).points[v] - spiral(kp.z, kp.c, s0.points[v], ts[k])).norm() / size;
                    oursMean[k] += e;
                    oursMax[k] = std::max(oursMax[k], e);
                    worstHere = std::max(worstHere, e);
                    if (k == 0) ++vertices;
                }
            }
            if (k == 2 && worstHere <= 1e-6) ++exact;
            // OpenToonz's scheme: stroke i with stroke i, vertex by vertex, linearly.
            for (int i = 0; i < a.strokeCount(); ++i) {
                const int n = 32;
                const Stroke ra = resampleCount(kp.a.stroke(i), n), rb = resampleCount(kp.b.stroke(i), n);
                if (ra.size() != rb.size()) continue;
                for (int v = 0; v < ra.size(); ++v) {
                    const Vec2 lin = (1 - ts[k]) * ra.points[v] + ts[k] * rb.points[v];
                    const double e = (lin - spiral(kp.z, kp.c, ra.points[v], ts[k])).norm() / size;
                    linMean[k] += e;
                    linMax[k] = std::max(linMax[k], e);
                    if (k == 0) ++linVertices;
                }
            }
        }
    }
    std::printf("similarity keys (shuffled, half reversed): %d icon pairs, %d strokes, %.1f%% matched automatically\n", cases, strokes,
                100.0 * matched / std::max(1, strokes));
    std::printf("icon pairs reproduced exactly (every vertex within 1e-6 of the diagonal at all t): %d of %d\n", exact, cases);
    std::printf("distance to the true inbetween, in units of the drawing's diagonal:\n");
    for (int k = 0; k < 3; ++k)
        std::printf("  t = %.2f   ours mean %.2e max %.2e   |   linear stroke i <-> i mean %.2e max %.2e\n", ts[k], oursMean[k] / std::max(1L, vertices),
                    oursMax[k], linMean[k] / std::max(1L, linVertices), linMax[k]);
    return 0;
}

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
