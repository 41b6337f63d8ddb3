// toonalgo/opentoonz/pli_shape_fills.h — fill regions for the closed filled shapes of a new drawing.
//
// In OpenToonz's region graph (INTERSECTION_DATA, notes §4) a closed stroke that meets no other stroke
// is one intersection at w = 0 ≡ 1 with two branches — leaving at w = 0, coming back at w = 1 (as
// OpenToonz writes circle.pli) — and the area inside takes the branches' fill style. OpenToonz keeps
// a region whose "quasi area" is positive, i.e. a loop running counter-clockwise with y up.
//
// In:  a drawing (px, y down) and per stroke its fill style id (0: not filled).
// Out: the fill branches naming strokes by their index (load order as writePli writes them), w in
//      polyline parameters (0 and 1); filled loops that run the other way are reversed in `drawing`;
//      the strokes whose fill was not made, because they are open or cross or touch another stroke.
//      An unfilled loop standing alone inside a filled one gets its loop too, unfilled (style 0): its
//      hole, which OpenToonz finds only in the fill data (a frame with fill data gets no other regions
//      on load; OpenToonz's own loader says so, manuals/opentoonz.md).
#pragma once

#include "toonalgo/opentoonz/pli.h"

#include <string>
#include <vector>

namespace toonalgo {

struct ShapeFills {
    std::vector<PliFillBranch> fills;
    std::vector<int> notFilled;  // stroke indices given a style that got no region
};

ShapeFills closedShapeFills(StrokeGraph& drawing, const std::vector<unsigned>& fillStyle);

}  // namespace toonalgo

namespace toonalgo {

// A frame redrawn from a source frame of the level without a stroke-by-stroke record of where each
// new stroke came from (denoised, vectorized again, …). Each new stroke is taken to descend from the
// source stroke its vertices lie along (mean distance at most maxDistance px, the nearer one when two
// qualify; each vertex at the arc-length fraction of its closest point there), and the source's fill
// regions are carried along that descent as inbetweens carry theirs (keepContacts, transferFills).
// When they cannot be, each closed new stroke standing alone gets the fill style of the source area
// its centre lies in (the smallest, as OpenToonz paints inner areas on top; closedShapeFills).
// In:  `source`, a frame read from a level (with fills); `target`, its new drawing (px, modified by
//      keepContacts). Out: the fills for `target` in polyline parameters (writePli moves them onto
//      its quadratics), and how they were made.
struct RedrawnFills {
    std::vector<PliFillBranch> fills;
    bool carried = false;      // the source's regions, carried
    int computed = 0;          // closed shapes filled with the style of the source area they lie in
    int contactsKept = 0;
    std::string problem;       // why the source's regions could not be carried (empty when they were)
};
RedrawnFills fillsForRedrawn(const PliFrame& source, StrokeGraph& target, double maxDistance = 4.0);

}  // namespace toonalgo
