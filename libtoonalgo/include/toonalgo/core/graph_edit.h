// toonalgo/core/graph_edit.h — topological edits of a stroke graph that keep it consistent.
#pragma once

#include "toonalgo/core/stroke_graph.h"

namespace toonalgo {

// Splits stroke `strokeIndex` at arc length `s` (px from its first vertex), creating a node there.
// The original stroke keeps its id and becomes the part before s; the part after s is appended as a
// new stroke with a fresh id. A vertex closer than 1e-9 px to s is reused. For a loop the two parts
// run node → new node → node. Throws when s is not strictly inside the stroke (open strokes).
// Returns the index of the new node.
int splitStroke(StrokeGraph& graph, int strokeIndex, double s);

// Merges the two stroke ends at valence-2 node `nodeIndex` into one stroke (seed 6.4 salient-point
// editing). The result keeps the id and attributes of the stroke that comes first in the graph;
// the node is removed. If both ends belong to one open stroke, that stroke becomes a closed loop and the
// node stays as its anchor. Returns the index of the merged stroke (indices of others may shift).
int mergeAtNode(StrokeGraph& graph, int nodeIndex);

// Merges two different open strokes that both end at `nodeIndex`, at a node of any valence (a stroke
// of one key may correspond to two strokes of the other split by a junction, seed 6.4). The node stays
// for its other strokes, and is removed when none is left. Returns the merged stroke's index.
int mergeStrokes(StrokeGraph& graph, int nodeIndex, int strokeA, int strokeB);

// Reverses the direction of a stroke (vertex order, attributes, from/to). A closed stroke keeps its
// first vertex and runs the other way round.
void reverseStroke(StrokeGraph& graph, int strokeIndex);

}  // namespace toonalgo
