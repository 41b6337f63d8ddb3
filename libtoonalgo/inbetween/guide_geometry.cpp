#include "guide_geometry.h"

#include "toonalgo/core/arc_length.h"
#include "toonalgo/core/resample.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace toonalgo::guide {

std::pair<double, double> closestOnStroke(const Stroke& s, const Vec2& p)
{
    const std::vector<double> cum = cumulativeArcLength(s.points, s.closed);
    double best = std::numeric_limits<double>::infinity(), at = 0;
    const int n = s.size(), segs = s.closed ? n : n - 1;
    for (int i = 0; i < segs; ++i) {
        const Vec2 a = s.points[i], ab = s.points[(i + 1) % n] - a;
        const double len2 = ab.squaredNorm();
        const double t = len2 > 0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
        const double d = (p - (a + t * ab)).norm();
        if (d < best) { best = d; at = cum[i] + t * std::sqrt(len2); }
    }
    return {best, at};
}

double distanceToPolyline(const Polyline& line, const Vec2& p)
{
    double best = std::numeric_limits<double>::infinity();
    for (size_t i = 0; i + 1 < line.size(); ++i) {
        const Vec2 a = line[i], ab = line[i + 1] - a;
        const double len2 = ab.squaredNorm();
        const double t = len2 > 0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
        best = std::min(best, (p - (a + t * ab)).norm());
    }
    if (line.size() == 1) best = (p - line[0]).norm();
    return best;
}

int nearestStroke(const StrokeGraph& g, const Vec2& p, double radius, int exclude)
{
    int best = -1;
    double bestD = radius;
    for (int i = 0; i < g.strokeCount(); ++i) {
        if (i == exclude) continue;
        const double d = closestOnStroke(g.stroke(i), p).first;
        if (d <= bestD) { bestD = d; best = i; }
    }
    return best;
}

double shareAlong(const Stroke& s, const Polyline& guide, double radius)
{
    const Stroke r = resampleCount(s, 16);
    int near = 0;
    for (const Vec2& p : r.points) near += distanceToPolyline(guide, p) <= radius;
    return static_cast<double>(near) / std::max(1, r.size());
}

}  // namespace toonalgo::guide
