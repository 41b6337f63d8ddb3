#include "toonalgo/segment/binary_cut.h"

#include "toonalgo/core/error.h"

#include <boost/graph/boykov_kolmogorov_max_flow.hpp>
#include <boost/graph/compressed_sparse_row_graph.hpp>
#include <boost/property_map/property_map.hpp>

#include <algorithm>

namespace toonalgo {
namespace {

struct ArcProps {
    double capacity = 0;
};
// A compressed sparse row graph: built in one pass from an edge list, compact and cache-friendly
// (an adjacency_list of vectors spends most of a million-pixel LazyBrush solve allocating).
using Graph = boost::compressed_sparse_row_graph<boost::directedS, boost::no_property, ArcProps>;
using Arc = boost::graph_traits<Graph>::edge_descriptor;

}  // namespace

std::vector<bool> minCut(const std::vector<double>& source, const std::vector<double>& sink, const std::vector<CutEdge>& edges,
                         double* cutValue)
{
    const int n = static_cast<int>(source.size());
    if (sink.size() != source.size()) throw Error("minCut: source and sink weights differ in size");
    const int s = n, t = n + 1;

    // Directed arcs with their capacities; every arc has its reverse (capacity 0 for terminal links).
    std::vector<std::pair<int, int>> arcs;
    std::vector<double> caps;
    arcs.reserve(2 * (edges.size() + source.size()));
    caps.reserve(arcs.capacity());
    auto addPair = [&](int a, int b, double c, double rc) {
        arcs.emplace_back(a, b);
        caps.push_back(c);
        arcs.emplace_back(b, a);
        caps.push_back(rc);
    };
    double constant = 0;
    for (int i = 0; i < n; ++i) {
        // Only the difference matters for the cut; the common part is a constant of the energy.
        const double common = std::min(source[i], sink[i]);
        constant += common;
        if (source[i] - common > 0) addPair(s, i, source[i] - common, 0);
        if (sink[i] - common > 0) addPair(i, t, sink[i] - common, 0);
    }
    // Merge parallel edges so that every arc has exactly one reverse.
    std::vector<CutEdge> merged;
    merged.reserve(edges.size());
    for (const CutEdge& e : edges)
        if (e.weight > 0 && e.a != e.b) merged.push_back({std::min(e.a, e.b), std::max(e.a, e.b), e.weight});
    if (!std::is_sorted(merged.begin(), merged.end(), [](const CutEdge& x, const CutEdge& y) { return x.a != y.a ? x.a < y.a : x.b < y.b; }))
        std::sort(merged.begin(), merged.end(), [](const CutEdge& x, const CutEdge& y) { return x.a != y.a ? x.a < y.a : x.b < y.b; });
    for (size_t k = 0; k < merged.size(); ++k) {
        double w = merged[k].weight;
        while (k + 1 < merged.size() && merged[k + 1].a == merged[k].a && merged[k + 1].b == merged[k].b) w += merged[++k].weight;
        addPair(merged[k].a, merged[k].b, w, w);
    }

    // CSR sorts the arcs by source; carry each arc's capacity along as its bundled property.
    std::vector<ArcProps> props(caps.size());
    for (size_t k = 0; k < caps.size(); ++k) props[k].capacity = caps[k];
    Graph g(boost::edges_are_unsorted_multi_pass, arcs.begin(), arcs.end(), props.begin(), static_cast<size_t>(n + 2));
    const auto edgeIndex = boost::get(boost::edge_index, g);
    const size_t m = boost::num_edges(g);
    std::vector<double> capacity(m), residual(m);
    std::vector<Arc> reverse(m);
    for (auto [e, end] = boost::edges(g); e != end; ++e) capacity[get(edgeIndex, *e)] = g[*e].capacity;
    auto findArc = [&](int from, int to) {
        for (auto [e, end] = boost::out_edges(static_cast<size_t>(from), g); e != end; ++e)
            if (static_cast<int>(boost::target(*e, g)) == to) return *e;
        throw Error("minCut: missing reverse arc");
    };
    // Reverse arcs: search the short adjacency of the non-terminal end only.
    for (int u = 0; u < n; ++u)
        for (auto [e, end] = boost::out_edges(static_cast<size_t>(u), g); e != end; ++e) {
            const int v = static_cast<int>(boost::target(*e, g));
            if (v < n) reverse[get(edgeIndex, *e)] = findArc(v, u);
        }
    for (int term : {s, t})
        for (auto [e, end] = boost::out_edges(static_cast<size_t>(term), g); e != end; ++e) {
            const int u = static_cast<int>(boost::target(*e, g));
            const Arc back = findArc(u, term);
            reverse[get(edgeIndex, *e)] = back;
            reverse[get(edgeIndex, back)] = *e;
        }

    std::vector<Arc> predecessor(n + 2);
    std::vector<boost::default_color_type> color(n + 2);
    std::vector<long> distance(n + 2);
    const auto vertexIndex = boost::get(boost::vertex_index, g);
    const double flow = boost::boykov_kolmogorov_max_flow(
        g, boost::make_iterator_property_map(capacity.begin(), edgeIndex), boost::make_iterator_property_map(residual.begin(), edgeIndex),
        boost::make_iterator_property_map(reverse.begin(), edgeIndex), boost::make_iterator_property_map(predecessor.begin(), vertexIndex),
        boost::make_iterator_property_map(color.begin(), vertexIndex), boost::make_iterator_property_map(distance.begin(), vertexIndex),
        vertexIndex, s, t);
    if (cutValue) *cutValue = flow + constant;
    std::vector<bool> side(n);
    for (int i = 0; i < n; ++i) side[i] = color[i] == color[s];
    return side;
}

}  // namespace toonalgo
