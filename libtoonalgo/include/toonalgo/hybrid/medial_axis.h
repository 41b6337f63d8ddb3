// toonalgo/hybrid/medial_axis.h — centerlines of areas drawn as knotty strokes (seed 3.4.2, Fig. 3.11): the
// medial axis of the ink's boundary, pruned by the scale axis (Giesen et al. 2009), traced into strokes.
//
// In: an ink mask (CV_8U, non-zero = ink; px). Medial axis: the boundary pixels (every contour, holes
// included, smoothed by [1 2 1] / 4 along the contour) are Voronoi sites (cv::Subdiv2D's Delaunay
// triangles); the circumcentre of every triangle that falls on ink is a medial ball, radius its
// circumradius + 0.5 px (the sites are the outermost ink pixels' centres, the edge is half a pixel out),
// and two balls are joined when their triangles share an edge (a Voronoi edge).
// Scale axis (Giesen et al. 2009, discretised as Miklos et al. 2010): every ball grown by s; a ball whose
// grown disc is covered by the union of the other grown discs is not medial in the grown shape, so it goes.
// Balls go smallest first, and a ball goes from the axis only once it is a leaf of what is left, so the axis
// erodes from the tips of its spurs inwards and keeps its topology. s = 1 keeps every ball: the raw medial
// axis. Out: strokes between the ends and junctions of what is left, vertices simplified to
// `simplifyPx`, full width 2r at each vertex (px).
#pragma once

#include "toonalgo/core/stroke_graph.h"
#include "toonalgo/hybrid/stroke_boundary.h"  // inkMask

#include <opencv2/core.hpp>

#include <utility>
#include <vector>

namespace toonalgo {

struct MedialBall {
    Vec2 centre{0, 0};  // px
    double radius = 0;  // px
};

struct MedialAxis {
    std::vector<MedialBall> balls;
    std::vector<std::pair<int, int>> edges;  // ball index pairs (Voronoi edges between inner vertices)
};

// The medial axis of the mask's ink (empty when the mask has no ink).
MedialAxis medialAxis(const cv::Mat& mask);

// Which balls the scale axis of factor s ≥ 1 keeps (1 = kept), as described above.
std::vector<char> scaleAxisKeep(const MedialAxis& axis, double scale);

struct ScaleAxisParams {
    double scale = 1.5;        // s (chosen on bench_hybrid_areas' fit seeds): balls covered by the others grown by s go (1 = the raw medial axis)
    int alphaLevel = 64;       // 0–255: ink where the alpha reaches it (as mapBoundary)
    int closePx = 2;           // the ink also closed by a disc of this radius (grain gaps inside an area; 0: none)
    double fillHolesPx = 30;   // holes in the ink up to this area (px²) are grain, filled before the axis
    double simplifyPx = 0.5;   // Douglas–Peucker tolerance of the traced strokes
    double minLengthPx = 2.0;  // traced pieces shorter than this (and not joining two others) are dropped
};

// The strokes of the kept axis (canvas = the mask's size); no stroke when the mask has no ink.
StrokeGraph centerlinesFromAxis(const MedialAxis& axis, const std::vector<char>& keep, cv::Size canvas, const ScaleAxisParams& params = {});
// inkMask, closed by closePx, holes up to fillHolesPx filled → medialAxis → scaleAxisKeep → centerlinesFromAxis.
StrokeGraph centerlinesFromArea(const cv::Mat& rgba, const ScaleAxisParams& params = {});

}  // namespace toonalgo
