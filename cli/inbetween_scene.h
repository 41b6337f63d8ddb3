// cli/inbetween_scene.h — `toonalgo inbetween SCENE.tnz --column N -o OUT.tnz`: keys and timing from the
// xsheet (a drawing held for several frames is a key; the held frames are where its inbetweens go), new
// drawings written into a copy of the level next to OUT and exposed in the column.
#pragma once

#include "args.h"

namespace toonalgo::cli {

int inbetweenScene(const Args& args);

}  // namespace toonalgo::cli
