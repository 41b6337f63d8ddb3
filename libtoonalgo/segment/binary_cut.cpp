#include "toonalgo/segment/binary_cut.h"

#include "toonalgo/core/error.h"

#include <boost/graph/adjacency_list.hpp>
#include <boost/graph/boykov_kolmogorov_max_flow.hpp>

namespace toonalgo {
namespace {

using Traits = boost::adjacency_list_traits<boost::vecS, boost::vecS, boost::directedS>;
using Graph = boost::adjacency_list<
    boost::vecS, boost::vecS, boost::directedS,
    boost::property<boost::vertex_color_t, boost::default_color_type,
                    boost::property<boost::vertex_distance_t, long,
                                    boost::property<boost::vertex_predecessor_t, Traits::edge_descriptor>>>,
    boost::property<boost::edge_capacity_t, double,
                    boost::property<boost::edge_residual_capacity_t, double,
                                    boost::property<boost::edge_reverse_t, Traits::edge_descriptor>>>>;

// Adds a→b with capacity c and b→a with capacity rc, each the other's reverse.
void addPair(Graph& g, int a, int b, double c, double rc)
{
    auto capacity = boost::get(boost::edge_capacity, g);
    auto reverse = boost::get(boost::edge_reverse, g);
    const auto e1 = boost::add_edge(a, b, g).first;
    const auto e2 = boost::add_edge(b, a, g).first;
    capacity[e1] = c;
    capacity[e2] = rc;
    reverse[e1] = e2;
    reverse[e2] = e1;
}

}  // namespace

std::vector<bool> minCut(const std::vector<double>& source, const std::vector<double>& sink, const std::vector<CutEdge>& edges,
                         double* cutValue)
{
    const int n = static_cast<int>(source.size());
    if (sink.size() != source.size()) throw Error("minCut: source and sink weights differ in size");
    const int s = n, t = n + 1;
    Graph g(n + 2);
    for (int i = 0; i < n; ++i) {
        // Only the difference matters for the cut; the common part is a constant of the energy.
        const double common = std::min(source[i], sink[i]);
        const double a = source[i] - common, b = sink[i] - common;
        if (a > 0) addPair(g, s, i, a, 0);
        if (b > 0) addPair(g, i, t, b, 0);
    }
    for (const CutEdge& e : edges)
        if (e.weight > 0 && e.a != e.b) addPair(g, e.a, e.b, e.weight, e.weight);
    const double flow = boost::boykov_kolmogorov_max_flow(g, s, t);
    if (cutValue) {
        double constant = 0;
        for (int i = 0; i < n; ++i) constant += std::min(source[i], sink[i]);
        *cutValue = flow + constant;
    }
    auto color = boost::get(boost::vertex_color, g);
    const auto sourceColor = color[s];
    std::vector<bool> side(n);
    for (int i = 0; i < n; ++i) side[i] = color[i] == sourceColor;
    return side;
}

}  // namespace toonalgo
