#include "toonalgo/core/smooth.h"

#include <algorithm>
#include <cmath>

namespace toonalgo {
namespace {

// Centripetal Catmull–Rom segment P1→P2 (Barry–Goldman pyramid), u ∈ [0, 1].
struct CatmullRom {
    Vec2 p0, p1, p2, p3;
    double t0 = 0, t1 = 0, t2 = 0, t3 = 0;

    CatmullRom(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) : p0(a), p1(b), p2(c), p3(d)
    {
        auto knot = [](const Vec2& x, const Vec2& y) { return std::max(std::sqrt((y - x).norm()), 1e-12); };
        t1 = t0 + knot(p0, p1);
        t2 = t1 + knot(p1, p2);
        t3 = t2 + knot(p2, p3);
    }
    Vec2 at(double u) const
    {
        const double t = t1 + u * (t2 - t1);
        const Vec2 a1 = ((t1 - t) * p0 + (t - t0) * p1) / (t1 - t0);
        const Vec2 a2 = ((t2 - t) * p1 + (t - t1) * p2) / (t2 - t1);
        const Vec2 a3 = ((t3 - t) * p2 + (t - t2) * p3) / (t3 - t2);
        const Vec2 b1 = ((t2 - t) * a1 + (t - t0) * a2) / (t2 - t0);
        const Vec2 b2 = ((t3 - t) * a2 + (t - t1) * a3) / (t3 - t1);
        return ((t2 - t) * b1 + (t - t1) * b2) / (t2 - t1);
    }
};

double distanceToChord(const Vec2& p, const Vec2& a, const Vec2& b)
{
    const Vec2 ab = b - a;
    const double len2 = ab.squaredNorm();
    if (len2 <= 0) return (p - a).norm();
    const double t = std::clamp((p - a).dot(ab) / len2, 0.0, 1.0);
    return (p - (a + t * ab)).norm();
}

void subdivide(const CatmullRom& c, double ua, double ub, const Vec2& pa, const Vec2& pb, double tol, int depth,
               std::vector<double>& params)
{
    const double um = 0.5 * (ua + ub);
    const Vec2 pm = c.at(um);
    if (depth <= 0 || distanceToChord(pm, pa, pb) <= tol) return;
    subdivide(c, ua, um, pa, pm, tol, depth - 1, params);
    params.push_back(um);
    subdivide(c, um, ub, pm, pb, tol, depth - 1, params);
}

}  // namespace

Stroke subdivideAdaptive(const Stroke& stroke, double tolerance, int maxDepth)
{
    const int n = stroke.size();
    if (n < 2 || (stroke.closed && n < 3)) return stroke;
    Stroke out = stroke;
    out.points.clear();
    out.width.clear();
    out.time.clear();
    out.pressure.clear();
    auto vertex = [&](int i) -> Vec2 {
        if (stroke.closed) return stroke.points[((i % n) + n) % n];
        if (i < 0) return 2 * stroke.points[0] - stroke.points[1];  // reflected phantom vertex
        if (i >= n) return 2 * stroke.points[n - 1] - stroke.points[n - 2];
        return stroke.points[i];
    };
    auto lerp = [](const std::vector<double>& v, int i, int j, double u) { return v[i] + u * (v[j] - v[i]); };
    const int segments = stroke.closed ? n : n - 1;
    for (int i = 0; i < segments; ++i) {
        const int j = (i + 1) % n;
        const CatmullRom c(vertex(i - 1), vertex(i), vertex(i + 1), vertex(i + 2));
        std::vector<double> params{0.0};
        subdivide(c, 0.0, 1.0, stroke.points[i], stroke.points[j], tolerance, maxDepth, params);
        for (double u : params) {
            out.points.push_back(u == 0.0 ? stroke.points[i] : c.at(u));
            out.width.push_back(lerp(stroke.width, i, j, u));
            if (stroke.hasTime()) out.time.push_back(lerp(stroke.time, i, j, u));
            if (stroke.hasPressure()) out.pressure.push_back(lerp(stroke.pressure, i, j, u));
        }
    }
    if (!stroke.closed) {
        out.points.push_back(stroke.points.back());
        out.width.push_back(stroke.width.back());
        if (stroke.hasTime()) out.time.push_back(stroke.time.back());
        if (stroke.hasPressure()) out.pressure.push_back(stroke.pressure.back());
    }
    return out;
}

Stroke smoothTaubin(const Stroke& stroke, int iterations, double lambda, double mu)
{
    Stroke out = stroke;
    const int n = stroke.size();
    if (n < 3) return out;
    Polyline next(n);
    auto step = [&](double factor) {
        for (int i = 0; i < n; ++i) {
            const bool end = !stroke.closed && (i == 0 || i == n - 1);
            if (end) { next[i] = out.points[i]; continue; }
            const Vec2& prev = out.points[(i + n - 1) % n];
            const Vec2& succ = out.points[(i + 1) % n];
            next[i] = out.points[i] + factor * (0.5 * (prev + succ) - out.points[i]);
        }
        out.points.swap(next);
    };
    for (int k = 0; k < iterations; ++k) {
        step(lambda);
        step(mu);
    }
    return out;
}

}  // namespace toonalgo
