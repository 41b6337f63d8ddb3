// toonalgo/denoise/level_blend.h — how a frame goes from its input (level 0) to its noise-free frame
// (level 1): the second pass of seed 7.3.1 ("smoothly interpolates the original noisy animation with the
// smooth inbetweens"), 7.4.4 (the level as an artistic control); issue 15.
//
// In: the stroke tracks of an input frame onto its noise-free counterpart (stroke_tracks.h; canvas px),
// a level L ∈ [0, 1]. Out: the frame at L.
//   uniform:   (default) every track at t = L, the seed as written. Halfway a paired vertex is the mean
//              of two independent sketches, and the held strokes (no partner: most of a re-sketched
//              frame's strokes) switch at L = 0.5. With the seed's noise-free frames (one sketch's noise
//              each) fidelity was best between the ends (held out 0.721, 0.659, 0.614, 0.626, 0.658 px at
//              L = 0, .25, .5, .75, 1); with the representative frames and inbetweens denoised by their
//              window (window_mean.h) it falls to L = 1 (manuals/denoising.md).
//   staggered: every pair crosses as a whole from its input place to its noise-free place, along its
//              spiral, within a short part `crossing` of the level range; which part is read from a
//              smooth field over the canvas (wavelength px) at the stroke's centroid, ranked over the
//              frame's pairs so that at level L a share L of their vertices has crossed: no pair is the
//              mean of two sketches. Held strokes switch at the middle of the range, each at its own
//              frame's place. Not the default: its fidelity is worse than the uniform blend's at the
//              levels between (held out, representative frames denoised: chisel large 0.705, 0.542,
//              0.527 px at .25, .5, .75 against the uniform blend's 0.620, 0.476, 0.462).
#pragma once

#include "toonalgo/denoise/stroke_tracks.h"

#include <vector>

namespace toonalgo {

enum class LevelBlend { staggered, uniform };

struct LevelBlendParams {
    LevelBlend mode = LevelBlend::uniform;
    double crossing = 0.05;   // share of the level range over which one stroke crosses (1: uniform)
    double wavelength = 96;   // px: the stagger field's scale (regions that cross together)
};

// The place in the level range, τ ∈ (0, 1), of each point (canvas px) with its weight (a stroke's vertex
// count): the points in order of the stagger field, each at the middle of its share of the total weight,
// so the weight with τ < L is L of the total (up to one point's share).
std::vector<double> staggerOrder(const std::vector<Vec2>& points, const std::vector<double>& weights, double wavelength);

// The blend parameter of a vertex with place τ at level L: 0 before its crossing, 1 after it.
double crossingT(double level, double tau, double crossing);

// The frame at `level` (canvas size W × H px).
StrokeGraph levelFrame(const StrokeTracks& tracks, double level, const LevelBlendParams& params, double canvasWidth, double canvasHeight);

}  // namespace toonalgo
