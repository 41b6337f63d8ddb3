// toonalgo/opentoonz/quadratic_fit.h — polylines with widths as chains of thick quadratics (the
// geometry of OpenToonz strokes, .pli THICK_QUADRATIC_CHAIN/LOOP).
//
// In:  n vertices (px) with half widths (px); closed: the chain returns to the first vertex.
// Out: 2m + 1 control points and thicknesses (px); per input vertex (closed: n + 1, the last being the
//      first again) its chain parameter g ∈ [0, m] — quadratic ⌊g⌋ at t = g − ⌊g⌋, so OpenToonz's stroke
//      parameter there is w = g / m.
#pragma once

#include "toonalgo/core/types.h"

#include <vector>

namespace toonalgo {

struct ThickQuadraticChain {
    std::vector<Vec2> points;       // 2m + 1: vertex, middle, vertex, …
    std::vector<double> thickness;  // 2m + 1 half widths
    std::vector<double> vertexParameter;
    int quadratics() const { return static_cast<int>(points.size() / 2); }
};

// Greedy fitting: each quadratic spans the longest run of vertices that one quadratic through the run's
// end vertices fits — its middle control point by least squares at chord-length parameters — within
// `tolerance` px of every vertex and segment midpoint, and its thickness within `tolerance` px of every
// half width. tolerance 0: one quadratic per segment, the polyline exactly.
ThickQuadraticChain fitThickQuadratics(const std::vector<Vec2>& points, const std::vector<double>& halfWidths, bool closed, double tolerance);

// The chain a polyline was flattened from, when each vertex's chain parameter g is known (a .pli stroke
// read back: w·m): one quadratic per unit of g, its middle control point and thickness by least squares
// at the vertices' own t — exact for points sampled from quadratics; degenerate quadratics the
// flattening merged come back as points. `g` has one value per vertex (closed: n + 1).
ThickQuadraticChain chainFromParameters(const std::vector<Vec2>& points, const std::vector<double>& halfWidths, bool closed,
                                        const std::vector<double>& g);

}  // namespace toonalgo
