#include "toonalgo/core/bounds.h"

namespace toonalgo {

Box2 strokeBounds(const Stroke& stroke, bool includeWidth)
{
    Box2 box;
    for (int i = 0; i < stroke.size(); ++i) {
        const double r = includeWidth && i < static_cast<int>(stroke.width.size()) ? 0.5 * stroke.width[i] : 0.0;
        box.add(stroke.points[i] - Vec2(r, r));
        box.add(stroke.points[i] + Vec2(r, r));
    }
    return box;
}

Box2 graphBounds(const StrokeGraph& graph, bool includeWidth)
{
    Box2 box;
    for (const Stroke& s : graph.strokes()) box.add(strokeBounds(s, includeWidth));
    for (const Node& n : graph.nodes()) box.add(n.pos);
    return box;
}

}  // namespace toonalgo
