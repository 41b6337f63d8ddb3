// toonalgo/inbetween/stroke_matching.h — stroke correspondence between two keys (seed 6.3.2).
//
// The similarity E(A, B) = (E_A + E_L²) / (L(A) + L(B))², with E_A the area between the strokes once B
// is brought into endpoint alignment with A and E_L the difference of arc lengths; pairs with E < T_E
// (1) are similar. The Correspondence Tracing Algorithm (CTA) grows matches from a seed pair through
// both stroke graphs at once, depth first, pairing the stroke ends around corresponding nodes in their
// counter-clockwise order, and stops at nodes of different valence or at dissimilar pairs.
#pragma once

#include "toonalgo/core/stroke_graph.h"
#include "toonalgo/inbetween/global_motion.h"

#include <vector>

namespace toonalgo {

struct StrokeMatch {
    int a = -1, b = -1;     // stroke indices in key A and key B
    bool reversed = false;  // B runs the other way: B's last vertex corresponds to A's first
    int shift = 0;          // closed strokes: B's resampled loop starts `shift` samples later
    double error = 0;       // E
};

struct MatchParams {
    double threshold = 1.0;  // T_E
    int samples = 32;        // resampling used to measure E_A
    // Automatic seeds (no lasso): candidate pairs' centroids lie within this share of the drawing's
    // diagonal (tight inbetweening); the seed, and its orientation, is the pair with the smallest
    // E + proximity·(mean squared displacement of corresponding samples)/diag² — E alone is blind to
    // position, and a straight stroke matches its own reverse.
    double seedRadius = 0.25;
    double proximity = 1.0;
    int seedCandidates = 16;  // per stroke of A, only this many nearest strokes of B (by centroid) are scored
    // Position-aware correspondence (issue 14): when one similarity (global_motion.h) explains at least
    // minMotionShare of key A's arc length, candidates are looked for where it takes each stroke and the
    // proximity term measures the residual displacement under it, so that of two identical strokes the
    // one that moved less than the drawing wins. false: the plain proximity above (the earlier default).
    bool globalMotion = true;
    double minMotionShare = 0.5;
    // Sessions: a stroke whole in one key and split in the other is split too and matched piece by piece
    // (coverage.h). false: it stays a partial match and the merge/split tools are the artist's.
    bool coverSplits = true;
};

struct Matching {
    std::vector<StrokeMatch> pairs;
    std::vector<int> unmatchedA, unmatchedB;
    // The keys' global motion when one similarity explains most of them (share ≥ minMotionShare), else
    // share 0: the interpolation then places a loop's start where the motion takes key A's.
    GlobalMotion motion;
    int partner(int a) const;  // index into pairs of the match of A's stroke a, or −1
};

// E between A's stroke and B's stroke taken in the given direction (and loop shift, for closed strokes).
double strokeError(const Stroke& a, const Stroke& b, bool reversed, int shift = 0, int samples = 32);
// How far B's stroke lies from A's, so taken: the rms distance of corresponding samples, px.
double strokeDisplacement(const Stroke& a, const Stroke& b, bool reversed, int shift = 0, int samples = 32);
// The best orientation (and shift) of B against A.
StrokeMatch bestAlignment(const StrokeGraph& A, int a, const StrokeGraph& B, int b, int samples = 32);

// Grows `matching` from one seed pair with CTA; strokes already matched are not revisited.
void traceFromSeed(const StrokeGraph& A, const StrokeGraph& B, const StrokeMatch& seed, const MatchParams& params, Matching& matching);

// Fully automatic: repeated CTA rounds from the best remaining seed until no pair with E < T_E remains.
// `seeds` (pairs of stroke ids, A then B) are traced first, in order.
Matching matchStrokes(const StrokeGraph& A, const StrokeGraph& B, const MatchParams& params = {},
                      const std::vector<std::pair<int, int>>& seedIds = {});
// The automatic rounds on top of an existing matching (earlier matches are kept), then the unmatched lists.
void extendMatching(const StrokeGraph& A, const StrokeGraph& B, const MatchParams& params, Matching& matching);
// Fills matching.unmatchedA / unmatchedB from its pairs.
void listUnmatched(const StrokeGraph& A, const StrokeGraph& B, Matching& matching);

}  // namespace toonalgo
