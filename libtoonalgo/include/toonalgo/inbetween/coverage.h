// toonalgo/inbetween/coverage.h — many-to-one matches: a stroke whole in one key and split in the other
// (issue 14, after the seed's merge/split of salient points, 6.4).
//
// In: both keys (px) and a matching of them (coverStrokeSplits edits all three). Wherever two strokes of
// one key meet at a node of valence 2 and, joined, explain a stroke of the other key better than the
// matching does (E of 6.3.2 plus the residual under the keys' global motion), that stroke is split at
// the matching point — arc length in the same proportion as the two pieces, a salient node — and the
// pieces are matched one to one. Chains of more pieces are covered by repeating. Out: the number of
// splits made; stroke indices already in the matching stay valid (splitStroke appends the new part).
#pragma once

#include "toonalgo/inbetween/stroke_matching.h"

namespace toonalgo {

int coverStrokeSplits(StrokeGraph& A, StrokeGraph& B, Matching& matching, const MatchParams& params = {});

// The automatic matching with coverage: matchStrokes, then coverStrokeSplits; after a split the keys'
// global motion is clearer (the pieces now have partners), so the matching is made again from scratch on
// the split keys. Splits the keys' strokes where needed.
Matching matchWithCoverage(StrokeGraph& A, StrokeGraph& B, const MatchParams& params = {});

}  // namespace toonalgo
