// bench_inbetween — BetweenIT accuracy against inbetweens known by construction, and speed (issue 5;
// figures in manuals/inbetweening.md).
//
//   bench_inbetween similarity ICON_DIR [--max N]
//       key B = a similarity of key A (rotation 10–30°, scale 0.85–1.2, shift), strokes shuffled and every
//       other one reversed; the true inbetween is the spiral similarity at t. Ours vs per-vertex linear
//       interpolation of stroke i with stroke i (OpenToonz's scheme), at t = 0.25, 0.5, 0.75.
//   bench_inbetween speed ICON_DIR
//       keys of ~500 strokes (a grid of icons): matching + 24 inbetweens
// ICON_DIR: @tabler/icons' icons/outline (scripts/fetch-datasets.sh) or samples/tabler.
#include "toonalgo/core/build_nodes.h"
#include "toonalgo/core/resample.h"
#include "toonalgo/core/transform.h"
#include "toonalgo/inbetween/session.h"
#include "toonalgo/io/graph_file.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <complex>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <random>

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

KeyPair makePair(const StrokeGraph& a, std::mt19937& rng, double minAngle = 10, double maxAngle = 30, double maxScale = 0.2)
{
    std::uniform_real_distribution<double> ang(minAngle, maxAngle), sc(1 - 0.75 * maxScale, 1 + maxScale), sh(-0.03, 0.03);
    const double angle = ang(rng) * M_PI / 180 * (rng() % 2 ? 1 : -1), scale = sc(rng);
    const Vec2 centre(a.canvasWidth / 2, a.canvasHeight / 2);
    const Eigen::Affine2d xf = Eigen::Translation2d(centre + Vec2(sh(rng), sh(rng)) * a.canvasWidth) * Eigen::Rotation2Dd(angle) *
                               Eigen::Scaling(scale) * Eigen::Translation2d(-centre);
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
        if (i % 2 && !s.closed) {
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
    std::fprintf(stderr, "usage: bench_inbetween similarity ICON_DIR [--max N] | articulated [--max N] | bending ICON_DIR [--max N] | speed ICON_DIR\n");
    return 2;
}
