// cli/drawing_input.h — what the commands accept as a drawing: the exchange formats of svg_io and, via
// the OpenToonz adapter, one frame of a .pli vector level.
#pragma once

#include "toonalgo/core/stroke_graph.h"
#include "toonalgo/opentoonz/pli.h"

#include <string>

namespace toonalgo::cli {

// `frame`: for .pli, the frame number to read (0: the level's first frame). Errors name the file.
StrokeGraph loadDrawing(const std::string& path, int frame = 0);
bool isPli(const std::string& path);
// A .pli level, and one of its frames by its id as OpenToonz names it — "12", "1b" (a lettered
// frame), "" or "0" for the first — with errors naming the file.
PliLevel loadLevel(const std::string& path);
const PliFrame& levelFrameById(const PliLevel& level, const std::string& id, const std::string& path);

// Frame k of a level, its drawing replaced by one redrawn from the level's frames (denoised: moved
// towards its neighbours), with fill regions carried from the nearest source frame they can be carried
// from — the frame itself, then its neighbours up to 3 frames away, strokes within 4 px, then 12 px —
// or computed for its closed shapes (fillsForRedrawn); a note on stderr when the source frame had
// fills that could not be carried. `source`: the level as read (before any frame was replaced).
void redrawLevelFrame(PliFrame& frame, StrokeGraph drawing, const PliLevel& source, size_t k);

// --fit-tolerance PX, for commands that write .pli levels: how closely new strokes' quadratics follow
// them (declare with declareFitTolerance, read into the options written with).
class Args;
void declareFitTolerance(Args& args);
PliReadOptions levelWriteOptions(const Args& args, PliReadOptions options = {});

}  // namespace toonalgo::cli
