// toonalgo/hybrid/hybrid_drawing.h — the vector–splats hybrid (seed 3.4.1, Figs. 3.6–3.7): a stroke graph,
// the splats of its raster, and the mapping between them.
//
// In: a raster drawing (see splat_set.h) and its stroke graph in the same px coordinates (given, or from
// the vectorizer). Out: every splat anchored to its nearest centerline by (arc length s, normal offset n,
// tangential offset τ — past the ends only); a splat close to several centerlines (a junction) gets one
// anchor ("clone") per centerline, each with weight 1/k, so the clones blend back to the pixel on render
// and each follows its own stroke under deformation.
//
// Multi-layer drawings (Fig. 3.7): with `perLayer`, a splat is only anchored to strokes of one layer — the
// layer of its nearest stroke — so layers move independently.
#pragma once

#include "toonalgo/core/progress.h"
#include "toonalgo/core/stroke_graph.h"
#include "toonalgo/hybrid/splat_set.h"

#include <cstdint>
#include <vector>

namespace toonalgo {

struct SplatAnchor {
    std::uint32_t splat = 0;  // index into SplatSet
    std::int32_t stroke = 0;  // stroke index in the graph
    float s = 0;              // arc length of the closest point, px
    float n = 0;              // signed normal offset, px (N = T rotated +90° on screen)
    float tau = 0;            // tangential offset, px (past an open stroke's end; else ≈ 0)
    float weight = 1;         // 1 / number of clones of this splat
};

struct MappingParams {
    double cloneMarginPx = 1.0;  // a stroke gets a clone when the splat is within its half width + this …
    double cloneBandPx = 1.5;    // … and no more than this farther than the nearest centerline
    bool perLayer = true;        // anchors only to strokes of the nearest stroke's layer (Fig. 3.7)
};

struct HybridDrawing {
    StrokeGraph graph;
    SplatSet splats;
    std::vector<SplatAnchor> anchors;  // sorted by splat; every splat has at least one when the graph has strokes
    MappingParams mapping;

    int cloneCount() const { return static_cast<int>(anchors.size()) - splats.size(); }
};

// Anchors every splat to the graph's centerlines (throws Error when the graph has no stroke).
std::vector<SplatAnchor> mapSplats(const SplatSet& splats, const StrokeGraph& graph, const MappingParams& params = {});

struct HybridBuildParams {
    SplatBuildParams splats;
    MappingParams mapping;
};
HybridDrawing buildHybrid(const cv::Mat& image, const StrokeGraph& graph, const HybridBuildParams& params = {});

}  // namespace toonalgo
