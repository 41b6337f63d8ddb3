#include "toonalgo/segment/binary_cut.h"

#include "toonalgo/core/error.h"

#include <boost/graph/boykov_kolmogorov_max_flow.hpp>
#include <boost/graph/compressed_sparse_row_graph.hpp>
#include <boost/property_map/property_map.hpp>

#include <algorithm>

namespace toonalgo {
namespace {

// A compressed sparse row graph: built in one pass from an edge list, compact and cache-friendly
// (an adjacency_list of vectors spends most of a million-pixel LazyBrush solve allocating).
using Graph = boost::compressed_sparse_row_graph<boost::directedS>;
using Arc = boost::graph_traits<Graph>::edge_descriptor;

}  // namespace

struct CutGraph::Impl {
    int n = 0;
    Graph g;
    std::vector<double> weight;           // per CSR arc: the edge's weight (terminal arcs: 0, set per cut)
    std::vector<int> from, to;            // per CSR arc
    std::vector<size_t> sourceArc, sinkArc;  // per node: CSR index of s → i and of i → t
    std::vector<int> pairOfEdge;             // per constructor edge: its merged pair (−1: dropped)
    std::vector<size_t> pairArc;             // per merged pair: CSR index of a → b (b → a is the next tag)
    std::vector<size_t> pairArcReverse;
    mutable std::vector<double> pairWeight;  // per merged pair, for cuts with their own edge weights
    std::vector<bool> solve(const std::vector<double>& source, const std::vector<double>& sink, const std::vector<char>& active,
                            const std::vector<double>* edgeWeight, double* cutValue);
    std::vector<Arc> reverse;
    mutable std::vector<double> capacity, residual;
    mutable std::vector<Arc> predecessor;
    mutable std::vector<boost::default_color_type> color;
    mutable std::vector<long> distance;
};

CutGraph::CutGraph(int n, const std::vector<CutEdge>& edges) : d_(std::make_unique<Impl>())
{
    d_->n = n;
    const int s = n, t = n + 1;
    // Merge parallel edges so that every arc has exactly one reverse.
    std::vector<CutEdge> merged;
    std::vector<int> origin;  // per kept edge: its index among the constructor's edges
    merged.reserve(edges.size());
    for (size_t k = 0; k < edges.size(); ++k) {
        const CutEdge& e = edges[k];
        if (e.a < 0 || e.b < 0 || e.a >= n || e.b >= n) throw Error("minCut: edge node out of range");
        if (e.weight > 0 && e.a != e.b) {
            merged.push_back({std::min(e.a, e.b), std::max(e.a, e.b), e.weight});
            origin.push_back(static_cast<int>(k));
        }
    }
    auto less = [](const CutEdge& x, const CutEdge& y) { return x.a != y.a ? x.a < y.a : x.b < y.b; };
    if (!std::is_sorted(merged.begin(), merged.end(), less)) {
        std::vector<size_t> idx(merged.size());
        for (size_t k = 0; k < idx.size(); ++k) idx[k] = k;
        std::stable_sort(idx.begin(), idx.end(), [&](size_t x, size_t y) { return less(merged[x], merged[y]); });
        std::vector<CutEdge> m2;
        std::vector<int> o2;
        m2.reserve(idx.size());
        o2.reserve(idx.size());
        for (size_t k : idx) { m2.push_back(merged[k]); o2.push_back(origin[k]); }
        merged.swap(m2);
        origin.swap(o2);
    }
    d_->pairOfEdge.assign(edges.size(), -1);
    std::vector<std::pair<int, int>> arcs;
    std::vector<double> w;
    arcs.reserve(2 * merged.size() + 4 * static_cast<size_t>(n));
    w.reserve(arcs.capacity());
    auto addPair = [&](int a, int b, double c) {
        arcs.emplace_back(a, b);
        arcs.emplace_back(b, a);
        w.push_back(c);
        w.push_back(c);
    };
    for (int i = 0; i < n; ++i) {
        addPair(s, i, 0);  // arcs 2k and 2k + 1 are each other's reverse
        addPair(i, t, 0);
    }
    int pairs = 0;
    for (size_t k = 0; k < merged.size(); ++k) {
        double sum = merged[k].weight;
        d_->pairOfEdge[origin[k]] = pairs;
        while (k + 1 < merged.size() && merged[k + 1].a == merged[k].a && merged[k + 1].b == merged[k].b) {
            sum += merged[++k].weight;
            d_->pairOfEdge[origin[k]] = pairs;
        }
        addPair(merged[k].a, merged[k].b, sum);
        ++pairs;
    }
    // Counting sort of the arcs by source (CSR's order), so the graph is built without a general sort.
    const size_t m = arcs.size();
    std::vector<size_t> offset(n + 3, 0), pos(m);
    for (const auto& a : arcs) ++offset[a.first + 1];
    for (int v = 0; v < n + 2; ++v) offset[v + 1] += offset[v];
    for (size_t k = 0; k < m; ++k) pos[k] = offset[arcs[k].first]++;
    std::vector<std::pair<int, int>> sorted(m);
    d_->weight.resize(m);
    d_->from.resize(m);
    d_->to.resize(m);
    for (size_t k = 0; k < m; ++k) {
        sorted[pos[k]] = arcs[k];
        d_->weight[pos[k]] = w[k];
        d_->from[pos[k]] = arcs[k].first;
        d_->to[pos[k]] = arcs[k].second;
    }
    d_->g = Graph(boost::edges_are_sorted, sorted.begin(), sorted.end(), static_cast<size_t>(n + 2));
    const Graph& g = d_->g;
    const auto edgeIndex = boost::get(boost::edge_index, g);
    std::vector<Arc> byIndex(m);
    for (auto [e, end] = boost::edges(g); e != end; ++e) byIndex[get(edgeIndex, *e)] = *e;
    d_->reverse.resize(m);
    for (size_t k = 0; k < m; ++k) d_->reverse[pos[k]] = byIndex[pos[k ^ 1]];
    d_->sourceArc.resize(n);
    d_->sinkArc.resize(n);
    for (int i = 0; i < n; ++i) {
        d_->sourceArc[i] = pos[4 * static_cast<size_t>(i)];  // arc tags 4i (s → i) and 4i + 2 (i → t)
        d_->sinkArc[i] = pos[4 * static_cast<size_t>(i) + 2];
    }
    d_->pairArc.resize(pairs);
    d_->pairArcReverse.resize(pairs);
    for (int k = 0; k < pairs; ++k) {  // pair k's arcs are tags 4n + 2k and 4n + 2k + 1
        d_->pairArc[k] = pos[4 * static_cast<size_t>(n) + 2 * static_cast<size_t>(k)];
        d_->pairArcReverse[k] = pos[4 * static_cast<size_t>(n) + 2 * static_cast<size_t>(k) + 1];
    }
    d_->pairWeight.resize(pairs);
    d_->capacity.resize(m);
    d_->residual.resize(m);
    d_->predecessor.resize(n + 2);
    d_->color.resize(n + 2);
    d_->distance.resize(n + 2);
}

CutGraph::~CutGraph() = default;
CutGraph::CutGraph(CutGraph&&) noexcept = default;
int CutGraph::nodes() const { return d_->n; }

std::vector<bool> CutGraph::cut(const std::vector<double>& source, const std::vector<double>& sink, const std::vector<char>& active,
                                double* cutValue) const
{
    return d_->solve(source, sink, active, nullptr, cutValue);
}

std::vector<bool> CutGraph::cut(const std::vector<double>& source, const std::vector<double>& sink, const std::vector<char>& active,
                                const std::vector<double>& edgeWeight, double* cutValue) const
{
    if (edgeWeight.size() != d_->pairOfEdge.size()) throw Error("minCut: one edge weight per edge expected");
    return d_->solve(source, sink, active, &edgeWeight, cutValue);
}

std::vector<bool> CutGraph::Impl::solve(const std::vector<double>& source, const std::vector<double>& sink, const std::vector<char>& active,
                                        const std::vector<double>* edgeWeight, double* cutValue)
{
    const int s = n, t = n + 1;
    if (source.size() != static_cast<size_t>(n) || sink.size() != source.size()) throw Error("minCut: source and sink weights differ in size");
    if (!active.empty() && active.size() != source.size()) throw Error("minCut: active mask differs in size");
    auto on = [&](int i) { return i >= n || active.empty() || active[i]; };
    // Terminal arcs are 0 except where set below; an edge takes part when both its ends do.
    if (edgeWeight) {
        std::fill(pairWeight.begin(), pairWeight.end(), 0.0);
        for (size_t e = 0; e < pairOfEdge.size(); ++e)
            if (pairOfEdge[e] >= 0) pairWeight[pairOfEdge[e]] += std::max(0.0, (*edgeWeight)[e]);
        std::fill(capacity.begin(), capacity.end(), 0.0);
        for (size_t k = 0; k < pairArc.size(); ++k)
            if (on(from[pairArc[k]]) && on(to[pairArc[k]])) capacity[pairArc[k]] = capacity[pairArcReverse[k]] = pairWeight[k];
    } else {
        for (size_t k = 0; k < weight.size(); ++k) capacity[k] = on(from[k]) && on(to[k]) ? weight[k] : 0.0;
    }
    double constant = 0;
    for (int i = 0; i < n; ++i) {
        if (!on(i)) continue;
        // Only the difference matters for the cut; the common part is a constant of the energy.
        const double common = std::min(source[i], sink[i]);
        constant += common;
        capacity[sourceArc[i]] = source[i] - common;
        capacity[sinkArc[i]] = sink[i] - common;
    }
    const auto edgeIndex = boost::get(boost::edge_index, g);
    const auto vertexIndex = boost::get(boost::vertex_index, g);
    std::fill(residual.begin(), residual.end(), 0.0);
    const double flow = boost::boykov_kolmogorov_max_flow(
        g, boost::make_iterator_property_map(capacity.begin(), edgeIndex), boost::make_iterator_property_map(residual.begin(), edgeIndex),
        boost::make_iterator_property_map(reverse.begin(), edgeIndex),
        boost::make_iterator_property_map(predecessor.begin(), vertexIndex),
        boost::make_iterator_property_map(color.begin(), vertexIndex), boost::make_iterator_property_map(distance.begin(), vertexIndex),
        vertexIndex, s, t);
    if (cutValue) *cutValue = flow + constant;
    std::vector<bool> side(n);
    for (int i = 0; i < n; ++i) side[i] = on(i) && color[i] == color[s];
    return side;
}

std::vector<bool> minCut(const std::vector<double>& source, const std::vector<double>& sink, const std::vector<CutEdge>& edges,
                         double* cutValue)
{
    if (sink.size() != source.size()) throw Error("minCut: source and sink weights differ in size");
    return CutGraph(static_cast<int>(source.size()), edges).cut(source, sink, {}, cutValue);
}

}  // namespace toonalgo
