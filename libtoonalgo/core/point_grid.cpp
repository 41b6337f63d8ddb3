#include "toonalgo/core/point_grid.h"

namespace toonalgo {

PointGrid::PointGrid(const std::vector<Vec2>& points, double cell)
{
    const size_t n = points.size();
    if (n == 0) {
        start_.assign(2, 0);
        return;
    }
    Box2 box;
    for (const Vec2& q : points)
        if (q.allFinite()) box.add(q);  // a non-finite point goes to cell 0 and is never within reach
    if (box.empty()) box.add(Vec2(0, 0));
    const Vec2 extent = box.size();
    // Cells of `cell` px, grown until there are at most ~4 per point (memory and the empty-cell scan).
    double size = std::max(cell, 1e-6);
    const double limit = 4.0 * static_cast<double>(n) + 64;
    while ((std::floor(extent.x() / size) + 1) * (std::floor(extent.y() / size) + 1) > limit) size *= 1.5;
    inv_ = 1.0 / size;
    ox_ = box.min.x();
    oy_ = box.min.y();
    nx_ = static_cast<int>(std::floor(extent.x() * inv_)) + 1;
    ny_ = static_cast<int>(std::floor(extent.y() * inv_)) + 1;
    const size_t cells = static_cast<size_t>(nx_) * ny_;
    std::vector<uint32_t> cellOf(n);
    start_.assign(cells + 1, 0);
    for (size_t i = 0; i < n; ++i) {
        cellOf[i] = static_cast<uint32_t>(static_cast<size_t>(cellY(points[i].y())) * nx_ + cellX(points[i].x()));
        ++start_[cellOf[i] + 1];
    }
    for (size_t c = 0; c < cells; ++c) start_[c + 1] += start_[c];
    std::vector<uint32_t> fill(start_.begin(), start_.end() - 1);
    xs_.resize(n);
    ys_.resize(n);
    index_.resize(n);
    for (size_t i = 0; i < n; ++i) {
        const uint32_t k = fill[cellOf[i]]++;
        xs_[k] = points[i].x();
        ys_[k] = points[i].y();
        index_[k] = static_cast<uint32_t>(i);
    }
}

}  // namespace toonalgo
