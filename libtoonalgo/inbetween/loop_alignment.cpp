// Closed strokes in vertex correspondence (seed 6.3.3); see loop_alignment.h.
#include "loop_alignment.h"

#include "spiral_motion.h"

#include "toonalgo/core/arc_length.h"
#include "toonalgo/core/resample.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace toonalgo::inbetween_detail {

Stroke loopStartingAt(const Stroke& s, const Vec2& p)
{
    const int n = s.size();
    double best = std::numeric_limits<double>::infinity(), at = 0;
    int seg = 0;
    for (int i = 0; i < n; ++i) {
        const Vec2 a = s.points[i], ab = s.points[(i + 1) % n] - a;
        const double len2 = ab.squaredNorm();
        const double u = len2 > 0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
        const double d = (p - (a + u * ab)).squaredNorm();
        if (d < best) { best = d; seg = i; at = u; }
    }
    Stroke out = s;
    out.points.clear();
    out.width.clear();
    const auto widthAt = [&](int i) { return i < static_cast<int>(s.width.size()) ? s.width[i] : 1.0; };
    const int j = (seg + 1) % n;
    const Vec2 start = s.points[seg] + at * (s.points[j] - s.points[seg]);
    const double w = (1 - at) * widthAt(seg) + at * widthAt(j);
    out.points.push_back(start);
    out.width.push_back(w);
    for (int k = 0; k < n; ++k) {
        const int i = (j + k) % n;
        if (k == n - 1 && at <= 1e-12) break;  // the start is a vertex already: not twice
        if (k == 0 && at >= 1 - 1e-12) continue;
        out.points.push_back(s.points[i]);
        out.width.push_back(widthAt(i));
    }
    out.time.clear();
    out.pressure.clear();
    return out;
}

// Key B's loop oriented like key A's (resampled ra, n vertices) and starting at the point that corresponds
// to A's first vertex: the matching's shift is coarse (one of 32 samples), so the start is refined by
// the least-squares similarity of the two loops, projected onto B — exact for a similarity motion.
Stroke alignedLoop(const Stroke& ra, const Stroke& b, const StrokeMatch& m, int n, const GlobalMotion& motion)
{
    Stroke loop = b;
    loop.time.clear();
    loop.pressure.clear();
    if (loop.width.size() != loop.points.size()) loop.width.assign(loop.points.size(), 1.0);
    if (m.reversed) {
        std::reverse(loop.points.begin(), loop.points.end());
        std::reverse(loop.width.begin(), loop.width.end());
    }
    // Coarse start: B's sample `shift` (of 32, in B's own direction), as the matching measured it.
    const std::vector<double> cum = cumulativeArcLength(b.points, true);
    Vec2 start = b.points.front();
    if (m.shift != 0) start = sampleStroke(b, cum, cum.back() * m.shift / 32.0).point;
    // With the keys' global motion the start is where it takes A's (exact for a similarity, and the only
    // way for a symmetric loop such as a circle, whose own fit cannot tell its start).
    if (motion.share > 0) {
        const Stroke even = resampleCount(loop, n);  // arc-length centroids, comparable with ra's
        Vec2 ca(0, 0), cb(0, 0);
        for (const Vec2& p : ra.points) ca += p;
        for (const Vec2& p : even.points) cb += p;
        ca /= static_cast<double>(std::max<size_t>(1, ra.points.size()));
        cb /= static_cast<double>(std::max<size_t>(1, even.points.size()));
        const double size = strokeLength(ra) / (2 * M_PI);
        if ((motion.apply(ca) - cb).norm() <= 0.05 * size + 1e-9)  // this loop moves with the drawing
            return resampleCount(loopStartingAt(loop, motion.apply(ra.points.front())), n);
    }
    Stroke rb = resampleCount(loopStartingAt(loop, start), n);
    for (int iter = 0; iter < 3; ++iter) {
        C ca(0, 0), cb(0, 0);
        for (int k = 0; k < n; ++k) { ca += cx(ra.points[k]); cb += cx(rb.points[k]); }
        ca /= double(n);
        cb /= double(n);
        C num(0, 0);
        double den = 0;
        for (int k = 0; k < n; ++k) {
            num += (cx(rb.points[k]) - cb) * std::conj(cx(ra.points[k]) - ca);
            den += std::norm(cx(ra.points[k]) - ca);
        }
        if (den <= 1e-18) break;
        const C z = num / den;
        const Vec2 target = vec(z * (cx(ra.points[0]) - ca) + cb);
        if ((target - rb.points[0]).norm() < 1e-9) break;
        rb = resampleCount(loopStartingAt(loop, target), n);
    }
    return rb;
}

}  // namespace toonalgo::inbetween_detail
