// Checks on output drawings shared by the vectorization tests.
#pragma once

#include "test_support.h"

namespace toonalgo::test {

// Whether one stroke of `g` passes within `tol` px of every point, in one piece.
inline bool oneStrokeThrough(const StrokeGraph& g, const std::vector<Vec2>& points, double tol)
{
    for (const Stroke& s : g.strokes()) {
        bool all = true;
        for (const Vec2& p : points) all = all && distanceToPolyline(p, s.points) <= tol;
        if (all) return true;
    }
    return false;
}

}  // namespace toonalgo::test
