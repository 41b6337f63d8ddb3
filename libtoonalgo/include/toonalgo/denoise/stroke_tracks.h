// toonalgo/denoise/stroke_tracks.h — how every stroke of two frames travels between them (seed 7.3.3,
// made safe: issue 15).
//
// In: frame F1, frame F2 (canvas px) and the motion field M of F1 onto F2. Out: one track per output
// stroke, each a polyline at t = 0 and at t = 1 with as many vertices, and the part of [0, 1] in which it
// is shown. An inbetween at t takes every shown track along a logarithmic spiral (the similarity that
// best maps its start onto its end, as BetweenIT's stroke motion, seed 6.3.3) plus t times what the
// similarity leaves over, so t = 0 and t = 1 are the tracks' ends exactly.
//   Pairs: strokes of D(M, F1) and F2 are paired one to one, in order of the seed's measure
//     h(s1, s2)·h(s2, s1), only where the halfway stroke of the pair lies on the pair's ink (within the
//     pairing tolerance): a piece of a loop is never paired with another arc, a stroke never with two.
//     The relative orientation and, for loops, the start are read on the deformed frames (7.5.2).
//   Held strokes: a stroke with no such partner (broken, merged, extra passes) is held: it follows M
//     and slides onto the other frame's ink, shown in the half of the interval nearer its own frame —
//     never drawn on top of a partner, so a frame has the strokes of F1 or of F2, never both.
#pragma once

#include "toonalgo/denoise/arap_registration.h"

#include <map>
#include <string>
#include <vector>

namespace toonalgo {

struct StrokeTrack {
    int first = -1, second = -1;  // source stroke in F1 / F2 (−1: none: a held stroke)
    bool closed = false;
    bool reversed = false;  // a pair: F2's stroke runs the other way
    Polyline start, end;  // vertices at t = 0 and t = 1, canvas px, same count
    std::vector<double> widthStart, widthEnd;  // px
    double shownFrom = 0, shownTo = 1;  // shown for shownFrom ≤ t < shownTo (shownTo = 1 includes t = 1)
    std::string color, label;
};

struct TrackParams {
    double pairTolerance = 2.5;  // × the pair's noise: halfway strokes farther from the ink are not paired
    double minTolerance = 1.5;   // px: the tolerance never goes below this
    double pullRadius = 6;       // × the pair's noise: how far a held stroke looks for the other frame's ink
    double minPullRadius = 3;    // px
    double switchTime = 0.5;     // held strokes of F1 are shown for t < this, those of F2 from it on
};

struct StrokeTracks {
    std::vector<StrokeTrack> tracks;
    double noise = 0;      // px: median distance of D(M, F1)'s vertices to F2's ink (the sketches' noise)
    double tolerance = 0;  // px: the pairing tolerance used
    int paired = 0, heldFirst = 0, heldSecond = 0;
};

StrokeTracks buildTracks(const StrokeGraph& first, const StrokeGraph& second, const MotionField& motion,
                         const TrackParams& params = {});

// One track's stroke at t ∈ [0, 1] along its spiral (widths blended linearly), moved by `bulge` (px)
// × t(1 − t) besides; colour, label and closedness from the track.
Stroke trackStrokeAt(const StrokeTrack& track, double t, Vec2 bulge = Vec2::Zero());

// The tracks shown at t, in the order trackFrame draws them (its stroke s is track shownTracks(…)[s]).
std::vector<int> shownTracks(const StrokeTracks& tracks, double t);

// The frame at t ∈ [0, 1]: the shown tracks, each along its spiral; with `bulges` (one per track, px),
// track i moved by t(1 − t)·bulges[i] besides (pathBulges).
StrokeGraph trackFrame(const StrokeTracks& tracks, double t, double canvasWidth, double canvasHeight,
                       const std::vector<Vec2>* bulges = nullptr);

// Where the spiral departs from the frames' own motion (issue 15). steps[0 … count) take F1 to F2 frame by
// frame (consecutive registrations, each small); frame k (0 < k < count) is shown at t[k − 1]. Per track:
// the mean offset, over the frames in between, of the registered placement (pathBlend) from the spiral's,
// fit as one bulge t(1 − t)·D by least squares — smooth in t like the spiral, zero at its ends, and
// averaged over frames and vertices, so the registrations' own noise does not become flicker.
std::vector<Vec2> pathBulges(const StrokeTracks& tracks, const MotionField* steps, int count, const std::vector<double>& t);

struct StrokeCorrespondence {
    int first = -1, second = -1;  // stroke indices in F1 and F2
    bool reversed = false;        // F2's stroke runs the other way
    double measure = 0;           // h(s1, s2)·h(s2, s1) in the deformed frames (px²)
};

// The one-to-one pairs of the stroke tracks between D(M, F1) and F2 (frames already overlapping).
std::vector<StrokeCorrespondence> pairStrokes(const StrokeGraph& deformedFirst, const StrokeGraph& second, const TrackParams& params = {});
// The seed's literal pairing: every stroke of each frame with its best partner in the other.
std::vector<StrokeCorrespondence> pairEveryStroke(const StrokeGraph& deformedFirst, const StrokeGraph& second);

// Corresponding points a[k] → b[k] at t: the least-squares similarity of a onto b taken along its
// logarithmic spiral (a^t), plus t times the residual. t = 0 gives a, t = 1 gives b, exactly.
Polyline spiralBlend(const Polyline& a, const Polyline& b, double t);
// The same with one t per vertex (t.size() == a.size()): vertex k at t[k] on the pair's spiral (a[k] at 0,
// b[k] at 1 exactly). Staggered levels (level_blend.h).
Polyline spiralBlend(const Polyline& a, const Polyline& b, const std::vector<double>& t);
// The same with the placement read from the frames' own motion, at frame `at` of `count` steps:
// G(a) + t·(b − G₁(a)), G the least-squares similarity of a onto where the first `at` steps take it, G₁
// onto where all of them do (the spiral is S^t(a) + t·(b − S(a))). Between representative frames far
// apart it follows the true path where the spiral departs from it, but carries each step's error.
Polyline pathBlend(const Polyline& a, const Polyline& b, double t, const MotionField* steps, int count, int at);

}  // namespace toonalgo
