// Gradient pixel clustering (seed 4.4.1).
#include "toonalgo/vectorize/gradient_clustering.h"

#include "toonalgo/core/error.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <thread>

namespace toonalgo {
namespace {

// floor(v) as an int, without the libm call (std::floor is a function call at -march=x86-64): the same
// integer for every finite v in int range.
inline int floorToInt(double v)
{
    const int t = static_cast<int>(v);
    return t - (v < t);
}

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
    int clampX(double x) const { return std::clamp(floorToInt(x / cell_), 0, nx_ - 1); }
    int clampY(double y) const { return std::clamp(floorToInt(y / cell_), 0, ny_ - 1); }
    int index(const Vec2& p) const { return clampY(p.y()) * nx_ + clampX(p.x()); }
    double cell_;
    int nx_, ny_;
    std::vector<int> start_, items_, cellOf_;
};


// The rings of cells around a pixel's 3×3 that a test may search for a longer sleep (1: none). On the
// 1024² page with 4 px lines: 1.21 M tests visiting 13.1 M list entries with 1, 0.38 M / 7.8 M with 2,
// 0.32 M / 7.7 M with 3, 0.29 M / 7.7 M with 4.
constexpr int kRing = 3;

// The seed's motion (4.4.1): every step, pixels move δt along their direction unless a pixel of the
// opposing band within the neighbourhood has travelled past them. Returns the steps taken.
//
// Five things make it cheap without changing a single stop (bench_vectorize speed; the contracted points
// are bit-identical to the plain loop's, test_vectorize clusteringPinnedOnARealPage):
// - The points sit in per-cell lists over the image, resting ones (which never move again) apart from
//   moving ones; only the moving lists are rebuilt each step, from the points, not from the cells.
// - Only moving pixels are visited, from a shrinking list; a point's position and direction are adjacent.
// - A pixel i is tested only when an opposing pixel can stop it. A test also bounds, for each opposing
//   pixel j among the cells around i's, the steps before j can stop i: j must come within the
//   neighbourhood, and it must get behind i — its distance ahead of i along ∇_i, `along`, shrinks by at
//   most 2δt per step while both move (δt once j rests), so j needs max(along, |p_j − p_i| − r) / 2δt
//   steps (/ δt for a resting j). All points outside the cells searched are at least i's distance to
//   their edge away; when that distance is what limits the sleep, the test searches one ring of cells
//   further (up to kRing). i sleeps until the first step at which one of them could stop it. (With the
//   3×3 cells and distances alone, the opposing band just ahead of i woke it almost every step.)
// - floor without the libm call; the coordinates read as plain doubles.
int simulate(std::vector<Vec2>& pos, const std::vector<Vec2>& dir, std::vector<double>& travelled, std::vector<char>& wandered, int width, int height,
             double maxTravel, const ClusteringParams& p, const ProgressFn& progress)
{
    const int n = static_cast<int>(pos.size());
    const double r = p.neighbourhood, r2 = r * r, cell = std::max(p.neighbourhood, 1e-3);
    const int nx = std::max(1, static_cast<int>(std::ceil(width / cell))), ny = std::max(1, static_cast<int>(std::ceil(height / cell)));
    const size_t cells = static_cast<size_t>(nx) * ny;
    std::vector<int> headMoving(cells, -1), headResting(cells, -1), next(n, -1), cellOf(n, 0);
    auto cellIndex = [&](double x, double y) {
        const int cx = std::clamp(floorToInt(x / cell), 0, nx - 1), cy = std::clamp(floorToInt(y / cell), 0, ny - 1);
        return cy * nx + cx;
    };
    std::vector<int> moving(n), still;  // indices of the moving pixels, ascending
    for (int i = 0; i < n; ++i) moving[i] = i;
    // Position and direction side by side (one cache line per visited point), written back at the end.
    struct Moving {
        double x, y, dx, dy;
    };
    std::vector<Moving> pt(n);
    for (int i = 0; i < n; ++i) pt[i] = {pos[i].x(), pos[i].y(), dir[i].x(), dir[i].y()};
    std::vector<int> wake(n, 0);  // the first step at which i may stop
    std::vector<char> stop(n, 0);
    const double closing = 2 * p.step * (1 + 1e-6), resting = p.step * (1 + 1e-6), slack = 1e-9;
    int it = 0;
    for (; it < p.maxIterations && static_cast<double>(moving.size()) >= std::max(1.0, p.stopFraction * n); ++it) {
        for (int i : moving) {  // the moving lists, in the cells the points are in now
            const int c = cellOf[i] = cellIndex(pt[i].x, pt[i].y);
            next[i] = headMoving[c];
            headMoving[c] = i;
        }
        // Stop where a pixel of the opposing band (∇_i·∇_j < 0) has travelled past p_i ((p_j − p_i)·∇_i < 0).
        auto test = [&](size_t begin, size_t end) {  // independent per pixel: split over the threads
            for (size_t k = begin; k < end; ++k) {
                const int i = moving[k];
                stop[i] = 0;
                if (p.sleep && wake[i] > it) continue;
                const double px = pt[i].x, py = pt[i].y, ix = pt[i].dx, iy = pt[i].dy;
                const double fx = px / cell, fy = py / cell;
                const int cx = floorToInt(fx), cy = floorToInt(fy);
                const bool inside = cx >= 0 && cy >= 0 && cx < nx && cy < ny;
                const int x0 = std::clamp(cx, 0, nx - 1), y0 = std::clamp(cy, 0, ny - 1);
                const int xa = std::max(0, x0 - 1), xb = std::min(nx - 1, x0 + 1), ya = std::max(0, y0 - 1), yb = std::min(ny - 1, y0 + 1);
                // The gaps (px) the nearest opposing moving / resting pixels must close before they can
                // stop i; the moving one starts at the unseen points' (the block's edge).
                const double minFrac = inside ? std::min({fx - cx, cx + 1 - fx, fy - cy, cy + 1 - fy}) : 0.0;
                double gapMoving = cell * (kRing + minFrac) - r, gapResting = std::numeric_limits<double>::infinity();
                // Whether an opposing point of the list from `j` stops i; else each lowers `gap`.
                auto visit = [&](int j, double& gap) {
                    for (; j >= 0; j = next[j]) {
                        const Moving& q = pt[j];
                        if (q.dx * ix + q.dy * iy >= 0) continue;  // j == i too
                        const double ex = q.x - px, ey = q.y - py;
                        const double dd = ex * ex + ey * ey, along = ex * ix + ey * iy;
                        if (dd <= r2 && along < 0) return true;
                        if (along < gap && dd < (gap + r) * (gap + r)) gap = std::max(along, std::sqrt(dd) - r);
                    }
                    return false;
                };
                auto scan = [&] {  // the 3×3 cells around i's
                    for (int y = ya; y <= yb; ++y)
                        for (int x = xa; x <= xb; ++x) {
                            const size_t c = static_cast<size_t>(y) * nx + x;
                            if (visit(headMoving[c], gapMoving) || visit(headResting[c], gapResting)) return true;
                        }
                    return false;
                };
                if ((stop[i] = scan()) || !inside) continue;
                // Limited by the unseen points: look one ring of cells further (up to kRing).
                int ring = 1;
                for (; ring < kRing && gapMoving >= cell * (ring + minFrac) - r; ++ring) {
                    const int d = ring + 1;
                    auto visitCell = [&](int x, int y) {
                        const size_t c = static_cast<size_t>(y) * nx + x;
                        visit(headMoving[c], gapMoving);
                        visit(headResting[c], gapResting);
                    };
                    const int xl = std::max(0, x0 - d), xr = std::min(nx - 1, x0 + d);
                    for (const int y : {y0 - d, y0 + d})  // the ring's top and bottom rows
                        if (y >= 0 && y < ny)
                            for (int x = xl; x <= xr; ++x) visitCell(x, y);
                    for (int y = std::max(0, y0 - d + 1); y <= std::min(ny - 1, y0 + d - 1); ++y) {  // its sides
                        if (x0 - d >= 0) visitCell(x0 - d, y);
                        if (x0 + d < nx) visitCell(x0 + d, y);
                    }
                }
                gapMoving = std::min(gapMoving, cell * (ring + minFrac) - r);
                // Safe for the steps m with gap − m·speed > 0.
                const double m = std::min((gapMoving - slack) / closing, (gapResting - slack) / resting);
                if (m > 1) wake[i] = it + static_cast<int>(std::ceil(std::min(m, 1e6)));  // the first step that may not be safe
            }
        };
        const size_t count = moving.size();
        const int threads = count < 20000 ? 1 : std::clamp(p.threads, 1, 8);
        std::vector<std::thread> pool;
        for (int t = 1; t < threads; ++t) pool.emplace_back(test, count * t / threads, count * (t + 1) / threads);
        test(0, count / threads);
        for (std::thread& th : pool) th.join();
        for (int i : moving) headMoving[cellOf[i]] = -1;
        still.clear();
        for (int i : moving) {
            bool rests = stop[i];
            if (!rests && travelled[i] + p.step > maxTravel) rests = (wandered[i] = 1) != 0;
            if (rests) {  // into the resting list of its cell, for good
                next[i] = headResting[cellOf[i]];
                headResting[cellOf[i]] = i;
                continue;
            }
            pt[i].x += p.step * pt[i].dx;
            pt[i].y += p.step * pt[i].dy;
            travelled[i] += p.step;
            still.push_back(i);
        }
        moving.swap(still);
        if ((it & 15) == 0) reportProgress(progress, 1.0 - static_cast<double>(moving.size()) / std::max(1, n), "clustering");
    }
    for (int i = 0; i < n; ++i) pos[i] = Vec2(pt[i].x, pt[i].y);
    return it;
}

// The centre of the ink across the line through `p` along `axis` (unit): the darkness-weighted mean of
// bilinear samples every half pixel over ±(radius + 2) px. The contracted pixels of an axis-aligned line
// stop on a half-pixel lattice (both bands start on pixel centres and move in lockstep), up to 0.25 px
// off its centre; the darkness of an area-sampled line is symmetric about its centre, so its mean is the
// centre. Returns the shift along `axis`, or 0 when the profile is not one line's (ink at the window's
// ends: a junction, a neighbouring line) or the shift exceeds `limit`.
double centreShift(const cv::Mat& dark, const Vec2& p, const Vec2& axis, double radius, double limit)
{
    const int half = static_cast<int>(std::ceil(2 * (radius + 2)));
    double sum = 0, moment = 0, peak = 0, ends = 0;
    for (int k = -half; k <= half; ++k) {
        const double s = 0.5 * k;
        const double x = p.x() + s * axis.x() - 0.5, y = p.y() + s * axis.y() - 0.5;  // pixel centres at +0.5
        const int x0 = floorToInt(x), y0 = floorToInt(y);
        if (x0 < 0 || y0 < 0 || x0 + 1 >= dark.cols || y0 + 1 >= dark.rows) return 0;
        const double fx = x - x0, fy = y - y0;
        const float* r0 = dark.ptr<float>(y0);
        const float* r1 = dark.ptr<float>(y0 + 1);
        const double v = (1 - fy) * ((1 - fx) * r0[x0] + fx * r0[x0 + 1]) + fy * ((1 - fx) * r1[x0] + fx * r1[x0 + 1]);
        sum += v;
        moment += s * v;
        peak = std::max(peak, v);
        if (std::abs(k) >= half - 1) ends = std::max(ends, v);
    }
    if (sum <= 0 || ends > 0.05 * peak) return 0;
    const double shift = moment / sum;
    return std::abs(shift) <= limit ? shift : 0;
}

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
    std::vector<double> travelled(n, 0.0);
    Grid grid(std::max(p.neighbourhood, 1e-3), gray.cols, gray.rows);
    const double r2 = p.neighbourhood * p.neighbourhood;
    if (p.method == ClusteringMethod::Rays) {
        out.iterations = 1;
        // Each moving pixel of the image grid, by pixel.
        std::vector<int> owner(static_cast<size_t>(gray.rows) * gray.cols, -1);
        for (int i = 0; i < n; ++i) owner[static_cast<size_t>(pos[i].y()) * gray.cols + static_cast<size_t>(pos[i].x())] = i;
        // Walk each pixel's ray in half-pixel steps over the 3×3 pixels around it. A pixel j of the opposing
        // band (∇_i·∇_j < 0) ahead, moving along its own direction until it stops at T_j, has travelled
        // past p_i at t = (p_j − p_i)·d_i / (1 − d_i·d_j) (half the distance when they face each other)
        // or, when that is after T_j, once p_i reaches j's resting place; the stopping rule counts it
        // when it is then within the neighbourhood. p_i stops at the first such t; the walk ends once no
        // pixel further on can come sooner. None within the largest travel: an outlier (it never meets
        // an opposing band). The stops depend on each other (the inner rows of two bands meet first and
        // the outer rows pass them at rest): a few rounds, each from the last round's T.
        const double reach2 = p.neighbourhood * p.neighbourhood;
        std::vector<double> rest(n, std::numeric_limits<double>::infinity()), best(n);
        auto walk = [&](int begin, int end) {
            for (int i = begin; i < end; ++i) {
                const Vec2 o = pos[i], d = dir[i];
                double b = maxTravel + 1e-9;
                for (double s = 0; b >= 0 && s <= 2 * b + 2; s += 0.5) {
                    const int qx = floorToInt(o.x() + s * d.x()), qy = floorToInt(o.y() + s * d.y());
                    if (qx < -1 || qy < -1 || qx > gray.cols || qy > gray.rows) break;
                    for (int y = std::max(0, qy - 1); y <= std::min(gray.rows - 1, qy + 1); ++y)
                        for (int x = std::max(0, qx - 1); x <= std::min(gray.cols - 1, qx + 1); ++x) {
                            const int j = owner[static_cast<size_t>(y) * gray.cols + x];
                            if (j < 0 || j == i) continue;
                            const double facing = d.dot(dir[j]);
                            if (facing >= 0) continue;
                            const Vec2 rel = pos[j] - o;
                            const double along = rel.dot(d);
                            if (along <= 0) {  // already past p_i: the rule stops it before it moves
                                if (s == 0 && rel.squaredNorm() <= reach2) b = -1;
                                continue;
                            }
                            double t = along / (1 - facing);
                            Vec2 at = rel + t * (dir[j] - d);  // p_j − p_i when they pass
                            if (t > rest[j]) {  // j is at rest by then: p_i passes its resting place
                                const Vec2 still = rel + rest[j] * dir[j];
                                t = std::max(rest[j], still.dot(d));
                                at = still - t * d;
                            }
                            if (t < b && at.squaredNorm() <= reach2 + 1e-9) b = t;
                        }
                }
                best[i] = b;
            }
        };
        const int threads = std::clamp(p.threads, 1, 8);
        for (int round = 0; round < p.rayRounds; ++round) {
            if (threads == 1 || n < 20000) {
                walk(0, n);
            } else {
                std::vector<std::thread> pool;
                for (int t = 1; t < threads; ++t) pool.emplace_back(walk, static_cast<int>(static_cast<long>(n) * t / threads), static_cast<int>(static_cast<long>(n) * (t + 1) / threads));
                walk(0, n / threads);
                for (std::thread& th : pool) th.join();
            }
            for (int i = 0; i < n; ++i) rest[i] = best[i] > maxTravel ? std::numeric_limits<double>::infinity() : std::max(0.0, best[i]);
        }
        for (int i = 0; i < n; ++i) {
            if (best[i] > maxTravel) wandered[i] = 1;
            else if (best[i] > 0) travelled[i] = best[i];  // else it never moved: dropped below
        }
        for (int i = 0; i < n; ++i) pos[i] += travelled[i] * dir[i];
        reportProgress(progress, 1.0, "clustering");
    } else {
        out.iterations = simulate(pos, dir, travelled, wandered, gray.cols, gray.rows, maxTravel, p, progress);
    }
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
    std::vector<int> kept;
    for (int i = 0; i < n; ++i)
        if (travelled[i] > 0 && !wandered[i] && neighbours[i] >= 2) kept.push_back(i);
    // Each kept pixel's line axis (its gradient direction, signed to agree within a merged point).
    std::vector<Vec2> axes;
    if (p.mergeCell <= 0) {
        for (int i : kept) {
            out.points.push_back(pos[i]);
            out.radius.push_back(conservative[i]);
            axes.push_back(dir[i]);
        }
    } else {
        // Pixels ending in the same cell become one point: ordered by cell (row-major), then merged.
        const long cols = static_cast<long>(std::ceil(gray.cols / p.mergeCell)) + 2;
        std::vector<std::pair<long, int>> byCell;
        byCell.reserve(kept.size());
        long lowest = 0;
        for (int i : kept) {
            const long cx = std::clamp(static_cast<long>(floorToInt(pos[i].x() / p.mergeCell)), -1L, cols - 2) + 1;
            const long cy = static_cast<long>(floorToInt(pos[i].y() / p.mergeCell)) + 1;
            byCell.emplace_back(cy * cols + cx, i);
            lowest = std::min(lowest, cy * cols + cx);
        }
        // Sorted as (cell, index) pairs packed into one integer each: the same order, compared as integers.
        std::vector<uint64_t> packed(byCell.size());
        for (size_t k = 0; k < byCell.size(); ++k) packed[k] = (static_cast<uint64_t>(byCell[k].first - lowest) << 32) | static_cast<uint32_t>(byCell[k].second);
        std::sort(packed.begin(), packed.end());
        for (size_t k = 0; k < byCell.size(); ++k) byCell[k] = {static_cast<long>(packed[k] >> 32) + lowest, static_cast<int>(packed[k] & 0xffffffffu)};
        for (size_t a = 0; a < byCell.size();) {
            size_t b = a;
            Vec2 sum(0, 0), axis(0, 0);
            double r = 0;
            const Vec2 first = dir[byCell[a].second];
            for (; b < byCell.size() && byCell[b].first == byCell[a].first; ++b) {
                const int i = byCell[b].second;
                sum += pos[i];
                axis += dir[i].dot(first) < 0 ? Vec2(-dir[i]) : dir[i];
                r = std::max(r, conservative[i]);
            }
            out.points.push_back(sum / static_cast<double>(b - a));
            out.radius.push_back(r);
            out.weight.push_back(static_cast<int>(b - a));
            axes.push_back(axis.norm() > 1e-9 ? Vec2(axis.normalized()) : first);
            a = b;
        }
    }
    if (p.centreRefinement > 0) {
        cv::Mat dark;
        gray.convertTo(dark, CV_32F, -1.0, 1.0);
        for (size_t k = 0; k < out.points.size(); ++k) out.points[k] += centreShift(dark, out.points[k], axes[k], out.radius[k], p.centreRefinement) * axes[k];
    }
    return out;
}

}  // namespace toonalgo
