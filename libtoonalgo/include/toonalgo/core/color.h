// toonalgo/core/color.h — colours as the exchange formats write them.
#pragma once

#include <optional>
#include <string>
#include <vector>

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
// The common English name of the nearest of ~30 everyday colours ("red", "dark blue", "light green",
// "grey", …), nearest in CIELAB: what a layer named after a scribble colour is called.
std::string commonColorName(const Rgba& c);
// A label as people read it: a label that is a hex colour ("#e6194b") becomes its common name ("red");
// other labels are returned as they are.
std::string readableLabel(const std::string& label);
// readableLabel of each, made unique ("red", "red 2") where two colours share a name or a name is taken.
std::vector<std::string> readableLabels(const std::vector<std::string>& labels);
// Colours for node valence overlays: 1 endpoint, 2 joint, >= 3 junction.
Rgba valenceColor(int valence);

}  // namespace toonalgo
