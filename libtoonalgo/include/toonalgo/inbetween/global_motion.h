// toonalgo/inbetween/global_motion.h — the keys' global motion, estimated robustly from confident stroke
// matches (position-aware correspondence, issue 14).
//
// E (6.3.2) is blind to position by design; tight inbetweening is not. In: two keys (px). Out: the
// similarity p ↦ z·p + c (z = scale·e^{i·angle}) that takes most of key A's arc length onto key B —
// hypotheses from pairs of similar strokes (E), each scored by the arc length of key A whose strokes land
// on a stroke of B of the right length (RANSAC-like, soft inliers), ties broken by the smaller motion,
// then refined by least squares on the inliers' centroids (exact for a similarity: arc-length samples
// move with the strokes). `share` is the share of key A's arc length it explains; below ~0.5 the keys
// do not move as one (articulated, non-rigid) and callers fall back to plain proximity.
#pragma once

#include "toonalgo/core/stroke_graph.h"

#include <complex>

namespace toonalgo {

struct GlobalMotion {
    std::complex<double> z{1, 0}, c{0, 0};  // B ≈ z·A + c (complex coordinates x + iy)
    double share = 0;                       // inlier arc length / key A's arc length, [0, 1]
    int inliers = 0;                        // strokes of A it explains
    bool confident(double minShare = 0.5) const { return share >= minShare; }
    Vec2 apply(const Vec2& p) const
    {
        const std::complex<double> q = z * std::complex<double>(p.x(), p.y()) + c;
        return {q.real(), q.imag()};
    }
};

GlobalMotion estimateGlobalMotion(const StrokeGraph& A, const StrokeGraph& B, int samples = 32);

}  // namespace toonalgo
