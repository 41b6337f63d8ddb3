// toonalgo/io/graph_file.h — load and save stroke graphs by file extension.
//
// .json (toonalgo-graph), .svg, .scap. Errors name the file: "drawing.svg: broken path data …".
// Saving is atomic: the target is replaced only once the whole file is written.
#pragma once

#include "toonalgo/core/stroke_graph.h"
#include "toonalgo/io/svg_read.h"
#include "toonalgo/io/svg_write.h"

#include <string>

namespace toonalgo {

enum class GraphFormat { Json, Svg, Scap };

// From the extension (case-insensitive); throws Error for anything else.
GraphFormat formatFromPath(const std::string& path);

StrokeGraph loadGraph(const std::string& path, const SvgReadOptions& svg = {});
void saveGraph(const std::string& path, const StrokeGraph& graph, const SvgWriteOptions& svg = {});

}  // namespace toonalgo
