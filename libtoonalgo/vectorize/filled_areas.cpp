// Filled areas next to the centerlines (the lines–areas hybrid of seed 3.4.2, first step).
#include "toonalgo/vectorize/filled_areas.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace toonalgo {
namespace {

double signedArea(const Polyline& p)
{
    double a = 0;
    for (size_t i = 0, n = p.size(); i < n; ++i) {
        const Vec2 &u = p[i], &v = p[(i + 1) % n];
        a += u.x() * v.y() - v.x() * u.y();
    }
    return 0.5 * a;
}

double bilinear(const cv::Mat& gray, double x, double y)  // pixel centres at +0.5
{
    const double fx = std::clamp(x - 0.5, 0.0, gray.cols - 1.0), fy = std::clamp(y - 0.5, 0.0, gray.rows - 1.0);
    const int x0 = static_cast<int>(fx), y0 = static_cast<int>(fy);
    const int x1 = std::min(x0 + 1, gray.cols - 1), y1 = std::min(y0 + 1, gray.rows - 1);
    const double tx = fx - x0, ty = fy - y0;
    auto g = [&](int xx, int yy) { return static_cast<double>(gray.at<uchar>(yy, xx)); };
    return (1 - ty) * ((1 - tx) * g(x0, y0) + tx * g(x1, y0)) + ty * ((1 - tx) * g(x0, y1) + tx * g(x1, y1));
}

// A pixel contour (pixel centres inside the mask) moved onto the ink's edge: along each vertex's outward
// normal to where the gray crosses mid-ink (127.5), or half a pixel out where the ink goes on (a line
// leaving the area); then smoothed twice (¼ ½ ¼) and simplified to 0.1 px.
Polyline refineContour(const std::vector<cv::Point>& c, const cv::Mat& gray, const cv::Mat& mask)
{
    const int n = static_cast<int>(c.size());
    Polyline out;
    if (n < 3) return out;
    for (int i = 0; i < n; ++i) {
        const cv::Point a = c[(i + n - 2) % n], b = c[(i + 2) % n];
        Vec2 t(b.x - a.x, b.y - a.y);
        const Vec2 p(c[i].x + 0.5, c[i].y + 0.5);
        if (t.norm() < 1e-9) {
            out.push_back(p);
            continue;
        }
        t.normalize();
        Vec2 nrm(-t.y(), t.x());
        const cv::Point probe(static_cast<int>(std::floor(p.x() + 1.2 * nrm.x())), static_cast<int>(std::floor(p.y() + 1.2 * nrm.y())));
        if (probe.x >= 0 && probe.y >= 0 && probe.x < mask.cols && probe.y < mask.rows && mask.at<uchar>(probe)) nrm = -nrm;
        double at = 0.5;
        double prev = bilinear(gray, p.x() - nrm.x(), p.y() - nrm.y());
        for (double s = -0.9; s <= 2.5; s += 0.1) {
            const double g = bilinear(gray, p.x() + s * nrm.x(), p.y() + s * nrm.y());
            if (prev < 127.5 && g >= 127.5) {
                at = s - 0.1 * (g - 127.5) / std::max(1e-9, g - prev);
                break;
            }
            prev = g;
        }
        out.push_back(p + at * nrm);
    }
    for (int it = 0; it < 2; ++it) {
        Polyline next(out.size());
        for (int i = 0; i < n; ++i) next[i] = 0.25 * out[(i + n - 1) % n] + 0.5 * out[i] + 0.25 * out[(i + 1) % n];
        out = next;
    }
    std::vector<cv::Point2f> f, g;
    for (const Vec2& q : out) f.emplace_back(static_cast<float>(q.x()), static_cast<float>(q.y()));
    cv::approxPolyDP(f, g, 0.1, true);
    Polyline simple;
    for (const cv::Point2f& q : g) simple.emplace_back(q.x, q.y);
    return simple.size() >= 3 ? simple : out;
}

}  // namespace

AreaSplit separateAreas(const cv::Mat& gray, const AreaParams& p)
{
    AreaSplit out;
    out.lines = gray;
    if (!p.enabled || gray.empty()) return out;
    cv::Mat ink;
    cv::threshold(gray, ink, 127, 255, cv::THRESH_BINARY_INV);
    if (cv::countNonZero(ink) == 0) return out;
    cv::Mat dist;
    cv::distanceTransform(ink, dist, cv::DIST_L2, cv::DIST_MASK_PRECISE);
    // The typical line radius: the median of the ridge (pixels not smaller than any 8-neighbour).
    cv::Mat dilated;
    cv::dilate(dist, dilated, cv::Mat());
    std::vector<float> ridge;
    for (int y = 0; y < dist.rows; ++y) {
        const float* d = dist.ptr<float>(y);
        const float* m = dilated.ptr<float>(y);
        for (int x = 0; x < dist.cols; ++x)
            if (d[x] > 0 && d[x] >= m[x]) ridge.push_back(d[x]);
    }
    std::nth_element(ridge.begin(), ridge.begin() + ridge.size() / 2, ridge.end());
    out.lineRadius = ridge[ridge.size() / 2];
    out.coreRadius = std::max(p.minRadius, p.widthRatio * std::min(out.lineRadius, 0.5 * p.widestLine));
    out.inkDistance = dist;  // until an area is cut out of the lines
    cv::Mat core = dist >= out.coreRadius;
    if (cv::countNonZero(core) == 0) return out;
    // A blot is deeper than its core radius; lines meeting at a small angle (three side by side where a
    // leaf leaves a stem, Tabler's macro at 6 px: 3 line radii) only just reach it. Such cores go.
    cv::Mat labels;
    const int count = cv::connectedComponents(core, labels, 8, CV_32S);
    std::vector<float> deepest(count, 0.f);
    for (int y = 0; y < dist.rows; ++y)
        for (int x = 0; x < dist.cols; ++x)
            if (const int l = labels.at<int>(y, x)) deepest[l] = std::max(deepest[l], dist.at<float>(y, x));
    const double depth = std::min(p.depthRatio * std::min(out.lineRadius, 0.5 * p.widestLine), out.coreRadius + p.coreDepth);
    for (int y = 0; y < dist.rows; ++y)
        for (int x = 0; x < dist.cols; ++x)
            if (const int l = labels.at<int>(y, x); l && deepest[l] < depth) core.at<uchar>(y, x) = 0;
    if (cv::countNonZero(core) == 0) return out;
    out.inkDistance.release();
    // The union of the inscribed disks of the core radius: within that distance of a core pixel.
    cv::Mat notCore = 255 - core, reach;
    cv::distanceTransform(notCore, reach, cv::DIST_L2, cv::DIST_MASK_PRECISE);
    cv::Mat mask = (reach <= out.coreRadius) & ink;
    std::vector<std::vector<cv::Point>> contours;
    std::vector<cv::Vec4i> hierarchy;
    cv::findContours(mask.clone(), contours, hierarchy, cv::RETR_CCOMP, cv::CHAIN_APPROX_NONE);
    for (size_t i = 0; i < contours.size(); ++i) {
        if (hierarchy[i][3] >= 0) continue;  // holes are taken with their outer contour
        FilledArea a;
        a.boundary = refineContour(contours[i], gray, mask);
        if (a.boundary.size() < 3) continue;
        if (signedArea(a.boundary) < 0) std::reverse(a.boundary.begin(), a.boundary.end());
        a.area = signedArea(a.boundary);
        for (int h = hierarchy[i][2]; h >= 0; h = hierarchy[h][0]) {
            Polyline hole = refineContour(contours[h], gray, mask);
            if (hole.size() < 3) continue;
            if (signedArea(hole) > 0) std::reverse(hole.begin(), hole.end());
            a.area += signedArea(hole);
            a.holes.push_back(std::move(hole));
        }
        // The mean ink inside, as the fill colour.
        cv::Mat one = cv::Mat::zeros(gray.size(), CV_8U);
        cv::drawContours(one, contours, static_cast<int>(i), cv::Scalar(255), cv::FILLED, cv::LINE_8, hierarchy, 1);
        const int level = static_cast<int>(std::lround(cv::mean(gray, one & mask)[0]));
        char hex[8];
        std::snprintf(hex, sizeof hex, "#%02x%02x%02x", level, level, level);
        a.color = hex;
        out.areas.push_back(std::move(a));
    }
    // The lines see paper where the areas were, and a 1.5 px rim around them (their anti-aliased edge).
    out.lines = gray.clone();
    out.lines.setTo(255, reach <= out.coreRadius + 1.5);
    return out;
}

bool isAreaStroke(const Stroke& s)
{
    return s.closed && s.properties.count("fill") > 0;
}

void addAreaStrokes(StrokeGraph& g, const std::vector<FilledArea>& areas)
{
    auto add = [&](const Polyline& ring, const std::string& fill, int holeOf) {
        Stroke s;
        s.closed = true;
        s.points = ring;
        s.width.assign(ring.size(), 0.0);
        s.properties["fill"] = fill;
        if (holeOf >= 0) s.properties["hole-of"] = std::to_string(holeOf);
        s.from = s.to = g.addNode(ring.front());
        return g.stroke(g.addStroke(std::move(s))).id;
    };
    for (const FilledArea& a : areas) {
        if (a.boundary.size() < 3) continue;
        const int id = add(a.boundary, a.color, -1);
        for (const Polyline& h : a.holes)
            if (h.size() >= 3) add(h, "none", id);
    }
}

}  // namespace toonalgo
