// toonalgo/core/transform.h — affine transforms of a stroke graph.
#pragma once

#include "toonalgo/core/stroke_graph.h"

#include <Eigen/Geometry>

namespace toonalgo {

// Applies `xf` to every vertex and node. Widths are multiplied by sqrt(|det|) of the linear part
// (exact for similarities, the area-preserving average otherwise) when scaleWidths is set. The
// counter-clockwise order is re-established (a reflection reverses it). The canvas is unchanged.
void transformGraph(StrokeGraph& graph, const Eigen::Affine2d& xf, bool scaleWidths = true);

}  // namespace toonalgo
