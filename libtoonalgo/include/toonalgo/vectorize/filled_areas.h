// toonalgo/vectorize/filled_areas.h — stage 0 of the vectorization: ink regions much wider than the
// lines around them (filled shapes, solid blacks, blots) become filled areas, a closed boundary with its
// fill, instead of collapsing to a point — the first step of the lines–areas hybrid of seed 3.4.2 (a
// stroke graph for the lines, closed boundaries for the areas). The seed's method is not designed for
// solid areas (4.5.5, Fig. 4.21b): they are cut out of the image before the clustering sees them.
//
// In:  `gray`, CV_8U, dark ink on light paper, px.
// Out: the areas' boundaries (closed polygons, px, sub-pixel: where the gray crosses mid-ink), their
//      holes, and the image with the areas erased to paper for the line stages.
#pragma once

#include "toonalgo/core/stroke_graph.h"
#include "toonalgo/core/types.h"

#include <opencv2/core.hpp>

#include <string>
#include <vector>

namespace toonalgo {

struct AreaParams {
    bool enabled = true;
    // An area is a region whose inscribed radius reaches `widthRatio` × the typical line radius (the
    // median of the distance transform's ridge, taken as at most `widestLine`/2 so that a page of blobs
    // alone still has areas), and at least `minRadius`. The area is the union of the ink's inscribed
    // disks of that radius.
    double widthRatio = 2.5;
    double widestLine = 16.0;  // px: lines up to this wide stay lines (and their junctions, ≤ 1.6× r)
    // px, of the distance transform (to the nearest paper pixel centre, ≈ the true radius + ½): a crossing
    // of two 3 px lines at 60° reaches 3.5, and 3 took thin crossings for blots (bench_vectorize widths,
    // the held-out topology-full's X at 3 px; the fit half is the same at 3 and 4).
    double minRadius = 4.0;
    // An area's deepest point reaches this many line radii (with the same cap), or `coreDepth` px beyond
    // the core radius (a page of blots alone, whose "line radius" is capped): three lines side by side
    // reach 3 (bench_vectorize widths, the macro icon at 6 px) and stay lines. 0 turns the test off.
    double depthRatio = 3.5;
    double coreDepth = 1.5;
};

struct FilledArea {
    Polyline boundary;            // closed (first vertex not repeated), clockwise on screen (y down), px
    std::vector<Polyline> holes;  // closed, inside the boundary
    double area = 0;              // px², the boundary's minus the holes'
    std::string color = "#000000";  // the mean ink inside, "#rrggbb"
};

struct AreaSplit {
    std::vector<FilledArea> areas;
    cv::Mat lines;            // CV_8U: `gray` with the areas (and a 1.5 px rim) turned to paper
    double lineRadius = 0;    // px: the typical line radius found
    double coreRadius = 0;    // px: the inscribed radius from which a region is an area (0: none looked for)
    // CV_32F, px: the precise distance transform of the ink of `lines` (threshold 127), kept when no area
    // was cut out (`lines` is `gray`) so that the later stages need not compute it again; else empty.
    cv::Mat inkDistance;
};

AreaSplit separateAreas(const cv::Mat& gray, const AreaParams& params = {});

// The areas as closed strokes of `graph` (appended): the boundary with the property "fill" = the area's
// colour, each hole a closed stroke with "fill" = "none" and "hole-of" = the boundary stroke's id; width 0.
// (toonalgo-graph v1: "fill" and "hole-of" are stroke fields a v1 reader keeps as properties.)
void addAreaStrokes(StrokeGraph& graph, const std::vector<FilledArea>& areas);

// Whether a stroke of a graph is an area boundary or hole (a closed stroke with the "fill" property).
bool isAreaStroke(const Stroke& stroke);

}  // namespace toonalgo
