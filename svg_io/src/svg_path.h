// SVG path data (the `d` attribute, SVG 1.1 §8.3) → flattened polylines in user units.
#pragma once

#include "toonalgo/core/types.h"

#include <string_view>
#include <vector>

namespace toonalgo::detail {

struct FlatSubpath {
    Polyline points;      // a closed subpath does not repeat its first point
    bool closed = false;
};

// Every command, absolute and relative, with implicit repetition; curves flattened so the polyline
// stays within `tolerance` (user units) of the curve. Throws Error "broken path data at character N:
// …" on malformed data.
std::vector<FlatSubpath> flattenPathData(std::string_view d, double tolerance);

// Elliptical arc from `from` to `to` with SVG's endpoint parametrisation (implementation notes F.6.5
// and F.6.6: out-of-range radii are scaled up). Appends points after `from`, ending exactly at `to`.
void flattenArc(const Vec2& from, double rx, double ry, double xAxisRotationDeg, bool largeArc, bool sweep,
                const Vec2& to, double tolerance, Polyline& out);

// A full ellipse as a closed polygon, starting at angle 0, counter-clockwise in the y-down frame.
Polyline flattenEllipse(const Vec2& centre, double rx, double ry, double tolerance);

// Cubic Bézier p0 p1 p2 p3: appends points after p0, ending exactly at p3.
void flattenCubic(const Vec2& p0, const Vec2& p1, const Vec2& p2, const Vec2& p3, double tolerance, Polyline& out);

}  // namespace toonalgo::detail
