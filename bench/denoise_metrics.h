// bench/denoise_metrics.h — the temporal-noise measures of bench_denoise (manuals/denoising.md).
// chamfer(A, B) = chamferDistance (temporal_noise.h); flicker and fidelity are built from it by the modes.
#pragma once

#include "toonalgo/denoise/temporal_noise.h"

#include <functional>
#include <string>
#include <vector>

namespace toonalgo::bench {

using Motion = std::function<Vec2(const Vec2&, double)>;  // clean point, time τ ∈ [0, 1] → position

inline double chamfer(const StrokeGraph& a, const StrokeGraph& b) { return chamferDistance(a, b); }

inline StrokeGraph moveGraph(const StrokeGraph& g, const std::function<Vec2(const Vec2&)>& f)
{
    StrokeGraph out = g;
    for (int i = 0; i < out.strokeCount(); ++i)
        for (Vec2& p : out.stroke(i).points) p = f(p);
    for (int n = 0; n < out.nodeCount(); ++n) out.node(n).pos = f(out.node(n).pos);
    return out;
}

// The inverse of motion(·, τ) by fixed-point iteration (for motions close to the identity).
inline Vec2 inverse(const Motion& m, const Vec2& q, double tau)
{
    Vec2 p = q;
    for (int k = 0; k < 60; ++k) p += q - m(p, tau);
    return p;
}

}  // namespace toonalgo::bench

// The issue-15 families mode (bench/denoise_families.cpp).
struct FamilyOptions {
    int frames = 30;
    std::string split = "all";  // dev | test | all
    std::string pictures;       // folder for the worst sequence's picture ("" : none)
    int maxIcons = 0;
    bool spiralPlacement = false;  // --spiral: the spiral alone (NoiseParams::followRegisteredPath = false)
    bool quick = false;            // --quick: skip the baseline and the literal preset
    std::string only;              // --only NAME: that drawing alone
    bool why = false;              // --why: where the farthest vertex at L = 1 is (guarded and not)
    toonalgo::LevelBlendParams blend;  // --blend uniform|staggered, --crossing X, --wavelength PX
    double inbetweenPull = toonalgo::NoiseParams{}.inbetweenPull;  // --mean-inbetweens X
    bool seedKeys = false;             // --seed-keys: representative frames as they are (NoiseParams::meanRepresentatives = false)
    toonalgo::WindowMeanParams windowMean;  // --mean-half H, --mean-radius X (× σ), --mean-smoothing PX
    double pullSmoothing = toonalgo::NoiseParams{}.pullSmoothing;  // --pull-smoothing FRAMES
    double pullMotionScale = toonalgo::NoiseParams{}.pullMotionScale;  // --pull-motion PX
    // Which drawings and noise: --pick-offset X takes the icon X of the way into each twelfth of the fitting
    // icons (0.5: the sets of sessions 1–4), --seed-base N the re-sketching seeds (1: those sessions').
    double pickOffset = 0.5;
    unsigned seedBase = 1;
    std::vector<std::string> icons;  // --icons A,B,…: these drawings (by file stem) instead of the pick, all reported as dev data
    std::string motion;              // --motion turn|large: that motion alone ("": both)
    bool diagnose = false;           // --diagnose: per frame, fidelity at L = .75 and 1 split into its two directions, and the strokes that got worse
};
int runDenoiseFamilies(const std::string& iconDir, const FamilyOptions& options);
