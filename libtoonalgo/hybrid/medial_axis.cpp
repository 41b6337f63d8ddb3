// The medial axis of an ink mask from the Voronoi diagram of its boundary pixels (seed 3.4.2, Fig. 3.12).
#include "toonalgo/hybrid/medial_axis.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <unordered_map>

namespace toonalgo {

MedialAxis medialAxis(const cv::Mat& mask)
{
    MedialAxis axis;
    if (mask.empty() || cv::countNonZero(mask) == 0) return axis;
    cv::Mat ink = mask != 0;
    std::vector<std::vector<cv::Point>> contours;
    cv::findContours(ink.clone(), contours, cv::RETR_LIST, cv::CHAIN_APPROX_NONE);
    // Sites: contour pixel centres, smoothed along the contour so a staircase edge does not sprout a spur at
    // every step; duplicates (a one-pixel-thin part is walked twice) kept once.
    std::vector<cv::Point2f> sites;
    std::map<std::pair<long, long>, int> seen;
    for (const auto& c : contours) {
        const int n = static_cast<int>(c.size());
        for (int k = 0; k < n; ++k) {
            const cv::Point& a = c[(k + n - 1) % n];
            const cv::Point& b = c[k];
            const cv::Point& d = c[(k + 1) % n];
            const cv::Point2f p(0.25f * (a.x + 2 * b.x + d.x) + 0.5f, 0.25f * (a.y + 2 * b.y + d.y) + 0.5f);
            const std::pair<long, long> key(std::lround(p.x * 1000), std::lround(p.y * 1000));
            if (seen.emplace(key, static_cast<int>(sites.size())).second) sites.push_back(p);
        }
    }
    if (sites.size() < 3) {
        // A dot or a sliver: one ball at the ink's centre.
        const cv::Moments m = cv::moments(ink, true);
        if (m.m00 > 0) axis.balls.push_back({Vec2(m.m10 / m.m00 + 0.5, m.m01 / m.m00 + 0.5), std::sqrt(m.m00 / M_PI)});
        return axis;
    }
    cv::Subdiv2D subdiv(cv::Rect(-2, -2, mask.cols + 4, mask.rows + 4));
    subdiv.insert(sites);
    std::vector<cv::Vec6f> triangles;
    subdiv.getTriangleList(triangles);
    // Triangles by their site indices (getTriangleList gives coordinates; the outer virtual vertices are
    // dropped by the rectangle test there).
    auto siteOf = [&](float x, float y) {
        const auto it = seen.find({std::lround(x * 1000), std::lround(y * 1000)});
        return it == seen.end() ? -1 : it->second;
    };
    std::unordered_map<long long, int> edgeOwner;  // sorted site pair → first inner ball on it
    const long long siteCount = static_cast<long long>(sites.size());
    for (const cv::Vec6f& t : triangles) {
        const int v[3] = {siteOf(t[0], t[1]), siteOf(t[2], t[3]), siteOf(t[4], t[5])};
        if (v[0] < 0 || v[1] < 0 || v[2] < 0) continue;
        const Vec2 a(t[0], t[1]), b(t[2], t[3]), c(t[4], t[5]);
        // Circumcentre.
        const Vec2 ab = b - a, ac = c - a;
        const double d = 2 * (ab.x() * ac.y() - ab.y() * ac.x());
        if (std::abs(d) < 1e-9) continue;
        const Vec2 o = a + Vec2(ac.y() * ab.squaredNorm() - ab.y() * ac.squaredNorm(), ab.x() * ac.squaredNorm() - ac.x() * ab.squaredNorm()) / d;
        const int ox = static_cast<int>(std::floor(o.x())), oy = static_cast<int>(std::floor(o.y()));
        if (ox < 0 || oy < 0 || ox >= ink.cols || oy >= ink.rows || !ink.at<uchar>(oy, ox)) continue;
        const int ball = static_cast<int>(axis.balls.size());
        axis.balls.push_back({o, (o - a).norm() + 0.5});
        for (int k = 0; k < 3; ++k) {
            const long long lo = std::min(v[k], v[(k + 1) % 3]), hi = std::max(v[k], v[(k + 1) % 3]);
            const auto [it, fresh] = edgeOwner.emplace(lo * siteCount + hi, ball);
            if (!fresh) axis.edges.emplace_back(it->second, ball);
        }
    }
    return axis;
}

}  // namespace toonalgo
