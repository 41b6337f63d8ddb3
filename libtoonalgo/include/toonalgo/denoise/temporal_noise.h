// toonalgo/denoise/temporal_noise.h — continuous control of temporal noise in sketchy animation
// (seed chapter 7).
//
//   pairStrokes:      the Hausdorff correspondence h(s1, s2)·h(s2, s1) between D(M, F1) and F2, every
//                     stroke of each frame with its best partner in the other, the relative orientation
//                     kept from the deformed frames (7.5.2).
//   createInbetween:  Algorithm 2, each pair interpolated by the BetweenIT composite interpolation.
//   noiseFree:        phase 1 — representative frames (uniform window or keyframes), every other frame
//                     replaced by the inbetween of its two representatives at its place in time.
//   reduceNoise:      phase 2 — each input frame with its noise-free counterpart at level L ∈ [0, 1].
//   neighbourhoodAverage: the baseline of 7.4.2.
#pragma once

#include "toonalgo/denoise/arap_registration.h"

#include <map>
#include <optional>
#include <vector>

namespace toonalgo {

struct StrokeCorrespondence {
    int first = -1, second = -1;  // stroke indices in F1 and F2
    bool reversed = false;        // F2's stroke runs the other way
    double measure = 0;           // h(s1, s2)·h(s2, s1) in the deformed frames (px²)
};

std::vector<StrokeCorrespondence> pairStrokes(const StrokeGraph& deformedFirst, const StrokeGraph& second);

struct InbetweenPair {
    StrokeGraph first, second;
    MotionField motion;
    std::vector<StrokeCorrespondence> pairs;
};

// Precompute (registration, correspondence) once per frame pair; inbetweens at any t are then cheap.
InbetweenPair prepareInbetween(const StrokeGraph& first, const StrokeGraph& second, const RegistrationParams& params = {},
                               const std::vector<Pin>& pins = {});
StrokeGraph createInbetween(const InbetweenPair& pair, double t);

struct NoiseParams {
    int window = 7;                      // uniform sampling of representative frames
    std::vector<int> keys;               // or these frames (0-based), sorted; overrides window
    std::vector<double> timing;          // optional per-frame t inside its interval (a timing chart)
    RegistrationParams registration;
    std::map<int, std::vector<Pin>> pins;  // by the first frame of a registered pair
};

// Indices of the representative frames (always the first and the last).
std::vector<int> representativeFrames(int frameCount, const NoiseParams& params);

// Phase 1. Representative frames are kept as they are. `progress` sees one step per frame.
std::vector<StrokeGraph> noiseFree(const std::vector<StrokeGraph>& frames, const NoiseParams& params, const ProgressFn& progress = {});

// Phase 2: frame i at level levels[i] (0: the input exactly, 1: the noise-free frame exactly).
std::vector<StrokeGraph> reduceNoise(const std::vector<StrokeGraph>& frames, const std::vector<StrokeGraph>& noiseFree,
                                     const std::vector<double>& levels, const RegistrationParams& params = {},
                                     const ProgressFn& progress = {});

// Baseline (7.4.2): every sample point averaged with its nearest points in the previous and next frame.
std::vector<StrokeGraph> neighbourhoodAverage(const std::vector<StrokeGraph>& frames);

// Levels per frame from a curve of (frame, level) points, linear between them, constant outside.
std::vector<double> levelCurve(int frameCount, const std::vector<std::pair<double, double>>& points);

}  // namespace toonalgo
