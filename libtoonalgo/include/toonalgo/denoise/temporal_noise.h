// toonalgo/denoise/temporal_noise.h — continuous control of temporal noise in sketchy animation
// (seed chapter 7). Frames are stroke graphs in canvas px; levels are in [0, 1].
//
//   prepareInbetween: registration M of F1 onto F2, then the stroke tracks (stroke_tracks.h): strokes
//                     paired one to one by the seed's Hausdorff measure where their inbetween stays on the
//                     ink, the others held (no stroke drawn twice, none lost).
//   createInbetween:  Algorithm 2 at t.
//   noiseFree:        phase 1 — representative frames (uniform window or keyframes), every other frame
//                     replaced by the inbetween of its two representatives at its place in time.
//   reduceNoise:      phase 2 — each input frame with its noise-free counterpart at level L ∈ [0, 1]
//                     (level_blend.h: the seed's blend at t = L, or staggered crossings),
//                     guarded: a frame is never farther from its input's ink than the noise band (3× the
//                     sketch jitter); a frame that would be is built at a lower level, and the report says so.
//   neighbourhoodAverage: the baseline of 7.4.2.
// The seed's literal correspondence (every stroke with its best partner in the other frame, both ways,
// interpolated by BetweenIT's composite interpolation) stays as the `literal` preset: on re-sketched
// frames it pairs pieces with several partners and loops of a closed outline with other arcs, and its
// inbetweens leave the drawing (issue 15).
#pragma once

#include "toonalgo/denoise/arap_registration.h"
#include "toonalgo/denoise/level_blend.h"
#include "toonalgo/denoise/stroke_tracks.h"
#include "toonalgo/denoise/window_mean.h"

#include <map>
#include <optional>
#include <vector>

namespace toonalgo {

struct InbetweenOptions {
    bool literal = false;  // the seed's pairing and BetweenIT's composite interpolation
    TrackParams tracks;
};

struct InbetweenPair {
    StrokeGraph first, second;
    MotionField motion;
    bool literal = false;
    std::vector<StrokeCorrespondence> pairs;  // literal preset
    StrokeTracks tracks;                      // default
};

// Precompute (registration, correspondence) once per frame pair; inbetweens at any t are then cheap.
InbetweenPair prepareInbetween(const StrokeGraph& first, const StrokeGraph& second, const RegistrationParams& params = {},
                               const std::vector<Pin>& pins = {}, const InbetweenOptions& options = {});
// The same with the motion already known (e.g. composed from consecutive frames).
InbetweenPair prepareInbetween(const StrokeGraph& first, const StrokeGraph& second, MotionField motion, const InbetweenOptions& options = {});
StrokeGraph createInbetween(const InbetweenPair& pair, double t);

struct NoiseParams {
    int window = 7;                      // uniform sampling of representative frames
    std::vector<int> keys;               // or these frames (0-based), sorted; overrides window
    std::vector<double> timing;          // optional per-frame t inside its interval (a timing chart)
    // Without a chart: each frame's t read from the frame itself (the inbetween nearest to it, kept in
    // order) instead of uniform steps — the input's own timing (ease in, ease out), 7.3.2.
    bool fitTiming = true;
    // The motion between representative frames composed from the registrations of consecutive frames
    // (each small) rather than registered in one step; pairs with pins, and the literal preset, register
    // directly.
    bool chainRegistration = true;
    // Chained intervals: every track's spiral bent by its bulge toward where the consecutive
    // registrations take it (pathBulges): the spiral between representative frames far apart departs
    // from the true path (issue 15). false: the spiral alone (the earlier default).
    bool followRegisteredPath = true;
    // Chained intervals: each representative frame moved onto the robust mean of the registered frames
    // of its window (window_mean.h) before it is interpolated, so the noise-free sequence is not one
    // sketch's noise (issue 15). false: the representative frames as they are (the seed, 7.3.1).
    bool meanRepresentatives = true;
    // With it, every inbetween pulled this share of the way onto the mode of the ink of the input frames
    // around it (windowMean without its own ink): the spiral's and the timing's departures from the
    // drawing's path corrected. Each frame's correction is first averaged over time per track vertex
    // (pullSmoothing frames, inbetween_pull.h), so the full pull costs no flicker (fifth session, chosen on
    // the development split: manuals/denoising.md). 0: off; pullSmoothing 0: each frame its own correction
    // (fourth session: pull 0.5, as a full pull of separate corrections missed flicker ≤ 0.5×).
    double inbetweenPull = 1;
    double pullSmoothing = 2;  // frames: σ of the Gaussian over time; the representative frames count as no correction
    // px: the scale at which the motions carrying the inbetweens' windows onto them are smoothed
    // (smoothMotion; the representative frames' windows use windowMean.motionScale). 0: as registered —
    // sixth session, chosen on development data: the pull's corrections are averaged over time anyway
    // (pullSmoothing), which is what the smoothing's protection against a registration following the
    // sketches' noise was for, and the smoothing's own error (a similarity of a neighbourhood fit to a
    // field that is not one) kept the noise-free frames of drawings with long straight outlines above the
    // level curve's turning point (fidelity rose from L = .75 to 1; manuals/denoising.md).
    double pullMotionScale = 0;
    WindowMeanParams windowMean;
    RegistrationParams registration;
    InbetweenOptions inbetween;
    std::map<int, std::vector<Pin>> pins;  // by the first frame of a registered pair
};

// Indices of the representative frames (always the first and the last).
std::vector<int> representativeFrames(int frameCount, const NoiseParams& params);

// Phase 1. Representative frames are kept as they are unless meanRepresentatives (then denoised by their
// window, and their inbetweens built from those). `progress` sees one step per frame.
// `jitter`, when given, receives the sketch jitter (px) read from the registered pairs: the median over
// consecutive pairs of registeredNoise ÷ 0.36 (chained intervals), else over the representative
// pairs ÷ 0.41 — the ratios re-sketched lines give (0 without pairs).
std::vector<StrokeGraph> noiseFree(const std::vector<StrokeGraph>& frames, const NoiseParams& params, const ProgressFn& progress = {},
                                   double* jitter = nullptr);

struct LevelParams {
    RegistrationParams registration;
    InbetweenOptions inbetween;
    bool guard = true;      // keep every frame within the noise band of its input
    double noiseBand = 0;   // px; 0: bandPerJitter × the sketch jitter × (1 − jitterSpread)
    double jitter = 0;      // px: the sketch jitter (noiseFree's); 0: estimated from the frames (estimateJitter)
    double bandPerJitter = 3;
    // A frame with at most this share of its vertices outside the band has them pulled in (each by its
    // excess, spread along its stroke); a frame with more is rebuilt at a lower level.
    double maxPulledShare = 0.03;
    // How a frame goes from its input to its noise-free frame between the ends (level_blend.h): the
    // seed's blend at t = L by default, or staggered crossings.
    LevelBlendParams blend;
    // How much the jitter estimate may read high: its ratio is 0.35–0.37 about 0.36 on the development
    // drawings (±2.8 %), and it read 2 % high on basket-key (far 3.03σ before) and 3.1 % on the test's
    // rough ring and bar. The band is taken at the estimate's low end, so that it stays within
    // bandPerJitter × the true jitter. Not applied to noiseBand.
    double jitterSpread = 0.05;
};

struct LevelReport {
    double jitter = 0;                  // px: the sketch jitter estimated from the sequence
    double band = 0;                    // px: the noise band the guard kept every frame within
    std::vector<double> levelUsed;      // per frame: the level built (below the one asked where guarded)
    std::vector<double> inkDistance;    // per frame: farthest output vertex from the input frame's ink (px)
    std::vector<int> guarded;           // frames built at a lower level than asked
    std::vector<int> pulledVertices;    // per frame: vertices pulled into the band
};

// Phase 2: frame i at level levels[i] (0: the input exactly, 1: the noise-free frame exactly, unless
// the guard had to lower it).
std::vector<StrokeGraph> reduceNoise(const std::vector<StrokeGraph>& frames, const std::vector<StrokeGraph>& noiseFree,
                                     const std::vector<double>& levels, const LevelParams& params, LevelReport* report = nullptr,
                                     const ProgressFn& progress = {});
std::vector<StrokeGraph> reduceNoise(const std::vector<StrokeGraph>& frames, const std::vector<StrokeGraph>& noiseFree,
                                     const std::vector<double>& levels, const RegistrationParams& params = {},
                                     const ProgressFn& progress = {});

// The sketch jitter (px) of a sequence, from how far its noise-free frames lie from the inputs' ink:
// the median over re-built frames of their median vertex distance, divided by the ratio that distance
// has to the jitter of re-sketched lines (fit on the benchmark's development drawings). 0 when no
// frame was re-built.
double estimateJitter(const std::vector<StrokeGraph>& frames, const std::vector<StrokeGraph>& noiseFree);
// Median distance (px) of the vertices of `deformed` (a frame moved by its registration onto `target`)
// to target's ink: the two sketches' noise, once the motion is removed (0 when target has no strokes).
double registeredNoise(const StrokeGraph& deformed, const StrokeGraph& target);
// Farthest vertex of `out` from the ink of `input` (px; 0 for an empty output).
double farthestFromInk(const StrokeGraph& out, const StrokeGraph& input);

// The t ∈ [0, 1] whose inbetween lies nearest `frame` (symmetric mean vertex-to-ink distance): a
// coarse scan, then golden-section refinement around the best step.
double fitTime(const InbetweenPair& pair, const StrokeGraph& frame);

// Chamfer distance (px): the mean of both directed mean distances from 1-px samples of one frame's
// strokes to the other's. Flicker and fidelity of the benchmark and tests are built from it.
double chamferDistance(const StrokeGraph& a, const StrokeGraph& b);

// Share of the vertices of `out` farther than `band` px from the ink of `input`.
double farShare(const StrokeGraph& out, const StrokeGraph& input, double band);
// Moves the vertices of `g` farther than `band` from `input`'s ink toward it, each by its excess spread
// over its ±3 neighbours along the stroke (no kinks), then clamps what is left: afterwards every vertex
// is within the band. Returns the number of vertices that were outside.
int pullIntoBand(StrokeGraph& g, const StrokeGraph& input, double band);

// Baseline (7.4.2): every sample point averaged with its nearest points in the previous and next frame.
std::vector<StrokeGraph> neighbourhoodAverage(const std::vector<StrokeGraph>& frames);

// Levels per frame from a curve of (frame, level) points, linear between them, constant outside.
std::vector<double> levelCurve(int frameCount, const std::vector<std::pair<double, double>>& points);

}  // namespace toonalgo
