// toonalgo/core/validate.h — consistency checks and clean-up.
#pragma once

#include "toonalgo/core/stroke_graph.h"

#include <string>
#include <vector>

namespace toonalgo {

// Every problem found, one sentence each naming the stroke/node id: non-finite numbers, negative
// widths, attribute arrays of the wrong size, too few vertices, zero-length strokes, references to
// missing nodes, node positions that do not match the stroke ends (tolerance px), incidence lists that
// do not match the strokes, duplicate ids.
std::vector<std::string> findProblems(const StrokeGraph& graph, double tolerance = 1e-6);

// Throws Error with the first problem (and how many more there are).
void validate(const StrokeGraph& graph, double tolerance = 1e-6);

struct CleanupReport {
    int removedVertices = 0;
    int removedStrokes = 0;
    int removedNodes = 0;
};

// Removes consecutive duplicate vertices (closer than minSegment px), strokes that are then degenerate
// (open: < 2 vertices or length < minSegment; closed: < 3 vertices), and nodes left isolated.
CleanupReport cleanup(StrokeGraph& graph, double minSegment = 1e-9);

}  // namespace toonalgo
