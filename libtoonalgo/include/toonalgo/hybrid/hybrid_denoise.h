// toonalgo/hybrid/hybrid_denoise.h — a denoised frame of a raster sketch drawn with the frame's own pixels
// (seed 3.4.1 with seed chapter 7).
//
// reduceNoise builds frame F at level L from the stroke tracks between F (t = 0) and its noise-free
// counterpart N (t = 1): prepareInbetween(F, N) registers F onto N, pairs their strokes one to one and holds
// the rest (stroke_tracks.h). Every track shown at L starts on F's ink: a paired or F-held track starts as
// F's own stroke, an N-held track slides onto F's ink at t = 0. So F's splats are mapped onto the shown
// tracks at t = 0 and placed with the same tracks at t = L (strokes by id: the same fraction of arc length,
// n scaled by the width ratio — splat_deform.h). A track shorter at t = 0 than a quarter of its length at L
// carries no splats (it would spread the ink near it along its whole length at L). At L = 1 the tracks end on N's strokes; the output's
// vertices are used where the guard moved them (pullIntoBand keeps the vertex counts).
//
// In: F's picture (any layout inkRgba takes; F's canvas px), F's graph, N, the output reduceNoise gave for
// F, the level it built (LevelReport::levelUsed) and the LevelParams it used. Out: 8-bit BGRA, straight
// alpha, the picture's size. Level ≤ 0, or a representative frame (N = F), gives the picture itself.
#pragma once

#include "toonalgo/denoise/temporal_noise.h"
#include "toonalgo/hybrid/hybrid_drawing.h"

#include <opencv2/core.hpp>

namespace toonalgo {

cv::Mat denoisedFrameTextured(const cv::Mat& picture, const StrokeGraph& frame, const StrokeGraph& noiseFree, const StrokeGraph& output,
                              double level, const LevelParams& params = {});

}  // namespace toonalgo
