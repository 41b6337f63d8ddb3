// toonalgo/io/svg_write.h — stroke graph → SVG.
//
// One <path> per stroke (centerline, fill="none", round caps and joins, the stroke's mean width),
// grouped by layer (Inkscape layers) and label (groups). The graph is kept losslessly in
// data-toonalgo-* attributes (ids, node ids, per-vertex widths, times and pressures, node positions,
// stroke order), so writeSvg → readSvg reproduces the JSON graph exactly. With `outlines`, each
// stroke is instead a filled shape of its exact variable-width outline, for tools that ignore the
// metadata (the centerline then travels in data-toonalgo-points).
#pragma once

#include "toonalgo/core/stroke_graph.h"

#include <string>
#include <vector>

namespace toonalgo {

// A filled area drawn under the strokes (an OpenToonz level's fill regions): a closed polygon, px.
struct SvgArea {
    std::vector<Vec2> polygon;
    std::string color;  // "#rrggbb"
    double opacity = 1;
    std::vector<std::vector<Vec2>> holes;  // left unfilled (fill-rule evenodd)
};

struct SvgWriteOptions {
    bool outlines = false;
    bool metadata = true;  // the data-toonalgo-* attributes
    std::string defaultColor = "#1a1a1a";
    // In a first group (an Inkscape layer "fills"), painted in order before the strokes. Readers of the
    // graph skip them: they carry no data-toonalgo-* attributes and no stroke paint.
    std::vector<SvgArea> areas;
};

std::string writeSvg(const StrokeGraph& graph, const SvgWriteOptions& options = {});

}  // namespace toonalgo
