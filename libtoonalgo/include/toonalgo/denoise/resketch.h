// toonalgo/denoise/resketch.h — a clean drawing re-drawn as a sketch: every line as several jittered,
// overlapping, broken strokes, with fresh randomness per call. The ground-truth generator of the
// temporal-noise benchmark and demo (a clean drawing moved by a known motion, re-sketched per frame).
//
// In: a clean drawing (canvas px). Out: a new drawing on the same canvas whose strokes all lie within a
// few σ (offset, jitter) of the clean lines. With the defaults each line is two overlapping pieces;
// the rough options make the structure itself change from frame to frame, as hand re-drawing does:
// 2–3 passes per line, a varying number of pieces with random cut points, closed outlines started at
// a random point of the loop in every pass, neighbouring lines drawn as one stroke now and then, and a
// time per vertex.
#pragma once

#include "toonalgo/core/stroke_graph.h"

namespace toonalgo {

struct ResketchParams {
    int piecesPerStroke = 2;  // broken into this many overlapping pieces …
    int passes = 1;           // … drawn this many times
    double offset = 1.2;      // px: σ of each piece's offset from the line (the sketch's jitter)
    double jitter = 0.35;     // px: σ of per-vertex wobble
    double overlap = 0.12;    // share of a piece's length it overlaps its neighbours
    double spacing = 3.0;     // px between vertices
    unsigned seed = 1;
    // Rough re-drawing (all off by default):
    int maxPasses = 0;        // > passes: each line drawn a random number of times in [passes, maxPasses]
    int maxPieces = 0;        // > piecesPerStroke: each pass broken into a random number of pieces
    bool randomCuts = false;  // cut points moved at random (up to ±40 % of a piece) instead of evenly
    bool loopPhase = false;   // every pass of a closed line starts at a random point of the loop
    double mergeChance = 0;   // chance that a line and the next one meeting its end are one stroke
    double msPerPx = 0;       // > 0: strokes carry a time per vertex (ms), drawing at this pace
};

StrokeGraph resketch(const StrokeGraph& clean, const ResketchParams& params);

// The rough re-drawing of issue 15's sequences: 2–3 passes, 1–3 pieces per pass at random cuts,
// closed outlines started anywhere, merges, per-vertex time.
ResketchParams roughResketch(unsigned seed);

}  // namespace toonalgo
