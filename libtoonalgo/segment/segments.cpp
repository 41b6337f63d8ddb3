#include "toonalgo/segment/segments.h"

#include "toonalgo/core/arc_length.h"

#include <algorithm>
#include <cmath>

namespace toonalgo {

std::vector<Segment> makeStrokeSegments(const Stroke& stroke, int strokeIndex, const SegmentOptions& opt)
{
    std::vector<Segment> out;
    if (stroke.size() < 2) return out;
    const std::vector<double> cum = cumulativeArcLength(stroke.points, stroke.closed);
    const double total = cum.back();
    if (!(total > 0)) return out;
    const int n = std::max(1, static_cast<int>(std::lround(total / std::max(opt.length, 1e-6))));
    const double step = total / n;
    std::vector<Vec2> pts(n + 1);
    for (int k = 0; k <= n; ++k) pts[k] = sampleStroke(stroke, cum, std::min(total, k * step)).point;
    if (!stroke.closed) pts[n] = stroke.points.back();

    out.resize(n);
    for (int k = 0; k < n; ++k) {
        Segment& s = out[k];
        s.stroke = strokeIndex;
        s.s0 = k * step;
        s.s1 = (k + 1) * step;
        s.p = 0.5 * (pts[k] + pts[k + 1]);
        const Vec2 dir = pts[k + 1] - pts[k];
        s.d = dir.norm() > 0 ? Vec2(dir.normalized()) : sampleStroke(stroke, cum, 0.5 * (s.s0 + s.s1)).tangent;
        const StrokeSample mid = sampleStroke(stroke, cum, 0.5 * (s.s0 + s.s1));
        s.time = stroke.hasTime() ? mid.time : strokeIndex * 1000.0 + 500.0 * (0.5 * (s.s0 + s.s1)) / total;
    }
    // Curvature from the tangent change across ±w segments (wrapping around loops).
    const int w = std::max(1, opt.curvatureWindow);
    for (int k = 0; k < n; ++k) {
        int lo = k - w, hi = k + w;
        if (stroke.closed) {
            lo = ((lo % n) + n) % n;
            hi = hi % n;
        } else {
            lo = std::max(lo, 0);
            hi = std::min(hi, n - 1);
        }
        Segment& s = out[k];
        const Vec2 &ta = out[lo].d, &tb = out[hi].d;
        const int span = stroke.closed ? 2 * w : (hi - lo);
        s.curvature = span > 0 ? Vec2(tb - ta) : Vec2(0, 0);
        const double turn = std::abs(std::atan2(ta.x() * tb.y() - ta.y() * tb.x(), ta.dot(tb)));
        const double arc = span * step;
        s.radius = turn > 1e-9 ? std::min(opt.radiusCap, arc / turn) : opt.radiusCap;
    }
    return out;
}

std::vector<Segment> makeSegments(const StrokeGraph& graph, const SegmentOptions& opt)
{
    std::vector<Segment> all;
    for (int i = 0; i < graph.strokeCount(); ++i) {
        std::vector<Segment> s = makeStrokeSegments(graph.stroke(i), i, opt);
        all.insert(all.end(), s.begin(), s.end());
    }
    return all;
}

}  // namespace toonalgo
