// bench/segment_families.h — generated sketchy drawings with a known segmentation, for bench_segment
// and test_smart_scribbles. Every line is drawn in 2–3 jittered passes, broken into pieces, with
// per-vertex time (0.4–1.5 px/ms, pauses between strokes); each part is drawn completely before the
// next unless the family says otherwise. Pixel sizes are for a 1024 px canvas and scale with `size`.
#pragma once

#include "toonalgo/core/stroke_graph.h"

#include <string>
#include <utility>
#include <vector>

namespace toonalgo::bench {

enum class Family {
    Simple,      // 3–6 objects side by side, some touching; one scribble per part along its outline
    Clutter,     // 3–5 overlapping objects with hatching and overdraw; one scribble per part
    WaitersLegs, // two long parallel lines ~2 px apart drawn seconds apart, each scribbled at its own far end
    Partial,     // simple objects, scribbles covering 30–50 % of the outline, 3–6 px off the strokes
    Several,     // clutter with 2–3 scribbles per label
    TwoMoments,  // clutter where one part is drawn at the start and finished at the end
};
std::vector<Family> allFamilies();
std::string familyName(Family f);

struct LabelledCase {
    StrokeGraph drawing;                                   // size × size canvas, strokes with per-vertex time
    std::vector<std::string> truth;                        // per stroke: the part it belongs to
    std::vector<std::pair<Stroke, std::string>> scribbles; // (scribble stroke, label), drawn after the sketch
};

// A drawing of `family` on a size × size px canvas; the same (family, size, seed) gives the same case.
LabelledCase makeCase(Family family, double size, unsigned seed);

// Share of the drawing's stroke length whose label (per stroke) is the truth.
double lengthAccuracy(const StrokeGraph& drawing, const std::vector<std::string>& labels, const std::vector<std::string>& truth);

// Each stroke takes the label of the nearest scribble point (the simple selection to beat).
std::vector<std::string> nearestScribbleLabels(const StrokeGraph& drawing, const std::vector<std::pair<Stroke, std::string>>& scribbles);

}  // namespace toonalgo::bench
