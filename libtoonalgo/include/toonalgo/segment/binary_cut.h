// toonalgo/segment/binary_cut.h — a two-terminal minimum cut (Boykov–Kolmogorov max-flow of
// Boost.Graph), the building block of the multi-label heuristic of seed 5.3.2 and of LazyBrush.
#pragma once

#include <vector>

namespace toonalgo {

struct CutEdge {
    int a = 0, b = 0;
    double weight = 0;  // symmetric capacity between a and b
};

// Minimises Σ_i [i on sink side]·source[i] + [i on source side]·sink[i] + Σ_edges [a, b on different
// sides]·weight. Returns true for the nodes on the source side. Ties go to the sink side.
std::vector<bool> minCut(const std::vector<double>& source, const std::vector<double>& sink, const std::vector<CutEdge>& edges,
                         double* cutValue = nullptr);

}  // namespace toonalgo
