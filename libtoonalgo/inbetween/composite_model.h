// libtoonalgo/inbetween/composite_model.h (internal) — what InbetweenModel precomputes from two keys and
// their matching (seed 6.3.3–6.3.4): per matched pair the corresponding vertices and intrinsic shapes, per
// moving node its spiral. composite_interpolation.cpp builds it; composite_frames.cpp evaluates a frame at
// t from it. Points in px, angles in radians.
#pragma once

#include "spiral_motion.h"

#include "toonalgo/core/error.h"
#include "toonalgo/inbetween/composite_interpolation.h"

#include <functional>
#include <map>
#include <string>
#include <vector>

namespace toonalgo {
namespace inbetween_detail {

struct StrokePair {
    int a = -1, b = -1;
    bool closed = false;
    bool loopLike = false;             // closed, or open with both ends on one node: no chord to fit
    int nodeA0 = -1, nodeA1 = -1;      // key A nodes at the first / last vertex
    std::vector<C> pa, pb;             // corresponding vertices (B oriented like A)
    std::vector<double> wa, wb;        // widths
    std::vector<double> lenA, lenB;    // edge lengths
    std::vector<double> turnA, turnB;  // turning angles at interior vertices
    double startA = 0, startB = 0;     // absolute angle of the first edge
    double endA = 0, endB = 0;         // absolute angle of the last edge
    Polyline guardA, guardB;           // pa, pb as points, for the fallbacks
    StrokeGuard guard;                 // the checks every inbetween of this pair passes
    Spiral loop;                       // closed strokes: the spiral of their least-squares similarity
    C loopZ{1, 0}, loopT{0, 0};        // that similarity, A → B: z·p + T
};

}  // namespace inbetween_detail

struct InbetweenModel::Impl {
    using C = inbetween_detail::C;
    using Spiral = inbetween_detail::Spiral;
    using StrokePair = inbetween_detail::StrokePair;

    StrokeGraph A, B;
    Matching matching;
    InterpolationParams params;
    std::vector<StrokePair> pairs;
    std::map<int, Spiral> spirals;  // per moving node of key A
    std::map<int, C> nodeStart;
    std::map<int, int> partnerNode;
    std::map<int, std::function<Vec2(double)>> custom;  // redrawn or blended trajectories

    C node(int n, double t) const
    {
        if (auto c = custom.find(n); c != custom.end()) return inbetween_detail::cx(c->second(t));
        auto it = spirals.find(n);
        if (it == spirals.end()) throw Error("node " + std::to_string(A.node(n).id) + " does not move with any matched stroke");
        return it->second.at(nodeStart.at(n), t);
    }

    // Buffers reused by every stroke of a frame (a frame of 505 strokes allocated ~50 k arrays before).
    struct Scratch {
        std::vector<C> I, W;
        std::vector<double> cum;
    };

    // The open stroke at t, into scratch.I.
    void openStroke(const StrokePair& sp, double t, Scratch& sc) const;

    // No wild inbetweens: a stroke that fails its checks becomes the safe inbetween (ends on the nodes'
    // positions at t), or the linear one when that fails too.
    void guardStroke(const StrokePair& sp, double t, Stroke& s, std::vector<GuardedStroke>* guarded) const;

    // The closed (or loop-like) stroke at t, into scratch.I.
    void closedStroke(const StrokePair& sp, double t, Scratch& sc) const;
};

}  // namespace toonalgo
