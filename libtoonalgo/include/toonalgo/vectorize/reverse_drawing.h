// toonalgo/vectorize/reverse_drawing.h — stage 4 of the vectorization (seed 4.4.3, "reverse drawing"):
// at every junction of the base centerlines, grow an ambiguous region until the strokes leaving it no
// longer overlap, replace the base centerlines inside it by continuous candidates (cubic Hermite curves
// between each pair of entry points), score each candidate by its stroke-curvature and pick a
// configuration with Algorithm 1 (threshold t; the seed's 50° is for its own curvature sampling, ours is
// calibrated the way the seed chose it, Fig. 4.13: see manuals/vectorization.md).
//
// Precompute/solve split: analyseJunctions() finds the regions, entries, candidates and the automatic
// choice; assembleCenterlines() builds the final stroke graph from the regions' current choices, so a
// junction edit (junction_editing.h) only re-runs the assembly. Works on any stroke graph whose junction
// nodes and widths are meaningful (the seed notes it can refine thinning results too).
#pragma once

#include "toonalgo/core/stroke_graph.h"

#include <vector>

namespace toonalgo {

struct ReverseDrawingParams {
    // t (degrees): candidates with a larger stroke-curvature are sharp turns. 20° minimises Algorithm 1's
    // misclassified candidates on 1,532 labelled ones (bench_vectorize selection, the seed's Fig. 4.13
    // procedure); at the seed's 50° our α accepts most right angles (α ≈ half the turn, see the .cpp).
    double turnThreshold = 20.0;
    double growStep = 0.25;       // px added to the region's radius per growth step
    double maxGrowth = 6.0;       // the region's radius stays below this × the largest stroke radius there
    double spacing = 1.0;         // px between the vertices of the continuous centerlines
    // The shape of the centerline drawn for an accepted candidate: Hermite tangents of up to this × the
    // distance between its entries, as round as the strokes it joins (the seed's third where two
    // straight lines meet, this where the entries' curvature accounts for the whole turn), never past
    // the crossing of the entry tangents. The seed's 1/3 (default) keeps a candidate near its chord; 1
    // follows a circular arc. 1 won on the bench's decagon "circles" (fit 8 px SPE 24.3 → 23.4 %) and
    // lost on true circles (14.5 → 16.2 %, `--arc-tolerance 0.1`): a preset, not the default.
    double drawnTangentScale = 1.0 / 3.0;
    // Entries Algorithm 1 prolongs follow the circle of their curvature (the higher-order extrapolation
    // of the seed's Fig. 4.21c) instead of their tangent. Off (the seed's linear prolongation): a
    // decagon's straight edge gives it nothing to follow, and on macro it cost 37 → 64 % at 5 px.
    bool curvedProlongation = false;
};

// Where a base centerline enters an ambiguous region.
struct JunctionEntry {
    StrokeEnd end;              // the base centerline's end at the junction (indices into the base graph)
    Vec2 point{0, 0};           // intersection of the region's circle with the base centerline (px)
    Vec2 inward{1, 0};          // unit tangent there, pointing into the region
    double radius = 0;          // local stroke radius r at the point (px; half the width)
    double cut = 0;             // arc length of the base centerline removed inside the region (px)
    double curvature = 0;       // of the base centerline over the 4r outside the region (1/px, unsigned)
    double bend = 0;            // the same, signed: > 0 where the centerline turns left going inwards
    bool tip = false;           // the whole branch lies inside the region: the entry is its endpoint
};

// A continuous candidate centerline CC joining entries a and b (a < b) through the region.
struct ContinuousCenterline {
    int a = -1, b = -1;
    Polyline points;            // from entry a's point to entry b's point
    std::vector<double> width;  // px, per point
    double strokeCurvature = 0; // α (degrees), the maximum along the candidate
};

// A configuration: accepted candidates (indices into `candidates`) and entries whose base centerline
// is prolonged linearly into the region until it meets an accepted centerline.
struct JunctionConfiguration {
    std::vector<int> centerlines;
    std::vector<int> extended;
    bool operator==(const JunctionConfiguration& o) const { return centerlines == o.centerlines && extended == o.extended; }
};

struct AmbiguousRegion {
    std::vector<int> nodes;         // junction nodes of the base graph it covers (close junctions merge)
    std::vector<int> innerStrokes;  // base strokes wholly inside it (removed)
    Vec2 centre{0, 0};
    double radius = 0;              // px
    std::vector<JunctionEntry> entries;
    std::vector<ContinuousCenterline> candidates;  // every pair of entries
    JunctionConfiguration automatic;               // Algorithm 1's choice
    JunctionConfiguration chosen;                  // what assembleCenterlines uses (automatic unless edited)
};

struct ReverseDrawing {
    StrokeGraph base;
    std::vector<AmbiguousRegion> regions;
    ReverseDrawingParams params;
};

// Regions, entries, candidates with their stroke-curvature, and Algorithm 1's choice for each.
ReverseDrawing analyseJunctions(const StrokeGraph& base, const ReverseDrawingParams& params = {});

// Algorithm 1: drop candidates above t, accept the straightest until every entry is connected; the
// entries left over are prolonged linearly.
JunctionConfiguration selectCenterlines(const AmbiguousRegion& region, double turnThreshold);

// α = 2·arcsin(r / 2c) for the circle through samples r apart (Fig. 4.9), maximum along `points`
// (degrees). `points` should include a stretch r of the strokes on either side.
double maxStrokeCurvature(const Polyline& points, double r);

// The final graph: base centerlines trimmed at the regions, the chosen candidates joined to them into
// continuous strokes, prolonged entries ending on the accepted centerline they meet (a new junction).
StrokeGraph assembleCenterlines(const ReverseDrawing& drawing);

}  // namespace toonalgo
