// toonalgo/io/svg_read.h — SVG documents → stroke graph.
//
// Reads path (all commands, absolute and relative), line, polyline, polygon, rect (with rounded
// corners), circle and ellipse; nested groups and transforms; viewBox with preserveAspectRatio;
// width/height in px, pt, pc, mm, cm, in (Krita writes points); stroke, stroke-width, color, fill and
// visibility inherited through groups, from presentation attributes, <style> sheets (type, class, id,
// attribute selectors, descendant and child combinators, grouped; by specificity) and style="…";
// <use> of elements and <symbol>s (x, y, width, height, viewBox), nested <svg> viewports, <switch>
// (the first child whose conditions hold); Inkscape layers become the `layer` field. Closed shapes
// with a declared fill keep it as the stroke property "fill". Curves are flattened adaptively so the polyline stays within `tolerance` output pixels.
// Elements that are not drawn (defs, clipPath, mask, marker, symbol outside <use>, …), text, images and
// unknown elements are skipped and counted in the report. Documents written by writeSvg() are read back exactly from their data-toonalgo-* attributes.
#pragma once

#include "toonalgo/core/stroke_graph.h"

#include <map>
#include <string>
#include <string_view>

namespace toonalgo {

struct SvgReadOptions {
    double tolerance = 0.1;         // px: maximal distance of the flattened polyline from the curve
    double dpi = 96.0;              // px per inch for absolute units (CSS: 96); Krita documents use theirs
    bool includeUnstroked = false;  // also take shapes without stroke paint (filled shapes' outlines)
    double defaultWidth = 1.0;      // px, for includeUnstroked shapes
};

// What a read left out: drawable elements skipped, by kind ("<text>", "filled shape without stroke
// …", "<use> of a missing id", …), and elements hidden by display or visibility.
struct SvgReadReport {
    int strokes = 0;
    std::map<std::string, int> skipped;
    int hidden = 0;
    // For a document that yields no strokes though it has drawable content: one line naming what was
    // skipped; empty otherwise.
    std::string emptyWarning() const;
};

StrokeGraph readSvg(std::string_view text, const SvgReadOptions& options = {}, SvgReadReport* report = nullptr);

}  // namespace toonalgo
