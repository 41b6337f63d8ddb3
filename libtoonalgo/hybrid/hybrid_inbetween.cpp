// Inbetweens of raster keys through their splats, cross-faded (seed 3.4.1 with BetweenIT, seed 6.3).
#include "toonalgo/hybrid/hybrid_inbetween.h"

#include "toonalgo/inbetween/stroke_matching.h"

#include <algorithm>
#include <cmath>

namespace toonalgo {

StrokeGraph keyStrokesAt(const StrokeGraph& keyGraph, const StrokeGraph& frame, const std::vector<StrokeOrigin>& origins, int key)
{
    StrokeGraph out = keyGraph;
    std::vector<int> drop;
    for (int k = 0; k < out.strokeCount(); ++k) {
        const int id = out.stroke(k).id;
        int from = -1;
        for (size_t i = 0; i < origins.size() && from < 0; ++i)
            if ((key == 0 ? origins[i].strokeA : origins[i].strokeB) == id) from = static_cast<int>(i);
        if (from < 0) {
            drop.push_back(k);
            continue;
        }
        Stroke& s = out.stroke(k);
        const Stroke& f = frame.stroke(from);
        s.points = f.points;
        s.width = f.width;
        s.width.resize(s.points.size(), s.width.empty() ? 1.0 : s.width.back());
        // The inbetween stroke may run against this key's stroke (a reversed match): turn it round.
        const std::vector<double>& frac = key == 0 ? origins[from].fractionA : origins[from].fractionB;
        if (!s.closed && frac.size() >= 2 && frac.front() > frac.back()) {
            std::reverse(s.points.begin(), s.points.end());
            std::reverse(s.width.begin(), s.width.end());
        }
        s.time.clear(), s.pressure.clear();
    }
    out.removeStrokes(drop);  // placeSplats matches by id and drops anchors of strokes that are gone
    return out;
}

HybridInbetween::HybridInbetween(const HybridDrawing& a, const HybridDrawing& b)
    : a_(a), b_(b), model_(a.graph, b.graph, matchStrokes(a.graph, b.graph))
{
}

cv::Mat crossFadedSplats(const HybridDrawing& a, const HybridDrawing& b, const StrokeGraph& frame, const std::vector<StrokeOrigin>& origins,
                         double t, double scale)
{
    EwaRenderParams p;
    p.scale = scale;
    p.size = cv::Size(std::max(1, static_cast<int>(std::ceil(a.splats.width * scale - 1e-9))),
                      std::max(1, static_cast<int>(std::ceil(a.splats.height * scale - 1e-9))));
    cv::Mat out = cv::Mat::zeros(p.size, CV_32FC4);
    for (int key = 0; key < 2; ++key) {
        const double share = key == 0 ? 1.0 - t : t;
        if (share <= 0) continue;
        const HybridDrawing& d = key == 0 ? a : b;
        const EwaImage img = renderSplats(placeSplats(d, keyStrokesAt(d.graph, frame, origins, key)), d.splats.kernel, p);
        cv::scaleAdd(img.premultiplied, share, out, out);
    }
    return out;
}

cv::Mat texturedLayerFrame(const InbetweenSession& session, const HybridDrawing& a, const HybridDrawing& b, double t)
{
    std::vector<StrokeOrigin> origins;
    const StrokeGraph frame = session.frame(t, &origins);
    EwaImage img;
    img.premultiplied = crossFadedSplats(a, b, frame, origins, t);
    return overPaper(img, {1, 1, 1, 0});
}

cv::Mat HybridInbetween::premultiplied(double t, double scale) const
{
    std::vector<StrokeOrigin> origins;
    const StrokeGraph frame = model_.frame(t, &origins);
    return crossFadedSplats(a_, b_, frame, origins, t, scale);
}

cv::Mat HybridInbetween::picture(double t, double scale, const Rgba& paper) const
{
    EwaImage img;
    img.premultiplied = premultiplied(t, scale);
    return overPaper(img, paper);
}

}  // namespace toonalgo
