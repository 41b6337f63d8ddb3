// toonalgo/hybrid/centerline_frame.h — a stroke's moving frame (point, tangent, normal) by arc length,
// the coordinates splats and boundaries are stored in (seed 3.4.1, "Mapping").
//
// The tangent is interpolated linearly between vertex tangents (each the mean direction of its two
// segments), so the frame turns continuously across vertices and a bent line carries its splats
// without tearing on the outside of a bend. Positions are px; arc length s in [0, length] (open) or
// wrapped (closed). Local coordinates of a point: (s, n, τ) with p = C(s) + n N(s) + τ T(s); the normal is
// T rotated by +90° in image coordinates, N = (−T_y, T_x); τ ≠ 0 only past the ends of an open stroke.
#pragma once

#include "toonalgo/core/stroke_graph.h"

#include <vector>

namespace toonalgo {

class CenterlineFrame {
public:
    explicit CenterlineFrame(const Stroke& stroke);

    double length() const { return length_; }
    bool closed() const { return closed_; }
    struct Sample {
        Vec2 point{0, 0}, tangent{1, 0};
        double width = 0;  // full width, px (the stroke's per-vertex widths, linear)
        Vec2 normal() const { return Vec2(-tangent.y(), tangent.x()); }
    };
    Sample at(double s) const;
    // The same with `segment` a hint (in) and the segment of s (out): O(1) when s is on or near the hinted
    // segment, a binary search when the hint is −1. Results equal at(s).
    Sample at(double s, int& segment) const;
    // at(s, segment).width alone (the mapping's clone test needs no frame).
    double widthAt(double s, int& segment) const;
    // The point of local coordinates (u, n) where u = s + τ: for an open stroke, u beyond [0, length] runs
    // along the end tangent. `normalScale` multiplies n (a thickness edit).
    Vec2 position(double u, double n, double normalScale = 1.0) const;
    // Local coordinates of p from its closest point at arc length s (from a nearest-point query). Inside
    // an open stroke τ is only the projection's residual (≪ 1 px), kept so that place() gives p back.
    struct Local {
        double s = 0, n = 0, tau = 0;
    };
    // `segment`: the hit's segment, a hint that saves the searches (−1: none).
    Local local(const Vec2& p, double s, int segment = -1) const;
    // C(s) + τ T(s) + n·normalScale N(s).
    Vec2 place(const Local& l, double normalScale = 1.0) const;

private:
    // The segment of arc length s (wrapped or clamped in place) from the hint, and s's place u ∈ [0, 1] on it.
    int segmentOf(double& s, int hint, double& u) const;
    // at()'s point and tangent (not the width) for a stroke of ≥ 2 points and positive length; returns u.
    double frameAt(double s, int& segment, Sample& out) const;

    Polyline points_;
    std::vector<Vec2> vertexTangent_;
    std::vector<double> cumulative_, width_;
    double length_ = 0;
    bool closed_ = false;
};

// Arc length at a nearest hit (segment index and position on it) of a stroke.
double arcLengthAt(const std::vector<double>& cumulative, int segment, double t);

}  // namespace toonalgo
