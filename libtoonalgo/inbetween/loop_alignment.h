// libtoonalgo/inbetween/loop_alignment.h (internal) — closed strokes of two keys put into vertex
// correspondence (seed 6.3.3): B's loop oriented like A's and started at the point matching A's start.
// Points in px.
#pragma once

#include "toonalgo/core/stroke_graph.h"
#include "toonalgo/inbetween/global_motion.h"
#include "toonalgo/inbetween/stroke_matching.h"

namespace toonalgo::inbetween_detail {

// A closed stroke starting at the point of its polyline nearest p (inserted as its first vertex).
Stroke loopStartingAt(const Stroke& s, const Vec2& p);

// Key B's loop `b` oriented like key A's (`ra`, already resampled to n vertices) and starting at the point
// that corresponds to A's first vertex, resampled to n vertices; `m` is the pair's match (direction,
// coarse shift of 32 samples), `motion` the keys' global motion.
Stroke alignedLoop(const Stroke& ra, const Stroke& b, const StrokeMatch& m, int n, const GlobalMotion& motion);

}  // namespace toonalgo::inbetween_detail
