// toonalgo/vectorize/gradient_clustering.h — stage 1 of the vectorization of clean line drawings
// (seed 4.4.1): pixels with a confident gradient move along their (fixed) gradient direction towards the
// stroke centre until the opposing band has travelled past them; the contracted point set densely
// samples the centerlines, and the distance each pixel travelled estimates the local stroke radius.
#pragma once

#include "toonalgo/core/progress.h"
#include "toonalgo/core/types.h"

#include <opencv2/core.hpp>

#include <algorithm>
#include <vector>

namespace toonalgo {

// How the bands meet. `Simulated` is the seed's motion (δt steps, the stopping rule tested among 1-px
// neighbours every step) and the default. `Rays` computes each pixel's stop from the others' straight
// motion (walking its ray once per round over the pixel grid): 40 % less clustering time than the
// simulation took before it kept moving and resting points apart (not re-measured since), but it misses
// opposing pixels that cross its path from the side, and bench_vectorize widths measures it worse on
// junctions of lines wider than 6 px (manuals/vectorization.md).
enum class ClusteringMethod { Simulated, Rays };

struct ClusteringParams {
    ClusteringMethod method = ClusteringMethod::Simulated;
    double gradientThreshold = 0.10;  // ε as a share of the largest gradient length
    double step = 0.1;                // δt: px moved per iteration
    double stopFraction = 0.01;       // Simulated: stop when fewer than this share of the moving pixels still move
    double neighbourhood = 1.0;       // px: the neighbourhood of the stopping rule and of the outlier test
    int maxIterations = 2000;         // Simulated
    // Simulated: a pixel is tested only at the steps at which an opposing pixel could stop it (the .cpp
    // bounds them); false tests every moving pixel every step, the plain loop: the same stops, slower.
    bool sleep = true;
    int threads = 2;                  // the stopping tests (and rays) are independent per pixel: split over this many threads
    int rayRounds = 3;                // Rays: rounds of stops computed from the last round's (see the .cpp)
    // px: the contracted pixels that end in one cell of this size become one point (their mean position,
    // largest radius, their count as its weight). The bands pile several pixels onto each spot of a
    // centerline; merging them halves the points and quarters the cluster graph's edges. 0: no merging.
    double mergeCell = 0.5;
    // px: each point is moved across its line onto the centre of the ink's darkness profile, by at most
    // this much (our addition: the seed's contracted pixels of an axis-aligned line sit on a half-pixel
    // lattice, up to 0.25 px off). 0: the seed's positions.
    double centreRefinement = 0.5;
};

struct PixelCluster {
    std::vector<Vec2> points;   // final positions (px, pixel centres at +0.5)
    std::vector<double> radius; // r_i: travelled distance, made conservative (max over the neighbourhood)
    std::vector<int> weight;    // pixels merged into each point (ClusteringParams::mergeCell); empty: 1 each
    int iterations = 0;         // Simulated: steps taken; Rays: 1
    int movingAtStart = 0;

    // The middle r_i (the upper median; 0 with no points): the typical query radius the later stages
    // size their point grids by.
    double medianRadius() const
    {
        if (radius.empty()) return 0;
        std::vector<double> r(radius);
        std::nth_element(r.begin(), r.begin() + r.size() / 2, r.end());
        return r[r.size() / 2];
    }
};

// `gray`: CV_8U or CV_32F, dark lines on light paper. Pixels that never moved, and pixels with fewer than
// two neighbours within `neighbourhood`, are dropped (outliers). Neighbour queries use a 1-px grid.
PixelCluster clusterPixels(const cv::Mat& gray, const ClusteringParams& params = {}, const ProgressFn& progress = {});

}  // namespace toonalgo
