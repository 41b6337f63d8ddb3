// Base centerlines (seed 4.4.3, eq. 4.1 and 4.2).
#include "toonalgo/vectorize/base_centerlines.h"

#include "toonalgo/core/build_nodes.h"
#include "toonalgo/core/point_kdtree.h"
#include "toonalgo/core/resample.h"

#include <boost/graph/adjacency_list.hpp>
#include <boost/graph/dijkstra_shortest_paths.hpp>

#include <algorithm>
#include <cmath>

namespace toonalgo {
namespace {

using Graph = boost::adjacency_list<boost::vecS, boost::vecS, boost::undirectedS, boost::no_property, boost::property<boost::edge_weight_t, double>>;

struct TargetReached {};

// Stops Dijkstra once the target is settled: the legs are short, the graph is the whole drawing.
struct StopAt : boost::default_dijkstra_visitor {
    int target;
    explicit StopAt(int t) : target(t) {}
    template <class V, class G>
    void examine_vertex(V u, const G&)
    {
        if (static_cast<int>(u) == target) throw TargetReached{};
    }
};

std::vector<int> shortestPath(const Graph& g, int from, int to, std::vector<int>& pred, std::vector<double>& dist)
{
    const size_t n = boost::num_vertices(g);
    pred.resize(n);
    dist.resize(n);
    try {
        boost::dijkstra_shortest_paths(g, from, boost::predecessor_map(pred.data()).distance_map(dist.data()).visitor(StopAt(to)));
    } catch (const TargetReached&) {
    }
    std::vector<int> path;
    for (int v = to; v != from; v = pred[v]) {
        if (pred[v] == v) return {};  // unreachable
        path.push_back(v);
    }
    path.push_back(from);
    std::reverse(path.begin(), path.end());
    return path;
}

}  // namespace

StrokeGraph baseCenterlines(const PixelCluster& c, const Topology& t, double w, double h, const CenterlineParams& p)
{
    const int n = static_cast<int>(c.points.size());
    Graph g(n);
    for (const auto& [a, b] : t.clusterEdges) boost::add_edge(a, b, (c.points[a] - c.points[b]).norm(), g);
    const PointKdTree tree(c.points);
    std::vector<Stroke> strokes;
    std::vector<std::pair<size_t, double>> found;
    std::vector<int> pred;
    std::vector<double> dist;
    for (const TopologySegment& seg : t.segments) {
        if (seg.points.size() < 2) continue;
        // Waypoints on the segment force the path along it (the seed's dummy valence-2 nodes): its thirds,
        // each shorter than any way round, which separates repeated edges, loops, and cycles through two
        // junctions next to each other.
        const size_t m = seg.points.size();
        const bool selfLoop = seg.loop || seg.points.front() == seg.points.back();
        // A tiny cycle at a node (a triangle the loop fixing left in the skeleton) is no stroke.
        if (selfLoop && !seg.loop && static_cast<double>(m) < 4 * std::max(1.0, c.radius[seg.points.front()])) continue;
        std::vector<int> stops = {seg.points.front()};
        stops.insert(stops.end(), {seg.points[m / 3], seg.points[2 * m / 3]});
        stops.push_back(seg.points.back());
        std::vector<int> path = {stops.front()};
        for (size_t k = 0; k + 1 < stops.size() && !path.empty(); ++k) {
            if (stops[k] == stops[k + 1]) continue;
            const std::vector<int> leg = shortestPath(g, stops[k], stops[k + 1], pred, dist);
            if (leg.empty()) path.clear();
            else path.insert(path.end(), leg.begin() + 1, leg.end());
        }
        if (path.size() < 2) continue;
        Stroke s;
        for (int i : path) {
            if (!s.points.empty() && (c.points[i] - s.points.back()).norm() < 1e-9) continue;
            s.points.push_back(c.points[i]);
            s.width.push_back(2.0 * c.radius[i]);
        }
        s.closed = selfLoop;
        if (s.closed && s.points.size() > 1 && (s.points.back() - s.points.front()).norm() < 1e-9) {
            s.points.pop_back();
            s.width.pop_back();
        }
        if (s.size() < (s.closed ? 3 : 2)) continue;
        s = resampleSpacing(s, p.spacing);
        // Eq. 4.1/4.2: p ← p + ((c − p)·n) n, c the Gaussian-weighted mean of the cluster pixels (σ = r).
        for (int it = 0; it < p.smoothingIterations; ++it) {
            Polyline next = s.points;
            const int m = s.size();
            for (int i = 0; i < m; ++i) {
                if (!s.closed && (i == 0 || i == m - 1)) continue;  // the ends stay on their topology nodes
                const Vec2 prev = s.points[(i + m - 1) % m], succ = s.points[(i + 1) % m];
                Vec2 tangent = succ - prev;
                if (tangent.norm() < 1e-12) continue;
                tangent.normalize();
                const Vec2 normal(-tangent.y(), tangent.x());
                const double sigma = std::max(0.5, 0.5 * s.width[i]);
                tree.within(s.points[i], 3 * sigma, found);
                Vec2 sum(0, 0);
                double wsum = 0;
                for (const auto& [j, d2] : found) {
                    const double wgt = std::exp(-d2 / (2 * sigma * sigma));
                    sum += wgt * c.points[j];
                    wsum += wgt;
                }
                if (wsum <= 0) continue;
                const Vec2 centre = sum / wsum;
                next[i] = s.points[i] + (centre - s.points[i]).dot(normal) * normal;
            }
            s.points = next;
        }
        strokes.push_back(std::move(s));
    }
    return graphFromStrokes(std::move(strokes), w, h, 1e-6);
}

}  // namespace toonalgo
