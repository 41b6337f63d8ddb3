// toonalgo/vectorize/merged_lines.h — a stage after reverse drawing (issue 16): where lines run into one
// another on the page, the clustering sees one line, and the graph gets ends, junctions and thin cycles
// the drawing lacks. Two repairs, both on the finished centerlines (px, full widths):
//  - a free end whose ink goes on along its tangent is no end: it is prolonged over the ink and joins
//    the centerline it runs into (a T the topology broke, a branch that left a tangential meeting), or
//    it runs on to where the ink ends (a tapered brush tip, seed 4.5.5), along the ink's ridge;
//  - tangential meetings (lines that touch at a small angle and part some way on, like a leaf growing
//    out of a stem: Tabler's macro icon) leave a short "trunk" between two junctions and, at its upper
//    junction, branches that all go on in the trunk's direction. Each branch takes the trunk over (the
//    lines overlap there), so they meet at the trunk's far junction as drawn; a pair of centerlines
//    between the same nodes with no paper between them (the slit's two sides) is one line.
#pragma once

#include "toonalgo/core/stroke_graph.h"

#include <opencv2/core.hpp>

namespace toonalgo {

struct MergedLineParams {
    bool joinEnds = true;           // prolong free ends over the ink (see above)
    double endReachWidths = 12.0;   // how far, in line widths (at 8 the 3 px macro's stem stopped 22 px short of its foot)
    bool followRidge = true;        // an end that runs on to a tip follows the ink's ridge, not its tangent
    bool collapseTrunks = true;     // tangential meetings (see above)
    double trunkWidths = 12.0;      // longest trunk, in line widths
    double trunkConeDegrees = 35.0; // every other branch within this of the trunk's continuation
};

// `graph`: centerlines in px; `distance`: CV_32F distance transform of the ink at `scale` samples per px
// (VectorizeResult::inkDistance); an empty `distance` leaves the graph as it is.
void repairMergedLines(StrokeGraph& graph, const cv::Mat& distance, double scale, const MergedLineParams& params = {});

}  // namespace toonalgo
