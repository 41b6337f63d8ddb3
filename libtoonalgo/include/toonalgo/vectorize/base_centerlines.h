// toonalgo/vectorize/base_centerlines.h — stage 3 of the vectorization (seed 4.4.3, "base method"):
// one centerline per topological segment, the shortest path on the full cluster graph between its two
// topology nodes (through the segment's middle, which splits loops and repeated edges like the seed's
// dummy valence-2 nodes), smoothed by the data-driven operator of eq. 4.1/4.2 (each point moves along the
// curve normal towards the Gaussian-weighted centre of the cluster pixels, σ = r_i), width 2·r from the
// path's points (σ = r_i/4 away from junctions by default: CenterlineParams::smoothingSigma). Free ends
// are then prolonged over the clustered pixels the pruning cut off. Reverse drawing at junctions (the
// rest of 4.4.3) is a later stage.
#pragma once

#include "toonalgo/core/stroke_graph.h"
#include "toonalgo/vectorize/topology.h"

#include <opencv2/core.hpp>

namespace toonalgo {

struct CenterlineParams {
    int smoothingIterations = 3;
    // σ of eq. 4.1/4.2 in local radii r_i. The seed's σ = r_i (1, kept as a preset) averages the cluster
    // pixels over 3r: on a curve of radius R the mean sits ≈ σ²/2R inside the ridge, and a hairpin's or a
    // loop's other arm within 3r pulls the line across the paper. The cluster centres lie on the ridge
    // to a fraction of a px already: r/4 measures best away from junctions (bench_vectorize brush CE
    // 5.54 → 1.91 %, widths CE ≤ 2.75 % at 2–12 px; manuals/vectorization.md, "fifth pass").
    double smoothingSigma = 0.25;
    // The seed's σ = r within this many r of a junction (to smoothingSigma·r by twice as far): the
    // branches' pixels mix there, and the wider mean steadies the tangents reverse drawing and the merged
    // lines read (r/4 up to the junction: a 30° fork lost its smooth join, macro's held-out SPE 149 %).
    double junctionSmoothingRadii = 6;
    // The Gaussian window of eq. 4.2 along the line, as a share of σ = r_i (across it stays σ). 1 is the
    // seed's round window, which at a corner averages both arms and pulls the centerline off it.
    double smoothingAlong = 1.0;
    double smoothingAlongMin = 0.0;  // px
    double spacing = 1.0;  // px between the vertices of the result
    bool extendEnds = true;  // prolong free ends over the clustered pixels the leaf pruning cut off
    // ... re-centred on them each ½ px instead of straight along the end's tangent (a straight run leaves
    // a curved end's ridge by ≈ L²/2R; brush CE 2.04 → 1.91 %). Weak: near a junction the run can bend
    // towards the other line's pixels and stop short (8 crossings of the 1024² speed page became two
    // junctions and a free end 2.6 px short).
    bool followClusters = true;
    // Widths from the ink's distance transform at each vertex (2·(d − ½), d to the nearest paper pixel
    // centre) instead of 2·r of the clustering, whose conservative r counts the outer pixels of the
    // gradient band (≈ 1 px more than the line's half width) — brush widths kept to their profile.
    bool inkWidths = true;
    int threads = 2;  // the segments are independent: split over this many threads (the same strokes)
};

// Sets every vertex width of `graph` from `distance` (CV_32F, the distance transform of the ink at
// `scale` samples per px of the graph): 2·(d − ½)/scale, bilinearly, at least 0.5 px.
void widthsFromInk(StrokeGraph& graph, const cv::Mat& distance, double scale = 1);
// `distance` (as above) at the graph point q, bilinearly between pixel centres: in samples, not px.
double inkDistanceAt(const cv::Mat& distance, double scale, const Vec2& q);

StrokeGraph baseCenterlines(const PixelCluster& cluster, const Topology& topology, double canvasWidth, double canvasHeight,
                            const CenterlineParams& params = {});

}  // namespace toonalgo
