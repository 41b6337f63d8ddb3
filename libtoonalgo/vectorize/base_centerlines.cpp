// Base centerlines (seed 4.4.3, eq. 4.1 and 4.2).
#include "toonalgo/vectorize/base_centerlines.h"

#include "toonalgo/core/arc_length.h"
#include "toonalgo/core/build_nodes.h"
#include "toonalgo/core/point_grid.h"
#include "toonalgo/core/resample.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>
#include <thread>

namespace toonalgo {
namespace {

// The full cluster graph, both directions of each edge, as compressed sparse rows (built in one pass).
struct Graph {
    std::vector<int> start, target;  // arcs of vertex v: start[v] .. start[v + 1]
    std::vector<double> length;
    Graph(int n, const std::vector<std::pair<int, int>>& edges, const std::vector<Vec2>& pts) : start(n + 1, 0), target(2 * edges.size()), length(2 * edges.size())
    {
        for (const auto& [a, b] : edges) ++start[a + 1], ++start[b + 1];
        for (int v = 0; v < n; ++v) start[v + 1] += start[v];
        std::vector<int> fill(start.begin(), start.end() - 1);
        for (const auto& [a, b] : edges) {
            const double d = (pts[a] - pts[b]).norm();
            target[fill[a]] = b, length[fill[a]++] = d;
            target[fill[b]] = a, length[fill[b]++] = d;
        }
    }
};

// Dijkstra from one point to another that touches only what it visits: the legs are short and the graph
// is the whole drawing, so any O(n) set-up per run (Boost's heap index map) would dominate. `dist` must
// hold +inf everywhere on entry and does again on return.
std::vector<int> shortestPath(const Graph& g, int from, int to, std::vector<int>& pred, std::vector<double>& dist)
{
    const size_t n = g.start.size() - 1;
    if (pred.size() != n) {
        pred.assign(n, -1);
        dist.assign(n, std::numeric_limits<double>::infinity());
    }
    std::vector<int> touched = {from};
    dist[from] = 0;
    pred[from] = from;
    using Item = std::pair<double, int>;
    std::priority_queue<Item, std::vector<Item>, std::greater<Item>> heap;
    heap.emplace(0.0, from);
    bool reached = false;
    while (!heap.empty()) {
        const auto [d, u] = heap.top();
        heap.pop();
        if (d > dist[u]) continue;  // a stale entry
        if (u == to) {
            reached = true;
            break;
        }
        for (int k = g.start[u]; k < g.start[u + 1]; ++k) {
            const int v = g.target[k];
            const double nd = d + g.length[k];
            if (nd < dist[v]) {
                if (dist[v] == std::numeric_limits<double>::infinity()) touched.push_back(v);
                dist[v] = nd;
                pred[v] = u;
                heap.emplace(nd, v);
            }
        }
    }
    std::vector<int> path;
    if (reached || from == to) {
        for (int v = to; v != from; v = pred[v]) path.push_back(v);
        path.push_back(from);
        std::reverse(path.begin(), path.end());
    }
    for (int v : touched) {
        dist[v] = std::numeric_limits<double>::infinity();
        pred[v] = -1;
    }
    return path;
}

// The centerlines of segments [begin, end) of t, in order: each on its own (threads may share the rest).
std::vector<Stroke> segmentCenterlines(const PixelCluster& c, const Topology& t, const Graph& g, const PointGrid& tree, const CenterlineParams& p, size_t begin, size_t end)
{
    std::vector<Stroke> strokes;
    std::vector<std::pair<size_t, double>> found;
    std::vector<int> pred;
    std::vector<double> dist;
    for (size_t segment = begin; segment < end; ++segment) {
        const TopologySegment& seg = t.segments[segment];
        if (seg.points.size() < 2) continue;
        // Waypoints on the segment force the path along it (the seed's dummy valence-2 nodes): at least its
        // thirds, which separate repeated edges, loops and cycles through two junctions next to each other,
        // and one every kWaypointRadii local radii, so that a stroke passing close to itself (a sharp
        // corner near a junction) cannot be short-cut through the ink between two waypoints.
        const size_t m = seg.points.size();
        const bool selfLoop = seg.loop || seg.points.front() == seg.points.back();
        // A tiny cycle at a node (a triangle the loop fixing left in the skeleton) is no stroke.
        if (selfLoop && !seg.loop && static_cast<double>(m) < 4 * std::max(1.0, c.radius[seg.points.front()])) continue;
        std::vector<double> along(m, 0.0);
        double radiusSum = 0;
        for (size_t k = 0; k < m; ++k) {
            if (k) along[k] = along[k - 1] + (c.points[seg.points[k]] - c.points[seg.points[k - 1]]).norm();
            radiusSum += std::max(1.0, c.radius[seg.points[k]]);
        }
        constexpr double kWaypointRadii = 12.0;
        const int pieces = std::max(3, static_cast<int>(along.back() / (kWaypointRadii * radiusSum / m)));
        std::vector<int> stops = {seg.points.front()};
        std::vector<size_t> stopAt = {0};  // the stops' indices in seg.points
        for (int k = 1, at = 0; k < pieces; ++k) {
            while (at + 1 < static_cast<int>(m) && along[at] < along.back() * k / pieces) ++at;
            if (at > 0 && at + 1 < static_cast<int>(m) && seg.points[at] != stops.back()) stops.push_back(seg.points[at]), stopAt.push_back(at);
        }
        stops.push_back(seg.points.back());
        stopAt.push_back(m - 1);
        std::vector<int> path = {stops.front()};
        for (size_t k = 0; k + 1 < stops.size(); ++k) {
            if (stops[k] == stops[k + 1]) continue;
            const std::vector<int> leg = shortestPath(g, stops[k], stops[k + 1], pred, dist);
            if (!leg.empty()) path.insert(path.end(), leg.begin() + 1, leg.end());
            // The skeleton's restored loops (local MSTs over 4r) may bridge a gap the cluster graph
            // (points within r) does not: that leg follows the skeleton rather than losing the stroke.
            else path.insert(path.end(), seg.points.begin() + stopAt[k] + 1, seg.points.begin() + stopAt[k + 1] + 1);
        }
        if (path.size() < 2) continue;
        Stroke s;
        for (int i : path) {
            if (!s.points.empty() && (c.points[i] - s.points.back()).norm() < 1e-9) continue;
            s.points.push_back(c.points[i]);
            s.width.push_back(2.0 * c.radius[i]);
        }
        // Only a ring with no node on it is a closed stroke; a loop at a junction leaves and returns to
        // that node, so it stays an open stroke whose two ends are fixed there (valence 2 from the loop).
        s.closed = seg.loop;
        if (s.closed && s.points.size() > 1 && (s.points.back() - s.points.front()).norm() < 1e-9) {
            s.points.pop_back();
            s.width.pop_back();
        }
        if (s.size() < (s.closed ? 3 : 2)) continue;
        s = resampleSpacing(s, p.spacing);
        // Eq. 4.1/4.2: p ← p + ((c − p)·n) n, c the Gaussian-weighted mean of the cluster pixels, σ = r
        // within J·r of a junction (where the branches' pixels mix and the reverse drawing reads the
        // tangents; J = CenterlineParams::junctionSmoothingRadii), s·r (smoothingSigma) from 2J·r on, linearly between.
        const bool junctionAtStart = !s.closed && std::find(t.junctions.begin(), t.junctions.end(), seg.points.front()) != t.junctions.end();
        const bool junctionAtEnd = !s.closed && std::find(t.junctions.begin(), t.junctions.end(), seg.points.back()) != t.junctions.end();
        std::vector<double> sigmaShare(s.size(), p.smoothingSigma);
        if (p.smoothingSigma < 1 && (junctionAtStart || junctionAtEnd)) {
            const std::vector<double> arc = cumulativeArcLength(s.points, false);
            for (int i = 0; i < s.size(); ++i) {
                const double toJunction = std::min(junctionAtStart ? arc[i] : 1e300, junctionAtEnd ? arc.back() - arc[i] : 1e300);
                const double r = std::max(0.5, 0.5 * s.width[i]), near = p.junctionSmoothingRadii * r, ramp = std::clamp((toJunction - near) / near, 0.0, 1.0);
                sigmaShare[i] = 1 + ramp * (p.smoothingSigma - 1);
            }
        }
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
                const double sigma = std::max(0.5, sigmaShare[i] * 0.5 * s.width[i]);
                Vec2 sum(0, 0);
                double wsum = 0;
                // The window is σ across the line and σ·smoothingAlong along it, at least smoothingAlongMin
                // px (CenterlineParams).
                const double sigmaAlong = std::min(sigma, std::max(p.smoothingAlong * sigma, p.smoothingAlongMin));
                const double alongShrink = sigma * sigma / (sigmaAlong * sigmaAlong) - 1.0;
                tree.forEachWithin(s.points[i], 3 * sigma, [&](size_t j, double d2) {
                    const double along = alongShrink > 0 ? (c.points[j] - s.points[i]).dot(tangent) : 0.0;
                    const double wgt = std::exp(-(d2 + alongShrink * along * along) / (2 * sigma * sigma)) * (c.weight.empty() ? 1 : c.weight[j]);
                    sum += wgt * c.points[j];
                    wsum += wgt;
                });
                if (wsum <= 0) continue;
                const Vec2 centre = sum / wsum;
                next[i] = s.points[i] + (centre - s.points[i]).dot(normal) * normal;
            }
            s.points = next;
        }
        // Pruning shortened every branch by up to its thickness 2r (4.4.2), but the clustered pixels of
        // a round end gather at the true centerline end: prolong free ends along their tangent while
        // cluster points lie on the way.
        if (!s.closed && p.extendEnds)
            for (bool last : {false, true}) {
                const int node = last ? seg.points.back() : seg.points.front();
                if (std::find(t.endpoints.begin(), t.endpoints.end(), node) == t.endpoints.end() || s.size() < 2) continue;
                const Vec2 tip = last ? s.points.back() : s.points.front();
                const double r = std::max(1.0, 0.5 * (last ? s.width.back() : s.width.front()));
                const std::vector<double> cum = cumulativeArcLength(s.points, false);
                const double L = cum.back(), probe = std::min(2 * r, L);
                const Vec2 back = sampleStroke(s, cum, last ? L - probe : probe).point;
                if ((tip - back).norm() < 1e-9) continue;
                Vec2 dir = (tip - back).normalized();
                const double near = 0.5 * std::max(1.0, 0.5 * r);  // how close a cluster point must be
                double reach = 0;
                std::vector<std::pair<double, double>> radiusAt;  // (distance, largest cluster radius there)
                // The run follows the cluster points: each ½ px step moves across onto their centre, half
                // the turn kept (a straight run leaves a curved end's ridge by ≈ L²/2R).
                Polyline run = {tip};
                for (double step = 0.5; step <= 3 * r; step += 0.5) {
                    Vec2 q = run.back() + 0.5 * dir;
                    tree.within(q, near, found);
                    if (found.empty()) break;
                    reach = step;
                    double rr = 0;
                    Vec2 centre(0, 0);
                    for (const auto& f : found) rr = std::max(rr, c.radius[f.first]), centre += c.points[f.first];
                    centre /= static_cast<double>(found.size());
                    if (p.followClusters) {
                        const Vec2 normal(-dir.y(), dir.x());
                        q += (centre - q).dot(normal) * normal;
                        dir = (dir + (q - run.back()).normalized()).normalized();
                    }
                    run.push_back(q);
                    radiusAt.emplace_back(step, rr);
                }
                reach -= near;  // the last ray point seen lies up to `near` beyond the last cluster point
                if (reach < 0.5) continue;
                // The width keeps the clustered pixels' radius: a round end stays as wide as its line, a
                // tapered brush tip narrows to its point (never wider than where the prolongation began).
                const double w = last ? s.width.back() : s.width.front();
                auto widthAt = [&](double u) {
                    double rr = radiusAt.front().second;
                    for (const auto& [at, rad] : radiusAt)
                        if (at <= u + 1e-9) rr = rad;
                    return std::min(w, 2 * rr);
                };
                const int steps = static_cast<int>(std::ceil(reach - 1e-9));  // 1 px apart, the last at `reach`
                for (int k = 1; k <= steps; ++k) {
                    const double u = std::min<double>(k, reach);
                    const size_t at = std::min(run.size() - 1, static_cast<size_t>(std::ceil(2 * u)));  // run points are ½ px apart
                    const Vec2 q = run[at - 1] + (2 * u - (at - 1)) * (run[at] - run[at - 1]);
                    if (last) s.points.push_back(q), s.width.push_back(widthAt(u));
                    else s.points.insert(s.points.begin(), q), s.width.insert(s.width.begin(), widthAt(u));
                }
            }
        strokes.push_back(std::move(s));
    }
    return strokes;
}

}  // namespace

StrokeGraph baseCenterlines(const PixelCluster& c, const Topology& t, double w, double h, const CenterlineParams& p)
{
    const int n = static_cast<int>(c.points.size());
    const Graph g(n, t.clusterEdges, c.points);
    // Cells half the typical smoothing radius (3σ ≈ 3r below): each query scans about twice its disk.
    const PointGrid tree(c.points, 1.5 * std::max(0.5, c.medianRadius()));
    // The segments split into runs of about equal point counts, one per thread, concatenated in order:
    // the same strokes whatever the thread count.
    const size_t segments = t.segments.size();
    size_t total = 0;
    for (const TopologySegment& seg : t.segments) total += seg.points.size();
    const int threads = total < 8000 ? 1 : std::clamp(p.threads, 1, 8);  // a thread costs ~0.1 ms
    std::vector<size_t> cut = {0};
    for (size_t k = 0, sum = 0; k < segments && static_cast<int>(cut.size()) < threads; ++k)
        if ((sum += t.segments[k].points.size()) * threads >= total * cut.size()) cut.push_back(k + 1);
    cut.push_back(segments);
    std::vector<std::vector<Stroke>> parts(cut.size() - 1);
    std::vector<std::thread> pool;
    for (size_t k = 1; k < parts.size(); ++k)
        pool.emplace_back([&, k] { parts[k] = segmentCenterlines(c, t, g, tree, p, cut[k], cut[k + 1]); });
    parts[0] = segmentCenterlines(c, t, g, tree, p, cut[0], cut[1]);
    for (std::thread& th : pool) th.join();
    std::vector<Stroke> strokes;
    for (std::vector<Stroke>& part : parts)
        for (Stroke& s : part) strokes.push_back(std::move(s));
    return graphFromStrokes(std::move(strokes), w, h, 1e-6);
}

double inkDistanceAt(const cv::Mat& dist, double scale, const Vec2& q)
{
    const Vec2 p = q * scale;
    const double fx = std::clamp(p.x() - 0.5, 0.0, dist.cols - 1.0), fy = std::clamp(p.y() - 0.5, 0.0, dist.rows - 1.0);
    const int x0 = static_cast<int>(fx), y0 = static_cast<int>(fy), x1 = std::min(x0 + 1, dist.cols - 1), y1 = std::min(y0 + 1, dist.rows - 1);
    const double tx = fx - x0, ty = fy - y0;
    return (1 - ty) * ((1 - tx) * dist.at<float>(y0, x0) + tx * dist.at<float>(y0, x1)) + ty * ((1 - tx) * dist.at<float>(y1, x0) + tx * dist.at<float>(y1, x1));
}

void widthsFromInk(StrokeGraph& g, const cv::Mat& dist, double scale)
{
    for (int i = 0; i < g.strokeCount(); ++i) {
        Stroke& s = g.stroke(i);
        for (int k = 0; k < s.size(); ++k) s.width[k] = std::max(0.5, 2 * (inkDistanceAt(dist, scale, s.points[k]) - 0.5) / scale);
    }
}

}  // namespace toonalgo
