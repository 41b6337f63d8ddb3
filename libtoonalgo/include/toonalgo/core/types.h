// toonalgo/core/types.h — basic geometric types shared by every toolset.
//
// Coordinates are pixels, origin top-left, y down (the JSON contract, manuals/toonalgo-graph.md).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

namespace toonalgo {

using Vec2 = Eigen::Vector2d;
using Polyline = std::vector<Vec2>;

// Axis-aligned bounding box; empty() until something is added.
struct Box2 {
    Vec2 min{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
    Vec2 max{-std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()};

    bool empty() const { return min.x() > max.x(); }
    void add(const Vec2& p) { min = min.cwiseMin(p); max = max.cwiseMax(p); }
    void add(const Box2& b) { if (!b.empty()) { add(b.min); add(b.max); } }
    void inflate(double r) { if (!empty()) { min.array() -= r; max.array() += r; } }
    Vec2 size() const { return empty() ? Vec2(0, 0) : Vec2(max - min); }
    bool contains(const Vec2& p) const {
        return p.x() >= min.x() && p.x() <= max.x() && p.y() >= min.y() && p.y() <= max.y();
    }
};

}  // namespace toonalgo
