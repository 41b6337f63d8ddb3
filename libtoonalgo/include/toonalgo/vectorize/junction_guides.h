// toonalgo/vectorize/junction_guides.h — junction choices by guide stroke (seed Fig. 4.20 with the guide
// strokes of 6.4): instead of clicking an entry point and picking from a list, the artist draws a stroke
// through an ambiguous junction. Where the guide enters the junction and where it leaves it name two
// entries; the candidate continuous centerline joining them becomes their only connection. A guide that
// starts or stops inside a junction's region makes the line it runs along end there (the prolongation). Entries the choice
// leaves without a connection are re-connected by Algorithm 1 among themselves (straightest smooth
// candidates first), else prolonged — the automatic follow-up of Fig. 4.20g.
//
// In: a ReverseDrawing (or a whole VectorizeResult) and a guide polyline in the image's px, in drawing
// order. Out: the regions' `chosen` configurations changed, and one JunctionGuideChoice per junction the
// guide went through, in the order it did. One guide may fix several junctions.
#pragma once

#include "toonalgo/vectorize/reverse_drawing.h"
#include "toonalgo/vectorize/vectorize.h"

#include <string>
#include <vector>

namespace toonalgo {

struct JunctionGuideParams {
    // px added to a region's radius: the guide counts as passing the junction inside this circle, and
    // entries are matched where their centerline crosses it (hand-drawn guides miss by a few px).
    double margin = 8.0;
    double widthFactor = 2.0;  // … and at least this × the widest entry's width (thick lines, big junctions)
};

struct JunctionGuideChoice {
    int junction = -1;         // index into ReverseDrawing::regions
    int from = -1, to = -1;    // entries (indices into region.entries) in the guide's direction; to = -1:
                               // the guide stopped inside, `from` is prolonged
    int candidate = -1;        // the chosen ContinuousCenterline (-1 for a prolongation)
    double strokeCurvature = 0;  // its α (degrees)
    bool sharp = false;        // α above the turn threshold (the guide overrode Algorithm 1)
    std::vector<int> changed;  // other entries of the region whose connection changed
};

struct JunctionGuideResult {
    std::vector<JunctionGuideChoice> choices;  // in the order the guide passes the junctions
    std::string reason;                        // why nothing was chosen (empty when something was)
};

// Applies one guide to `drawing` (its regions' `chosen`). Assemble afterwards (assembleCenterlines).
JunctionGuideResult applyJunctionGuide(ReverseDrawing& drawing, const Polyline& guide, const JunctionGuideParams& params = {});

// The same on a whole vectorization, re-assembling result.graph (widths and filled areas as before).
JunctionGuideResult applyJunctionGuide(VectorizeResult& result, const Polyline& guide, const JunctionGuideParams& params = {});

// Makes `entry` of `region` continue into `other` only (other = -1: prolong `entry`), then re-connects the
// entries this left unconnected (Algorithm 1 among them). Returns those entries whose connection changed.
std::vector<int> pinJunctionPair(AmbiguousRegion& region, int entry, int other, double turnThreshold);

}  // namespace toonalgo
