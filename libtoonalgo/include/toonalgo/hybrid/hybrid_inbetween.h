// toonalgo/hybrid/hybrid_inbetween.h — inbetweens of raster keys drawn with the keys' own texture
// (seed 3.4.1 with 6.3): the BetweenIT inbetween of the two keys' graphs carries each key's splats along
// its strokes, and the two renders are cross-faded, (1 − t)·A + t·B in premultiplied RGBA.
//
// In: two hybrid drawings (their graphs are the keys) and t ∈ [0, 1]. Out: CV_32FC4 premultiplied RGBA of
// key A's canvas size × scale, or an 8-bit picture over paper. A key stroke that no inbetween stroke
// comes from keeps no splats (an unmatched stroke held by BetweenIT comes from one key only).
#pragma once

#include "toonalgo/core/color.h"
#include "toonalgo/hybrid/ewa_render.h"
#include "toonalgo/inbetween/composite_interpolation.h"
#include "toonalgo/inbetween/session.h"

#include <opencv2/core.hpp>

#include <vector>

namespace toonalgo {

// Key `key`'s graph with each of its strokes replaced by the inbetween stroke that comes from it
// (origins from InbetweenModel::frame(t, &origins); key 0 = A, 1 = B). Strokes without one are dropped.
StrokeGraph keyStrokesAt(const StrokeGraph& keyGraph, const StrokeGraph& frame, const std::vector<StrokeOrigin>& origins, int key);

// An inbetween frame made by any BetweenIT model or session whose keys are `a.graph` and `b.graph` (the
// ids `origins` name), drawn with the keys' splats and cross-faded, (1 − t)·A + t·B. CV_32FC4
// premultiplied RGBA of key A's canvas × scale. t here weighs the textures only (an eased frame passes
// its eased t).
cv::Mat crossFadedSplats(const HybridDrawing& a, const HybridDrawing& b, const StrokeGraph& frame, const std::vector<StrokeOrigin>& origins,
                         double t, double scale = 1.0);

// The frame of `session` at t drawn with its keys' splats (a, b built on session.key(A), session.key(B),
// whose strokes the matching may have split), as a paint layer's pixels: 8-bit BGRA, straight alpha.
cv::Mat texturedLayerFrame(const InbetweenSession& session, const HybridDrawing& a, const HybridDrawing& b, double t);

class HybridInbetween {
public:
    HybridInbetween(const HybridDrawing& a, const HybridDrawing& b);
    cv::Mat premultiplied(double t, double scale = 1.0) const;  // CV_32FC4
    cv::Mat picture(double t, double scale = 1.0, const Rgba& paper = {1, 1, 1, 1}) const;
    const InbetweenModel& model() const { return model_; }

private:
    const HybridDrawing& a_;
    const HybridDrawing& b_;
    InbetweenModel model_;
};

}  // namespace toonalgo
