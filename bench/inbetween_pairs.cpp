// Key pairs with known inbetweens and their errors (see inbetween_pairs.h).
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


KeyPair makePairWith(const StrokeGraph& a, double angle, double scale, const Vec2& shift, std::mt19937& rng, bool reverseClosed)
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

KeyPair makePair(const StrokeGraph& a, std::mt19937& rng, double minAngle, double maxAngle, double maxScale)
{
    std::uniform_real_distribution<double> ang(minAngle, maxAngle), sc(1 - 0.75 * maxScale, 1 + maxScale), sh(-0.03, 0.03);
    const double angle = ang(rng) * M_PI / 180 * (rng() % 2 ? 1 : -1), scale = sc(rng);
    const Vec2 shift = Vec2(sh(rng), sh(rng)) * a.canvasWidth;
    return makePairWith(a, angle, scale, shift, rng);
}



void Errors::print(const char* title) const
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

}  // namespace toonalgo::bench
