// toonalgo/io/svg_read.h — SVG documents → stroke graph.
//
// Reads path (all commands, absolute and relative), line, polyline, polygon, rect (with rounded
// corners), circle and ellipse; nested groups and transforms; viewBox with preserveAspectRatio;
// width/height in px, pt, pc, mm, cm, in (Krita writes points); stroke, stroke-width and color inherited
// through groups, from presentation attributes and style="…"; Inkscape layers become the `layer`
// field. Curves are flattened adaptively so the polyline stays within `tolerance` output pixels.
// Elements that are not drawn (defs, clipPath, mask, marker, symbol, …) and unknown elements are
// skipped. Documents written by writeSvg() are read back exactly from their data-toonalgo-* attributes.
#pragma once

#include "toonalgo/core/stroke_graph.h"

#include <string_view>

namespace toonalgo {

struct SvgReadOptions {
    double tolerance = 0.1;         // px: maximal distance of the flattened polyline from the curve
    double dpi = 96.0;              // px per inch for absolute units (CSS: 96); Krita documents use theirs
    bool includeUnstroked = false;  // also take shapes without stroke paint (filled shapes' outlines)
    double defaultWidth = 1.0;      // px, for includeUnstroked shapes
};

StrokeGraph readSvg(std::string_view text, const SvgReadOptions& options = {});

}  // namespace toonalgo
