#include "toonalgo/render/raster.h"

#include "toonalgo/core/error.h"
#include "toonalgo/core/limits.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace toonalgo {
namespace {

// Signed distance from p to the convex hull of disc(a, ra) ∪ disc(b, rb) — the "uneven capsule"
// (closed form after Quílez). Negative inside.
struct UnevenCapsule {
    Vec2 a, ba, perp;
    double ra, rb, h, cx, cy;
    bool degenerate;  // one disc contains the other: the union is just the bigger disc

    UnevenCapsule(const Vec2& pa, const Vec2& pb, double r0, double r1) : a(pa), ba(pb - pa), ra(r0), rb(r1)
    {
        h = ba.squaredNorm();
        const double bdiff = ra - rb;
        degenerate = h <= bdiff * bdiff + 1e-12;
        perp = Vec2(ba.y(), -ba.x());
        cy = bdiff;
        cx = degenerate ? 0.0 : std::sqrt(h - bdiff * bdiff);
    }
    double distance(const Vec2& p0) const
    {
        const Vec2 p = p0 - a;
        if (degenerate) return std::min(p.norm() - ra, (p - ba).norm() - rb);
        const double qx = std::abs(p.dot(perp)) / h;
        const double qy = p.dot(ba) / h;
        const double k = cx * qy - cy * qx;
        const double m = cx * qx + cy * qy;
        const double n = qx * qx + qy * qy;
        if (k < 0) return std::sqrt(h * n) - ra;
        if (k > cx) return std::sqrt(std::max(0.0, h * (n + 1.0 - 2.0 * qy))) - rb;
        return m - ra;
    }
};

cv::Rect clipRect(const Box2& box, int w, int h)
{
    const int x0 = std::max(0, static_cast<int>(std::floor(box.min.x())));
    const int y0 = std::max(0, static_cast<int>(std::floor(box.min.y())));
    const int x1 = std::min(w, static_cast<int>(std::ceil(box.max.x())) + 1);
    const int y1 = std::min(h, static_cast<int>(std::ceil(box.max.y())) + 1);
    if (x1 <= x0 || y1 <= y0) return {};
    return {x0, y0, x1 - x0, y1 - y0};
}

}  // namespace

Raster::Raster(int width, int height, const Rgba& bg)
{
    if (width <= 0 || height <= 0) throw Error("image size " + std::to_string(width) + "x" + std::to_string(height) + " is out of range");
    checkImageSize(width, height, "raster");
    pixels_.create(height, width, CV_32FC4);
    pixels_.setTo(cv::Scalar(bg.r * bg.a, bg.g * bg.a, bg.b * bg.a, bg.a));
}

void Raster::compositeCoverage(const cv::Mat& coverage, const cv::Rect& roi, const Rgba& c)
{
    const float pr = static_cast<float>(c.r * c.a), pg = static_cast<float>(c.g * c.a),
                pb = static_cast<float>(c.b * c.a), pa = static_cast<float>(c.a);
    for (int y = 0; y < roi.height; ++y) {
        const float* cov = coverage.ptr<float>(y);
        cv::Vec4f* dst = pixels_.ptr<cv::Vec4f>(roi.y + y) + roi.x;
        for (int x = 0; x < roi.width; ++x) {
            const float k = cov[x];
            if (k <= 0) continue;
            const float keep = 1.0f - k * pa;
            dst[x] = cv::Vec4f(pr * k + dst[x][0] * keep, pg * k + dst[x][1] * keep, pb * k + dst[x][2] * keep,
                               pa * k + dst[x][3] * keep);
        }
    }
}

void Raster::drawStroke(const std::vector<Vec2>& points, const std::vector<double>& radii, bool closed, const Rgba& color)
{
    const size_t n = points.size();
    if (n == 0 || radii.size() != n) return;
    // Hairlines: draw at 0.5 px radius, with the opacity the thinner line would have had.
    double maxRadius = 0;
    for (double r : radii) maxRadius = std::max(maxRadius, r);
    if (!(maxRadius > 0)) return;
    Rgba ink = color;
    if (maxRadius < 0.5) ink.a *= maxRadius / 0.5;
    std::vector<double> r(radii);
    for (double& x : r) x = std::max(x, 0.5);

    Box2 box;
    for (size_t i = 0; i < n; ++i) {
        box.add(points[i] - Vec2(r[i] + 1, r[i] + 1));
        box.add(points[i] + Vec2(r[i] + 1, r[i] + 1));
    }
    const cv::Rect roi = clipRect(box, width(), height());
    if (roi.empty()) return;
    cv::Mat dist(roi.height, roi.width, CV_32F, cv::Scalar(std::numeric_limits<float>::max()));

    auto stamp = [&](const UnevenCapsule& cap, const Vec2& pa, const Vec2& pb, double rmax) {
        Box2 sb;
        sb.add(pa);
        sb.add(pb);
        sb.inflate(rmax + 1);
        const cv::Rect sr = clipRect(sb, width(), height()) & roi;
        for (int y = sr.y; y < sr.y + sr.height; ++y) {
            float* row = dist.ptr<float>(y - roi.y);
            for (int x = sr.x; x < sr.x + sr.width; ++x) {
                const double d = cap.distance(Vec2(x + 0.5, y + 0.5));
                float& cell = row[x - roi.x];
                if (d < cell) cell = static_cast<float>(d);
            }
        }
    };
    if (n == 1) stamp(UnevenCapsule(points[0], points[0], r[0], r[0]), points[0], points[0], r[0]);
    const size_t segments = closed ? n : n - 1;
    for (size_t i = 0; i < segments; ++i) {
        const size_t j = (i + 1) % n;
        stamp(UnevenCapsule(points[i], points[j], r[i], r[j]), points[i], points[j], std::max(r[i], r[j]));
    }
    cv::Mat coverage(dist.size(), CV_32F);
    for (int y = 0; y < dist.rows; ++y) {
        const float* d = dist.ptr<float>(y);
        float* c = coverage.ptr<float>(y);
        for (int x = 0; x < dist.cols; ++x) c[x] = std::clamp(0.5f - d[x], 0.0f, 1.0f);
    }
    compositeCoverage(coverage, roi, ink);
}

void Raster::drawDisc(const Vec2& centre, double radius, const Rgba& color)
{
    drawStroke({centre}, {radius}, false, color);
}

void Raster::drawRing(const Vec2& centre, double radius, double thickness, const Rgba& color)
{
    Box2 box;
    box.add(centre);
    box.inflate(radius + thickness + 1);
    const cv::Rect roi = clipRect(box, width(), height());
    if (roi.empty()) return;
    cv::Mat coverage(roi.height, roi.width, CV_32F);
    for (int y = 0; y < roi.height; ++y)
        for (int x = 0; x < roi.width; ++x) {
            const Vec2 p(roi.x + x + 0.5, roi.y + y + 0.5);
            const double d = std::abs((p - centre).norm() - radius) - 0.5 * thickness;
            coverage.at<float>(y, x) = static_cast<float>(std::clamp(0.5 - d, 0.0, 1.0));
        }
    compositeCoverage(coverage, roi, color);
}

void Raster::blit(const Raster& src, int x, int y)
{
    const cv::Rect target = cv::Rect(x, y, src.width(), src.height()) & cv::Rect(0, 0, width(), height());
    if (target.empty()) return;
    src.pixels_(cv::Rect(target.x - x, target.y - y, target.width, target.height)).copyTo(pixels_(target));
}

void Raster::composite(const Raster& top, double opacity)
{
    if (top.width() != width() || top.height() != height()) throw Error("cannot composite rasters of different sizes");
    const float o = static_cast<float>(opacity);
    for (int y = 0; y < height(); ++y) {
        cv::Vec4f* dst = pixels_.ptr<cv::Vec4f>(y);
        const cv::Vec4f* src = top.pixels_.ptr<cv::Vec4f>(y);
        for (int x = 0; x < width(); ++x) {
            const cv::Vec4f s = src[x] * o;
            dst[x] = s + dst[x] * (1.0f - s[3]);
        }
    }
}

void Raster::fillCoverage(const cv::Mat& coverage, const Rgba& color)
{
    if (coverage.size() != pixels_.size() || coverage.type() != CV_32F) throw Error("coverage must match the raster (CV_32F)");
    compositeCoverage(coverage, cv::Rect(0, 0, width(), height()), color);
}

void Raster::drawText(const std::string& text, const Vec2& origin, double heightPx, const Rgba& color)
{
    cv::Mat mask(height(), width(), CV_8U, cv::Scalar(0));
    const double fontScale = heightPx / 22.0;  // FONT_HERSHEY_SIMPLEX is ~22 px tall at scale 1
    cv::putText(mask, text, cv::Point(static_cast<int>(origin.x()), static_cast<int>(origin.y())),
                cv::FONT_HERSHEY_SIMPLEX, fontScale, cv::Scalar(255), std::max(1, static_cast<int>(fontScale * 1.5)),
                cv::LINE_AA);
    cv::Mat coverage;
    mask.convertTo(coverage, CV_32F, 1.0 / 255.0);
    compositeCoverage(coverage, cv::Rect(0, 0, width(), height()), color);
}

cv::Mat Raster::toBgra8() const
{
    cv::Mat out(pixels_.size(), CV_8UC4);
    for (int y = 0; y < pixels_.rows; ++y) {
        const cv::Vec4f* src = pixels_.ptr<cv::Vec4f>(y);
        cv::Vec4b* dst = out.ptr<cv::Vec4b>(y);
        for (int x = 0; x < pixels_.cols; ++x) {
            const float a = src[x][3];
            auto chan = [&](int c) {
                const float v = a > 0 ? src[x][c] / a : 0.0f;
                return static_cast<uchar>(std::lround(std::clamp(v, 0.0f, 1.0f) * 255.0f));
            };
            dst[x] = cv::Vec4b(chan(2), chan(1), chan(0), static_cast<uchar>(std::lround(std::clamp(a, 0.0f, 1.0f) * 255.0f)));
        }
    }
    return out;
}

}  // namespace toonalgo
