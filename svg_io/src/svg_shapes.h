// SVG drawable elements → flattened subpaths in the element's user units: path data (§8) and the basic
// shapes (SVG 1.1 §9: line, polyline, polygon, rect with rounded corners, circle, ellipse).
#pragma once

#include "svg_path.h"

#include <pugixml.hpp>

#include <optional>
#include <string>
#include <vector>

namespace toonalgo::detail {

// What percentages and units of an element's lengths refer to: the viewport's size (user units) and
// the resolution of absolute units (dots per inch).
struct SvgViewport {
    double width = 0, height = 0;
    double dpi = 96;
};

// The length attribute `name` of `el` in user units, 0 when absent; a percentage is of `base`.
// Throws Error "malformed SVG: <el> name='…' is not a length".
double attributeLength(const pugi::xml_node& el, const char* name, double dpi, double base = 0.0);

// The geometry of `el` (its local name is `name`) flattened within `tolerance` user units; nothing when
// it is not a drawable element. Degenerate shapes (zero radius, size) give no subpath. Throws Error on
// malformed path data (naming the path's id) or lengths.
std::optional<std::vector<FlatSubpath>> shapeSubpaths(const pugi::xml_node& el, const std::string& name, const SvgViewport& viewport,
                                                      double tolerance);

}  // namespace toonalgo::detail
