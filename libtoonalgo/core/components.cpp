#include "toonalgo/core/components.h"

#include <boost/graph/adjacency_list.hpp>
#include <boost/graph/connected_components.hpp>

namespace toonalgo {

Components connectedComponents(const StrokeGraph& graph)
{
    using G = boost::adjacency_list<boost::vecS, boost::vecS, boost::undirectedS>;
    G g(graph.nodeCount());
    for (const Stroke& s : graph.strokes()) boost::add_edge(s.from, s.to, g);
    std::vector<int> raw(graph.nodeCount());
    boost::connected_components(g, raw.data());

    // Renumber so that only components holding strokes count, in stroke order.
    Components out;
    out.ofNode.assign(graph.nodeCount(), -1);
    std::vector<int> renumber(graph.nodeCount(), -1);
    out.ofStroke.reserve(graph.strokeCount());
    for (const Stroke& s : graph.strokes()) {
        int& c = renumber[raw[s.from]];
        if (c < 0) c = out.count++;
        out.ofStroke.push_back(c);
    }
    for (int i = 0; i < graph.nodeCount(); ++i) out.ofNode[i] = renumber[raw[i]];
    return out;
}

}  // namespace toonalgo
