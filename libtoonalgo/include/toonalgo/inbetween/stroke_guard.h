// toonalgo/inbetween/stroke_guard.h — no wild inbetweens: checks an interpolated stroke against the two
// key strokes it comes from, and a safe interpolation to fall back on.
//
// In: the two key strokes as corresponding vertices (n ≥ 2 each, the same n, B oriented like A; px),
// whether they are closed, and the inbetween stroke (any vertex count ≥ 2, px). Out: a verdict — the
// first test that fails (length, turning, distance from the swept region), its measured value and its
// limit — so that callers (inbetweening, temporal denoising) can replace the stroke and say why.
//   Length: within [min(L_A, L_B)/ratio − slack, max(L_A, L_B)·ratio + slack].
//   Turning: total absolute turning ≤ max(T_A, T_B) + turningSlack (an extra loop adds 2π).
//   Distance: every vertex lies within slack + sweepShare·D of the region the key strokes sweep (the
//   quads a_k a_{k+1} b_{k+1} b_k), D the largest displacement |b_k − a_k|: a spiral motion bulges out of
//   the straight sweep by at most D/2 (a half turn).
#pragma once

#include "toonalgo/core/types.h"

#include <string>
#include <vector>

namespace toonalgo {

struct StrokeGuardParams {
    double lengthRatio = 1.5;
    double turningSlack = 3.14159265358979;  // rad
    double sweepShare = 0.5;
    double slack = 2.0;  // px
};

enum class GuardTest { None, Length, Turning, Distance };

struct GuardVerdict {
    GuardTest failed = GuardTest::None;
    double value = 0, limit = 0;  // the measured quantity and its bound (px or rad)
    bool ok() const { return failed == GuardTest::None; }
    std::string reason() const;   // e.g. "distance 312.4 px from the swept region > 24.1 px"; "" when ok
};

// The two key strokes of one correspondence, measured once; check() then tests any number of inbetweens.
class StrokeGuard {
public:
    StrokeGuard() = default;
    StrokeGuard(const Polyline& a, const Polyline& b, bool closed, StrokeGuardParams params = {});
    GuardVerdict check(const Polyline& inbetween, bool closed) const;
    GuardVerdict check(const Vec2* inbetween, int n, bool closed) const;  // the same on raw vertices

private:
    Polyline a_, b_;
    bool closed_ = false;
    StrokeGuardParams p_;
    double lenLo_ = 0, lenHi_ = 0, turnMax_ = 0, margin_ = 0;
};

// Total absolute turning of a polyline, rad (closed: including the turn at its first vertex).
double totalTurning(const Vec2* p, int n, bool closed);

// A safe inbetween of corresponding vertices a, b (same count) at t ∈ [0, 1]: their shapes blended in A's
// frame and moved by the logarithmic spiral of the least-squares similarity A → B (exact for a similarity
// motion; never farther than that spiral from the sweep); `ends`, when given, pins the first and last
// vertices there (open strokes: the nodes' positions at t) with a linear correction along the stroke.
Polyline safeInbetween(const Polyline& a, const Polyline& b, double t, const Vec2* start = nullptr, const Vec2* end = nullptr);
// The last resort: vertex-by-vertex linear interpolation, end-pinned the same way (inside the sweep).
Polyline linearInbetween(const Polyline& a, const Polyline& b, double t, const Vec2* start = nullptr, const Vec2* end = nullptr);

}  // namespace toonalgo
