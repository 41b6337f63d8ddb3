// toonalgo/core/smooth.h — adaptive subdivision and smoothing of strokes.
#pragma once

#include "toonalgo/core/stroke_graph.h"

namespace toonalgo {

// Adaptive subdivision by the centripetal Catmull–Rom spline through the vertices: each segment is
// split recursively at its parameter midpoint until the spline deviates from the chord by less than
// `tolerance` px (at most 2^maxDepth pieces per segment). Existing vertices are kept exactly, so the
// result interpolates the input. Attributes are interpolated linearly along each segment.
Stroke subdivideAdaptive(const Stroke& stroke, double tolerance = 0.1, int maxDepth = 8);

// Taubin λ|μ smoothing (λ = 0.5, μ = −0.53): low-pass filtering of vertex positions without the
// shrinkage of plain Laplacian smoothing. The end vertices of an open stroke stay fixed so that the
// stroke keeps its nodes. `iterations` λ|μ pairs.
Stroke smoothTaubin(const Stroke& stroke, int iterations, double lambda = 0.5, double mu = -0.53);

}  // namespace toonalgo
