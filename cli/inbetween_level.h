// cli/inbetween_level.h — `toonalgo inbetween LEVEL.pli --keys 1,5,9 -o OUT.pli`: the OpenToonz
// workflow, inbetweens between consecutive key frames of a vector level written back as level frames.
#pragma once

#include "args.h"

#include "toonalgo/inbetween/composite_interpolation.h"
#include "toonalgo/inbetween/session.h"
#include "toonalgo/opentoonz/pli.h"

namespace toonalgo::cli {

int inbetweenLevel(const Args& args);

// --ease as the library's Ease (linear, in, out, inout).
Ease easeOption(const Args& args);

// --match for OpenToonz keys: "order" pairs stroke i with stroke i wherever they are similar (keys drawn
// by editing a copy of the previous one, as OpenToonz's own inbetweener assumes), then matches the rest
// automatically; "auto" is BetweenIT's automatic matching alone. Default: order when the keys have as
// many strokes, else auto.
// Returns whether the keys were matched in order.
bool matchLevelKeys(const Args& args, InbetweenSession& session);

// Makes the inbetween frames of OpenToonz keys: the drawing at t, its strokes keeping the palette style
// of the key stroke they come from (textured and brush styles have no plain colour), and the fill
// regions of the nearer key, else of the other one (keepContacts, then transferFills along the
// strokes' origins). A frame neither key's fills can be carried onto is named on stderr with the
// reasons, and OpenToonz shows it unfilled.
struct LevelInbetweens {
    int carried = 0, notCarried = 0, contactsKept = 0;
    void make(const InbetweenSession& session, const PliFrame& keyA, const PliFrame& keyB, double t, PliFrame& inbetween);
};

}  // namespace toonalgo::cli
