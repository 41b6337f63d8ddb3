// A stroke's continuous moving frame by arc length (seed 3.4.1).
#include "toonalgo/hybrid/centerline_frame.h"

#include "toonalgo/core/arc_length.h"

#include <algorithm>
#include <cmath>

namespace toonalgo {

double arcLengthAt(const std::vector<double>& cumulative, int segment, double t)
{
    if (cumulative.size() < 2) return 0;
    const int seg = std::clamp(segment, 0, static_cast<int>(cumulative.size()) - 2);
    return cumulative[seg] + t * (cumulative[seg + 1] - cumulative[seg]);
}

CenterlineFrame::CenterlineFrame(const Stroke& stroke) : points_(stroke.points), closed_(stroke.closed && stroke.size() > 2)
{
    const int n = static_cast<int>(points_.size());
    cumulative_ = cumulativeArcLength(points_, closed_);
    length_ = cumulative_.empty() ? 0 : cumulative_.back();
    width_ = stroke.width;
    width_.resize(n, width_.empty() ? 1.0 : width_.back());
    const int segments = closed_ ? n : n - 1;
    std::vector<Vec2> segDir(std::max(segments, 0), Vec2(1, 0));
    for (int i = 0; i < segments; ++i) {
        const Vec2 d = points_[(i + 1) % n] - points_[i];
        segDir[i] = d.norm() > 1e-12 ? Vec2(d.normalized()) : (i > 0 ? segDir[i - 1] : Vec2(1, 0));
    }
    vertexTangent_.assign(n, Vec2(1, 0));
    for (int i = 0; i < n && segments > 0; ++i) {
        Vec2 t;
        if (closed_) t = segDir[(i + segments - 1) % segments] + segDir[i % segments];
        else if (i == 0) t = segDir[0];
        else if (i == n - 1) t = segDir[segments - 1];
        else t = segDir[i - 1] + segDir[i];
        vertexTangent_[i] = t.norm() > 1e-9 ? Vec2(t.normalized()) : segDir[std::min(i, segments - 1)];
    }
}

CenterlineFrame::Sample CenterlineFrame::at(double s) const
{
    int segment = -1;
    return at(s, segment);
}

int CenterlineFrame::segmentOf(double& s, int hint, double& u) const
{
    if (closed_) s = s - length_ * std::floor(s / length_);
    else s = std::clamp(s, 0.0, length_);
    // The segment with cumulative[seg] <= s < cumulative[seg + 1] (the last one at the end): walked from the
    // hint, since a splat's queries stay on or next to its closest point's segment; else binary search.
    const int last = static_cast<int>(cumulative_.size()) - 2;
    int seg = hint;
    if (seg < 0 || seg > last) {
        const auto it = std::upper_bound(cumulative_.begin(), cumulative_.end(), s);
        seg = std::clamp(static_cast<int>(it - cumulative_.begin()) - 1, 0, last);
    } else {
        while (seg < last && cumulative_[seg + 1] <= s) ++seg;
        while (seg > 0 && cumulative_[seg] > s) --seg;
    }
    const double segLen = cumulative_[seg + 1] - cumulative_[seg];
    u = segLen > 0 ? std::clamp((s - cumulative_[seg]) / segLen, 0.0, 1.0) : 0.0;
    return seg;
}

double CenterlineFrame::widthAt(double s, int& segment) const
{
    const int n = static_cast<int>(points_.size());
    if (n == 0) return 0;
    if (n == 1 || length_ <= 0) return width_[0];
    double u = 0;
    segment = segmentOf(s, segment, u);
    return (1 - u) * width_[segment] + u * width_[(segment + 1) % n];
}

CenterlineFrame::Sample CenterlineFrame::at(double s, int& segment) const
{
    Sample out;
    const int n = static_cast<int>(points_.size());
    if (n == 0) return out;
    if (n == 1 || length_ <= 0) {
        out.point = points_[0];
        out.width = width_[0];
        return out;
    }
    const double u = frameAt(s, segment, out);
    out.width = (1 - u) * width_[segment] + u * width_[(segment + 1) % n];
    return out;
}

double CenterlineFrame::frameAt(double s, int& segment, Sample& out) const
{
    const int n = static_cast<int>(points_.size());
    double u = 0;
    segment = segmentOf(s, segment, u);
    const int a = segment, b = (segment + 1) % n;
    out.point = points_[a] + u * (points_[b] - points_[a]);
    const Vec2 t = (1 - u) * vertexTangent_[a] + u * vertexTangent_[b];
    const double len = t.norm();  // t.normalized() is t / t.norm(): one square root instead of two
    out.tangent = len > 1e-9 ? Vec2(t / len) : vertexTangent_[a];
    return u;
}

Vec2 CenterlineFrame::position(double u, double n, double normalScale) const
{
    double s = u, tau = 0;
    if (!closed_) {
        s = std::clamp(u, 0.0, length_);
        tau = u - s;
    }
    const Sample f = at(s);
    return f.point + tau * f.tangent + n * normalScale * f.normal();
}

CenterlineFrame::Local CenterlineFrame::local(const Vec2& p, double s, int segment) const
{
    // The frame alone (no width) when the stroke has a segment; at() handles the degenerate strokes.
    const bool plain = points_.size() >= 2 && length_ > 0;
    auto frame = [&](double at_s) {
        Sample f;
        if (plain) frameAt(at_s, segment, f);
        else f = at(at_s, segment);
        return f;
    };
    const Sample f = frame(s);
    const Vec2 d = p - f.point;
    Local l;
    l.s = closed_ ? s - length_ * std::floor(s / std::max(length_, 1e-12)) : std::clamp(s, 0.0, length_);
    l.n = d.dot(f.normal());
    l.tau = d.dot(f.tangent);
    // Inside the stroke the closest point makes the offset normal; keep τ only past the ends (seed 3.4.1),
    // folding the small interior remainder (from the smoothed tangent) into s so p is reproduced.
    const bool pastEnd = !closed_ && ((l.s <= 0 && l.tau < 0) || (l.s >= length_ && l.tau > 0));
    // A residual under 1e-3 px is kept as τ (place() gives p back either way): most splats need no second frame.
    for (int it = 0; it < 2 && !pastEnd && std::abs(l.tau) > 1e-3; ++it) {
        l.s += l.tau;
        if (!closed_) l.s = std::clamp(l.s, 0.0, length_);
        const Sample g = frame(l.s);
        l.n = (p - g.point).dot(g.normal());
        l.tau = (p - g.point).dot(g.tangent);
    }
    return l;
}

Vec2 CenterlineFrame::place(const Local& l, double normalScale) const
{
    const Sample f = at(l.s);
    return f.point + l.tau * f.tangent + l.n * normalScale * f.normal();
}

}  // namespace toonalgo
