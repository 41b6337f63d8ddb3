#include "toonalgo/core/graph_edit.h"

#include "toonalgo/core/arc_length.h"
#include "toonalgo/core/error.h"

#include <algorithm>

namespace toonalgo {
namespace {

void replaceEnd(Node& node, const StrokeEnd& from, const StrokeEnd& to)
{
    auto it = std::find(node.ends.begin(), node.ends.end(), from);
    if (it == node.ends.end()) throw Error("inconsistent graph: node " + std::to_string(node.id) + " misses a stroke end");
    *it = to;
}

void eraseEnd(Node& node, const StrokeEnd& end)
{
    auto it = std::find(node.ends.begin(), node.ends.end(), end);
    if (it == node.ends.end()) throw Error("inconsistent graph: node " + std::to_string(node.id) + " misses a stroke end");
    node.ends.erase(it);
}

// Vertex range [a, b] of s (indices may reach n for the closing vertex of a loop).
Stroke slice(const Stroke& s, int a, int b)
{
    Stroke out = s;
    out.points.clear();
    out.width.clear();
    out.time.clear();
    out.pressure.clear();
    const int n = s.size();
    for (int i = a; i <= b; ++i) {
        const int k = i % n;
        out.points.push_back(s.points[k]);
        out.width.push_back(s.width[k]);
        if (s.hasTime()) out.time.push_back(s.time[k]);
        if (s.hasPressure()) out.pressure.push_back(s.pressure[k]);
    }
    out.closed = false;
    return out;
}

}  // namespace

int splitStroke(StrokeGraph& g, int si, double s)
{
    Stroke original = g.stroke(si);
    const std::vector<double> cum = cumulativeArcLength(original.points, original.closed);
    const double total = cum.back();
    const double eps = 1e-9;
    if (!(s > eps && s < total - eps))
        throw Error("cannot split stroke " + std::to_string(original.id) + " at arc length " + std::to_string(s) +
                    ": outside (0, " + std::to_string(total) + ")");

    // Insert the split vertex unless one is already there.
    const StrokeSample smp = sampleStroke(original, cum, s);
    // s lies strictly inside, so an existing vertex hit is never the first or the last one.
    int splitVertex = -1;
    if (s - cum[smp.segment] < eps) splitVertex = smp.segment;
    else if (cum[smp.segment + 1] - s < eps) splitVertex = smp.segment + 1;
    if (splitVertex < 0) {
        const int at = smp.segment + 1;
        original.points.insert(original.points.begin() + at, smp.point);
        original.width.insert(original.width.begin() + at, smp.width);
        if (original.hasTime()) original.time.insert(original.time.begin() + at, smp.time);
        if (original.hasPressure()) original.pressure.insert(original.pressure.begin() + at, smp.pressure);
        splitVertex = at;
    }
    const int n = original.size();
    const int lastVertex = original.closed ? n : n - 1;  // n: the loop's closing vertex (vertex 0)
    Stroke first = slice(original, 0, splitVertex);
    Stroke second = slice(original, splitVertex, lastVertex);

    const int endNode = original.to;
    const int newNode = g.addNode(original.points[splitVertex % n]);
    // The old last end now belongs to the second part, which addStroke registers itself.
    eraseEnd(g.node(endNode), {si, true});
    first.from = original.from;
    first.to = newNode;
    g.stroke(si) = std::move(first);
    g.node(newNode).ends.push_back({si, true});
    second.from = newNode;
    second.to = endNode;
    second.id = -1;
    g.addStroke(std::move(second));
    g.sortEnds(g.stroke(si).from);
    g.sortEnds(newNode);
    g.sortEnds(endNode);
    return newNode;
}

void reverseStroke(StrokeGraph& g, int si)
{
    Stroke& s = g.stroke(si);
    auto flip = [&](auto& v) {
        if (v.empty()) return;
        std::reverse(v.begin(), v.end());
        if (s.closed) std::rotate(v.rbegin(), v.rbegin() + 1, v.rend());  // keep the first vertex first
    };
    flip(s.points);
    flip(s.width);
    flip(s.time);
    flip(s.pressure);
    std::swap(s.from, s.to);
    for (int ni : {s.from, s.to}) {
        for (StrokeEnd& e : g.node(ni).ends)
            if (e.stroke == si && ni == s.from && ni != s.to) e.last = false;
            else if (e.stroke == si && ni == s.to && ni != s.from) e.last = true;
    }
    if (s.from == s.to) {
        // Both ends at one node: swap their roles.
        for (StrokeEnd& e : g.node(s.from).ends)
            if (e.stroke == si) e.last = !e.last;
    }
    g.sortEnds(s.from);
    if (s.to != s.from) g.sortEnds(s.to);
}

int mergeAtNode(StrokeGraph& g, int ni)
{
    const Node& node = g.node(ni);
    if (node.valence() != 2)
        throw Error("cannot merge at node " + std::to_string(node.id) + ": valence is " +
                    std::to_string(node.valence()) + ", not 2");
    StrokeEnd e1 = node.ends[0];
    StrokeEnd e2 = node.ends[1];
    if (e1.stroke == e2.stroke) {
        Stroke& s = g.stroke(e1.stroke);
        if (s.closed) throw Error("node " + std::to_string(node.id) + " anchors a closed loop: nothing to merge");
        // An open stroke that returns to its start: drop the repeated vertex and close it.
        s.points.pop_back();
        s.width.pop_back();
        if (s.hasTime()) s.time.pop_back();
        if (s.hasPressure()) s.pressure.pop_back();
        s.closed = true;
        g.sortEnds(ni);
        return e1.stroke;
    }
    return mergeStrokes(g, ni, e1.stroke, e2.stroke);
}

int mergeStrokes(StrokeGraph& g, int ni, int strokeA, int strokeB)
{
    if (strokeA == strokeB) throw Error("cannot merge a stroke with itself");
    if (strokeA > strokeB) std::swap(strokeA, strokeB);
    const int a = strokeA;
    const int b = strokeB;
    if (g.stroke(a).closed || g.stroke(b).closed)
        throw Error("cannot merge at node " + std::to_string(g.node(ni).id) + ": a closed loop has no free end");
    auto endAt = [&](int si) -> StrokeEnd {
        for (const StrokeEnd& e : g.node(ni).ends)
            if (e.stroke == si) return e;
        throw Error("stroke " + std::to_string(g.stroke(si).id) + " does not end at node " + std::to_string(g.node(ni).id));
    };
    if (!endAt(a).last) reverseStroke(g, a);  // a must end at the node
    if (endAt(b).last) reverseStroke(g, b);   // b must start at it
    Stroke& sa = g.stroke(a);
    const Stroke& sb = g.stroke(b);
    sa.points.insert(sa.points.end(), sb.points.begin() + 1, sb.points.end());
    sa.width.insert(sa.width.end(), sb.width.begin() + 1, sb.width.end());
    auto joinOptional = [&](std::vector<double>& va, const std::vector<double>& vb) {
        if (!va.empty() && !vb.empty()) va.insert(va.end(), vb.begin() + 1, vb.end());
        else va.clear();  // one side lacks the attribute: the merged stroke cannot keep it
    };
    joinOptional(sa.time, sb.time);
    joinOptional(sa.pressure, sb.pressure);
    const int farNode = sb.to;
    sa.to = farNode;
    replaceEnd(g.node(farNode), {b, true}, {a, true});
    eraseEnd(g.node(ni), {a, true});
    eraseEnd(g.node(ni), {b, false});
    const bool dropNode = g.node(ni).ends.empty();
    if (dropNode) g.node(ni).salient = false;
    g.removeStrokes({b});
    if (dropNode) g.removeNodes({ni});
    // a < b: a's index did not change.
    const Stroke& merged = g.stroke(a);
    g.sortEnds(merged.from);
    if (merged.to != merged.from) g.sortEnds(merged.to);
    if (!dropNode) g.sortEnds(ni);
    return a;
}

}  // namespace toonalgo
