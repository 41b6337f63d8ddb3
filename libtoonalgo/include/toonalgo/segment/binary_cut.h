// toonalgo/segment/binary_cut.h — a two-terminal minimum cut (Boykov–Kolmogorov max-flow of
// Boost.Graph), the building block of the multi-label heuristic of seed 5.3.2 and of LazyBrush.
#pragma once

#include <memory>
#include <vector>

namespace toonalgo {

struct CutEdge {
    int a = 0, b = 0;
    double weight = 0;  // symmetric capacity between a and b
};

// The max-flow graph of n nodes and fixed symmetric edges, built once; each cut() only sets the terminal
// capacities (and which nodes take part), so successive cuts and re-solves after a new scribble do not
// rebuild the graph.
class CutGraph {
public:
    CutGraph(int nodes, const std::vector<CutEdge>& edges);
    ~CutGraph();
    CutGraph(CutGraph&&) noexcept;

    // Minimises Σ_i [i on sink side]·source[i] + [i on source side]·sink[i] + Σ_edges [a, b on different
    // sides]·weight over the nodes with active[i] ≠ 0 (all nodes when `active` is empty; the others and their
    // edges are left out and reported on the sink side). Returns true for the nodes on the source side; ties
    // go to the sink side. source and sink have one weight per node (≥ 0).
    std::vector<bool> cut(const std::vector<double>& source, const std::vector<double>& sink, const std::vector<char>& active = {},
                          double* cutValue = nullptr) const;
    // The same cut with this cut's own edge weights: edgeWeight has one weight (≥ 0) per edge given to the
    // constructor, in its order (α-expansion halves the ties between differently labelled nodes).
    std::vector<bool> cut(const std::vector<double>& source, const std::vector<double>& sink, const std::vector<char>& active,
                          const std::vector<double>& edgeWeight, double* cutValue = nullptr) const;
    int nodes() const;

private:
    struct Impl;
    std::unique_ptr<Impl> d_;
};

// One cut on a graph built for it (LazyBrush's single solve).
std::vector<bool> minCut(const std::vector<double>& source, const std::vector<double>& sink, const std::vector<CutEdge>& edges,
                         double* cutValue = nullptr);

}  // namespace toonalgo
