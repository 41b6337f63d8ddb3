// toonalgo/hybrid/space_deformation.h — the lines–areas hybrid's second editing flow (seed 3.4.2, "Space
// Deformation"): a deformation field φ (an ARAP motion, an affine map, a bend) moves the three parts —
// centerlines, splats, boundary — each on its own, and then the mappings between them are computed again.
//
// In: a drawing with its boundary (linesAreas) and φ on the plane (px → px). Out: the deformed drawing, as
// if it had been built from the deformed picture, ready for the next edit:
//  - centerlines: every vertex through φ, its full width times the stretch of φ across the stroke,
//    |Dφ N| (exact for an affine φ);
//  - splats: placed through φ (centre φ(p), covariance Dφ σ_r² Dφᵀ, splat_deform.h), rendered at scale 1
//    on the drawing's canvas (straight RGBA over transparent paper) and made into splats again on the pixel
//    grid — so a stretch does not thin them out and the next edit starts from one splat per pixel — then
//    mapped onto the deformed centerlines (mapSplats: nearest, clones);
//  - boundary: every point through φ, anchored again to its nearest deformed centerline (s, n, τ).
// Ink carried past the canvas is cut off there. Units px.
#pragma once

#include "toonalgo/hybrid/splat_deform.h"
#include "toonalgo/hybrid/stroke_boundary.h"

#include <opencv2/core.hpp>

#include <vector>

namespace toonalgo {

struct LinesAreasDrawing {
    HybridDrawing drawing;
    std::vector<std::vector<BoundaryPoint>> boundary;
    BoundaryParams boundaryParams;
    HybridBuildParams buildParams;  // what splats are made again with after a space deformation
};

// buildHybrid + mapBoundary on the image's ink.
LinesAreasDrawing buildLinesAreas(const cv::Mat& image, const StrokeGraph& graph, const HybridBuildParams& params = {},
                                  const BoundaryParams& boundary = {});

// The graph through φ with each vertex's width scaled by |Dφ N| (central differences, h = 0.5 px).
StrokeGraph deformGraph(const StrokeGraph& graph, const PlaneMap& phi);

// A bend-and-stretch field (tests, benchmark, demo): p ↦ c + R(k·(p_x − c_x)) · diag(sx, sy) · (p − c), the
// rotation R by k rad per px to the right of c.
PlaneMap bendField(const Vec2& centre, double radiansPerPx, double sx, double sy);

// The space-deformation flow: all three through φ, then splats and boundary re-mapped to the new centerlines.
LinesAreasDrawing spaceDeformed(const LinesAreasDrawing& in, const PlaneMap& phi);

}  // namespace toonalgo
