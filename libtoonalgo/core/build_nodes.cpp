#include "toonalgo/core/build_nodes.h"

#include "toonalgo/core/error.h"

#include <algorithm>
#include <cmath>
#include <unordered_map>
#include <unordered_set>

namespace toonalgo {
namespace {

// Hash grid of node positions with cell = tolerance: a match is in the 3×3 cells around a point.
class NodeSnapper {
public:
    NodeSnapper(StrokeGraph& g, double tolerance) : g_(g), tol_(tolerance), cell_(tolerance > 0 ? tolerance : 1.0) {}

    int nodeAt(const Vec2& p)
    {
        const long long cx = cellOf(p.x());
        const long long cy = cellOf(p.y());
        int best = -1;
        double bestDist = tol_;
        for (long long dy = -1; dy <= 1; ++dy)
            for (long long dx = -1; dx <= 1; ++dx) {
                auto it = cells_.find(key(cx + dx, cy + dy));
                if (it == cells_.end()) continue;
                for (int n : it->second) {
                    const double d = (g_.node(n).pos - p).norm();
                    if (d <= bestDist) { bestDist = d; best = n; }
                }
            }
        if (best >= 0) return best;
        const int n = g_.addNode(p);
        cells_[key(cx, cy)].push_back(n);
        return n;
    }

private:
    long long cellOf(double v) const { return static_cast<long long>(std::clamp(std::floor(v / cell_), -1e15, 1e15)); }
    // Cells that collide in the hash share a bucket, which only costs a distance test.
    static unsigned long long key(long long x, long long y)
    {
        return static_cast<unsigned long long>(x) * 0x9E3779B97F4A7C15ULL ^ static_cast<unsigned long long>(y);
    }
    StrokeGraph& g_;
    double tol_;
    double cell_;
    std::unordered_map<unsigned long long, std::vector<int>> cells_;
};

}  // namespace

StrokeGraph graphFromStrokes(std::vector<Stroke> strokes, double canvasWidth, double canvasHeight, double tolerance,
                             bool keepIds)
{
    StrokeGraph g;
    g.canvasWidth = canvasWidth;
    g.canvasHeight = canvasHeight;
    NodeSnapper snapper(g, tolerance);
    std::unordered_set<int> seen;
    for (size_t i = 0; i < strokes.size(); ++i) {
        Stroke& s = strokes[i];
        if (s.points.empty()) throw Error("stroke " + std::to_string(keepIds ? s.id : static_cast<int>(i)) + " has no points");
        if (keepIds && !seen.insert(s.id).second) throw Error("duplicate stroke id " + std::to_string(s.id));
        s.from = snapper.nodeAt(s.points.front());
        s.to = s.closed ? s.from : snapper.nodeAt(s.points.back());
        // Snap the ends exactly onto their nodes so the graph validates with a tight tolerance.
        s.points.front() = g.node(s.from).pos;
        if (!s.closed) s.points.back() = g.node(s.to).pos;
        const int id = keepIds ? s.id : static_cast<int>(i);
        g.addStroke(std::move(s), id);
    }
    return g;
}

}  // namespace toonalgo
