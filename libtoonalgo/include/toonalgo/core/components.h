// toonalgo/core/components.h — connected components of the stroke graph (Boost.Graph).
#pragma once

#include "toonalgo/core/stroke_graph.h"

#include <vector>

namespace toonalgo {

struct Components {
    int count = 0;                 // number of components that contain at least one stroke
    std::vector<int> ofStroke;     // component of each stroke, 0 … count−1
    std::vector<int> ofNode;       // component of each node; isolated nodes get −1
};

Components connectedComponents(const StrokeGraph& graph);

}  // namespace toonalgo
