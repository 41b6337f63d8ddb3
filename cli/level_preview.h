// cli/level_preview.h — an OpenToonz level frame drawn as OpenToonz shows it: fill regions, then lines.
#pragma once

#include "toonalgo/core/bounds.h"
#include "toonalgo/io/svg_write.h"
#include "toonalgo/opentoonz/pli.h"
#include "toonalgo/render/render.h"

namespace toonalgo::cli {

// A drawing moved into a box of its canvas (px): the box's corner becomes the origin, its size the canvas.
void cropToBox(StrokeGraph& graph, const Box2& box);

// The frame's fill regions (fillRegions: traced from its fill data as OpenToonz traces them), painted
// in their palette styles' colours largest first, anti-aliased, under its strokes. `crop` (px of the
// camera) limits the picture to a box of the frame, at opt.scale.
Raster renderLevelFrame(const PliLevel& level, const PliFrame& frame, const RenderOptions& opt, const Box2* crop = nullptr);

// The frame's filled regions as SVG areas (largest first), in their styles' colours (textured and other
// styles without one: light grey).
std::vector<SvgArea> levelFrameAreas(const PliLevel& level, const PliFrame& frame);

}  // namespace toonalgo::cli
