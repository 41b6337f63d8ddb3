// toonalgo/opentoonz/pli_regions.h — the filled areas of an OpenToonz frame, from its fill data.
#pragma once

#include "toonalgo/opentoonz/pli.h"

#include <vector>

namespace toonalgo {

// The filled areas of a frame read from a level, traced from its fill data as OpenToonz traces them
// on load (tcomputeregions.cpp): branches linked along each stroke to the nearest branch of opposite
// direction; from every linked branch, the walk that leaves each intersection by the next linked
// branch in its list; a walk that returns to its first branch is a region, kept when OpenToonz's
// "quasi area" is positive (counter-clockwise with y up); its style, the last non-zero branch style met.
// Autoclose strokes are the straight segments between their two end intersections.
// Out: the regions, largest first (so that painting them in order leaves inner ones on top), each a
//      closed polygon in px (the frame's strokes, flattened) with its fill style id (0: unfilled),
//      and its holes, which OpenToonz leaves out of the region's fill (TRegionOutline's interior
//      boundaries): regions are nested as OpenToonz nests them (addRegion) — a region holds every
//      region inside it, of one stroke or of several, that shares no edge with it — and a region's
//      holes are the outlines of its direct sub-regions. Only the fill data makes regions: OpenToonz
//      computes none from the strokes of a frame with fill data (setFillData marks every stroke old for
//      fill), so a closed stroke the fill data leaves out is no hole in OpenToonz either. (A frame
//      without fill data gets regions from its strokes in OpenToonz, all unfilled.)
struct PliRegion {
    unsigned style = 0;
    std::vector<Vec2> polygon;
    double area = 0;  // px², of the outer polygon
    std::vector<std::vector<Vec2>> holes;
};
std::vector<PliRegion> fillRegions(const PliFrame& frame);

}  // namespace toonalgo
