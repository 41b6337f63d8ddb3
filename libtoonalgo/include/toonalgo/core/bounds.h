// toonalgo/core/bounds.h — bounding boxes of strokes and graphs (px).
#pragma once

#include "toonalgo/core/stroke_graph.h"

namespace toonalgo {

// With `includeWidth` the box grows by half the width at every vertex (the inked area).
Box2 strokeBounds(const Stroke& stroke, bool includeWidth = true);
Box2 graphBounds(const StrokeGraph& graph, bool includeWidth = true);

}  // namespace toonalgo
