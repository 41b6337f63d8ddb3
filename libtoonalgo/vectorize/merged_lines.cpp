// Lines that run into one another on the page (merged_lines.h): free ends prolonged over their ink,
// tangential meetings moved to where the lines really part.
#include "toonalgo/vectorize/merged_lines.h"

#include "toonalgo/core/arc_length.h"
#include "toonalgo/core/build_nodes.h"
#include "toonalgo/core/graph_edit.h"
#include "toonalgo/vectorize/base_centerlines.h"

#include <algorithm>
#include <cmath>
#include <optional>

namespace toonalgo {
namespace {

constexpr double kPi = 3.14159265358979323846;

struct Ink {
    const cv::Mat& dist;
    double scale;
    // Distance to the paper, px (the pixel-centre distance transform: ½ px on the ink's edge).
    double at(const Vec2& q) const { return inkDistanceAt(dist, scale, q) / scale; }
    bool inside(const Vec2& q) const { return at(q) >= 0.5 / scale; }
    // The line's width: twice the median distance to the paper over the stroke's vertices.
    double width(const Stroke& s) const
    {
        std::vector<double> d;
        for (const Vec2& q : s.points) d.push_back(at(q));
        std::nth_element(d.begin(), d.begin() + d.size() / 2, d.end());
        return std::max(1.0, 2 * d[d.size() / 2]);
    }
};

// Loose strokes back into a graph; the valence-2 nodes the edits leave between two strokes are merged.
StrokeGraph rebuild(std::vector<Stroke> strokes, double canvasWidth, double canvasHeight)
{
    for (Stroke& s : strokes) s.from = s.to = -1;
    StrokeGraph g = graphFromStrokes(std::move(strokes), canvasWidth, canvasHeight, 1e-4);
    for (int v = 0; v < g.nodeCount();) {
        const Node& nd = g.node(v);
        if (nd.valence() == 2 && nd.ends[0].stroke != nd.ends[1].stroke && !nd.salient) {
            mergeAtNode(g, v);  // removes node v
            continue;
        }
        ++v;
    }
    g.removeIsolatedNodes();
    return g;
}

struct RayHit {
    double t = 1e300;  // along the ray, px
    int stroke = -1;
    double arc = 0;    // along the stroke, px from its first vertex
    Vec2 point{0, 0};
};

// Nearest crossing of the ray o + t·d (0 < t ≤ reach) with a centerline; the stroke `own` only farther
// than `ownSkip` px of arc from its end `ownLast`.
std::optional<RayHit> firstCrossing(const StrokeGraph& g, const Vec2& o, const Vec2& d, double reach, int own, bool ownLast, double ownSkip)
{
    RayHit best;
    const Vec2 far = o + reach * d;
    const Vec2 lo = o.cwiseMin(far), hi = o.cwiseMax(far);
    for (int si = 0; si < g.strokeCount(); ++si) {
        const Stroke& s = g.stroke(si);
        if (s.size() < 2) continue;
        Vec2 slo = s.points.front(), shi = slo;
        for (const Vec2& q : s.points) slo = slo.cwiseMin(q), shi = shi.cwiseMax(q);
        if ((slo.array() > hi.array()).any() || (shi.array() < lo.array()).any()) continue;
        const std::vector<double> cum = cumulativeArcLength(s.points, s.closed);
        const int segs = s.closed ? s.size() : s.size() - 1;
        for (int i = 0; i < segs; ++i) {
            if (si == own && (ownLast ? cum.back() - cum[i] : cum[i + 1]) < ownSkip) continue;
            const Vec2 a = s.points[i], e = s.points[(i + 1) % s.size()] - a;
            const double den = d.x() * e.y() - d.y() * e.x();
            if (std::abs(den) < 1e-12) continue;
            const Vec2 w = a - o;
            const double t = (w.x() * e.y() - w.y() * e.x()) / den, u = (w.x() * d.y() - w.y() * d.x()) / den;
            if (t > 1e-6 && t <= reach && u >= 0 && u <= 1 && t < best.t) best = {t, si, cum[i] + u * (cum[i + 1] - cum[i]), a + u * e};
        }
    }
    if (best.stroke < 0) return std::nullopt;
    return best;
}

// How far the ink goes on from q along the unit direction d (px, to 0.05 px; at most `limit`).
double inkAhead(const Ink& ink, const Vec2& q, const Vec2& d, double limit)
{
    double u = 0;
    while (u < limit && ink.inside(q + (u + 0.25) * d)) u += 0.25;
    double lo = u, hi = u + 0.25;
    for (int k = 0; k < 3; ++k) (ink.inside(q + 0.5 * (lo + hi) * d) ? lo : hi) = 0.5 * (lo + hi);
    return std::min(limit, lo);
}

// A tip's run over its ink along the ridge (MergedLineParams::followRidge): ½ px steps from `tip`
// leaving along `out`, each re-centred across the step on the deepest ink within ±1 px, the direction
// turning at most kMaxTurn a step; it stops where the ink ahead is no deeper than the ink's depth there
// (the centre of a round cap, the point of a taper: the rule of the straight run below), or after
// `reach` px. A straight run leaves the ridge of a curved end (a hook, the tail of a brush stroke) by
// about L²/2R over the L px it runs on.
template <class Explained>
Polyline ridgeRun(const Ink& ink, const Vec2& tip, Vec2 out, double reach, const Explained& explained)
{
    constexpr double kStep = 0.5, kMaxTurn = 20.0 * kPi / 180.0, kMaxTotalTurn = 135.0 * kPi / 180.0;
    Polyline run;
    Vec2 q = tip;
    const Vec2 start = out;
    for (double walked = 0; walked < reach;) {
        const double depth = ink.at(q);
        if (inkAhead(ink, q, out, depth + kStep + 1.0) <= depth) break;
        // No run winds round a blob: a hook turns back at most 135°, and the run never comes back
        // within the ink's depth of where it has been.
        if (std::acos(std::clamp(start.dot(out), -1.0, 1.0)) > kMaxTotalTurn) break;
        bool back = false;
        for (size_t k = 0; k + 4 < run.size() && !back; ++k) back = (run[k] - q).norm() < std::max(kStep, depth);
        if (back || explained(q, depth)) break;  // nor runs onto ink another centerline already explains
        const Vec2 c = q + kStep * out, normal(-out.y(), out.x());
        Vec2 best = c;
        double deepest = -1;
        for (double o = -1.0; o <= 1.0 + 1e-9; o += 0.125)
            if (const double dd = ink.at(c + o * normal); dd > deepest + 1e-6 || (std::abs(dd - deepest) <= 1e-6 && std::abs(o) < (best - c).norm())) deepest = dd, best = c + o * normal;
        if (!ink.inside(best)) break;
        Vec2 dir = (out + (best - q).normalized()).normalized();  // half the measured turn: the ridge's sampling noise damped
        const double turn = std::atan2(out.x() * dir.y() - out.y() * dir.x(), out.dot(dir));
        if (std::abs(turn) > kMaxTurn) {
            const double a = std::copysign(kMaxTurn, turn);
            dir = Vec2(std::cos(a) * out.x() - std::sin(a) * out.y(), std::sin(a) * out.x() + std::cos(a) * out.y());
        }
        q = q + kStep * dir;
        out = dir;
        run.push_back(q);
        walked += kStep;
    }
    // every other point: 1 px apart, the last where the run stopped
    Polyline thinned;
    for (size_t k = 1; k < run.size(); k += 2) thinned.push_back(run[k]);
    if (!run.empty() && (thinned.empty() || thinned.back() != run.back())) thinned.push_back(run.back());
    return thinned;
}

// Free ends whose ink goes on (merged_lines.h). Returns whether anything changed.
bool joinEndsAlongInk(StrokeGraph& g, const Ink& ink, const MergedLineParams& p)
{
    const int n = g.strokeCount();
    std::vector<Polyline> prefix(n), suffix(n);           // points to put before the first / after the last vertex
    std::vector<std::vector<std::pair<double, Vec2>>> splits(n);  // (arc, point) where a prolonged end joins
    bool changed = false;
    for (const Node& nd : g.nodes()) {
        if (nd.valence() != 1) continue;
        const StrokeEnd e = nd.ends[0];
        const Stroke& s = g.stroke(e.stroke);
        if (s.closed || s.size() < 2) continue;
        const Vec2 tip = e.last ? s.points.back() : s.points.front();
        const double w = ink.width(s), reach = p.endReachWidths * w;
        const Vec2 out = -g.leavingDirection(e, std::max(2.0, w));
        const std::optional<RayHit> hit = firstCrossing(g, tip, out, reach, e.stroke, e.last, 3 * w);
        // Walk the ink up to the crossing (or the reach): where it ends first, the end is a tip.
        const double limit = hit ? hit->t : reach;
        std::optional<double> inkEnds;
        for (double u = 0.5; u < limit; u += 0.5)
            if (!ink.inside(tip + u * out)) {
                double lo = u - 0.5, hi = u;  // the ink's edge, to 0.01 px
                for (int k = 0; k < 6; ++k) (ink.inside(tip + 0.5 * (lo + hi) * out) ? lo : hi) = 0.5 * (lo + hi);
                inkEnds = hi;
                break;
            }
        // Ink that another centerline (or the stroke's own part beyond 2w of the end) runs through
        // within its depth is explained: no run goes onto it.
        auto explained = [&](const Vec2& q, double depth) {
            const double near = std::max(1.0, depth);
            for (int si = 0; si < n; ++si) {
                const Stroke& o = g.stroke(si);
                const int from = si != e.stroke ? 0 : e.last ? 0 : static_cast<int>(2 * w), to = si != e.stroke ? o.size() : e.last ? o.size() - static_cast<int>(2 * w) : o.size();
                for (int k = std::max(0, from); k < std::min(o.size(), to); ++k)
                    if ((o.points[k] - q).squaredNorm() < near * near) return true;
            }
            return false;
        };
        double length = 0;
        if (!inkEnds && hit && ink.inside(hit->point)) {
            length = hit->t;
            splits[hit->stroke].emplace_back(hit->arc, hit->point);
        } else if (inkEnds && *inkEnds - ink.at(tip) > 1.0) {
            // A round end's ink lasts its half width (the distance to the paper at the end) beyond the
            // centerline's end; a tapered one goes on thinning: end where the ink is as thin as the
            // distance still left to its edge.
            const double rho = ink.at(tip + std::max(0.0, *inkEnds - ink.at(tip)) * out);
            length = *inkEnds - rho;
            if (length <= 1.0) continue;
        } else {
            continue;
        }
        Polyline ext;
        if (inkEnds && p.followRidge) {
            ext = ridgeRun(ink, tip, out, reach, explained);
            if (ext.empty() || strokeLength(ext, false) + (ext.front() - tip).norm() <= 1.0) continue;
        } else {
            const int steps = std::max(1, static_cast<int>(std::ceil(length)));
            for (int k = 1; k <= steps; ++k) ext.push_back(k == steps && hit && !inkEnds ? hit->point : Vec2(tip + (length * k / steps) * out));
        }
        if (e.last) suffix[e.stroke] = ext;
        else prefix[e.stroke] = Polyline(ext.rbegin(), ext.rend());
        changed = true;
    }
    if (!changed) return false;
    std::vector<Stroke> strokes;
    for (int si = 0; si < n; ++si) {
        const Stroke& s = g.stroke(si);
        std::vector<Stroke> pieces = {s};
        if (s.closed && !splits[si].empty()) {  // a ring opens at its first vertex and splits at the hits
            Stroke open = s;
            open.closed = false;
            open.points.push_back(open.points.front());
            open.width.push_back(open.width.front());
            pieces = {open};
        }
        if (!splits[si].empty()) {
            StrokeGraph one;
            Stroke st = pieces.front();
            st.time.clear();
            st.pressure.clear();
            one.addStrokeWithNodes(st);
            std::sort(splits[si].begin(), splits[si].end(), [](const auto& x, const auto& y) { return x.first > y.first; });
            const double L = strokeLength(st.points, false);
            for (const auto& [arc, point] : splits[si])  // from the far end, so the first part keeps its arc lengths
                if (arc > 1e-6 && arc < L - 1e-6) {
                    splitStroke(one, 0, arc);
                    Stroke& head = one.stroke(0);
                    head.points.back() = point;  // exactly where the prolonged end stops
                    one.stroke(one.strokeCount() - 1).points.front() = point;
                }
            pieces.assign(one.strokes().begin(), one.strokes().end());
            // splitStroke appends each later part: the first part, then the parts from the far end back
            if (pieces.size() > 2) std::reverse(pieces.begin() + 1, pieces.end());
        }
        for (size_t k = 0; k < pieces.size(); ++k) {
            Stroke& q = pieces[k];
            if (k == 0 && !prefix[si].empty()) {
                const double w0 = q.width.front();
                q.points.insert(q.points.begin(), prefix[si].begin(), prefix[si].end());
                q.width.insert(q.width.begin(), prefix[si].size(), w0);
            }
            if (k + 1 == pieces.size() && !suffix[si].empty()) {
                const double w1 = q.width.back();
                q.points.insert(q.points.end(), suffix[si].begin(), suffix[si].end());
                q.width.insert(q.width.end(), suffix[si].size(), w1);
            }
            if (!prefix[si].empty() || !suffix[si].empty()) q.time.clear(), q.pressure.clear();
            strokes.push_back(std::move(q));
        }
    }
    g = rebuild(std::move(strokes), g.canvasWidth, g.canvasHeight);
    return true;
}

double distanceToPolyline(const Vec2& q, const Polyline& pl)
{
    double best = 1e300;
    for (size_t i = 0; i + 1 < pl.size(); ++i) {
        const Vec2 e = pl[i + 1] - pl[i];
        const double len2 = e.squaredNorm();
        const double t = len2 > 0 ? std::clamp((q - pl[i]).dot(e) / len2, 0.0, 1.0) : 0.0;
        best = std::min(best, (pl[i] + t * e - q).norm());
    }
    return best;
}

// Two centerlines between the same nodes with no paper between them (within a quarter of the line's
// width everywhere) are one line: the second goes. Returns whether anything changed.
bool mergeTwins(StrokeGraph& g, const Ink& ink)
{
    for (int a = 0; a < g.strokeCount(); ++a)
        for (int b = a + 1; b < g.strokeCount(); ++b) {
            const Stroke &sa = g.stroke(a), &sb = g.stroke(b);
            if (sa.closed || sb.closed) continue;
            if (!((sa.from == sb.from && sa.to == sb.to) || (sa.from == sb.to && sa.to == sb.from))) continue;
            const double limit = 0.25 * ink.width(sa);
            bool twins = true;
            for (const Vec2& q : sb.points) twins = twins && distanceToPolyline(q, sa.points) < limit;
            for (const Vec2& q : sa.points) twins = twins && distanceToPolyline(q, sb.points) < limit;
            if (!twins) continue;
            std::vector<Stroke> strokes(g.strokes());
            strokes.erase(strokes.begin() + b);
            g = rebuild(std::move(strokes), g.canvasWidth, g.canvasHeight);
            return true;
        }
    return false;
}

// One tangential meeting (merged_lines.h): a short trunk between two junctions whose other branches at
// one of them all go on in its direction. Returns whether one was collapsed.
bool collapseOneTrunk(StrokeGraph& g, const Ink& ink, const MergedLineParams& p)
{
    const double cone = std::cos(p.trunkConeDegrees * kPi / 180.0);
    for (int v = 0; v < g.nodeCount(); ++v) {
        const Node& nd = g.node(v);
        if (nd.valence() < 3) continue;
        for (const StrokeEnd& et : nd.ends) {
            const Stroke& trunk = g.stroke(et.stroke);
            if (trunk.closed || trunk.from == trunk.to) continue;
            const int u = et.last ? trunk.from : trunk.to;
            if (g.node(u).valence() < 3) continue;
            const double w = ink.width(trunk);
            if (strokeLength(trunk.points, false) > p.trunkWidths * w) continue;
            const double probe = std::max(2.0, 2 * w);
            const Vec2 down = g.leavingDirection(et, probe);
            bool allAlong = true;
            for (const StrokeEnd& e : nd.ends)
                if (!(e == et)) allAlong = allAlong && g.leavingDirection(e, probe).dot(-down) >= cone;
            if (!allAlong) continue;
            // The trunk from v to u, and each other branch at v takes it over.
            Polyline path(trunk.points);
            std::vector<double> widths(trunk.width);
            if (et.last) {
                std::reverse(path.begin(), path.end());
                std::reverse(widths.begin(), widths.end());
            }
            std::vector<Stroke> strokes(g.strokes());
            for (const StrokeEnd& e : nd.ends) {
                if (e == et) continue;
                Stroke& s = strokes[e.stroke];
                s.time.clear();
                s.pressure.clear();
                if (e.last) {
                    s.points.insert(s.points.end(), path.begin() + 1, path.end());
                    s.width.insert(s.width.end(), widths.begin() + 1, widths.end());
                } else {
                    s.points.insert(s.points.begin(), path.rbegin(), path.rend() - 1);
                    s.width.insert(s.width.begin(), widths.rbegin(), widths.rend() - 1);
                }
            }
            strokes.erase(strokes.begin() + et.stroke);
            g = rebuild(std::move(strokes), g.canvasWidth, g.canvasHeight);
            return true;
        }
    }
    return false;
}

}  // namespace

void repairMergedLines(StrokeGraph& g, const cv::Mat& distance, double scale, const MergedLineParams& p)
{
    if (distance.empty() || g.strokeCount() == 0) return;
    const Ink ink{distance, scale};
    if (p.joinEnds) joinEndsAlongInk(g, ink, p);
    if (!p.collapseTrunks) return;
    for (int round = 0, limit = g.nodeCount(); round < limit; ++round) {
        const bool twins = mergeTwins(g, ink);
        if (!collapseOneTrunk(g, ink, p) && !twins) break;
    }
}

}  // namespace toonalgo
