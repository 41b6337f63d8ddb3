// toonalgo/core/color.h — colours as the exchange formats write them.
#pragma once

#include <optional>
#include <string>

namespace toonalgo {

// Straight (not premultiplied) RGBA, each channel in [0, 1].
struct Rgba {
    double r = 0, g = 0, b = 0, a = 1;
};

// Parses "#rgb", "#rrggbb", "#rrggbbaa", "rgb(r, g, b)" (0–255 or %), and the CSS named colours most
// drawings use (black, white, red, …, plus "none" → nullopt). Returns nullopt for anything else.
std::optional<Rgba> parseColor(const std::string& text, bool* isNone = nullptr);
// "#rrggbb" (alpha is not written).
std::string formatColor(const Rgba& c);
// A stable, well-separated colour for a label name (the same name always gets the same colour).
Rgba labelColor(const std::string& label);
// Colours for node valence overlays: 1 endpoint, 2 joint, >= 3 junction.
Rgba valenceColor(int valence);

}  // namespace toonalgo
