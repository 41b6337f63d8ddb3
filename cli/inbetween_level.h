// cli/inbetween_level.h — `toonalgo inbetween LEVEL.pli --keys 1,5,9 -o OUT.pli`: the OpenToonz
// workflow, inbetweens between consecutive key frames of a vector level written back as level frames.
#pragma once

#include "args.h"

#include "toonalgo/inbetween/composite_interpolation.h"

namespace toonalgo::cli {

int inbetweenLevel(const Args& args);

// --ease as the library's Ease (linear, in, out, inout).
Ease easeOption(const Args& args);

}  // namespace toonalgo::cli
