// toonalgo/opentoonz/pli_fills.h — carrying a frame's fill regions onto a drawing made from it.
//
// OpenToonz stores a vector frame's colours of areas as its region graph (INTERSECTION_DATA, notes §4):
// per intersection, its branches in counter-clockwise order, each naming a stroke by load order, the
// stroke parameter w where it leaves or enters, and the fill style of the area beside it. On load,
// OpenToonz relinks the branches along each stroke by w (tcomputeregions.cpp findNearestIntersection)
// and traces the regions from that graph, so a frame whose strokes moved without changing how they
// meet keeps its fills when its graph is carried over: the same intersections and branches, each w
// moved to where the stroke now crosses.
//
// In:  `key`, a frame read from a level (its fills, and per stroke its load index and vertex w);
//      `target`, a drawing whose strokes descend from the key's, and per target stroke that descent
//      (an inbetween's StrokeOrigin for this key; or the key's own strokes, by id).
// Out: the fills for `target` in polyline parameters — stroke i of `target` is load index i, and w is
//      the vertex parameter over the segments (vertex k of an n-segment stroke: w = k / n); writePli
//      moves them onto the quadratics it fits — or the reason they cannot be carried (a stroke gone,
//      split or reversed; an intersection that came apart).
#pragma once

#include "toonalgo/inbetween/composite_interpolation.h"
#include "toonalgo/opentoonz/pli.h"
#include "toonalgo/opentoonz/pli_regions.h"

#include <string>
#include <vector>

namespace toonalgo {

struct FillTransferParams {
    // An intersection is kept when every stroke through it passes within this much of the crossing
    // point: max(minTolerance px, widthFraction × the stroke's width there).
    double minTolerance = 1.0;
    double widthFraction = 0.5;
    // Choosing among a stroke's crossings: px of distance traded per px the crossing slid along the
    // stroke from its arc-length position in the key.
    double slideWeight = 0.1;
};

struct FillTransfer {
    std::vector<PliFillBranch> fills;  // empty when the key has none or they could not be carried
    std::string problem;               // why not, when the key had fills; empty on success
    double largestGap = 0;             // px: the farthest a stroke passes from its crossing point
};

// What a stroke of the target descends from: the id of a stroke of the key's drawing (−1: none) and,
// per vertex, its arc-length fraction along that key stroke (closed strokes wrap at 1).
struct StrokeDescent {
    int keyStroke = -1;
    std::vector<double> keyFraction;
};

FillTransfer transferFills(const PliFrame& key, const StrokeGraph& target, const std::vector<StrokeDescent>& descent,
                           const FillTransferParams& params = {});
// An inbetween's descent from key A (fromA) or key B, from the origins InbetweenSession::frame gives.
std::vector<StrokeDescent> descentFrom(const std::vector<StrokeOrigin>& origins, bool fromA);
// Contacts that close the key's fill regions — a stroke end on, or just across, another stroke — kept
// in the target where they came apart by a near miss (inbetweening moves the ends of such strokes on
// their own: to the stroke graph they are free ends, not junctions). The end part of the stroke is
// moved by the miss, fading out along `fade` of its length, so that the key's crossing point lies on
// the other stroke again; only free ends (no other stroke at their node) within endShare of the
// stroke's end, and misses up to max(maxMove, maxMoveWidths × width) px.
struct ContactParams {
    double endShare = 0.2;
    double maxMove = 8.0;
    double maxMoveWidths = 4.0;
    double fade = 0.15;
};
struct ContactRepair {
    int moved = 0;           // stroke ends moved
    double largestMove = 0;  // px
};
ContactRepair keepContacts(const PliFrame& key, StrokeGraph& target, const std::vector<StrokeDescent>& descent,
                           const ContactParams& contacts = {}, const FillTransferParams& params = {});

// Target strokes that are the key's own, by id, vertex for vertex where they are unchanged.
FillTransfer transferFills(const PliFrame& key, const StrokeGraph& target, const FillTransferParams& params = {});
std::vector<StrokeDescent> sameStrokes(const StrokeGraph& target);

}  // namespace toonalgo
