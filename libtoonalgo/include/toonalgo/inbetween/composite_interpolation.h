// toonalgo/inbetween/composite_interpolation.h — stroke motion and deformation (seed 6.3.3, 6.3.4).
//
// Precompute/solve split: InbetweenModel is built once from two keys and their matching (vertex
// correspondence by uniform arc-length resampling, per-node logarithmic spirals, intrinsic stroke
// descriptions); frame(t) then evaluates any inbetween cheaply.
//   Stroke motion: every node moves on a logarithmic spiral A_t = F + r(αt)·s(ρ^t)·(A_0 − F) (eq. 6.3),
//   α and ρ averaged over the node's matched strokes with arc-length weights (eq. 6.1), F from eq. 6.2;
//   a pure translation (no rotation, no scaling) moves on a straight line.
//   Stroke deformation: intrinsic interpolation of edge lengths, turning angles and widths (Sederberg &
//   Greenwood), a similarity about A_t that takes the curve's end onto B_t, and the twister warp of
//   eq. 6.4 that turns the end tangents to their interpolated polar angles.
// Strokes sharing a node share it at every t; a similarity motion of the key is reproduced exactly.
#pragma once

#include "toonalgo/core/stroke_graph.h"
#include "toonalgo/inbetween/stroke_guard.h"
#include "toonalgo/inbetween/stroke_matching.h"

#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace toonalgo {

struct InterpolationParams {
    bool smooth = true;          // resample smooth (subdivided, seed 6.3.3) versions of the key strokes
    // Catmull–Rom subdivision tolerance as a share of the stroke's length: relative, so that both keys of
    // a similarity motion are subdivided alike and the motion stays exact.
    double smoothTolerance = 2e-4;
    double spacing = 2.0;  // px between corresponding vertices after resampling
    int minVertices = 8;
    int maxVertices = 1024;
    bool holdUnmatched = true;  // unmatched strokes are held from the nearer key
    // No wild inbetweens: every interpolated stroke is checked (stroke_guard.h); one that fails is replaced
    // by safeInbetween (then linearInbetween) and reported.
    bool guard = true;
    StrokeGuardParams guardParams;
};

// An inbetween stroke the guard replaced: key strokes (ids), why, and by what ("safe" or "linear").
struct GuardedStroke {
    int strokeA = -1, strokeB = -1;
    double t = 0;
    std::string reason, fallback;
};

// Where a stroke of an inbetween comes from, so that data tied to the keys' strokes (an OpenToonz
// level's fill regions, say) can follow it: per key, the id of the key stroke (−1: none) and, per
// vertex of the inbetween stroke, its arc-length fraction along that key stroke, in [0, 1] (closed
// strokes: measured from the key stroke's first vertex, wrapping).
struct StrokeOrigin {
    int strokeA = -1, strokeB = -1;
    std::vector<double> fractionA, fractionB;
};

class InbetweenModel {
public:
    InbetweenModel(const StrokeGraph& keyA, const StrokeGraph& keyB, Matching matching, InterpolationParams params = {});
    ~InbetweenModel();
    InbetweenModel(InbetweenModel&&) noexcept;

    // The drawing at t ∈ [0, 1] (0: key A's matched strokes, 1: key B's, resampled).
    StrokeGraph frame(double t) const;
    // The same, with the origin of each of its strokes (origins->at(i) for stroke i).
    StrokeGraph frame(double t, std::vector<StrokeOrigin>* origins) const;
    // The same, also listing the strokes the guard replaced (appended to *guarded).
    StrokeGraph frame(double t, std::vector<StrokeOrigin>* origins, std::vector<GuardedStroke>* guarded) const;
    // Position of key A's node `node` at t (its spiral); throws for nodes no matched stroke touches.
    Vec2 nodeAt(int node, double t) const;
    // The nodes that move (touched by matched strokes), as indices into key A.
    std::vector<int> movingNodes() const;
    // Key B's node that key A's `node` becomes, or −1.
    int partnerNode(int node) const;
    const Matching& matching() const;

    // Replaces a node's spiral by another trajectory, with f(0) = its position in key A and f(1) in key B
    // (trajectory redrawing, C¹ blending across keys). The strokes follow.
    void setNodeTrajectory(int node, std::function<Vec2(double)> trajectory);
    // Velocity d/dt of the node's current trajectory (numerical, central differences).
    Vec2 nodeVelocity(int node, double t) const;
    // A copy of the node's current trajectory (its spiral, or the trajectory set for it).
    std::function<Vec2(double)> trajectory(int node) const;

private:
    struct Impl;
    std::unique_ptr<Impl> d_;
};

// Key A's strokes may carry the property "hidden" = "f0:f1,f2:f3" (fractions of arc length, occluded
// parts, seed 6.4): frames then leave those parts out, cutting the stroke into its visible pieces.

// Timing helpers: t_i = i / (n + 1) for i = 1 … n, and the easing curves.
enum class Ease { Linear, In, Out, InOut };
std::vector<double> uniformTiming(int inbetweens);
double applyEase(double t, Ease ease);

}  // namespace toonalgo
