#include "level_preview.h"

#include "toonalgo/core/transform.h"
#include "toonalgo/opentoonz/pli_regions.h"

#include <opencv2/imgproc.hpp>

#include <cmath>
#include <optional>

namespace toonalgo::cli {

namespace {

// A fill style's colour: the palette's solid colour, else light grey; transparent styles: none.
std::optional<Rgba> fillColor(const PliLevel& level, unsigned style)
{
    if (style == 0) return std::nullopt;
    Rgba color{0.8, 0.8, 0.8, 1};
    for (const PliStyle& s : level.styles)
        if (s.id == static_cast<int>(style) && s.hasColor) color = s.color;
    if (color.a <= 0) return std::nullopt;
    return color;
}

}  // namespace

std::vector<SvgArea> levelFrameAreas(const PliLevel& level, const PliFrame& frame)
{
    std::vector<SvgArea> areas;
    for (const PliRegion& r : fillRegions(frame))
        if (const auto c = fillColor(level, r.style)) areas.push_back({r.polygon, formatColor({c->r, c->g, c->b, 1}), c->a, r.holes});
    return areas;
}

void cropToBox(StrokeGraph& g, const Box2& box)
{
    transformGraph(g, Eigen::Affine2d(Eigen::Translation2d(-box.min)), false);
    g.canvasWidth = box.size().x();
    g.canvasHeight = box.size().y();
}

Raster renderLevelFrame(const PliLevel& level, const PliFrame& frame, const RenderOptions& opt, const Box2* crop)
{
    StrokeGraph g = frame.drawing;
    const Vec2 origin = crop ? crop->min : Vec2(0, 0);
    if (crop) cropToBox(g, *crop);
    const cv::Size size = outputSize(g, opt.scale);  // the camera's (or the crop's)
    Raster raster(size.width, size.height, opt.background);
    for (const PliRegion& r : fillRegions(frame)) {
        const auto c = fillColor(level, r.style);
        if (!c) continue;
        const Rgba color = *c;
        constexpr int shift = 4;  // sub-pixel vertex positions for cv::fillPoly
        // The outline and its holes in one fillPoly: crossings are counted over all contours, so the
        // holes stay paper.
        std::vector<std::vector<cv::Point>> contours;
        auto add = [&](const std::vector<Vec2>& polygon) {
            std::vector<cv::Point>& pts = contours.emplace_back();
            for (const Vec2& p : polygon) {
                const Vec2 q = (p - origin) * opt.scale * (1 << shift);
                pts.emplace_back(static_cast<int>(std::lround(q.x())), static_cast<int>(std::lround(q.y())));
            }
        };
        add(r.polygon);
        for (const auto& hole : r.holes) add(hole);
        cv::Mat mask = cv::Mat::zeros(size, CV_8U);
        cv::fillPoly(mask, contours, cv::Scalar(255), cv::LINE_AA, shift);
        cv::Mat coverage;
        mask.convertTo(coverage, CV_32F, 1.0 / 255);
        raster.fillCoverage(coverage, color);
    }
    drawGraph(raster, g, opt);
    return raster;
}

}  // namespace toonalgo::cli
