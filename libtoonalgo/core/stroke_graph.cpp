#include "toonalgo/core/stroke_graph.h"

#include "toonalgo/core/arc_length.h"
#include "toonalgo/core/error.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace toonalgo {

double Stroke::meanWidth() const
{
    if (width.empty()) return 0.0;
    return std::accumulate(width.begin(), width.end(), 0.0) / static_cast<double>(width.size());
}

void Stroke::fillAttributes(double w)
{
    if (width.size() != points.size()) width.assign(points.size(), w);
    if (!time.empty() && time.size() != points.size()) time.clear();
    if (!pressure.empty() && pressure.size() != points.size()) pressure.clear();
}

int StrokeGraph::addNode(const Vec2& pos, int id)
{
    Node n;
    n.id = id < 0 ? nextNodeId_ : id;
    n.pos = pos;
    nextNodeId_ = std::max(nextNodeId_, n.id + 1);
    nodes_.push_back(std::move(n));
    return nodeCount() - 1;
}

int StrokeGraph::addStroke(Stroke s, int id)
{
    if (s.from < 0 || s.from >= nodeCount() || s.to < 0 || s.to >= nodeCount())
        throw Error("stroke refers to a node that does not exist");
    if (s.closed && s.from != s.to) throw Error("a closed stroke must start and end at the same node");
    s.fillAttributes();
    if (id >= 0) s.id = id;
    else s.id = nextStrokeId_;
    nextStrokeId_ = std::max(nextStrokeId_, s.id + 1);
    strokes_.push_back(std::move(s));
    const int index = strokeCount() - 1;
    const Stroke& added = strokes_.back();
    nodes_[added.from].ends.push_back({index, false});
    nodes_[added.to].ends.push_back({index, true});
    sortEnds(added.from);
    if (added.to != added.from) sortEnds(added.to);
    return index;
}

int StrokeGraph::addStrokeWithNodes(Stroke s, int id)
{
    if (s.points.empty()) throw Error("cannot add a stroke without points");
    s.closed = false;
    s.from = addNode(s.points.front());
    s.to = addNode(s.points.back());
    return addStroke(std::move(s), id);
}

void StrokeGraph::removeStrokes(std::vector<int> indices)
{
    std::sort(indices.begin(), indices.end());
    indices.erase(std::unique(indices.begin(), indices.end()), indices.end());
    if (indices.empty()) return;
    std::vector<int> remap(strokes_.size(), -1);
    std::vector<Stroke> kept;
    kept.reserve(strokes_.size() - indices.size());
    size_t k = 0;
    for (int i = 0; i < strokeCount(); ++i) {
        if (k < indices.size() && indices[k] == i) { ++k; continue; }
        remap[i] = static_cast<int>(kept.size());
        kept.push_back(std::move(strokes_[i]));
    }
    strokes_ = std::move(kept);
    for (Node& n : nodes_) {
        std::vector<StrokeEnd> ends;
        for (const StrokeEnd& e : n.ends)
            if (e.stroke >= 0 && e.stroke < static_cast<int>(remap.size()) && remap[e.stroke] >= 0)
                ends.push_back({remap[e.stroke], e.last});
        n.ends = std::move(ends);
    }
}

void StrokeGraph::removeIsolatedNodes()
{
    std::vector<bool> drop(nodes_.size(), false);
    for (int i = 0; i < nodeCount(); ++i) drop[i] = nodes_[i].ends.empty() && !nodes_[i].salient;
    compactNodes(drop);
}

void StrokeGraph::removeNodes(std::vector<int> indices)
{
    std::vector<bool> drop(nodes_.size(), false);
    for (int i : indices) {
        if (!nodes_.at(i).ends.empty())
            throw Error("node " + std::to_string(nodes_[i].id) + " still has strokes and cannot be removed");
        drop[i] = true;
    }
    compactNodes(drop);
}

void StrokeGraph::compactNodes(const std::vector<bool>& drop)
{
    std::vector<int> remap(nodes_.size(), -1);
    std::vector<Node> kept;
    for (int i = 0; i < nodeCount(); ++i) {
        if (drop[i]) continue;
        remap[i] = static_cast<int>(kept.size());
        kept.push_back(std::move(nodes_[i]));
    }
    nodes_ = std::move(kept);
    for (Stroke& s : strokes_) {
        s.from = remap.at(s.from);
        s.to = remap.at(s.to);
    }
}

int StrokeGraph::findNode(int id) const
{
    for (int i = 0; i < nodeCount(); ++i)
        if (nodes_[i].id == id) return i;
    return -1;
}

int StrokeGraph::findStroke(int id) const
{
    for (int i = 0; i < strokeCount(); ++i)
        if (strokes_[i].id == id) return i;
    return -1;
}

Vec2 StrokeGraph::endPoint(const StrokeEnd& end) const
{
    const Stroke& s = strokes_.at(end.stroke);
    if (s.closed || !end.last) return s.points.front();
    return s.points.back();
}

Vec2 StrokeGraph::leavingDirection(const StrokeEnd& end, double probe) const
{
    const Stroke& s = strokes_.at(end.stroke);
    const int n = s.size();
    if (n < 2) return Vec2(1, 0);
    // Walk from the end vertex into the stroke until `probe` px are covered (or a third of it).
    // The length only matters below 3·probe: summed until it gets there (the same sum as strokeLength).
    double length = 0;
    for (int i = 1; i < n && length < 3 * probe; ++i) length += (s.points[i] - s.points[i - 1]).norm();
    if (s.closed && length < 3 * probe) length += (s.points.front() - s.points.back()).norm();
    const double limit = std::min(probe, length / 3.0);
    const Vec2 origin = endPoint(end);
    Vec2 target = origin;
    auto vertexFromEnd = [&](int k) -> const Vec2& {
        // k-th vertex walking away from the end; for a loop the last end walks backwards from
        // the (implicit) closing vertex, which is the first vertex.
        if (!end.last) return s.points[k % n];
        if (s.closed) return s.points[(n - k % n) % n];
        return s.points[n - 1 - k];
    };
    const int steps = s.closed ? n : n - 1;
    for (int k = 1; k <= steps; ++k) {
        target = vertexFromEnd(k);
        if ((target - origin).norm() >= limit) break;
    }
    Vec2 d = target - origin;
    const double len = d.norm();
    return len > 0 ? Vec2(d / len) : Vec2(1, 0);
}

void StrokeGraph::sortEnds(int nodeIndex)
{
    Node& n = nodes_.at(nodeIndex);
    std::vector<std::pair<double, StrokeEnd>> keyed;
    keyed.reserve(n.ends.size());
    for (const StrokeEnd& e : n.ends) {
        const Vec2 d = leavingDirection(e);
        double a = std::atan2(-d.y(), d.x());  // y-down pixels: negate y for the on-screen angle
        if (a < 0) a += 2 * M_PI;
        keyed.emplace_back(a, e);
    }
    std::stable_sort(keyed.begin(), keyed.end(), [](const auto& a, const auto& b) {
        if (a.first != b.first) return a.first < b.first;
        if (a.second.stroke != b.second.stroke) return a.second.stroke < b.second.stroke;
        return a.second.last < b.second.last;
    });
    for (size_t i = 0; i < keyed.size(); ++i) n.ends[i] = keyed[i].second;
}

void StrokeGraph::sortAllEnds()
{
    for (int i = 0; i < nodeCount(); ++i) sortEnds(i);
}

void StrokeGraph::rebuildIncidence()
{
    for (Node& n : nodes_) n.ends.clear();
    for (int i = 0; i < strokeCount(); ++i) {
        const Stroke& s = strokes_[i];
        if (s.from < 0 || s.from >= nodeCount() || s.to < 0 || s.to >= nodeCount())
            throw Error("stroke " + std::to_string(s.id) + " refers to a node that does not exist");
        nodes_[s.from].ends.push_back({i, false});
        nodes_[s.to].ends.push_back({i, true});
    }
    sortAllEnds();
}

Box2 StrokeGraph::canvasBox() const
{
    Box2 b;
    b.add(Vec2(0, 0));
    b.add(Vec2(canvasWidth, canvasHeight));
    return b;
}

double StrokeGraph::canvasDiagonal() const { return std::hypot(canvasWidth, canvasHeight); }

}  // namespace toonalgo
