// toonalgo/denoise/arap_registration.h — motion between two frames of a sketchy animation (seed 7.3.3,
// after Sýkora et al. 2009, "As-rigid-as-possible image registration for hand-drawn cartoon animations").
//
// Both frames' strokes are rasterized and turned into distance fields, which serve as the images to
// register (a chamfer-like cue) and, thresholded, as the mask that decides which cells of the control
// lattice are active — so the lattice follows the drawing's topology and small gaps close (Fig. 7.3).
// Coarse to fine over a pyramid (factor 2 per level), each level iterates: every active control point
// moves by local block matching, then every active cell is pulled to its best rigid transform and each
// point takes the mean of its cells' predictions. Pinned points (user drags) weigh heavily. The coarse
// motion initialises the next finer lattice. The result is defined on the whole canvas.
#pragma once

#include "toonalgo/core/progress.h"
#include "toonalgo/core/stroke_graph.h"

#include <vector>

namespace toonalgo {

// A displacement field on a regular control lattice, bilinear between control points; canvas px.
struct MotionField {
    Vec2 origin{0, 0};         // canvas position of control point (0, 0) (the lattice overhangs the canvas)
    double spacing = 16;       // px between control points
    int cols = 0, rows = 0;    // control points
    std::vector<Vec2> displacement;  // cols × rows, row major
    std::vector<char> active;        // control points of cells the drawing covers
    double canvasWidth = 0, canvasHeight = 0;

    Vec2 at(const Vec2& p) const;                 // displacement at p (clamped to the lattice)
    Vec2 controlPoint(int i, int j) const { return origin + Vec2(i * spacing, j * spacing); }
};

struct Pin {
    Vec2 from{0, 0};  // a point of frame 1 (canvas px) …
    Vec2 to{0, 0};    // … and where the user wants it in frame 2
};

struct RegistrationParams {
    double maxResolution = 512;  // working size of the finest level (long side, px)
    double cellSize = 16;        // lattice cell, px at every level
    double fieldRadius = 12;     // px (working): distance-field fall-off, and the mask's reach
    int searchRadius = 2;        // px (working): block-matching search at each iteration
    int iterations = 12;         // per level
    int minLevelSize = 48;       // coarsest level's long side
    double pinWeight = 1000;
    double margin = 32;          // px (working) of paper around the canvas: motion may leave it
};

MotionField registerFrames(const StrokeGraph& frame1, const StrokeGraph& frame2, const RegistrationParams& params = {},
                           const std::vector<Pin>& pins = {}, const ProgressFn& progress = {});

// The motion of following `chain[0]`, then `chain[1]`, …: registrations of consecutive frames, each
// small, composed into the motion across the interval (on chain[0]'s lattice). Large motions between
// representative frames (beyond the pyramid's reach) are tracked this way.
MotionField composeMotions(const std::vector<MotionField>& chain);

// D(M, F): every vertex (and node) moved by the field.
StrokeGraph deformFrame(const MotionField& motion, const StrokeGraph& frame);

}  // namespace toonalgo
