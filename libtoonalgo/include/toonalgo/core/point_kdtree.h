// toonalgo/core/point_kdtree.h — nearest-neighbour queries on a fixed set of 2D points (a nanoflann
// k-d tree). For queries on strokes (segments) use StrokeIndex (spatial_index.h).
#pragma once

#include "toonalgo/core/types.h"

#include <memory>
#include <utility>
#include <vector>

namespace toonalgo {

class PointKdTree {
public:
    explicit PointKdTree(std::vector<Vec2> points);
    ~PointKdTree();
    PointKdTree(PointKdTree&&) noexcept;

    size_t size() const;
    const Vec2& point(size_t i) const;
    // The k nearest points (fewer when there are fewer), nearest first: (index, squared distance).
    std::vector<std::pair<size_t, double>> nearest(const Vec2& p, size_t k) const;
    // Every point within `radius` (unsorted): (index, squared distance). `out` is reused.
    void within(const Vec2& p, double radius, std::vector<std::pair<size_t, double>>& out) const;

private:
    struct Impl;
    std::unique_ptr<Impl> d_;
};

}  // namespace toonalgo
