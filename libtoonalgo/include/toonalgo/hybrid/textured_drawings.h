// toonalgo/hybrid/textured_drawings.h — procedural "scanned" drawings with a known seed: the stroke graph
// drawn in pencil grain, charcoal or dry brush, for tests, benchmarks and the demo (no scans needed).
//
// In: a stroke graph (px, full widths), a medium and a seed. Out: an 8-bit BGR image on white paper of
// the graph's canvas size, the texture a function of the pixel's place along its stroke (arc length s,
// normal offset n) and of the paper (x, y), so it is the same for the same seed on every machine.
#pragma once

#include "toonalgo/core/stroke_graph.h"

#include <opencv2/core.hpp>

#include <cstdint>
#include <string>

namespace toonalgo {

enum class Medium {
    Pencil,    // graphite: fine paper grain, pressure that swells and fades along the stroke
    Charcoal,  // coarse grain, ragged edges, near-black
    DryBrush,  // ink with bristle streaks along the stroke that open up as the brush dries
};
Medium mediumFromName(const std::string& name);  // "pencil", "charcoal", "brush"; throws Error otherwise

// Smooth value noise in [0, 1] (cubic Hermite between hashed lattice values), period-free.
double valueNoise(double x, double y, std::uint32_t seed);

cv::Mat drawTextured(const StrokeGraph& graph, Medium medium, std::uint32_t seed);

// Test scenes, each with its canvas set:
// 160 × height px: one horizontal stroke from x 20 to 140 at y (13 vertices, 10 px apart)
StrokeGraph straightStrokeScene(double width = 8.0, double height = 64, double y = 32);
StrokeGraph crossingScene();                                   // 128 × 128: a T junction of two strokes
StrokeGraph clutterScene(int canvas, int strokes, std::uint32_t seed);  // random curves, loops, thin and thick
// 240 × 260: a hand of five finger loops (stroke 3 the index finger, its base at (162, 130)) and a palm
// line — the chapter's finger edit (Fig. 3.8).
StrokeGraph handScene();
// 200 × 128: an area hatched back and forth by one pen stroke (pen 4–8 px, swing ±7–13 px, turns every 0.3–0.5
// pen widths, so the legs overlap) along a gentle random S path from x 30 to 170 — a band with a scalloped, knotty edge (Fig. 3.11 a).
// `path` (out, may be null): the band's middle, 1 px steps, the centerline the area stands for.
StrokeGraph hatchedAreaScene(std::uint32_t seed, Polyline* path = nullptr);

}  // namespace toonalgo
