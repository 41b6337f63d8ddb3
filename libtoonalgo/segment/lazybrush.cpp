// LazyBrush area masks for labelled strokes (seed 5.4; Sýkora, Dingliana, Collins 2009).
#include "toonalgo/segment/lazybrush.h"

#include "toonalgo/core/bounds.h"
#include "toonalgo/core/error.h"
#include "toonalgo/render/render.h"
#include "toonalgo/segment/binary_cut.h"

#include <algorithm>
#include <cmath>

namespace toonalgo {
namespace {

// The strokes of `keep` labels rendered as ink coverage (1 = ink) into a crop of the canvas.
cv::Mat coverage(const StrokeGraph& g, const std::vector<int>& strokes, const LazyBrushParams& p, const cv::Rect& crop)
{
    Raster r(crop.width, crop.height, {1, 1, 1, 0});
    std::vector<Vec2> pts;
    std::vector<double> radii;
    for (int i : strokes) {
        const Stroke& s = g.stroke(i);
        pts.clear();
        radii.clear();
        for (int k = 0; k < s.size(); ++k) {
            pts.push_back(s.points[k] * p.scale - Vec2(crop.x, crop.y));
            radii.push_back(0.5 * std::max(s.width[k], p.strokeWidth) * p.scale);
        }
        r.drawStroke(pts, radii, s.closed, {0, 0, 0, 1});
    }
    std::vector<cv::Mat> ch;
    cv::split(r.premultiplied(), ch);
    return ch[3];  // alpha = coverage
}

}  // namespace

cv::Mat lazyBrushMask(const StrokeGraph& g, const std::string& label, const LazyBrushParams& p)
{
    if (!(p.scale > 0)) throw Error("LazyBrush scale must be positive");
    const cv::Size size = outputSize(g, p.scale);
    cv::Mat mask(size, CV_8U, cv::Scalar(0));
    std::vector<int> fg, bg;
    Box2 box;
    for (int i = 0; i < g.strokeCount(); ++i) {
        const Stroke& s = g.stroke(i);
        if (s.label == label) {
            fg.push_back(i);
            box.add(strokeBounds(s));
        } else if (!s.label.empty()) {
            bg.push_back(i);  // other labels: background soft scribbles (holes)
        }
    }
    if (fg.empty()) return mask;
    // Nothing outside the label's bounding box can be enclosed by it: solve on that crop only, its
    // border being the hard background scribble.
    box.min *= p.scale;
    box.max *= p.scale;
    box.inflate(3);
    const cv::Rect crop = cv::Rect(cv::Point(static_cast<int>(std::floor(box.min.x())), static_cast<int>(std::floor(box.min.y()))),
                                   cv::Point(static_cast<int>(std::ceil(box.max.x())) + 1, static_cast<int>(std::ceil(box.max.y())) + 1)) &
                          cv::Rect(0, 0, size.width, size.height);
    if (crop.width < 3 || crop.height < 3) return mask;

    std::vector<int> all(fg);
    all.insert(all.end(), bg.begin(), bg.end());
    const cv::Mat ink = coverage(g, all, p, crop);        // intensity image: I = 1 − ink
    const cv::Mat fgInk = coverage(g, fg, p, crop);
    const cv::Mat bgInk = bg.empty() ? cv::Mat(crop.size(), CV_32F, cv::Scalar(0)) : coverage(g, bg, p, crop);

    const int w = crop.width, h = crop.height;
    const double K = 2.0 * (w + h);                 // LazyBrush's K
    const double soft = p.softness * K, hard = 1e3 * K * (w + h);
    std::vector<double> source(static_cast<size_t>(w) * h, 0.0), sink(source.size(), 0.0);
    std::vector<CutEdge> edges;
    edges.reserve(source.size() * 2);
    auto id = [w](int x, int y) { return y * w + x; };
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const int i = id(x, y);
            if (fgInk.at<float>(y, x) >= 0.5f) source[i] = soft;  // the label's own strokes want to be inside
            if (bgInk.at<float>(y, x) >= 0.5f) sink[i] = soft;    // other labels' strokes want to be outside
            if (x == 0 || y == 0 || x == w - 1 || y == h - 1) sink[i] = hard;
            // w_pq = 1 + K·I: cheap to cut along dark lines, expensive through empty paper.
            const double Ip = 1.0 - ink.at<float>(y, x);
            if (x + 1 < w) edges.push_back({i, id(x + 1, y), 1.0 + K * std::min(Ip, 1.0 - static_cast<double>(ink.at<float>(y, x + 1)))});
            if (y + 1 < h) edges.push_back({i, id(x, y + 1), 1.0 + K * std::min(Ip, 1.0 - static_cast<double>(ink.at<float>(y + 1, x)))});
        }
    // An enclosed area has no terminal link of its own: it cuts equally cheaply on the inner or outer
    // side of its outline. Boykov–Kolmogorov's search trees are maximal when the flow is, so the area
    // joins the source tree through the unsaturated edges of its strokes, and minCut counts it inside.
    const std::vector<bool> inside = minCut(source, sink, edges);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            if (inside[id(x, y)]) mask.at<uchar>(crop.y + y, crop.x + x) = 255;
    return mask;
}

}  // namespace toonalgo
