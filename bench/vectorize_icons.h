// The Tabler icon set as vectorization ground truth, shared by bench_vectorize's modes.
#pragma once

#include "toonalgo/core/stroke_graph.h"

#include <opencv2/core.hpp>

#include <filesystem>
#include <string>
#include <vector>

namespace toonalgo::bench {

// The .svg files of `dir`, at most `max` of them spread evenly over the alphabet.
std::vector<std::filesystem::path> icons(const std::string& dir, int max);

// How finely iconAt flattens arcs, px of the scaled drawing; 0 keeps the SVG reader's 0.1 px of the
// 24-unit box (every earlier figure: a radius-2 circle is a decagon).
extern double arcTolerance;
// An icon (24-unit box) scaled to `scale` px per unit with every stroke `width` px wide: exact centerlines.
StrokeGraph iconAt(const std::filesystem::path& file, double scale, double width);

// The graph rendered as black line art on white (CV_8U).
cv::Mat grayOf(const StrokeGraph& g);

}  // namespace toonalgo::bench
