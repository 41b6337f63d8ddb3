// Splats → centerline coordinates, with clones at junctions (seed 3.4.1, "Mapping", Fig. 3.6).
#include "toonalgo/hybrid/hybrid_drawing.h"

#include "toonalgo/core/arc_length.h"
#include "toonalgo/core/error.h"
#include "toonalgo/core/spatial_index.h"
#include "toonalgo/hybrid/centerline_frame.h"
#include "toonalgo/hybrid/parallel.h"

#include <algorithm>

namespace toonalgo {

std::vector<SplatAnchor> mapSplats(const SplatSet& splats, const StrokeGraph& graph, const MappingParams& params)
{
    if (graph.strokeCount() == 0) throw Error("the stroke graph has no stroke to map the splats to");
    const StrokeIndex index(graph);
    std::vector<CenterlineFrame> frames;
    std::vector<std::vector<double>> cumulative;
    frames.reserve(graph.strokeCount());
    for (const Stroke& s : graph.strokes()) {
        frames.emplace_back(s);
        cumulative.push_back(cumulativeArcLength(s.points, s.closed && s.size() > 2));
    }
    const int n = splats.size();
    std::vector<std::vector<SplatAnchor>> parts(hybridThreads());
    parallelChunks(n, [&](int part, int begin, int end) {
        std::vector<SplatAnchor>& out = parts[part];
        out.reserve(static_cast<size_t>((end - begin) * 1.25));  // clutter has ~1.2 anchors per splat
        std::vector<NearestHit> near;  // one buffer for every splat's clone query
        for (int i = begin; i < end; ++i) {
            const Vec2 p(splats.x(i), splats.y(i));
            const NearestHit best = index.nearest(p);
            if (best.stroke < 0) continue;
            const std::string& layer = graph.stroke(best.stroke).layer;
            const size_t first = out.size();
            auto anchor = [&](const NearestHit& h) {
                const CenterlineFrame& f = frames[h.stroke];
                const CenterlineFrame::Local l = f.local(p, arcLengthAt(cumulative[h.stroke], h.segment, h.t), h.segment);
                SplatAnchor a;
                a.splat = static_cast<std::uint32_t>(i);
                a.stroke = h.stroke;
                a.s = static_cast<float>(l.s), a.n = static_cast<float>(l.n), a.tau = static_cast<float>(l.tau);
                out.push_back(a);
            };
            anchor(best);
            index.within(p, best.distance + params.cloneBandPx, near);
            for (const NearestHit& h : near) {
                if (h.stroke == best.stroke) continue;
                if (params.perLayer && graph.stroke(h.stroke).layer != layer) continue;
                const double s = arcLengthAt(cumulative[h.stroke], h.segment, h.t);
                int segment = h.segment;
                if (h.distance > 0.5 * frames[h.stroke].at(s, segment).width + params.cloneMarginPx) continue;
                anchor(h);
            }
            const float w = 1.0f / static_cast<float>(out.size() - first);
            for (size_t k = first; k < out.size(); ++k) out[k].weight = w;
        }
    });
    std::vector<SplatAnchor> all;
    size_t total = 0;
    for (const auto& p : parts) total += p.size();
    all.reserve(total);
    for (const auto& p : parts) all.insert(all.end(), p.begin(), p.end());
    return all;
}

HybridDrawing buildHybrid(const cv::Mat& image, const StrokeGraph& graph, const HybridBuildParams& params)
{
    HybridDrawing d;
    d.graph = graph;
    if (d.graph.canvasWidth <= 0 || d.graph.canvasHeight <= 0) {
        d.graph.canvasWidth = image.cols;
        d.graph.canvasHeight = image.rows;
    }
    d.splats = buildSplats(image, params.splats);
    d.mapping = params.mapping;
    d.anchors = mapSplats(d.splats, d.graph, params.mapping);
    return d;
}

}  // namespace toonalgo
