// libtoonalgo/segment/containment_ties.h — the containment stage of the Smart Scribbles precompute (internal).
//
// In: the drawing, its segments (SmartScribbles' cut of it), the energy's parameters already scaled to the artboard,
// and the smoothness edges built so far. Out: edges gains the containment ties (each inner stroke to three points of
// every stroke of every pass of its outline, C_x = κ·n_x·f_x split between them), each tied outline stroke's
// consecutive pairs the weight of its ties, and contain_apart's weakening; returned, per segment, its part's unit.
#pragma once

#include "toonalgo/core/stroke_graph.h"
#include "toonalgo/segment/binary_cut.h"
#include "toonalgo/segment/segments.h"
#include "toonalgo/segment/smart_scribbles.h"

#include <vector>

namespace toonalgo {

struct ContainmentUnits {
    std::vector<int> unitOf;  // per segment: the outline pass group of its part (its own outline's, or its container's; −1: none)
    std::vector<char> inner;  // per segment: 1 when it belongs to an inner chain (inside an outline)
};

ContainmentUnits addContainmentTies(const StrokeGraph& drawing, const std::vector<Segment>& segments, const ScribbleParams& p, std::vector<CutEdge>& edges);

}  // namespace toonalgo
