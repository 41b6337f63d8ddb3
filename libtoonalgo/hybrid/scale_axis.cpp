// The scale axis (Giesen et al. 2009) of a medial axis, and its strokes (seed 3.4.2, Fig. 3.11 c–d).
#include "toonalgo/core/build_nodes.h"
#include "toonalgo/hybrid/medial_axis.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <queue>
#include <set>

namespace toonalgo {
namespace {

// Ball centres bucketed on a square grid, for "which grown discs hold this point".
class BallGrid {
public:
    BallGrid(const std::vector<MedialBall>& balls, double scale) : balls_(balls), scale_(scale)
    {
        double rmax = 0;
        for (const MedialBall& b : balls) {
            rmax = std::max(rmax, b.radius);
            lo_ = lo_.cwiseMin(b.centre), hi_ = hi_.cwiseMax(b.centre);
        }
        reach_ = scale * rmax;
        cell_ = std::max(2.0, reach_ / 3);
        cols_ = static_cast<int>((hi_.x() - lo_.x()) / cell_) + 1;
        rows_ = static_cast<int>((hi_.y() - lo_.y()) / cell_) + 1;
        cells_.resize(static_cast<size_t>(cols_) * rows_);
        for (int i = 0; i < static_cast<int>(balls.size()); ++i) cells_[cellOf(balls[i].centre)].push_back(i);
    }
    void remove(int i)
    {
        auto& c = cells_[cellOf(balls_[i].centre)];
        c.erase(std::find(c.begin(), c.end(), i));
    }
    // Some ball other than `self` whose grown disc holds q, or −1; `hint` is tried first.
    int holder(const Vec2& q, int self, int hint) const
    {
        if (hint >= 0 && inside(q, hint)) return hint;
        const int x0 = std::max(0, static_cast<int>((q.x() - reach_ - lo_.x()) / cell_));
        const int x1 = std::min(cols_ - 1, static_cast<int>((q.x() + reach_ - lo_.x()) / cell_));
        const int y0 = std::max(0, static_cast<int>((q.y() - reach_ - lo_.y()) / cell_));
        const int y1 = std::min(rows_ - 1, static_cast<int>((q.y() + reach_ - lo_.y()) / cell_));
        for (int y = y0; y <= y1; ++y)
            for (int x = x0; x <= x1; ++x)
                for (int j : cells_[static_cast<size_t>(y) * cols_ + x])
                    if (j != self && inside(q, j)) return j;
        return -1;
    }

private:
    bool inside(const Vec2& q, int j) const
    {
        const double r = scale_ * balls_[j].radius;
        return (q - balls_[j].centre).squaredNorm() <= r * r * (1 + 1e-9);
    }
    size_t cellOf(const Vec2& p) const
    {
        const int x = std::clamp(static_cast<int>((p.x() - lo_.x()) / cell_), 0, cols_ - 1);
        const int y = std::clamp(static_cast<int>((p.y() - lo_.y()) / cell_), 0, rows_ - 1);
        return static_cast<size_t>(y) * cols_ + x;
    }
    const std::vector<MedialBall>& balls_;
    double scale_, reach_ = 0, cell_ = 1;
    Vec2 lo_{1e300, 1e300}, hi_{-1e300, -1e300};
    int cols_ = 1, rows_ = 1;
    std::vector<std::vector<int>> cells_;
};

std::vector<std::vector<int>> neighbours(const MedialAxis& axis)
{
    std::vector<std::set<int>> sets(axis.balls.size());
    for (const auto& [a, b] : axis.edges)
        if (a != b) sets[a].insert(b), sets[b].insert(a);
    std::vector<std::vector<int>> out(axis.balls.size());
    for (size_t i = 0; i < sets.size(); ++i) out[i].assign(sets[i].begin(), sets[i].end());
    return out;
}

// Douglas–Peucker on chain[first..last]: indices of the vertices kept (first and last always).
void simplify(const std::vector<Vec2>& p, int first, int last, double tolerance, std::vector<int>& kept)
{
    double worst = -1;
    int at = -1;
    const Vec2 ab = p[last] - p[first];
    const double len = ab.norm();
    for (int k = first + 1; k < last; ++k) {
        const Vec2 ap = p[k] - p[first];
        const double d = len > 1e-12 ? std::abs(ab.x() * ap.y() - ab.y() * ap.x()) / len : ap.norm();
        if (d > worst) worst = d, at = k;
    }
    if (at >= 0 && worst > tolerance) {
        simplify(p, first, at, tolerance, kept);
        simplify(p, at, last, tolerance, kept);
    } else {
        kept.push_back(last);
    }
}

Stroke strokeOf(const std::vector<MedialBall>& balls, const std::vector<int>& chain, bool closed, double tolerance)
{
    std::vector<Vec2> p;
    for (int b : chain) p.push_back(balls[b].centre);
    std::vector<int> kept{0};
    if (p.size() > 1) simplify(p, 0, static_cast<int>(p.size()) - 1, tolerance, kept);
    Stroke s;
    s.closed = closed;
    for (size_t k = 0; k < kept.size(); ++k) {
        // Full width: the median 2r of the chain's balls halfway to the neighbouring kept vertices.
        const int lo = k == 0 ? kept[k] : (kept[k - 1] + kept[k]) / 2;
        const int hi = k + 1 == kept.size() ? kept[k] : (kept[k] + kept[k + 1] + 1) / 2;
        std::vector<double> r;
        for (int i = lo; i <= hi; ++i) r.push_back(balls[chain[i]].radius);
        std::nth_element(r.begin(), r.begin() + r.size() / 2, r.end());
        s.points.push_back(p[kept[k]]);
        s.width.push_back(2 * r[r.size() / 2]);
    }
    if (closed && s.points.size() > 1 && (s.points.front() - s.points.back()).norm() < 1e-9) s.points.pop_back(), s.width.pop_back();
    return s;
}

double chainLength(const std::vector<MedialBall>& balls, const std::vector<int>& chain)
{
    double len = 0;
    for (size_t k = 1; k < chain.size(); ++k) len += (balls[chain[k]].centre - balls[chain[k - 1]].centre).norm();
    return len;
}

}  // namespace

std::vector<char> scaleAxisKeep(const MedialAxis& axis, double scale)
{
    const int n = static_cast<int>(axis.balls.size());
    std::vector<char> keep(n, 1);
    if (scale <= 1.0 || n < 2) return keep;
    const std::vector<std::vector<int>> adj = neighbours(axis);
    std::vector<int> degree(n);
    for (int i = 0; i < n; ++i) degree[i] = static_cast<int>(adj[i].size());
    BallGrid grid(axis.balls, scale);
    // Leaves, smallest ball first: a leaf whose grown disc the other grown discs cover is not medial in the
    // grown shape (Giesen et al. 2009) and goes; its neighbour may become a leaf in turn. Removal only
    // shrinks the union, so a leaf that stays once stays for good.
    using Item = std::pair<double, int>;
    std::priority_queue<Item, std::vector<Item>, std::greater<>> leaves;
    for (int i = 0; i < n; ++i)
        if (degree[i] <= 1) leaves.push({axis.balls[i].radius, i});
    constexpr int kSamples = 32;
    std::vector<char> tried(n, 0);
    while (!leaves.empty()) {
        const int i = leaves.top().second;
        leaves.pop();
        if (!keep[i] || tried[i]) continue;
        tried[i] = 1;
        const MedialBall& b = axis.balls[i];
        bool covered = true;
        int hint = -1;
        for (int k = 0; k < kSamples && covered; ++k) {
            const double a = 2 * M_PI * k / kSamples;
            hint = grid.holder(b.centre + scale * b.radius * Vec2(std::cos(a), std::sin(a)), i, hint);
            covered = hint >= 0;
        }
        if (!covered) continue;
        keep[i] = 0;
        grid.remove(i);
        for (int j : adj[i])
            if (keep[j] && --degree[j] <= 1) leaves.push({axis.balls[j].radius, j});
    }
    return keep;
}

StrokeGraph centerlinesFromAxis(const MedialAxis& axis, const std::vector<char>& keep, cv::Size canvas, const ScaleAxisParams& params)
{
    const int n = static_cast<int>(axis.balls.size());
    std::vector<std::vector<int>> adj = neighbours(axis);
    for (int i = 0; i < n; ++i) {
        if (!keep[i]) adj[i].clear();
        adj[i].erase(std::remove_if(adj[i].begin(), adj[i].end(), [&](int j) { return !keep[j]; }), adj[i].end());
    }
    // Chains between balls of degree ≠ 2 (ends, junctions), then the cycles left (loops with no junction).
    std::set<std::pair<int, int>> used;
    auto take = [&](int a, int b) { return used.insert({std::min(a, b), std::max(a, b)}).second; };
    std::vector<std::pair<std::vector<int>, bool>> chains;  // balls, closed
    for (int i = 0; i < n; ++i) {
        if (!keep[i] || adj[i].size() == 2) continue;
        if (adj[i].empty()) {
            chains.push_back({{i}, false});
            continue;
        }
        for (int j : adj[i]) {
            if (!take(i, j)) continue;
            std::vector<int> chain{i, j};
            int prev = i, at = j;
            while (adj[at].size() == 2) {
                const int next = adj[at][0] == prev ? adj[at][1] : adj[at][0];
                if (!take(at, next)) break;
                chain.push_back(next);
                prev = at, at = next;
            }
            chains.push_back({chain, false});
        }
    }
    for (int i = 0; i < n; ++i) {
        if (!keep[i] || adj[i].size() != 2) continue;
        for (int j : adj[i]) {
            if (!take(i, j)) continue;
            std::vector<int> chain{i, j};
            int prev = i, at = j;
            while (at != i) {
                const int next = adj[at][0] == prev ? adj[at][1] : adj[at][0];
                if (!take(at, next)) break;
                chain.push_back(next);
                prev = at, at = next;
            }
            chains.push_back({chain, true});
        }
    }
    std::vector<Stroke> strokes;
    for (const auto& [chain, closed] : chains) {
        // A piece hanging free at one end or both and shorter than minLength is grain, not a stroke (a lone
        // ball is a dot: kept as a one-segment stroke of its width).
        const bool twig = !closed && (adj[chain.front()].size() <= 1 || adj[chain.back()].size() <= 1);
        if (chain.size() > 1 && twig && chainLength(axis.balls, chain) < params.minLengthPx && !(adj[chain.front()].empty() && adj[chain.back()].empty()))
            continue;
        Stroke s = strokeOf(axis.balls, chain, closed, params.simplifyPx);
        if (s.points.size() == 1) s.points.push_back(s.points.front() + Vec2(1e-3, 0)), s.width.push_back(s.width.front());
        strokes.push_back(std::move(s));
    }
    return graphFromStrokes(std::move(strokes), canvas.width, canvas.height, 1e-6);
}

StrokeGraph centerlinesFromArea(const cv::Mat& rgba, const ScaleAxisParams& params)
{
    cv::Mat mask = inkMask(rgba, params.alphaLevel);
    if (params.closePx > 0)
        cv::morphologyEx(mask, mask, cv::MORPH_CLOSE,
                         cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(2 * params.closePx + 1, 2 * params.closePx + 1)));
    std::vector<std::vector<cv::Point>> contours;
    std::vector<cv::Vec4i> hierarchy;
    cv::findContours(mask.clone(), contours, hierarchy, cv::RETR_CCOMP, cv::CHAIN_APPROX_NONE);
    for (size_t k = 0; k < contours.size(); ++k)
        if (hierarchy[k][3] >= 0 && cv::contourArea(contours[k]) <= params.fillHolesPx)  // a hole
            cv::drawContours(mask, contours, static_cast<int>(k), cv::Scalar(255), cv::FILLED);
    const MedialAxis axis = medialAxis(mask);
    return centerlinesFromAxis(axis, scaleAxisKeep(axis, params.scale), mask.size(), params);
}

}  // namespace toonalgo
