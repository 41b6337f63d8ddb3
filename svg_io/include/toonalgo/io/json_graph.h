// toonalgo/io/json_graph.h — the `toonalgo-graph` JSON format, version 1 (manuals/toonalgo-graph.md).
//
// The contract every tool and test reads and writes. Readers reject unknown versions and malformed data
// with a message naming the field (e.g. "strokes[3].points[5]: expected [x, y]"). Writers print every
// number in its shortest exact form, so write → read reproduces the graph bit for bit.
#pragma once

#include "toonalgo/core/stroke_graph.h"

#include <string>
#include <string_view>

namespace toonalgo {

StrokeGraph readJsonGraph(std::string_view text);
std::string writeJsonGraph(const StrokeGraph& graph);
// The same with node positions, points and widths rounded to `decimals` places (computed drawings such as
// inbetweens, whose digits past 1/1000 px carry nothing): files several times smaller. decimals < 0: exact.
std::string writeJsonGraph(const StrokeGraph& graph, int decimals);

}  // namespace toonalgo
