// toonalgo/core/stroke_graph.h — the drawing as a graph of strokes (seed 3.4.1 and 6.3.1).
//
// Nodes are salient points (endpoints, junctions, user-added salient points); edges are strokes.
// Each node keeps its incident stroke ends ordered counter-clockwise *as seen on screen* (pixel
// coordinates are y-down, so the order is by increasing atan2(-dy, dx) of the direction in which the
// stroke leaves the node), starting from the direction closest to +x.
//
// A stroke is a polyline with one full width (px) per vertex and optional per-vertex time (ms) and
// pressure ([0, 1]). An open stroke runs from node `from` (its first vertex) to node `to` (its last
// vertex). A closed stroke (a loop) has from == to, a node at its first vertex, and does not repeat the
// first vertex at its end: the closing segment is implicit. Several strokes may join the same two nodes.
//
// Strokes and nodes are stored in vectors and refer to each other by *index*; `id` is the stable
// identity that survives edits and file round trips. Any edit that removes elements re-indexes them.
#pragma once

#include "toonalgo/core/types.h"

#include <map>
#include <string>
#include <vector>

namespace toonalgo {

// One end of a stroke, as seen from the node it touches.
struct StrokeEnd {
    int stroke = -1;    // stroke index
    bool last = false;  // false: the stroke's first vertex; true: its last vertex (or loop closure)
    bool operator==(const StrokeEnd& o) const { return stroke == o.stroke && last == o.last; }
};

struct Node {
    int id = 0;
    Vec2 pos{0, 0};
    std::vector<StrokeEnd> ends;  // counter-clockwise on screen
    bool salient = false;         // user-added salient point: kept even where valence is 2
    int valence() const { return static_cast<int>(ends.size()); }
};

struct Stroke {
    int id = 0;
    int from = -1;  // node index at points.front()
    int to = -1;    // node index at points.back() (== from for a closed stroke)
    bool closed = false;
    Polyline points;
    std::vector<double> width;     // full width in px, points.size() values
    std::vector<double> time;      // ms since the drawing started; empty or points.size() values
    std::vector<double> pressure;  // empty or points.size() values
    std::string label;
    std::string layer;
    std::string color;  // "#rrggbb", empty = default ink
    // Other string fields of the exchange formats (e.g. a scribble's "locality"), kept through round
    // trips: JSON stroke fields, SVG data-<key> attributes.
    std::map<std::string, std::string> properties;

    int size() const { return static_cast<int>(points.size()); }
    bool hasTime() const { return !time.empty(); }
    bool hasPressure() const { return !pressure.empty(); }
    double meanWidth() const;
    // Makes the attribute arrays match points.size(): width filled with `w`, time/pressure cleared
    // when their size is wrong.
    void fillAttributes(double w = 1.0);
};

class StrokeGraph {
public:
    double canvasWidth = 0;   // px
    double canvasHeight = 0;  // px

    const std::vector<Node>& nodes() const { return nodes_; }
    const std::vector<Stroke>& strokes() const { return strokes_; }
    int nodeCount() const { return static_cast<int>(nodes_.size()); }
    int strokeCount() const { return static_cast<int>(strokes_.size()); }
    const Node& node(int index) const { return nodes_.at(index); }
    const Stroke& stroke(int index) const { return strokes_.at(index); }
    // Mutable access. After moving points or node positions call sortEnds() for the affected nodes
    // (or sortAllEnds()); after changing from/to call rebuildIncidence().
    Node& node(int index) { return nodes_.at(index); }
    Stroke& stroke(int index) { return strokes_.at(index); }

    // Adds a node; id < 0 picks a fresh id. Returns its index.
    int addNode(const Vec2& pos, int id = -1);
    // Adds a stroke whose from/to are node indices (a closed stroke: from == to). Fills missing
    // widths with 1 px, registers its ends at the nodes in CCW order. id < 0 picks a fresh id.
    int addStroke(Stroke stroke, int id = -1);
    // Adds an open stroke and creates nodes at both ends.
    int addStrokeWithNodes(Stroke stroke, int id = -1);

    // Removes strokes (by index); nodes stay, possibly isolated. Re-indexes the remaining strokes.
    void removeStrokes(std::vector<int> indices);
    // Removes nodes with no incident stroke that are not user salient points. Re-indexes nodes.
    void removeIsolatedNodes();
    // Removes the given nodes, which must have no incident stroke. Re-indexes nodes.
    void removeNodes(std::vector<int> indices);

    int findNode(int id) const;    // index or -1
    int findStroke(int id) const;  // index or -1
    int nextNodeId() const { return nextNodeId_; }
    int nextStrokeId() const { return nextStrokeId_; }

    // Direction in which the stroke leaves its node at `end`: towards the vertex about
    // `probe` px along the stroke (robust against tiny wiggles at the end). Unit length.
    Vec2 leavingDirection(const StrokeEnd& end, double probe = 2.0) const;
    // Position of an end's vertex.
    Vec2 endPoint(const StrokeEnd& end) const;

    void sortEnds(int nodeIndex);
    void sortAllEnds();
    // Recomputes every node's incident ends from the strokes' from/to, then sorts them.
    void rebuildIncidence();

    Box2 canvasBox() const;
    double canvasDiagonal() const;

private:
    void compactNodes(const std::vector<bool>& drop);

    std::vector<Node> nodes_;
    std::vector<Stroke> strokes_;
    int nextNodeId_ = 0;
    int nextStrokeId_ = 0;
};

}  // namespace toonalgo
