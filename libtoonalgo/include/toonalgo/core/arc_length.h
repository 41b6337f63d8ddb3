// toonalgo/core/arc_length.h — arc-length parametrisation of polylines and strokes.
#pragma once

#include "toonalgo/core/stroke_graph.h"

#include <vector>

namespace toonalgo {

// Cumulative arc length at each vertex: size n (open) or n + 1 (closed: the last entry is the length
// including the implicit closing segment). Entry 0 is 0. Units: px.
std::vector<double> cumulativeArcLength(const Polyline& points, bool closed);
double strokeLength(const Polyline& points, bool closed);
inline double strokeLength(const Stroke& s) { return strokeLength(s.points, s.closed); }

// A point of a stroke at arc length s, with its attributes interpolated linearly.
struct StrokeSample {
    Vec2 point{0, 0};
    Vec2 tangent{1, 0};  // unit, direction of increasing arc length
    double width = 0;
    double time = 0;      // 0 when the stroke has no time
    double pressure = 0;  // 0 when the stroke has no pressure
    int segment = 0;      // segment index containing s
    double t = 0;         // position inside that segment, [0, 1]
};

// `cumulative` must come from cumulativeArcLength(stroke.points, stroke.closed); s is clamped to
// [0, length] (open) or wrapped (closed).
StrokeSample sampleStroke(const Stroke& stroke, const std::vector<double>& cumulative, double s);

}  // namespace toonalgo
