// cli/drawing_input.h — what the commands accept as a drawing: the exchange formats of svg_io and, via
// the OpenToonz adapter, one frame of a .pli vector level.
#pragma once

#include "toonalgo/core/stroke_graph.h"

#include <string>

namespace toonalgo::cli {

// `frame`: for .pli, the frame number to read (0: the level's first frame). Errors name the file.
StrokeGraph loadDrawing(const std::string& path, int frame = 0);
bool isPli(const std::string& path);

}  // namespace toonalgo::cli
