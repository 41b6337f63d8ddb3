// toonalgo/segment/multilabel_cut.h — minimising the Potts energy of Smart Scribbles (eq. 5.1) over L labels on a
// CutGraph built once:
//   E(φ) = Σ_edges w_ab·[φ_a ≠ φ_b] + λ Σ_i (1 − A_{φ_i}(i))
// In: the graph and its edges (the same list, same order, as given to the CutGraph), A[l][i] ∈ [0, ∞) per
// label l and segment i, λ, the labels that take part. Out: one label per segment.
#pragma once

#include "toonalgo/segment/binary_cut.h"

#include <vector>

namespace toonalgo {

using Affinities = std::vector<std::vector<double>>;  // A[label][segment]

double pottsEnergy(const std::vector<CutEdge>& edges, const Affinities& A, double lambda, const std::vector<int>& labelOf);

// Seed 5.3.2: N − 1 successive binary cuts, "label order[k] against the later ones"; what is left takes
// order.back().
std::vector<int> successiveCuts(const CutGraph& graph, const Affinities& A, double lambda, const std::vector<int>& order);

// α-expansion (Boykov, Veksler and Zabih 2001): from `start`, each label in turn may take any set of segments
// (one binary cut per label; the Potts term is submodular, so each move is the exact best expansion), until a
// cycle changes nothing or after maxCycles cycles. The energy never rises; the result is within a factor 2 of
// the optimum. Each cut is over the segments not yet labelled α.
std::vector<int> alphaExpansion(const CutGraph& graph, const std::vector<CutEdge>& edges, const Affinities& A, double lambda,
                                const std::vector<int>& labels, std::vector<int> start, int maxCycles);

}  // namespace toonalgo
