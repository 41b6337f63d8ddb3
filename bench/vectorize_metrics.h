// The seed's vectorization metrics (4.5.1) and the thinning baseline, shared by bench_vectorize's modes.
#pragma once

#include "toonalgo/core/stroke_graph.h"

#include <opencv2/core.hpp>

#include <string>
#include <vector>

namespace toonalgo::bench {

// Salient points the same way for ground truth and output: nodes of valence ≠ 2 and crossings of
// strokes (an X vectorized as two continuous strokes has no node), merged within 1 px.
std::vector<Vec2> salientPoints(const StrokeGraph& g);

struct Score {
    double ce = 0, spe = 0, chamfer = 0;  // CE and SPE in % of `width`; chamfer in px
    double f[5] = {0, 0, 0, 0, 0};        // F-measure at 1..5 px
    int salient = 0, salientTruth = 0;
};

// `out` against the exact centerlines `truth`, both px; `width` the stroke width (px) the % refer to.
Score score(const StrokeGraph& out, const StrokeGraph& truth, double width);

// Means and worst drawings over many scores.
struct Tally {
    double ce = 0, spe = 0, chamfer = 0, f[5] = {0, 0, 0, 0, 0}, worstCe = 0, worstSpe = 0, countErr = 0, worstCount = 0;
    std::string worstCeName, worstSpeName;
    int n = 0;
    void add(const Score& s, const std::string& name);
    void print(const char* label) const;
};

// Whether the thinning baseline was built (OpenCV ximgproc installed).
bool haveThinning();
// Zhang–Suen thinning of the ink (gray < 128) traced into strokes; an empty graph without ximgproc.
StrokeGraph thinningBaseline(const cv::Mat& gray);

}  // namespace toonalgo::bench
