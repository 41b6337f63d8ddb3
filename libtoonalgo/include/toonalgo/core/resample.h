// toonalgo/core/resample.h — uniform resampling in arc length (seed 6.3.3 uses it for vertex
// correspondence; every toolset uses it to get evenly spaced samples).
#pragma once

#include "toonalgo/core/stroke_graph.h"

namespace toonalgo {

// Open stroke: `count` >= 2 vertices at arc lengths k·L/(count−1), both ends kept exactly.
// Closed stroke: `count` >= 3 vertices at k·L/count starting at the first vertex.
// Width, time and pressure are interpolated linearly in arc length; from/to/id/label are kept.
Stroke resampleCount(const Stroke& stroke, int count);

// Same with the count chosen so that the spacing is as close as possible to `spacing` px.
Stroke resampleSpacing(const Stroke& stroke, double spacing);

}  // namespace toonalgo
