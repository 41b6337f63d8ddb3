// Internal: where the branches of a key frame's fill data lie on a drawing made from it — the first
// stage shared by carrying fills (pli_fills.cpp) and keeping the contacts that close them
// (pli_contacts.cpp). Vertex parameters v run over [0, segments] of a polyline; fill data in polyline
// parameters has w = v / segments.
#pragma once

#include "toonalgo/opentoonz/pli_fills.h"

#include "toonalgo/core/arc_length.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace toonalgo::fill_places {

// Segments of a polyline: n − 1 open, n closed (the closing one); its "vertex parameter" v runs over
// [0, segments], and fill data in polyline parameters has w = v / segments (writePli moves it onto
// the quadratics it fits).
int segments(const Stroke& s);

// Vertex k of s, wrapping round a closed stroke.
Vec2 vertex(const Stroke& s, int k);
// The point and the width at vertex parameter v.
Vec2 pointAt(const Stroke& s, double v);
double widthAt(const Stroke& s, double v);
// The vertex parameter of the point of `s` nearest to p, among v ∈ [lo, hi].
double project(const Stroke& s, const Vec2& p, double lo, double hi);

// Where a branch (load-order stroke, w) of the key lies on the target.
struct Place {
    int target = -1;      // stroke index in the target
    double v = 0;         // predicted vertex parameter there
    bool end = false;     // w = 0 or 1: a stroke end, kept exactly
    bool held = false;    // the target stroke is the key's, unchanged: v is exact
    bool reversed = false;  // the target stroke runs the other way: w → 1 − w, in ↔ out
};

// Step 1 of a transfer: where every (stroke, w) of the key's fill data lies on the target — its
// arc-length fraction on the key stroke, found among the fractions the target stroke's vertices
// descend from — or why it cannot be placed.
struct Prediction {
    std::map<std::pair<long, double>, Place> places;
    std::map<long, int> byLoadIndex;  // load index → stroke of key.drawing
    std::string problem;
};

// Crossings searched on the target: strokes moved by the inbetweening slide along each other (a leg
// attached further down a body), so searches span whole strokes, each candidate penalised by how far
// it slid (in px along the strokes) from where the key had it.
class Crossings {
public:
    Crossings(const StrokeGraph& target, double slide) : target_(target), slide_(slide) {}

    // Cumulative arc length per vertex of target stroke t, cached until the stroke moves.
    const std::vector<double>& arcs(int t)
    {
        auto it = arcs_.find(t);
        if (it == arcs_.end()) it = arcs_.emplace(t, cumulativeArcLength(target_.stroke(t).points, target_.stroke(t).closed)).first;
        return it->second;
    }
    // Arc length at vertex parameter v.
    static double arcAt(const std::vector<double>& c, double v)
    {
        const int j = std::clamp(static_cast<int>(v), 0, static_cast<int>(c.size()) - 2);
        return c[j] + (v - j) * (c[j + 1] - c[j]);
    }
    double arcAt(int t, double v) { return arcAt(arcs(t), v); }
    void strokeMoved(int t) { arcs_.erase(t); }

    // The point of a stroke nearest to p.
    double nearest(const Place& pl, const Vec2& p)
    {
        const Stroke& ts = target_.stroke(pl.target);
        const std::vector<double>& arc = arcs(pl.target);
        const double a0 = arcAt(arc, pl.v);
        double best = pl.v, bestCost = (pointAt(ts, pl.v) - p).norm();
        for (int j = 0; j < segments(ts); ++j) {
            const Vec2 a = vertex(ts, j), b = vertex(ts, j + 1);
            const double gapX = std::max({0.0, std::min(a.x(), b.x()) - p.x(), p.x() - std::max(a.x(), b.x())});
            const double gapY = std::max({0.0, std::min(a.y(), b.y()) - p.y(), p.y() - std::max(a.y(), b.y())});
            if (std::hypot(gapX, gapY) >= bestCost) continue;  // farther than the best so far, slide aside
            const double v = project(ts, p, j, j + 1);
            const double cost = (pointAt(ts, v) - p).norm() + slide_ * std::abs(arcAt(arc, v) - a0);
            if (cost < bestCost) { bestCost = cost; best = v; }
        }
        return best;
    }

    // Where two strokes cross or come closest (segment pairs; a stroke against itself skips
    // neighbouring segments).
    void meet(const Place& p, const Place& q, double& vp, double& vq)
    {
        const Stroke &sp = target_.stroke(p.target), &sq = target_.stroke(q.target);
        const std::vector<double>& arcP = arcs(p.target), &arcQ = arcs(q.target);  // map nodes: stable
        const double ap = arcAt(arcP, p.v), aq = arcAt(arcQ, q.v);
        // The predicted points are a candidate: its cost bounds the search, and segment pairs whose
        // boxes lie farther apart than the best cost so far cannot do better.
        double bestCost = (pointAt(sp, p.v) - pointAt(sq, q.v)).norm();
        vp = p.v;
        vq = q.v;
        for (int i = 0; i < segments(sp); ++i)
            for (int j = 0; j < segments(sq); ++j) {
                if (p.target == q.target && std::abs(i - j) < 2) continue;
                const Vec2 a = vertex(sp, i), b = vertex(sp, i + 1), c = vertex(sq, j), d = vertex(sq, j + 1);
                const double gapX = std::max({0.0, std::min(a.x(), b.x()) - std::max(c.x(), d.x()), std::min(c.x(), d.x()) - std::max(a.x(), b.x())});
                const double gapY = std::max({0.0, std::min(a.y(), b.y()) - std::max(c.y(), d.y()), std::min(c.y(), d.y()) - std::max(a.y(), b.y())});
                if (std::hypot(gapX, gapY) >= bestCost) continue;
                double ti = 0, tj = 0;
                const Vec2 r = b - a, e = d - c;
                const double den = r.x() * e.y() - r.y() * e.x();
                bool crossed = false;
                if (std::abs(den) > 1e-12) {
                    const Vec2 ac = c - a;
                    ti = (ac.x() * e.y() - ac.y() * e.x()) / den;
                    tj = (ac.x() * r.y() - ac.y() * r.x()) / den;
                    crossed = ti >= 0 && ti <= 1 && tj >= 0 && tj <= 1;
                }
                double dist = 0;
                if (!crossed) {  // closest approach: an end of one segment against the other
                    dist = std::numeric_limits<double>::infinity();
                    auto tryPair = [&](double si, double sj) {
                        const double dd = (((1 - si) * a + si * b) - ((1 - sj) * c + sj * d)).norm();
                        if (dd < dist) { dist = dd; ti = si; tj = sj; }
                    };
                    for (double si : {0.0, 1.0}) tryPair(si, std::clamp((((1 - si) * a + si * b) - c).dot(e) / std::max(e.squaredNorm(), 1e-300), 0.0, 1.0));
                    for (double sj : {0.0, 1.0}) tryPair(std::clamp((((1 - sj) * c + sj * d) - a).dot(r) / std::max(r.squaredNorm(), 1e-300), 0.0, 1.0), sj);
                }
                const double cost = dist + slide_ * (std::abs(arcAt(arcP, i + ti) - ap) + std::abs(arcAt(arcQ, j + tj) - aq));
                if (cost < bestCost) { bestCost = cost; vp = i + ti; vq = j + tj; }
            }
    }

private:
    const StrokeGraph& target_;
    double slide_;
    std::map<int, std::vector<double>> arcs_;  // target stroke → cumulative arc length per vertex
};

// "frame 3b".
std::string frameName(const PliFrame& f);
Prediction predict(const PliFrame& key, const StrokeGraph& target, const std::vector<StrokeDescent>& descent);
// The intersections of a key's fill data: per run of branches with one |index|, its distinct
// (stroke, w) on real strokes.
std::vector<std::vector<std::pair<long, double>>> intersections(const PliFrame& key);
// How far apart the key's own flattened strokes pass at an intersection (OpenToonz computed its
// crossings on the quadratics; a few px can separate them on the polylines).
double keyGap(const PliFrame& key, const Prediction& pr, const std::vector<std::pair<long, double>>& ids);

}  // namespace toonalgo::fill_places
