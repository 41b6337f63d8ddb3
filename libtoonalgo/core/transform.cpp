#include "toonalgo/core/transform.h"

#include <cmath>

namespace toonalgo {

void transformGraph(StrokeGraph& graph, const Eigen::Affine2d& xf, bool scaleWidths)
{
    const double widthScale = std::sqrt(std::abs(xf.linear().determinant()));
    for (int i = 0; i < graph.strokeCount(); ++i) {
        Stroke& s = graph.stroke(i);
        for (Vec2& p : s.points) p = xf * p;
        if (scaleWidths)
            for (double& w : s.width) w *= widthScale;
    }
    for (int i = 0; i < graph.nodeCount(); ++i) graph.node(i).pos = xf * graph.node(i).pos;
    graph.sortAllEnds();
}

}  // namespace toonalgo
