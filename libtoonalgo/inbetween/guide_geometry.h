// libtoonalgo/inbetween/guide_geometry.h (internal) — where a guide stroke lies against a key's strokes:
// the measurements the artist's tools (session.cpp) and the guide-stroke interpreter (guide_strokes.cpp)
// share. Points and distances in the keys' px.
#pragma once

#include "toonalgo/core/stroke_graph.h"

#include <utility>

namespace toonalgo::guide {

// Closest point of a stroke to p: (distance, arc length along the stroke to it).
std::pair<double, double> closestOnStroke(const Stroke& s, const Vec2& p);
// Distance from p to a polyline (one point: to that point).
double distanceToPolyline(const Polyline& line, const Vec2& p);
// Index of the stroke of g nearest p within `radius` (not `exclude`), or −1.
int nearestStroke(const StrokeGraph& g, const Vec2& p, double radius, int exclude = -1);
// A guide "runs along" a stroke when more than half of the stroke's 16 samples lie within `radius`
// of it; returns that share (0..1).
double shareAlong(const Stroke& s, const Polyline& guide, double radius);

}  // namespace toonalgo::guide
