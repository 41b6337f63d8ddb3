// toonalgo/hybrid/splat_deform.h — deformations of the centerlines carried to the splats (seed 3.4.1,
// Fig. 3.8; seed 3.4.2 "Editing cases").
//
// Line editing: given the edited graph (strokes matched by id), each anchor moves with its stroke's frame:
// s' = s · L'/L (the same fraction of arc length), n' = n · w'(s')/w(s) (a thickness change scales the
// normal offset: the splats follow the boundary), τ' = τ (rigid past the ends). Its covariance becomes
// J σ_r² Jᵀ, J the Jacobian of that map at the splat (central differences in (s, n), h = 0.5 px), so a
// bend stretches the outer side's splats instead of opening holes. Space deformation: any map φ on the
// plane moves splats and centerlines alike, J = Dφ.
// Units: px of the drawing (the renderer applies its screen scale).
#pragma once

#include "toonalgo/hybrid/hybrid_drawing.h"

#include <array>
#include <functional>
#include <vector>

namespace toonalgo {

struct PlacedSplat {
    float x = 0, y = 0;                  // centre, px
    float vxx = 0, vxy = 0, vyy = 0;     // reconstruction covariance J σ_r² Jᵀ, px²
    float weight = 1;                    // clone weight × |J| (the EWA kernel's 1/|J⁻¹|)
    std::array<float, 4> value{};        // premultiplied RGBA splat value
};

// The drawing at rest: one splat per pixel, weight 1 (clones of one splat sit on each other).
std::vector<PlacedSplat> placeSplats(const HybridDrawing& drawing);

struct LineEditParams {
    bool followWidth = true;  // n' = n · w'/w; false keeps the normal offsets
};
// The drawing with its centerlines replaced by `edited` (strokes by id; anchors of strokes that are
// gone are dropped). Strokes that did not change keep their splats exactly where they were.
std::vector<PlacedSplat> placeSplats(const HybridDrawing& drawing, const StrokeGraph& edited, const LineEditParams& params = {});

// A space deformation (e.g. an ARAP motion field): every splat centre through φ, covariance through Dφ
// (central differences, h = 0.5 px).
using PlaneMap = std::function<Vec2(const Vec2&)>;
std::vector<PlacedSplat> placeSplats(const HybridDrawing& drawing, const PlaneMap& phi);
// The graph's points through φ (what goes with the splats in a space deformation).
StrokeGraph mapGraph(const StrokeGraph& graph, const PlaneMap& phi);

}  // namespace toonalgo
