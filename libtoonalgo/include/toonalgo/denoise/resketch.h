// toonalgo/denoise/resketch.h — a clean drawing re-drawn as a sketch: every line as several jittered,
// overlapping, broken strokes, with fresh randomness per call. The ground-truth generator of the
// temporal-noise benchmark and demo (a clean drawing moved by a known motion, re-sketched per frame).
#pragma once

#include "toonalgo/core/stroke_graph.h"

namespace toonalgo {

struct ResketchParams {
    int piecesPerStroke = 2;  // broken into this many overlapping pieces …
    int passes = 1;           // … drawn this many times
    double offset = 1.2;      // px: σ of each piece's offset from the line
    double jitter = 0.35;     // px: σ of per-vertex wobble
    double overlap = 0.12;    // share of a piece's length it overlaps its neighbours
    double spacing = 3.0;     // px between vertices
    unsigned seed = 1;
};

StrokeGraph resketch(const StrokeGraph& clean, const ResketchParams& params);

}  // namespace toonalgo
