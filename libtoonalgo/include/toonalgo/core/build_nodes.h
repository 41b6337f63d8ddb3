// toonalgo/core/build_nodes.h — build a stroke graph from loose strokes.
#pragma once

#include "toonalgo/core/stroke_graph.h"

#include <vector>

namespace toonalgo {

// Creates a graph from strokes whose from/to are not set: stroke ends closer than `tolerance` px
// share a node (the node sits at the first end seen, the stroke ends snap onto it). Closed strokes get
// a node at their first vertex. Stroke ids are kept when `keepIds` (they must be unique), otherwise
// numbered 0, 1, … The JSON contract uses tolerance = 1e-6 × canvas diagonal.
StrokeGraph graphFromStrokes(std::vector<Stroke> strokes, double canvasWidth, double canvasHeight,
                             double tolerance, bool keepIds = false);

}  // namespace toonalgo
