// toonalgo/vectorize/vectorize.h — the whole vectorization of a clean line drawing (seed chapter 4):
// optional super-sampling → gradient clustering (4.4.1) → topology (4.4.2) → base centerlines (4.4.3)
// → reverse drawing at junctions (4.4.3). Ink regions much wider than the lines are cut out first and
// come back as filled areas (filled_areas.h, seed 3.4.2). Each stage has its own header; this runs them
// in order and times them.
#pragma once

#include "toonalgo/core/progress.h"
#include "toonalgo/vectorize/base_centerlines.h"
#include "toonalgo/vectorize/filled_areas.h"
#include "toonalgo/vectorize/gradient_clustering.h"
#include "toonalgo/vectorize/merged_lines.h"
#include "toonalgo/vectorize/reverse_drawing.h"

#include <opencv2/core.hpp>

#include <string>
#include <utility>
#include <vector>

namespace toonalgo {

struct VectorizeParams {
    AreaParams areas;
    ClusteringParams clustering;
    CenterlineParams centerlines;
    ReverseDrawingParams reverse;
    MergedLineParams mergedLines;  // after the centerlines: ends over the ink, tangential meetings
    bool reverseDrawing = true;  // false: the seed's "base method"
    int supersample = 0;         // 1, 2 or 4 samples per pixel along each axis; 0 chooses (see below)
};

struct VectorizeResult {
    StrokeGraph graph;            // px of the input image, full widths; the areas last, as closed strokes
                                  // with a "fill" property (addAreaStrokes)
    std::vector<FilledArea> areas;  // the filled areas, px
    ReverseDrawing junctions;     // the base graph and its ambiguous regions (empty with the base method)
    int supersample = 1;          // the factor used
    cv::Mat inkDistance;          // CV_32F distance transform of the (super-sampled) ink, kept so that a
                                  // re-assembly after junction edits measures the same widths (may be empty)
    MergedLineParams mergedLines;  // the repair reassembleCenterlines repeats
    int movingPixels = 0, clusteredPixels = 0, endpoints = 0, junctionCount = 0;
    std::vector<std::pair<std::string, double>> stageSeconds;     // wall time per stage
    std::vector<std::pair<std::string, double>> stageCpuSeconds;  // CPU time of the process per stage (all threads)
};

// The super-sampling factor for `gray` (CV_8U, dark on light): 4 when the typical stroke is under
// 1.5 px wide, 2 under 3 px, else 1 — below that, too few pixels move for the clustering (seed 4.5).
// The typical width is twice the median of the distance-transform ridge over the ink.
int chooseSupersampling(const cv::Mat& gray);

// Any image (gray, BGR or BGRA; 8, 16 bit or float) as the 8-bit gray line art vectorizeImage takes:
// transparency is composited onto white paper.
cv::Mat lineArtOnWhite(const cv::Mat& image);

// `gray`: CV_8U, dark lines on light paper. An empty page gives an empty graph.
VectorizeResult vectorizeImage(const cv::Mat& gray, const VectorizeParams& params = {}, const ProgressFn& progress = {});

// The output graph again from result.junctions' current choices (after junction edits): the assembly,
// the ink widths and the filled areas exactly as vectorizeImage finishes them. Stores it in result.graph.
void reassembleCenterlines(VectorizeResult& result);

}  // namespace toonalgo
