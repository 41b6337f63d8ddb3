#include "toonalgo/render/render.h"

#include "toonalgo/core/atomic_file.h"
#include "toonalgo/core/bounds.h"
#include "toonalgo/core/error.h"
#include "toonalgo/core/png_codec.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>

namespace toonalgo {

cv::Size outputSize(const StrokeGraph& g, double scale)
{
    if (!(scale > 0) || !std::isfinite(scale)) throw Error("render scale must be a positive number");
    double w = g.canvasWidth, h = g.canvasHeight;
    if (!(w > 0 && h > 0)) {
        const Box2 b = graphBounds(g);
        w = b.empty() ? 1.0 : std::max(1.0, b.max.x());
        h = b.empty() ? 1.0 : std::max(1.0, b.max.y());
    }
    return {std::max(1, static_cast<int>(std::ceil(w * scale - 1e-9))), std::max(1, static_cast<int>(std::ceil(h * scale - 1e-9)))};
}

namespace {

// A filled area (a closed stroke with a "fill" property, vectorize/filled_areas.h): its boundary and
// the holes that name it ("hole-of"), filled even-odd, anti-aliased (16× sub-pixel vertices).
void fillArea(Raster& raster, const StrokeGraph& g, const Stroke& s, double scale, const Rgba& color)
{
    std::vector<std::vector<cv::Point>> rings;
    auto ring = [&](const Stroke& r) {
        rings.emplace_back();
        for (const Vec2& p : r.points) rings.back().emplace_back(static_cast<int>(std::lround((p.x() * scale - 0.5) * 16)), static_cast<int>(std::lround((p.y() * scale - 0.5) * 16)));
    };
    ring(s);
    const std::string id = std::to_string(s.id);
    for (const Stroke& h : g.strokes()) {
        const auto it = h.properties.find("hole-of");
        if (h.closed && it != h.properties.end() && it->second == id) ring(h);
    }
    cv::Mat mask = cv::Mat::zeros(raster.height(), raster.width(), CV_8U), coverage;
    cv::fillPoly(mask, rings, cv::Scalar(255), cv::LINE_AA, 4);
    mask.convertTo(coverage, CV_32F, 1.0 / 255.0);
    raster.fillCoverage(coverage, color);
}

}  // namespace

void drawGraph(Raster& raster, const StrokeGraph& g, const RenderOptions& opt, const Rgba* tint)
{
    std::vector<Vec2> pts;
    std::vector<double> radii;
    for (const Stroke& s : g.strokes()) {
        if (const auto fill = s.properties.find("fill"); s.closed && fill != s.properties.end()) {
            if (fill->second == "none") continue;  // a hole, filled with its area
            Rgba c = tint ? *tint : opt.colorMode == ColorMode::StrokeColor ? parseColor(fill->second).value_or(opt.ink) : opt.ink;
            c.a *= opt.opacity;
            fillArea(raster, g, s, opt.scale, c);
            continue;
        }
        Rgba c = opt.ink;
        if (tint) c = *tint;
        else if (opt.colorMode == ColorMode::StrokeColor && !s.color.empty()) c = parseColor(s.color).value_or(opt.ink);
        else if (opt.colorMode == ColorMode::Label) c = s.label.empty() ? Rgba{0.6, 0.6, 0.6, 1} : labelColor(s.label);
        c.a *= opt.opacity;
        pts.clear();
        radii.clear();
        for (int i = 0; i < s.size(); ++i) {
            pts.push_back(s.points[i] * opt.scale);
            radii.push_back(0.5 * s.width[i] * opt.scale * opt.widthScale);
        }
        raster.drawStroke(pts, radii, s.closed, c);
    }
    if (opt.showNodes && !tint) drawNodes(raster, g, opt);
}

void drawNodes(Raster& raster, const StrokeGraph& g, const RenderOptions& opt)
{
    for (const Node& n : g.nodes()) {
        const Vec2 p = n.pos * opt.scale;
        raster.drawDisc(p, opt.nodeRadiusPx, valenceColor(n.valence()));
        if (n.salient) raster.drawRing(p, opt.nodeRadiusPx + 2, 1.2, {0.1, 0.1, 0.1, 1});
    }
}

Raster renderGraph(const StrokeGraph& g, const RenderOptions& opt)
{
    const cv::Size size = outputSize(g, opt.scale);
    Raster raster(size.width, size.height, opt.background);
    drawGraph(raster, g, opt);
    return raster;
}

Raster renderOnionSkin(const std::vector<StrokeGraph>& frames, int current, const RenderOptions& opt, double falloff, int range)
{
    if (frames.empty()) throw Error("onion skin needs at least one frame");
    if (current < 0 || current >= static_cast<int>(frames.size())) throw Error("onion skin: current frame out of range");
    const cv::Size size = outputSize(frames[current], opt.scale);
    Raster raster(size.width, size.height, opt.background);
    // Farthest first so that nearer frames sit on top.
    for (int d = range; d >= 1; --d) {
        const double alpha = std::pow(falloff, d);
        for (int f : {current - d, current + d}) {
            if (f < 0 || f >= static_cast<int>(frames.size())) continue;
            const Rgba tint = f < current ? Rgba{0.85, 0.15, 0.15, alpha} : Rgba{0.1, 0.6, 0.2, alpha};
            drawGraph(raster, frames[f], opt, &tint);
        }
    }
    drawGraph(raster, frames[current], opt);
    return raster;
}

Raster contactSheet(const std::vector<Raster>& tiles, const std::vector<std::string>& captions, int columns, const Rgba& bg)
{
    if (tiles.empty()) throw Error("contact sheet needs at least one image");
    columns = std::clamp(columns, 1, static_cast<int>(tiles.size()));
    const int tw = tiles[0].width(), th = tiles[0].height();
    const int margin = 8, captionH = 20;
    const int rows = (static_cast<int>(tiles.size()) + columns - 1) / columns;
    Raster sheet(columns * (tw + margin) + margin, rows * (th + margin + captionH) + margin, bg);
    for (size_t i = 0; i < tiles.size(); ++i) {
        if (tiles[i].width() != tw || tiles[i].height() != th) throw Error("contact sheet images differ in size");
        const int col = static_cast<int>(i) % columns, row = static_cast<int>(i) / columns;
        const int x = margin + col * (tw + margin), y = margin + row * (th + margin + captionH);
        sheet.blit(tiles[i], x, y);
        if (i < captions.size())
            sheet.drawText(captions[i], Vec2(x, y + th + captionH - 5), 13, {0.2, 0.2, 0.2, 1});
    }
    return sheet;
}

void writePng(const std::string& path, const Raster& raster) { writePng(path, raster.toBgra8()); }

void writePng(const std::string& path, const cv::Mat& image)
{
    std::string bytes;
    try {
        bytes = encodePng(image);
    } catch (const Error& e) {
        throw Error(path + ": " + e.what());
    }
    writeFileAtomically(path, bytes);
}

}  // namespace toonalgo
