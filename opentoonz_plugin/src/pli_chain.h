// Internal: a thick quadratic chain as a .pli file holds it, and what OpenToonz's load does to it
// before anyone sees it.
#pragma once

#include "toonalgo/core/stroke_graph.h"
#include "toonalgo/core/types.h"
#include "toonalgo/opentoonz/pli.h"

#include <vector>

namespace toonalgo {

struct Quadratic {
    Vec2 p[3];    // stage units
    double t[3];  // thickness (half width), stage units
};

struct ChainTag {
    std::vector<Quadratic> quads;
    bool loop = false;
};

// A frame without fill data gets its regions computed on load, and OpenToonz first moves the control
// points of every stroke that is no dot onto its region grid (tcomputeregions.cpp: roundStroke, called
// where the strokes are new for fill and not m_isPoint): each coordinate truncated towards zero to
// 1/128 unit (REGION_COMPUTING_PRECISION), then a degenerate first or last quadratic (three equal
// control points) mended from the next control point. A dot: the stroke's box, grown by its thickness
// (the outline's box), within 2.1 × its first thickness both ways.
ChainTag onRegionGrid(const ChainTag& c);

// Thick quadratics (stage units) → a polyline in camera pixels with a full width per vertex, adaptively
// (opt.tolerance px of flatness). `vertexW` receives each vertex's stroke parameter w, as OpenToonz's
// TStroke has it (control point i of a chain of m quads at w = i / 2m, linear in t within a quad). A
// loop whose ends meet comes back closed; a dot as a 0.01 px segment.
Stroke flattenChain(const ChainTag& c, const PliReadOptions& opt, std::vector<double>& vertexW);

}  // namespace toonalgo
