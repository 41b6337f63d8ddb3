// toonalgo/render/raster.h — an anti-aliased rasterizer for variable-width strokes.
//
// A stroke of per-vertex width is the union of "uneven capsules" (two discs of the vertex radii and
// the tangent lines between them), which gives round joins and caps for free. Every pixel stores the
// signed distance to that union (exact, per-segment closed form), and coverage is the 1-px box filter
// of the edge, clamp(0.5 − d, 0, 1): the same anti-aliasing an analytic area renderer produces along a
// straight edge. Strokes are composited source-over in premultiplied float RGBA.
#pragma once

#include "toonalgo/core/color.h"
#include "toonalgo/core/types.h"

#include <opencv2/core.hpp>
#include <vector>

namespace toonalgo {

class Raster {
public:
    Raster(int width, int height, const Rgba& background);

    int width() const { return pixels_.cols; }
    int height() const { return pixels_.rows; }

    // Points in raster pixels (x right, y down, pixel centres at +0.5); radii in pixels (half widths).
    // closed: the last point connects to the first. Radii below 0.5 px are drawn at 0.5 px with the
    // opacity reduced in proportion (a hairline keeps its weight instead of vanishing).
    void drawStroke(const std::vector<Vec2>& points, const std::vector<double>& radii, bool closed, const Rgba& color);
    void drawDisc(const Vec2& centre, double radius, const Rgba& color);
    void drawRing(const Vec2& centre, double radius, double thickness, const Rgba& color);
    // Copies src into this raster with its top-left corner at (x, y) (clipped).
    void blit(const Raster& src, int x, int y);
    // Composites another raster of the same size on top with extra opacity.
    void composite(const Raster& top, double opacity = 1.0);
    // Composites `color` with a per-pixel coverage (CV_32F in [0, 1], the raster's size), e.g. a mask.
    void fillCoverage(const cv::Mat& coverage, const Rgba& color);
    // Text (OpenCV Hershey font, anti-aliased), for captions on contact sheets.
    void drawText(const std::string& text, const Vec2& baselineLeft, double heightPx, const Rgba& color);

    // 8-bit BGRA (OpenCV's channel order, straight alpha), ready for cv::imencode.
    cv::Mat toBgra8() const;
    // The pixels: CV_32FC4, premultiplied RGBA in [0, 1].
    const cv::Mat& premultiplied() const { return pixels_; }

private:
    void compositeCoverage(const cv::Mat& coverage, const cv::Rect& roi, const Rgba& color);
    cv::Mat pixels_;  // CV_32FC4, premultiplied RGBA
};

}  // namespace toonalgo
