#include "toonalgo/core/point_kdtree.h"

#include <nanoflann.hpp>

namespace toonalgo {

struct PointKdTree::Impl {
    struct Cloud {
        std::vector<Vec2> pts;
        size_t kdtree_get_point_count() const { return pts.size(); }
        double kdtree_get_pt(size_t i, size_t dim) const { return pts[i][static_cast<int>(dim)]; }
        template <class Box> bool kdtree_get_bbox(Box&) const { return false; }
    };
    using Tree = nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<double, Cloud>, Cloud, 2, size_t>;
    Cloud cloud;
    std::unique_ptr<Tree> tree;
};

PointKdTree::PointKdTree(std::vector<Vec2> points) : d_(std::make_unique<Impl>())
{
    d_->cloud.pts = std::move(points);
    d_->tree = std::make_unique<Impl::Tree>(2, d_->cloud, nanoflann::KDTreeSingleIndexAdaptorParams(10));
    if (!d_->cloud.pts.empty()) d_->tree->buildIndex();
}

PointKdTree::~PointKdTree() = default;
PointKdTree::PointKdTree(PointKdTree&&) noexcept = default;

size_t PointKdTree::size() const { return d_->cloud.pts.size(); }
const Vec2& PointKdTree::point(size_t i) const { return d_->cloud.pts[i]; }

std::vector<std::pair<size_t, double>> PointKdTree::nearest(const Vec2& p, size_t k) const
{
    std::vector<std::pair<size_t, double>> out;
    k = std::min(k, size());
    if (k == 0) return out;
    std::vector<size_t> idx(k);
    std::vector<double> dist(k);
    const double q[2] = {p.x(), p.y()};
    const size_t found = d_->tree->knnSearch(q, k, idx.data(), dist.data());
    for (size_t i = 0; i < found; ++i) out.emplace_back(idx[i], dist[i]);
    return out;
}

void PointKdTree::within(const Vec2& p, double radius, std::vector<std::pair<size_t, double>>& out) const
{
    out.clear();
    if (size() == 0) return;
    const double q[2] = {p.x(), p.y()};
    d_->tree->radiusSearch(q, radius * radius, out, nanoflann::SearchParams(32, 0, false));
}

}  // namespace toonalgo
