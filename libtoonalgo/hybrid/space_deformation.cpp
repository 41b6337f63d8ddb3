// The space-deformation flow of the lines–areas hybrid (seed 3.4.2): deform all three, then re-map.
#include "toonalgo/hybrid/space_deformation.h"

#include "toonalgo/core/arc_length.h"
#include "toonalgo/hybrid/centerline_frame.h"
#include "toonalgo/hybrid/ewa_render.h"

#include <Eigen/Geometry>

#include <cmath>

namespace toonalgo {

LinesAreasDrawing buildLinesAreas(const cv::Mat& image, const StrokeGraph& graph, const HybridBuildParams& params, const BoundaryParams& boundary)
{
    LinesAreasDrawing out;
    out.drawing = buildHybrid(image, graph, params);
    out.boundary = mapBoundary(inkRgba(image), out.drawing.graph, boundary);
    out.boundaryParams = boundary;
    out.buildParams = params;
    return out;
}

StrokeGraph deformGraph(const StrokeGraph& graph, const PlaneMap& phi)
{
    StrokeGraph g = mapGraph(graph, phi);
    const double h = 0.5;
    for (int k = 0; k < g.strokeCount(); ++k) {
        const Stroke& before = graph.stroke(k);
        Stroke& after = g.stroke(k);
        if (before.width.size() != before.points.size()) continue;
        const CenterlineFrame frame(before);
        const std::vector<double> cum = cumulativeArcLength(before.points, before.closed && before.size() > 2);
        for (int i = 0; i < before.size(); ++i) {
            // The stretch across the stroke: how far φ carries the two points ±h along the normal apart.
            const Vec2 n = frame.at(cum[i]).normal();
            const double stretch = (phi(before.points[i] + h * n) - phi(before.points[i] - h * n)).norm() / (2 * h);
            if (std::isfinite(stretch) && stretch > 1e-6) after.width[i] = before.width[i] * stretch;
        }
    }
    return g;
}

PlaneMap bendField(const Vec2& centre, double radiansPerPx, double sx, double sy)
{
    return [=](const Vec2& p) {
        const Vec2 q = p - centre;
        return Vec2(centre + Eigen::Rotation2Dd(radiansPerPx * q.x()) * Vec2(sx * q.x(), sy * q.y()));
    };
}

LinesAreasDrawing spaceDeformed(const LinesAreasDrawing& in, const PlaneMap& phi)
{
    const HybridDrawing& d = in.drawing;
    LinesAreasDrawing out;
    out.boundaryParams = in.boundaryParams;
    out.buildParams = in.buildParams;
    // 1. Each part on its own: centerlines, splats, boundary points.
    const StrokeGraph graph = deformGraph(d.graph, phi);
    EwaRenderParams render;
    render.size = cv::Size(d.splats.width, d.splats.height);
    const cv::Mat picture = overPaper(renderSplats(placeSplats(d, phi), d.splats.kernel, render), {1, 1, 1, 0});
    std::vector<std::vector<Vec2>> rings;
    for (const auto& ring : in.boundary) {
        std::vector<Vec2> moved;
        for (const BoundaryPoint& b : ring) moved.push_back(phi(b.point));
        rings.push_back(std::move(moved));
    }
    // 2. The mappings again: the deformed ink made into splats on the pixel grid and mapped to the deformed
    // centerlines, the boundary anchored to them.
    out.drawing = buildHybrid(picture, graph, in.buildParams);
    out.boundary = anchorBoundary(rings, out.drawing.graph);
    return out;
}

}  // namespace toonalgo
