// toonalgo/segment/stroke_groups.h — how a sketch was drawn, as groups the Smart Scribbles energy can tie:
// pen chains (strokes drawn one after another, each starting where the last ended), drawing sessions
// (runs of time between pauses much longer than the drawing's usual pause) and containment (the closed
// chain — an outline — that an inner chain such as a hatching block or a detail lies inside).
//
// In: the drawing and each stroke's start/end time (ms). Out: per stroke its chain, session and
// container chain (−1: none). Pixel options are in the drawing's pixels.
#pragma once

#include "toonalgo/core/stroke_graph.h"

#include <vector>

namespace toonalgo {

struct StrokeTiming {
    double start = 0, end = 0;  // ms
};

struct GroupOptions {
    double chainGap = 12;      // px: a stroke continues the previous one drawn when it starts this close to its end …
    double chainPause = 400;   // ms: … after at most this pause
    double closeGap = 20;      // px: a chain is closed when its end comes back this close to its first quarter
    double jump = 3000;        // ms: a session break is a pause ≥ max(jump, jumpFactor × median pause)
    double jumpFactor = 6;
    double enclosedShare = 0.6;  // a chain lies inside an outline when at least this share of its samples do
    double innerArea = 0.35;     // a closed chain counts as inner only when its area is below this share of the outline's
    bool preferEmpty = true;     // a chain of another session goes back to an enclosing outline left empty when there is one
    double passGap = 8;          // px: an outline whose samples lie on average this close to the previous outline is another pass of it
};

struct PenChain {
    std::vector<int> strokes;   // in drawing order
    bool closed = false;
    double area = 0;            // px² (closed chains; 0 otherwise)
    Vec2 centroid{0, 0};        // mean of the samples (px)
    double start = 0, end = 0;  // ms
    int session = 0;
    std::vector<Vec2> polygon;  // ≤ 96 samples along the chain (px)
    Vec2 lo{0, 0}, hi{0, 0};    // bounding box of the samples
};

struct StrokeGroups {
    std::vector<PenChain> chains;   // in drawing order
    std::vector<int> chainOf;       // per stroke
    std::vector<int> containerOf;   // per chain: the closed chain it lies inside (−1: none)
    std::vector<double> insideShare;  // per chain: the share of its samples inside that container
    // Passes of one outline: consecutive outlines (closed chains inside none) of the same session drawn over each
    // other (mean distance ≤ passGap, areas within a factor 2) — one line drawn over 2–3 times.
    std::vector<int> passesOf;                 // per chain: index into `passes` (−1: not an outline)
    std::vector<std::vector<int>> passes;      // chains of each outline, in drawing order
};

// Container rule: among the closed chains drawn before X that enclose it (and are not themselves X or
// comparable in size when X is closed), the most recent one in X's own session — a part is drawn
// outline first, then what lies inside it; when none (a part finished at another moment, seed 5.5)
// the enclosing outline of another session whose centroid is nearest X's — preferring (preferEmpty) outlines
// with no inner chain of their own session, left empty for the details drawn later.
StrokeGroups groupStrokes(const StrokeGraph& drawing, const std::vector<StrokeTiming>& timing, const GroupOptions& options);

}  // namespace toonalgo
