// toonalgo/segment/segments.h — strokes cut into short linear segments with the features of the
// Smart Scribbles energy (seed 5.3.1): position, direction, radius of curvature, oriented curvature
// and time of creation.
#pragma once

#include "toonalgo/core/stroke_graph.h"

#include <vector>

namespace toonalgo {

struct Segment {
    int stroke = -1;       // stroke index in the graph the segment comes from
    double s0 = 0, s1 = 0; // arc-length range on that stroke (px)
    Vec2 p{0, 0};          // midpoint (px)
    Vec2 d{1, 0};          // unit direction
    double radius = 0;     // radius of curvature (px), capped at SegmentOptions::radiusCap
    Vec2 curvature{0, 0};  // oriented curvature: t(k+w) − t(k−w), the change of the unit tangent across
                           // ±w segments (dimensionless, ≈ κ·2wℓ, pointing to the centre of curvature)
    double time = 0;       // ms
};

struct SegmentOptions {
    double length = 5.0;        // target segment length (px)
    int curvatureWindow = 2;    // w: segments on each side used for the curvature estimate
    double radiusCap = 1200.0;  // straight segments get this radius
};

// Segments of every stroke, in stroke order, each stroke split into round(L/length) (at least 1) equal
// pieces. Time: the stroke's own per-vertex time, interpolated at the segment midpoint; a stroke
// without time uses its drawing order (stroke k spans [k·1000, k·1000 + 500] ms, as for .scap).
std::vector<Segment> makeSegments(const StrokeGraph& graph, const SegmentOptions& options);
std::vector<Segment> makeStrokeSegments(const Stroke& stroke, int strokeIndex, const SegmentOptions& options);

}  // namespace toonalgo
