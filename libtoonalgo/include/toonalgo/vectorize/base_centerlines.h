// toonalgo/vectorize/base_centerlines.h — stage 3 of the vectorization (seed 4.4.3, "base method"):
// one centerline per topological segment, the shortest path on the full cluster graph between its two
// topology nodes (through the segment's middle, which splits loops and repeated edges like the seed's
// dummy valence-2 nodes), smoothed by the data-driven operator of eq. 4.1/4.2 (each point moves along the
// curve normal towards the Gaussian-weighted centre of the cluster pixels, σ = r_i), width 2·r from the
// path's points. Reverse drawing at junctions (the rest of 4.4.3) is a later stage.
#pragma once

#include "toonalgo/core/stroke_graph.h"
#include "toonalgo/vectorize/topology.h"

#include <opencv2/core.hpp>

namespace toonalgo {

struct CenterlineParams {
    int smoothingIterations = 3;
    // The Gaussian window of eq. 4.2 along the line, as a share of σ = r_i (across it stays σ). 1 is the
    // seed's round window, which at a corner averages both arms and pulls the centerline off it.
    double smoothingAlong = 1.0;
    double smoothingAlongMin = 0.0;  // px
    double spacing = 1.0;  // px between the vertices of the result
    bool extendEnds = true;  // prolong free ends over the clustered pixels the leaf pruning cut off
    // Widths from the ink's distance transform at each vertex (2·(d − ½), d to the nearest paper pixel
    // centre) instead of 2·r of the clustering, whose conservative r counts the outer pixels of the
    // gradient band (≈ 1 px more than the line's half width) — brush widths kept to their profile.
    bool inkWidths = true;
};

// Sets every vertex width of `graph` from `distance` (CV_32F, the distance transform of the ink at
// `scale` samples per px of the graph): 2·(d − ½)/scale, bilinearly, at least 0.5 px.
void widthsFromInk(StrokeGraph& graph, const cv::Mat& distance, double scale = 1);
// `distance` (as above) at the graph point q, bilinearly between pixel centres: in samples, not px.
double inkDistanceAt(const cv::Mat& distance, double scale, const Vec2& q);

StrokeGraph baseCenterlines(const PixelCluster& cluster, const Topology& topology, double canvasWidth, double canvasHeight,
                            const CenterlineParams& params = {});

}  // namespace toonalgo
