// cli/inbetween_level.h — `toonalgo inbetween LEVEL.pli --keys 1,5,9 -o OUT.pli`: the OpenToonz
// workflow, inbetweens between consecutive key frames of a vector level written back as level frames.
#pragma once

#include "args.h"

namespace toonalgo::cli {

int inbetweenLevel(const Args& args);

}  // namespace toonalgo::cli
