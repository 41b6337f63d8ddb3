// toonalgo/vectorize/gradient_clustering.h — stage 1 of the vectorization of clean line drawings
// (seed 4.4.1): pixels with a confident gradient move along their (fixed) gradient direction towards the
// stroke centre until the opposing band has travelled past them; the contracted point set densely
// samples the centerlines, and the distance each pixel travelled estimates the local stroke radius.
#pragma once

#include "toonalgo/core/progress.h"
#include "toonalgo/core/types.h"

#include <opencv2/core.hpp>
#include <vector>

namespace toonalgo {

struct ClusteringParams {
    double gradientThreshold = 0.10;  // ε as a share of the largest gradient length
    double step = 0.1;                // δt: px moved per iteration
    double stopFraction = 0.01;       // stop when fewer than this share of the moving pixels still move
    double neighbourhood = 1.0;       // px: the neighbourhood of the stopping rule and of the outlier test
    int maxIterations = 2000;
};

struct PixelCluster {
    std::vector<Vec2> points;   // final positions (px, pixel centres at +0.5)
    std::vector<double> radius; // r_i: travelled distance, made conservative (max over the neighbourhood)
    int iterations = 0;
    int movingAtStart = 0;
};

// `gray`: CV_8U or CV_32F, dark lines on light paper. Pixels that never moved, and pixels with fewer than
// two neighbours within `neighbourhood`, are dropped (outliers). Neighbour queries use a 1-px grid.
PixelCluster clusterPixels(const cv::Mat& gray, const ClusteringParams& params = {}, const ProgressFn& progress = {});

}  // namespace toonalgo
