// toonalgo/hybrid/stroke_boundary.h — the lines–areas hybrid (seed 3.4.2, Fig. 3.9): each shape's boundary
// (the contour of its ink) mapped to its centerline in tangent–normal coordinates, and the editing flows.
//
// In: the drawing's straight RGBA (inkRgba) and its graph. The boundary is the outer contour of the ink
// (alpha ≥ `alphaLevel`, closed by a 3 × 3 morphological close so pencil grain does not make holes),
// every contour point anchored like a splat (stroke, s, n, τ). Flows:
//  1. line edit — placeBoundary() moves the boundary with the edited centerlines (splats: splat_deform.h);
//  2a. space deformation — all three through φ, then splats and boundary re-mapped (space_deformation.h);
//  2b. boundary edit that keeps the centerline — thicknessFromBoundary(): the stroke's width at each vertex
//      becomes the boundary's normal extent there (the median |n| of the boundary points of each side within
//      one vertex spacing, summed over the two sides); the splats follow through placeSplats(edited), whose
//      n' = n · w'/w scales every splat's normal offset by the same ratio as its boundary.
#pragma once

#include "toonalgo/hybrid/hybrid_drawing.h"

#include <opencv2/core.hpp>

#include <vector>

namespace toonalgo {

struct BoundaryPoint {
    Vec2 point{0, 0};  // px
    int stroke = 0;    // stroke index
    double s = 0, n = 0, tau = 0;
};

struct BoundaryParams {
    int alphaLevel = 64;  // 0–255
};

// Ink mask of straight RGBA (inkRgba): alpha ≥ level, closed by 3 × 3 (grain does not make holes). CV_8U.
cv::Mat inkMask(const cv::Mat& rgba, int alphaLevel);
// Anchors boundary points (px) to their nearest centerline of `graph`; rings left empty stay out.
std::vector<std::vector<BoundaryPoint>> anchorBoundary(const std::vector<std::vector<Vec2>>& rings, const StrokeGraph& graph);
// Outer contours of the ink, each point anchored to its nearest centerline.
std::vector<std::vector<BoundaryPoint>> mapBoundary(const cv::Mat& rgba, const StrokeGraph& graph, const BoundaryParams& params = {});
// Flow 1: the boundary points through the edited centerlines (strokes by id; s' = s·L'/L, n' = n·w'/w).
std::vector<std::vector<Vec2>> placeBoundary(const std::vector<std::vector<BoundaryPoint>>& boundary, const StrokeGraph& graph,
                                             const StrokeGraph& edited);
// Flow 2b: the graph with each stroke's widths taken from the (edited) boundary offsets n of its points.
StrokeGraph thicknessFromBoundary(const StrokeGraph& graph, const std::vector<std::vector<BoundaryPoint>>& boundary);

}  // namespace toonalgo
