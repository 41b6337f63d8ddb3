// cli/inbetween_kra.h — `toonalgo inbetween DOC.kra --layer Anim [--keys 0,6] -o OUT.kra`: the keyframes
// of an animated paint layer vectorized, BetweenIT between consecutive keys, every frame between them
// rendered into a new animated layer "<layer> inbetweens" (the keys keep their own pixels).
#pragma once

#include "args.h"

namespace toonalgo::cli {

int inbetweenKra(const Args& args);

}  // namespace toonalgo::cli
