// bench_inbetween similarity, articulated and bending: motions whose inbetweens are known exactly.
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

}  // namespace toonalgo::bench
