// toonalgo/core/polygon.h — a closed polygon (px, its last vertex joined to its first): containment and distance.
#pragma once

#include "toonalgo/core/types.h"

namespace toonalgo {

// Whether p lies inside the polygon by the even-odd rule (crossings of a ray towards +x); a point on
// the boundary may go either way.
bool insidePolygon(const Polyline& polygon, const Vec2& p);

// Distance (px) from p to the polygon's boundary, its closing edge included; +∞ for an empty polygon.
double distanceToPolygon(const Polyline& polygon, const Vec2& p);

}  // namespace toonalgo
