// cli/convert_outputs.h — `toonalgo convert` to OpenToonz levels and Krita documents.
//
// In:  a drawing (toonalgo-graph JSON, SVG, .scap; px, canvasWidth × canvasHeight) or a .pli level.
// Out: LEVEL.pli (71.0): a level re-saved with everything kept, a new one-frame level, or the drawing
//      as frame N of an existing level (--into LEVEL.pli, or --in-place on it); stroke colours become
//      palette styles (and a .tpl with --palette), widths thickness, closed strokes with a `fill`
//      colour fill regions. DOC.kra: a new Krita document of the drawing's canvas with one vector layer.
#pragma once

#include "args.h"

#include "toonalgo/core/stroke_graph.h"
#include "toonalgo/opentoonz/pli.h"

#include <string>

namespace toonalgo::cli {

// LEVEL.pli -o OUT.pli: every frame, style, page and fill region kept; written as 71.0 (120.0 for 120).
int levelToLevel(const std::string& in, const std::string& out, const PliReadOptions& writing);

// A drawing as a level frame: centred on the camera (1 drawing px = 1 camera px), its stroke colours
// and fill colours as palette styles of `level` (added when missing), closed filled strokes as fill
// regions. Notes on stderr for fills that cannot be made (a shape crossing another stroke).
void putDrawingInLevel(PliLevel& level, StrokeGraph drawing, int frame, const std::string& suffix, const PliReadOptions& writing);

// IN (drawing) -o OUT.pli [--into LEVEL.pli [--in-place: OUT is LEVEL.pli]] [--frame N] [--palette OUT.tpl].
int drawingToLevel(const Args& args, const StrokeGraph& drawing, const std::string& out);

// IN (drawing) -o OUT.kra: a new document of the drawing's canvas (at least 1 × 1 px, 72 dpi) with the
// drawing as one vector layer named after the input file.
int drawingToKra(const StrokeGraph& drawing, const std::string& name, const std::string& out);

// The level's palette as an OpenToonz .tpl (style 0 transparent, then the level's styles by id).
std::string levelPalette(const PliLevel& level, const std::string& name);

}  // namespace toonalgo::cli
