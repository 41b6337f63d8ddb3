// toonalgo/core/point_grid.h — radius queries on a fixed set of 2D points, bucketed in square cells.
// In: the points (px, any range) and a cell size (px, > 0; about the typical query radius). Queries
// visit only the cells the disk touches, so for many small queries on dense points (the vectorization's
// cluster: 10^5–10^6 points, radii 1–12 px) it costs a third of the k-d tree's (point_kdtree.h) and
// builds in one counting pass. Answers are the same set as PointKdTree::within (d² < r², d² computed
// the same way), in a fixed order: cell by cell (row-major), ascending index within a cell.
#pragma once

#include "toonalgo/core/types.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <utility>
#include <vector>

namespace toonalgo {

class PointGrid {
public:
    // At most about 4 cells per point: a sparse drawing on a large canvas gets bigger cells.
    PointGrid(const std::vector<Vec2>& points, double cell);

    size_t size() const { return index_.size(); }
    // Calls f(index, squared distance) for every point with d² < radius².
    template <class F> void forEachWithin(const Vec2& p, double radius, F f) const
    {
        if (index_.empty() || !(radius > 0)) return;
        const double r2 = radius * radius;
        const int x0 = cellX(p.x() - radius), x1 = cellX(p.x() + radius);
        const int y0 = cellY(p.y() - radius), y1 = cellY(p.y() + radius);
        for (int y = y0; y <= y1; ++y) {
            const size_t row = static_cast<size_t>(y) * nx_;
            for (uint32_t k = start_[row + x0], end = start_[row + x1 + 1]; k < end; ++k) {
                const double dx = p.x() - xs_[k], dy = p.y() - ys_[k];
                const double d2 = dx * dx + dy * dy;
                if (d2 < r2) f(static_cast<size_t>(index_[k]), d2);
            }
        }
    }
    // Every point within `radius`: (index, squared distance), as PointKdTree::within. `out` is reused.
    void within(const Vec2& p, double radius, std::vector<std::pair<size_t, double>>& out) const
    {
        out.clear();
        forEachWithin(p, radius, [&](size_t j, double d2) { out.emplace_back(j, d2); });
    }

private:
    // Clamped in floating point first: a huge radius or a far query never overflows the int.
    static int clampCell(double v, int count) { return v >= count - 1 ? count - 1 : v > 0 ? static_cast<int>(v) : 0; }
    int cellX(double x) const { return clampCell(std::floor((x - ox_) * inv_), nx_); }
    int cellY(double y) const { return clampCell(std::floor((y - oy_) * inv_), ny_); }

    double ox_ = 0, oy_ = 0, inv_ = 1;
    int nx_ = 1, ny_ = 1;
    std::vector<uint32_t> start_;  // points of cell c: start_[c] .. start_[c + 1] (a row's cells are contiguous)
    std::vector<double> xs_, ys_;  // the points in cell order
    std::vector<uint32_t> index_;  // their indices in the input
};

}  // namespace toonalgo
