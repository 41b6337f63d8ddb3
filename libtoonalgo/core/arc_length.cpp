#include "toonalgo/core/arc_length.h"

#include <algorithm>
#include <cmath>

namespace toonalgo {

std::vector<double> cumulativeArcLength(const Polyline& points, bool closed)
{
    std::vector<double> cum;
    if (points.empty()) return cum;
    cum.reserve(points.size() + 1);
    cum.push_back(0.0);
    for (size_t i = 1; i < points.size(); ++i) cum.push_back(cum.back() + (points[i] - points[i - 1]).norm());
    if (closed && points.size() > 1) cum.push_back(cum.back() + (points.front() - points.back()).norm());
    return cum;
}

double strokeLength(const Polyline& points, bool closed)
{
    // The same sum as cumulativeArcLength's last entry, without its array (sortEnds asks per stroke end).
    double L = 0.0;
    for (size_t i = 1; i < points.size(); ++i) L += (points[i] - points[i - 1]).norm();
    if (closed && points.size() > 1) L += (points.front() - points.back()).norm();
    return L;
}

StrokeSample sampleStroke(const Stroke& stroke, const std::vector<double>& cum, double s)
{
    StrokeSample out;
    const int n = stroke.size();
    if (n == 0) return out;
    auto attr = [](const std::vector<double>& v, int i, int j, double t) {
        return v.empty() ? 0.0 : v[i] + t * (v[j] - v[i]);
    };
    if (n == 1 || cum.back() <= 0) {
        out.point = stroke.points[0];
        out.width = stroke.width.empty() ? 0 : stroke.width[0];
        out.time = stroke.time.empty() ? 0 : stroke.time[0];
        out.pressure = stroke.pressure.empty() ? 0 : stroke.pressure[0];
        return out;
    }
    const double total = cum.back();
    if (stroke.closed) {
        s = std::fmod(s, total);
        if (s < 0) s += total;
    } else {
        s = std::clamp(s, 0.0, total);
    }
    const int segments = static_cast<int>(cum.size()) - 1;
    // Segment k spans [cum[k], cum[k+1]]; find the last k with cum[k] <= s.
    int k = static_cast<int>(std::upper_bound(cum.begin(), cum.end(), s) - cum.begin()) - 1;
    k = std::clamp(k, 0, segments - 1);
    // Skip zero-length segments so the tangent is meaningful.
    while (k < segments - 1 && cum[k + 1] - cum[k] <= 0) ++k;
    const int i = k;
    const int j = (k + 1) % n;
    const double segLen = cum[k + 1] - cum[k];
    const double t = segLen > 0 ? std::clamp((s - cum[k]) / segLen, 0.0, 1.0) : 0.0;
    const Vec2& a = stroke.points[i];
    const Vec2& b = stroke.points[j];
    out.point = a + t * (b - a);
    if (segLen > 0) out.tangent = (b - a) / segLen;
    out.width = attr(stroke.width, i, j, t);
    out.time = attr(stroke.time, i, j, t);
    out.pressure = attr(stroke.pressure, i, j, t);
    out.segment = k;
    out.t = t;
    return out;
}

}  // namespace toonalgo
