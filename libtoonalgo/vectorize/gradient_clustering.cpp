// Gradient pixel clustering (seed 4.4.1).
#include "toonalgo/vectorize/gradient_clustering.h"

#include "toonalgo/core/error.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>

namespace toonalgo {
namespace {

// Points bucketed in cells of `cell` px over the image (a counting sort into a dense array, rebuilt as
// they move; points that leave the image fall into the border cells).
class Grid {
public:
    Grid(double cell, int width, int height)
        : cell_(cell), nx_(std::max(1, static_cast<int>(std::ceil(width / cell)))), ny_(std::max(1, static_cast<int>(std::ceil(height / cell)))),
          start_(static_cast<size_t>(nx_) * ny_ + 1)
    {
    }
    void build(const std::vector<Vec2>& pts)
    {
        cellOf_.resize(pts.size());
        std::fill(start_.begin(), start_.end(), 0);
        for (size_t i = 0; i < pts.size(); ++i) ++start_[(cellOf_[i] = index(pts[i])) + 1];
        for (size_t c = 1; c < start_.size(); ++c) start_[c] += start_[c - 1];
        items_.resize(pts.size());
        std::vector<int> fill(start_.begin(), start_.end() - 1);
        for (size_t i = 0; i < pts.size(); ++i) items_[fill[cellOf_[i]]++] = static_cast<int>(i);
    }
    template <class F> void around(const Vec2& p, F f) const
    {
        any(p, [&](int j) { f(j); return false; });
    }
    // Whether `pred` holds for a point in the 3×3 cells around p; stops at the first that does.
    template <class F> bool any(const Vec2& p, F pred) const
    {
        const int cx = clampX(p.x()), cy = clampY(p.y());
        for (int y = std::max(0, cy - 1); y <= std::min(ny_ - 1, cy + 1); ++y)
            for (int x = std::max(0, cx - 1); x <= std::min(nx_ - 1, cx + 1); ++x) {
                const size_t c = static_cast<size_t>(y) * nx_ + x;
                for (int k = start_[c]; k < start_[c + 1]; ++k)
                    if (pred(items_[k])) return true;
            }
        return false;
    }

private:
    int clampX(double x) const { return std::clamp(static_cast<int>(std::floor(x / cell_)), 0, nx_ - 1); }
    int clampY(double y) const { return std::clamp(static_cast<int>(std::floor(y / cell_)), 0, ny_ - 1); }
    int index(const Vec2& p) const { return clampY(p.y()) * nx_ + clampX(p.x()); }
    double cell_;
    int nx_, ny_;
    std::vector<int> start_, items_, cellOf_;
};

}  // namespace

PixelCluster clusterPixels(const cv::Mat& input, const ClusteringParams& p, const ProgressFn& progress)
{
    if (input.empty() || input.channels() != 1) throw Error("clustering needs a single-channel image");
    cv::Mat gray;
    input.convertTo(gray, CV_32F, input.depth() == CV_8U ? 1.0 / 255.0 : 1.0);
    cv::Mat gx, gy;
    cv::Sobel(gray, gx, CV_32F, 1, 0, 3, 1.0 / 8.0);
    cv::Sobel(gray, gy, CV_32F, 0, 1, 3, 1.0 / 8.0);
    cv::Mat mag;
    cv::magnitude(gx, gy, mag);
    double maxMag = 0;
    cv::minMaxLoc(mag, nullptr, &maxMag);
    PixelCluster out;
    if (maxMag <= 0) return out;
    const float eps = static_cast<float>(p.gradientThreshold * maxMag);

    // Moving pixels: |∇| ≥ ε. They head towards darker ink, i.e. along −∇ (lines are dark), at a fixed direction.
    std::vector<Vec2> pos, dir;
    for (int y = 0; y < gray.rows; ++y)
        for (int x = 0; x < gray.cols; ++x) {
            const float m = mag.at<float>(y, x);
            if (m < eps) continue;
            pos.emplace_back(x + 0.5, y + 0.5);
            dir.emplace_back(-gx.at<float>(y, x) / m, -gy.at<float>(y, x) / m);
        }
    const int n = static_cast<int>(pos.size());
    out.movingAtStart = n;
    // A pixel that never meets the opposing band (a gradient of shading, not of a line's edge) would walk
    // on; no line is wider than the ink's largest inscribed radius, so beyond 1.5× that it is an outlier.
    cv::Mat ink8, dist;
    cv::Mat gray8;
    gray.convertTo(gray8, CV_8U, 255.0);
    cv::threshold(gray8, ink8, 0, 255, cv::THRESH_BINARY_INV | cv::THRESH_OTSU);
    cv::distanceTransform(ink8, dist, cv::DIST_L2, cv::DIST_MASK_5);
    double maxInscribed = 0;
    cv::minMaxLoc(dist, nullptr, &maxInscribed);
    const double maxTravel = 1.5 * (maxInscribed + 1.0);
    std::vector<char> wandered(n, 0);
    std::vector<char> moving(n, 1);
    std::vector<double> travelled(n, 0.0);
    Grid grid(std::max(p.neighbourhood, 1e-3), gray.cols, gray.rows);
    const double r2 = p.neighbourhood * p.neighbourhood;
    int stillMoving = n;
    int it = 0;
    for (; it < p.maxIterations && stillMoving >= std::max(1.0, p.stopFraction * n); ++it) {
        grid.build(pos);
        // Stop where a pixel of the opposing band (∇_i·∇_j < 0) has travelled past p_i ((p_j − p_i)·∇_i < 0).
        std::vector<char> stop(n, 0);
        for (int i = 0; i < n; ++i) {
            if (!moving[i]) continue;
            stop[i] = grid.any(pos[i], [&](int j) {
                const Vec2 d = pos[j] - pos[i];
                return j != i && d.squaredNorm() <= r2 && dir[i].dot(dir[j]) < 0 && d.dot(dir[i]) < 0;
            });
        }
        stillMoving = 0;
        for (int i = 0; i < n; ++i) {
            if (!moving[i]) continue;
            if (stop[i]) { moving[i] = 0; continue; }
            if (travelled[i] + p.step > maxTravel) {
                moving[i] = 0;
                wandered[i] = 1;
                continue;
            }
            pos[i] += p.step * dir[i];
            travelled[i] += p.step;
            ++stillMoving;
        }
        if ((it & 15) == 0) reportProgress(progress, 1.0 - static_cast<double>(stillMoving) / std::max(1, n), "clustering");
    }
    out.iterations = it;
    // Outliers: pixels that never moved, or with fewer than two neighbours within the neighbourhood.
    grid.build(pos);
    std::vector<int> neighbours(n, 0);
    for (int i = 0; i < n; ++i)
        if (wandered[i]) travelled[i] = 0;  // outliers lend no radius to their neighbours
    std::vector<double> conservative(travelled);
    for (int i = 0; i < n; ++i)
        grid.around(pos[i], [&](int j) {
            if (j == i || (pos[j] - pos[i]).squaredNorm() > r2) return;
            ++neighbours[i];
            conservative[i] = std::max(conservative[i], travelled[j]);  // r_i = max r_j over the neighbourhood
        });
    for (int i = 0; i < n; ++i) {
        if (travelled[i] <= 0 || wandered[i] || neighbours[i] < 2) continue;
        out.points.push_back(pos[i]);
        out.radius.push_back(conservative[i]);
    }
    return out;
}

}  // namespace toonalgo
