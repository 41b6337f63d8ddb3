// toonalgo/render/render.h — rendering stroke graphs to images: plain, overlays, onion skins,
// contact sheets. All sizes are in canvas pixels unless named *Px (output pixels).
#pragma once

#include "toonalgo/core/color.h"
#include "toonalgo/core/stroke_graph.h"
#include "toonalgo/render/raster.h"

#include <string>
#include <vector>

namespace toonalgo {

enum class ColorMode {
    StrokeColor,  // each stroke's own colour (default ink when it has none)
    Label,        // labelColor(label); unlabelled strokes in gray
    Fixed,        // RenderOptions::ink for everything
};

struct RenderOptions {
    double scale = 1.0;            // output px per canvas px
    Rgba background{1, 1, 1, 1};   // alpha 0 for a transparent PNG
    ColorMode colorMode = ColorMode::StrokeColor;
    Rgba ink{0.1, 0.1, 0.1, 1};    // default and Fixed colour
    double opacity = 1.0;
    bool showNodes = false;        // discs coloured by valence (valenceColor), salient points ringed
    double nodeRadiusPx = 3.0;
    double widthScale = 1.0;       // multiplies stroke widths (thin previews of thick drawings)
};

// Output size: ceil(canvas × scale), at least 1×1. A graph without canvas uses its bounds.
cv::Size outputSize(const StrokeGraph& graph, double scale);

Raster renderGraph(const StrokeGraph& graph, const RenderOptions& options = {});
// Draws onto an existing raster (same scale rules); `tint` overrides colours when set (alpha used).
void drawGraph(Raster& raster, const StrokeGraph& graph, const RenderOptions& options, const Rgba* tint = nullptr);
void drawNodes(Raster& raster, const StrokeGraph& graph, const RenderOptions& options);

// Onion skin: frames[current] in its colours on top, earlier frames tinted red and later ones green,
// opacity falloff^distance (at most `range` frames each side).
Raster renderOnionSkin(const std::vector<StrokeGraph>& frames, int current, const RenderOptions& options,
                       double falloff = 0.5, int range = 3);

// Tiles images (all the same size) in `columns` columns with a caption under each.
Raster contactSheet(const std::vector<Raster>& tiles, const std::vector<std::string>& captions, int columns,
                    const Rgba& background = {1, 1, 1, 1});

// PNG encoding, written atomically.
void writePng(const std::string& path, const Raster& raster);
void writePng(const std::string& path, const cv::Mat& image);  // 8-bit gray, BGR or BGRA

}  // namespace toonalgo
