// toonalgo/vectorize/junction_editing.h — interactive re-configuration of a junction (seed Fig. 4.20):
// the user picks an entry point of an ambiguous region and is offered the valid ways to connect it, in
// the seed's order — one connection before two before three; within a count, the straighter continuous
// centerlines first, then the linear prolongation of the base centerline, then the rejected (sharp)
// candidates. Applying a choice may leave other entries unconnected: they are prolonged and reported,
// so a UI selects them next (Fig. 4.20g). Reassemble with assembleCenterlines() afterwards.
#pragma once

#include "toonalgo/vectorize/reverse_drawing.h"

#include <string>
#include <vector>

namespace toonalgo {

struct EntryOption {
    std::vector<int> centerlines;  // candidate indices (into region.candidates) that touch the entry
    bool extend = false;           // prolong the entry's base centerline linearly instead
    bool sharp = false;            // uses a candidate above the turn threshold
    std::string describe(const AmbiguousRegion& region, int entry) const;  // "to entry 2 (α 6°)", "prolong"
};

// The options for `entry` (index into region.entries), in the order of Fig. 4.20.
std::vector<EntryOption> entryOptions(const AmbiguousRegion& region, int entry, double turnThreshold);

// Makes `option` the connection of `entry` in region.chosen. Returns the other entries whose
// connectivity changed (those left without any connection are prolonged).
std::vector<int> applyEntryOption(AmbiguousRegion& region, int entry, const EntryOption& option);

// The region nearest to `point` (px) and its entry nearest to `entryPoint`; -1 when none is within
// `tolerance` px.
int findRegion(const ReverseDrawing& drawing, const Vec2& point, double tolerance);
int findEntry(const AmbiguousRegion& region, const Vec2& point, double tolerance);

}  // namespace toonalgo
