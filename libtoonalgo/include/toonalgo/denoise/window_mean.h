// toonalgo/denoise/window_mean.h — the representative frames denoised by the frames around them
// (issue 15: the noise-free sequence made more accurate at the root).
//
// The seed's noise-free sequence (7.3.1) interpolates the representative frames as they are: each is a
// single noisy sample of the drawing, so the inbetweens carry that frame's sketch noise (and a level
// between the input and the noise-free frame, the mean of two independent sketches, lay nearer the
// clean drawing than either end: fidelity was best in the middle of the level range). Here each
// representative frame's strokes are moved onto the robust mean of the ink of the frames of its window,
// each moved onto it by the registered motion, so the noise-free sequence is itself denoised.
//
// In: the frame (canvas px), its neighbours already moved onto it (D(M, F_k), same canvas), the sketch
// jitter σ (px). Out: the frame with the same strokes and vertex counts, each vertex moved along its
// normal onto the mode of the ink offsets found there (mean shift, flat window ±radius·σ), the moves
// smoothed along the stroke (a Gaussian of `smoothing` px of arc length: the stroke moves as a whole,
// no kinks — the seed's objection to point-wise averaging, 7.4.2).
#pragma once

#include "toonalgo/denoise/arap_registration.h"

#include <vector>

namespace toonalgo {

struct WindowMeanParams {
    int halfWindow = 3;          // neighbours on each side of a representative frame
    double radius = 3;           // × σ: ink offsets farther than this from the current estimate are ignored
    double smoothing = 10;       // px: σ of the along-stroke Gaussian on the moves
    double minAlignment = 0.7;   // |cos| between a vertex's tangent and the ink's segment (crossing lines do not count)
    int shifts = 5;              // mean-shift iterations
    // px: the neighbours' registered motions smoothed at this scale (smoothMotion) before they are moved
    // onto the representative frame: a registration of two sketches follows part of their noise (its
    // cells are smaller than a stroke's offset), which would pull the mean back onto the frame's own noise.
    double motionScale = 96;
    // The smoothing's similarity fit weighs each control point's residual across the ink's lines there,
    // not along them (structure tensor of the frame's segments, plus `alongInkShare` of the isotropic
    // residual): along a straight line a registration cannot see the motion (the aperture problem), and
    // its error there, harmless unsmoothed (ink moved along its own line), became a rotation error of the
    // whole neighbourhood once fit as a similarity — the sixth session's diagnosis of the non-monotonic
    // levels on drawings with long straight outlines (manuals/denoising.md). false: every point alike.
    bool acrossInk = true;
    double alongInkShare = 0.05;
    double strength = 1;  // share of the (smoothed) move applied: 1 onto the mode
};

// ownInk: the frame's own strokes count among the ink (a representative frame: one sketch of the
// window); false for a frame that is an estimate, not a sketch (an inbetween pulled onto its window).
StrokeGraph windowMean(const StrokeGraph& frame, const std::vector<StrokeGraph>& neighbours, double jitter, const WindowMeanParams& params = {},
                       bool ownInk = true);

// The field with each control point moved by the weighted least-squares similarity of the active
// control points around it (Gaussian weights, σ = scale px, out to 2σ) onto their displaced places: the
// motion's shape at that scale, without the finer detail (0: the field as it is).
MotionField smoothMotion(const MotionField& motion, double scale);
// The same fit weighing each control point's residual by the structure tensor of `ink`'s segments in
// the cells around it (their unit normals' outer products, by length, normalised, plus alongShare × the
// identity; control points with no ink there: alongShare × the identity): a similarity that lines the ink up across
// its lines, blind to the registration's error along them. `ink` is the frame the field starts from.
MotionField smoothMotionAcrossInk(const MotionField& motion, double scale, const StrokeGraph& ink, double alongShare = 0.05);

// D(M⁻¹, F): every vertex q (and node) moved to the p with p + M(p) = q (fixed point, for the small,
// smooth motions of a few consecutive frames).
StrokeGraph deformFrameBack(const MotionField& motion, const StrokeGraph& frame);

}  // namespace toonalgo
