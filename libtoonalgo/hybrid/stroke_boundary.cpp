// Boundaries in tangent–normal coordinates and the boundary → thickness flow (seed 3.4.2).
#include "toonalgo/hybrid/stroke_boundary.h"

#include "toonalgo/core/arc_length.h"
#include "toonalgo/core/spatial_index.h"
#include "toonalgo/hybrid/centerline_frame.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>

namespace toonalgo {

cv::Mat inkMask(const cv::Mat& rgba, int alphaLevel)
{
    cv::Mat alpha;
    cv::extractChannel(rgba, alpha, 3);
    cv::Mat mask = alpha >= alphaLevel;
    cv::morphologyEx(mask, mask, cv::MORPH_CLOSE, cv::getStructuringElement(cv::MORPH_RECT, cv::Size(3, 3)));
    return mask;
}

std::vector<std::vector<BoundaryPoint>> anchorBoundary(const std::vector<std::vector<Vec2>>& rings, const StrokeGraph& graph)
{
    std::vector<std::vector<BoundaryPoint>> out;
    if (graph.strokeCount() == 0) return out;
    const StrokeIndex index(graph);
    std::vector<CenterlineFrame> frames;
    std::vector<std::vector<double>> cumulative;
    for (const Stroke& s : graph.strokes()) {
        frames.emplace_back(s);
        cumulative.push_back(cumulativeArcLength(s.points, s.closed && s.size() > 2));
    }
    for (const auto& c : rings) {
        std::vector<BoundaryPoint> ring;
        for (const Vec2& p : c) {
            const NearestHit h = index.nearest(p);
            if (h.stroke < 0) continue;
            const CenterlineFrame::Local l = frames[h.stroke].local(p, arcLengthAt(cumulative[h.stroke], h.segment, h.t), h.segment);
            ring.push_back({p, h.stroke, l.s, l.n, l.tau});
        }
        if (!ring.empty()) out.push_back(std::move(ring));
    }
    return out;
}

std::vector<std::vector<BoundaryPoint>> mapBoundary(const cv::Mat& rgba, const StrokeGraph& graph, const BoundaryParams& params)
{
    if (graph.strokeCount() == 0 || rgba.empty()) return {};
    std::vector<std::vector<cv::Point>> contours;
    cv::findContours(inkMask(rgba, params.alphaLevel), contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE);
    std::vector<std::vector<Vec2>> rings;
    for (const auto& c : contours) {
        // The contour runs through the outermost ink pixels: their outer edge is half a pixel further.
        std::vector<Vec2> ring;
        for (const cv::Point& q : c) ring.emplace_back(q.x + 0.5, q.y + 0.5);
        rings.push_back(std::move(ring));
    }
    return anchorBoundary(rings, graph);
}

std::vector<std::vector<Vec2>> placeBoundary(const std::vector<std::vector<BoundaryPoint>>& boundary, const StrokeGraph& graph,
                                             const StrokeGraph& edited)
{
    std::vector<std::vector<Vec2>> out;
    for (const auto& ring : boundary) {
        std::vector<Vec2> placed;
        for (const BoundaryPoint& b : ring) {
            const int e = edited.findStroke(graph.stroke(b.stroke).id);
            if (e < 0) continue;
            const CenterlineFrame f0(graph.stroke(b.stroke)), f1(edited.stroke(e));
            const double k = f0.length() > 1e-9 ? f1.length() / f0.length() : 1.0;
            const double w0 = f0.at(b.s).width, w1 = f1.at(b.s * k).width;
            placed.push_back(f1.place({b.s * k, b.n * (w0 > 0.05 && w1 > 0 ? w1 / w0 : 1.0), b.tau}));
        }
        out.push_back(std::move(placed));
    }
    return out;
}

StrokeGraph thicknessFromBoundary(const StrokeGraph& graph, const std::vector<std::vector<BoundaryPoint>>& boundary)
{
    StrokeGraph g = graph;
    std::vector<std::vector<const BoundaryPoint*>> byStroke(graph.strokeCount());
    for (const auto& ring : boundary)
        for (const BoundaryPoint& b : ring)
            if (b.tau == 0 || std::abs(b.tau) < 0.5) byStroke[b.stroke].push_back(&b);  // beside the stroke, not past its ends
    for (int k = 0; k < g.strokeCount(); ++k) {
        Stroke& s = g.stroke(k);
        if (byStroke[k].empty()) continue;
        const std::vector<double> cum = cumulativeArcLength(s.points, s.closed && s.size() > 2);
        const double spacing = std::max(2.0, cum.back() / std::max(1, s.size() - 1));
        for (int v = 0; v < s.size(); ++v) {
            std::vector<double> left, right;
            for (const BoundaryPoint* b : byStroke[k])
                if (std::abs(b->s - cum[v]) <= spacing) (b->n > 0 ? left : right).push_back(std::abs(b->n));
            if (left.empty() || right.empty()) continue;
            auto median = [](std::vector<double>& x) {
                std::nth_element(x.begin(), x.begin() + x.size() / 2, x.end());
                return x[x.size() / 2];
            };
            // The contour passes through pixel centres of the outermost ink: the edge is 0.5 px further out.
            s.width[v] = median(left) + median(right) + 1.0;
        }
    }
    return g;
}

}  // namespace toonalgo
