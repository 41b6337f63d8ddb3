// SVG attribute values (SVG 1.1 §4, §7.6; CSS 2.1 lengths): names, number lists, lengths and transforms,
// shared by the reader (svg_read.cpp), its shapes (svg_shapes.cpp) and its style sheets (svg_css.cpp).
#pragma once

#include "toonalgo/core/types.h"

#include <Eigen/Geometry>

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace toonalgo::detail {

using Affine = Eigen::Affine2d;

// "svg:path" → "path": the name without its namespace prefix.
std::string localName(const char* name);

// `s` without leading and trailing white space.
std::string trim(std::string_view s);

// Numbers separated by whitespace and/or commas ("points", "viewBox", data-toonalgo-* arrays). Throws
// Error "<what>: '…' is not a list of numbers".
std::vector<double> numberList(const std::string& text, const std::string& what);

// A CSS length in px (user units) at `dpi`; percentBase: what 100% means. Nothing when it is not a length.
std::optional<double> parseLength(const std::string& raw, double dpi, double percentBase);

// transform="matrix(…) translate(…) scale(…) rotate(a [cx cy]) skewX(a) skewY(a)", composed left to
// right. Throws Error "malformed transform …".
Affine parseTransform(const std::string& text);

// Largest stretch of the linear part (so a tolerance in px maps to user units conservatively).
double maxScale(const Affine& a);

}  // namespace toonalgo::detail
