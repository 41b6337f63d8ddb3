// Carrying fill regions (INTERSECTION_DATA) from a key frame onto a drawing made from it.
#include "toonalgo/opentoonz/pli_fills.h"
#include "stroke_w.h"

#include "toonalgo/core/arc_length.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

namespace toonalgo {
namespace {

// Segments of a polyline: n − 1 open, n closed (the closing one); its "vertex parameter" v runs over
// [0, segments], and fill data in polyline parameters has w = v / segments (writePli moves it onto
// the quadratics it fits).
int segments(const Stroke& s) { return s.closed ? s.size() : s.size() - 1; }

Vec2 vertex(const Stroke& s, int k) { return s.points[static_cast<size_t>(k % s.size())]; }

Vec2 pointAt(const Stroke& s, double v)
{
    const int n = segments(s);
    v = std::clamp(v, 0.0, static_cast<double>(n));
    const int j = std::min(static_cast<int>(v), n - 1);
    const double t = v - j;
    return (1 - t) * vertex(s, j) + t * vertex(s, j + 1);
}

double widthAt(const Stroke& s, double v)
{
    const int n = segments(s);
    const int j = std::clamp(static_cast<int>(v), 0, n - 1);
    const double t = std::clamp(v - j, 0.0, 1.0);
    return (1 - t) * s.width[static_cast<size_t>(j % s.size())] + t * s.width[static_cast<size_t>((j + 1) % s.size())];
}

// The vertex parameter of the point of `s` nearest to p, among v ∈ [lo, hi].
double project(const Stroke& s, const Vec2& p, double lo, double hi)
{
    const int n = segments(s);
    lo = std::clamp(lo, 0.0, static_cast<double>(n));
    hi = std::clamp(hi, 0.0, static_cast<double>(n));
    double best = lo, bestD = (pointAt(s, lo) - p).squaredNorm();
    for (int j = static_cast<int>(lo); j < n && j <= static_cast<int>(hi); ++j) {
        const Vec2 a = vertex(s, j), d = vertex(s, j + 1) - a;
        const double len2 = d.squaredNorm();
        double t = len2 > 0 ? std::clamp((p - a).dot(d) / len2, 0.0, 1.0) : 0.0;
        const double v = std::clamp(j + t, lo, hi);
        const double dist = (pointAt(s, v) - p).squaredNorm();
        if (dist < bestD) { bestD = dist; best = v; }
    }
    return best;
}

// Where a branch (load-order stroke, w) of the key lies on the target.
struct Place {
    int target = -1;      // stroke index in the target
    double v = 0;         // predicted vertex parameter there
    bool end = false;     // w = 0 or 1: a stroke end, kept exactly
    bool held = false;    // the target stroke is the key's, unchanged: v is exact
    bool reversed = false;  // the target stroke runs the other way: w → 1 − w, in ↔ out
};

// The key stroke's vertex parameter and arc-length fraction at OpenToonz's parameter w.
void keyPosition(const Stroke& s, std::vector<double> ws, double w, double& vertexParam, double& fraction)
{
    if (s.closed) ws.push_back(1.0);  // the closing segment ends where w = 1
    const std::vector<double> cum = cumulativeArcLength(s.points, s.closed);
    size_t j;
    double t;
    segmentAtW(ws, w, j, t);
    vertexParam = static_cast<double>(j) + t;
    fraction = cum.back() > 0 ? (cum[j] + t * (cum[j + 1] - cum[j])) / cum.back() : 0.0;
}

bool sameVertices(const Stroke& a, const Stroke& b)
{
    if (a.size() != b.size() || a.closed != b.closed) return false;
    for (int k = 0; k < a.size(); ++k)
        if ((a.points[k] - b.points[k]).norm() > 1e-6) return false;
    return true;
}

// Unwrapped descent fractions per target segment end: F[0..segments], increasing; closed strokes wrap
// once (F spans one unit). Empty when they run backwards (the stroke was reversed).
std::vector<double> unwrappedFractions(const Stroke& ts, const std::vector<double>& fr)
{
    std::vector<double> F;
    double lift = 0;
    const int n = segments(ts);
    for (int k = 0; k <= n; ++k) {
        double f = fr[static_cast<size_t>(k % ts.size())] + lift;
        if (!F.empty() && f < F.back() - 0.5) { lift += 1; f += 1; }  // past the start of a loop
        if (!F.empty() && f < F.back() - 1e-9) return {};
        F.push_back(f);
    }
    return F;
}

// Step 1 of a transfer: where every (stroke, w) of the key's fill data lies on the target — its
// arc-length fraction on the key stroke, found among the fractions the target stroke's vertices
// descend from — or why it cannot be placed.
struct Prediction {
    std::map<std::pair<long, double>, Place> places;
    std::map<long, int> byLoadIndex;  // load index → stroke of key.drawing
    std::string problem;
};

std::string frameName(const PliFrame& f) { return "frame " + std::to_string(f.number) + f.suffix; }

Prediction predict(const PliFrame& key, const StrokeGraph& target, const std::vector<StrokeDescent>& descent)
{
    const std::string frameName = toonalgo::frameName(key);
    Prediction out;
    if (!key.hasSourceChains()) {
        out.problem = frameName + " was not read from a level (or its strokes changed since)";
        return out;
    }
    if (static_cast<int>(descent.size()) != target.strokeCount()) {
        out.problem = "the drawing's strokes have no descent from " + frameName;
        return out;
    }
    for (size_t i = 0; i < key.loadIndex.size(); ++i) out.byLoadIndex[key.loadIndex[i]] = static_cast<int>(i);

    for (const PliFillBranch& b : key.fills) {
        if (b.stroke < 0 || out.places.count({b.stroke, b.w})) continue;  // autoclose strokes: OpenToonz rebuilds them
        const std::string name = "stroke " + std::to_string(b.stroke) + " of " + frameName;
        auto k = out.byLoadIndex.find(b.stroke);
        if (k == out.byLoadIndex.end()) {
            out.problem = frameName + ": a fill region names stroke " + std::to_string(b.stroke) + ", which was not read";
            return out;
        }
        const Stroke& ks = key.drawing.stroke(k->second);
        Place p;
        for (int i = 0; i < target.strokeCount(); ++i)
            if (descent[i].keyStroke == ks.id) {
                if (p.target >= 0) {
                    out.problem = name + " is split into pieces";
                    return out;
                }
                p.target = i;
            }
        if (p.target < 0) {
            out.problem = name + " has no counterpart";
            return out;
        }
        const Stroke& ts = target.stroke(p.target);
        const std::vector<double>& fr = descent[p.target].keyFraction;
        if (ts.closed != ks.closed || ts.size() < 2 || fr.size() != ts.points.size()) {
            out.problem = name + " changed from open to closed or back";
            return out;
        }
        // A target stroke running the other way (B matched reversed) is read through 1 − fraction.
        std::vector<double> F = unwrappedFractions(ts, fr);
        if (F.empty()) {
            std::vector<double> back(fr.size());
            for (size_t q = 0; q < fr.size(); ++q) back[q] = 1 - fr[q];
            F = unwrappedFractions(ts, back);
            p.reversed = true;
            if (F.empty()) {
                out.problem = name + " runs back and forth";
                return out;
            }
        }
        double vertexParam = 0, u = 0;
        keyPosition(ks, key.vertexW[static_cast<size_t>(k->second)], b.w, vertexParam, u);
        if (p.reversed) u = 1 - u;
        p.held = !p.reversed && sameVertices(ks, ts);
        p.end = b.w == 0.0 || b.w == 1.0;
        const int n = segments(ts);
        if (p.end) {
            // Its ends stay its ends (a loop keeps its start).
            if (std::abs(F.front()) > 1e-9 || std::abs(F.back() - 1) > 1e-9) {
                out.problem = name + " lost an end";
                return out;
            }
            p.v = (b.w == 1.0) != p.reversed ? n : 0.0;
        } else if (p.held) {
            p.v = vertexParam;
        } else {
            if (u < F.front()) u += 1;  // a loop whose samples start past the key's start
            size_t j = static_cast<size_t>(std::upper_bound(F.begin(), F.end(), u) - F.begin());
            if (j == 0 || (j == F.size() && u > F.back() + 1e-9)) {
                out.problem = name + " is hidden where its fill region meets it";
                return out;
            }
            j = std::min(j, F.size() - 1);
            const double span = F[j] - F[j - 1];
            p.v = static_cast<double>(j - 1) + (span > 0 ? std::clamp((u - F[j - 1]) / span, 0.0, 1.0) : 0.0);
        }
        out.places[{b.stroke, b.w}] = p;
    }
    return out;
}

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

// The intersections of a key's fill data: per run of branches with one |index|, its distinct
// (stroke, w) on real strokes.
std::vector<std::vector<std::pair<long, double>>> intersections(const PliFrame& key)
{
    std::vector<std::vector<std::pair<long, double>>> out;
    for (size_t i = 0; i < key.fills.size();) {
        size_t j = i;
        while (j < key.fills.size() && std::labs(key.fills[j].intersection) == std::labs(key.fills[i].intersection)) ++j;
        std::vector<std::pair<long, double>> ids;
        for (size_t b = i; b < j; ++b)
            if (key.fills[b].stroke >= 0 && std::find(ids.begin(), ids.end(), std::make_pair(key.fills[b].stroke, key.fills[b].w)) == ids.end())
                ids.emplace_back(key.fills[b].stroke, key.fills[b].w);
        out.push_back(std::move(ids));
        i = j;
    }
    return out;
}

// How far apart the key's own flattened strokes pass at an intersection (OpenToonz computed its
// crossings on the quadratics; a few px can separate them on the polylines).
double keyGap(const PliFrame& key, const Prediction& pr, const std::vector<std::pair<long, double>>& ids)
{
    Vec2 mean(0, 0);
    std::vector<Vec2> pts;
    for (const auto& id : ids) {
        const int k = pr.byLoadIndex.at(id.first);
        double vertexParam = 0, fraction = 0;
        keyPosition(key.drawing.stroke(k), key.vertexW[static_cast<size_t>(k)], id.second, vertexParam, fraction);
        pts.push_back(pointAt(key.drawing.stroke(k), vertexParam));
        mean += pts.back();
    }
    mean /= static_cast<double>(pts.size());
    double gap = 0;
    for (const Vec2& q : pts) gap = std::max(gap, 2 * (q - mean).norm());
    return gap;
}

}  // namespace

ContactRepair keepContacts(const PliFrame& key, StrokeGraph& target, const std::vector<StrokeDescent>& descent,
                           const ContactParams& contacts, const FillTransferParams& params)
{
    ContactRepair out;
    if (key.fills.empty()) return out;
    const Prediction pr = predict(key, target, descent);
    if (!pr.problem.empty()) return out;
    Crossings search(target, params.slideWeight);
    for (const auto& ids : intersections(key)) {
        if (ids.size() != 2 || ids[0].first == ids[1].first) continue;  // two strokes meeting
        const Place &a = pr.places.at(ids[0]), &b = pr.places.at(ids[1]);
        if (a.held && b.held) continue;
        // Still meeting?
        double va = a.v, vb = b.v;
        if (a.end) vb = search.nearest(b, pointAt(target.stroke(a.target), a.v));
        else if (b.end) va = search.nearest(a, pointAt(target.stroke(b.target), b.v));
        else search.meet(a, b, va, vb);
        const double gap = (pointAt(target.stroke(a.target), va) - pointAt(target.stroke(b.target), vb)).norm();
        const double width = std::max(widthAt(target.stroke(a.target), va), widthAt(target.stroke(b.target), vb));
        if (gap <= keyGap(key, pr, ids) + std::max(params.minTolerance, params.widthFraction * width)) continue;
        if (gap > std::max(contacts.maxMove, contacts.maxMoveWidths * width)) continue;  // a real separation
        // The stroke whose free end is there moves (the nearer end, if both are).
        auto endDistance = [&](const Place& p) {
            const Stroke& s = target.stroke(p.target);
            if (s.closed) return std::numeric_limits<double>::infinity();
            const double total = search.arcAt(p.target, segments(s)), at = search.arcAt(p.target, p.v);
            const bool last = at > 0.5 * total;
            const Node& n = target.node(last ? s.to : s.from);
            if (n.ends.size() != 1 || std::min(at, total - at) > contacts.endShare * total) return std::numeric_limits<double>::infinity();
            return std::min(at, total - at);
        };
        const double da = endDistance(a), db = endDistance(b);
        if (!std::isfinite(da) && !std::isfinite(db)) continue;
        const Place& e = da <= db ? a : b;
        const Place& o = da <= db ? b : a;
        // Bring the key's crossing point of e onto o, with its overshoot.
        Stroke& s = target.stroke(e.target);
        const Vec2 from = pointAt(s, e.v);
        const Vec2 d = pointAt(target.stroke(o.target), search.nearest(o, from)) - from;
        const double total = search.arcAt(e.target, segments(s)), at = search.arcAt(e.target, e.v);
        const bool last = at > 0.5 * total;
        const double fade = std::max(3 * d.norm(), contacts.fade * total);
        for (int k = 0; k < s.size(); ++k) {
            const double ak = search.arcAt(e.target, k);
            const double beyond = last ? ak - at : at - ak;  // > 0: between the crossing and the end
            const double weight = beyond >= 0 ? 1.0 : std::max(0.0, 1 + beyond / fade);
            s.points[k] += weight * d;
        }
        const int node = last ? s.to : s.from;
        target.node(node).pos = last ? s.points.back() : s.points.front();
        target.sortEnds(node);
        search.strokeMoved(e.target);
        ++out.moved;
        out.largestMove = std::max(out.largestMove, d.norm());
    }
    return out;
}

std::vector<StrokeDescent> descentFrom(const std::vector<StrokeOrigin>& origins, bool fromA)
{
    std::vector<StrokeDescent> descent;
    for (const StrokeOrigin& o : origins) descent.push_back({fromA ? o.strokeA : o.strokeB, fromA ? o.fractionA : o.fractionB});
    return descent;
}

std::vector<StrokeDescent> sameStrokes(const StrokeGraph& target)
{
    std::vector<StrokeDescent> d(static_cast<size_t>(target.strokeCount()));
    for (int i = 0; i < target.strokeCount(); ++i) {
        const Stroke& s = target.stroke(i);
        d[i].keyStroke = s.id;
        const std::vector<double> cum = cumulativeArcLength(s.points, s.closed);
        for (int k = 0; k < s.size(); ++k) d[i].keyFraction.push_back(cum.back() > 0 ? cum[k] / cum.back() : 0.0);
    }
    return d;
}

FillTransfer transferFills(const PliFrame& key, const StrokeGraph& target, const FillTransferParams& params)
{
    return transferFills(key, target, sameStrokes(target), params);
}

FillTransfer transferFills(const PliFrame& key, const StrokeGraph& target, const std::vector<StrokeDescent>& descent,
                           const FillTransferParams& params)
{
    FillTransfer out;
    if (key.fills.empty()) return out;
    const Prediction pr = predict(key, target, descent);
    if (!pr.problem.empty()) {
        out.problem = pr.problem;
        return out;
    }
    const auto& places = pr.places;

    // 2. Per intersection, find the crossing on the target and move every interior w there: the
    //    stroke end through it when there is one; else where the first two strokes cross (or come
    //    closest), among all their crossings the one that slid least from where the key had it.
    Crossings search(target, params.slideWeight);
    std::map<std::pair<long, double>, double> moved;  // (stroke, key w) → target vertex parameter
    for (const auto& ids : intersections(key)) {
        if (ids.empty()) continue;
        bool allHeld = true;
        Vec2 crossing(0, 0);
        int ends = 0;
        for (const auto& id : ids) {
            const Place& p = places.at(id);
            allHeld = allHeld && p.held;
            if (p.end) { crossing += pointAt(target.stroke(p.target), p.v); ++ends; }
        }
        if (allHeld || ids.size() == 1) {
            for (const auto& id : ids) moved[id] = places.at(id).v;
            crossing = pointAt(target.stroke(places.at(ids[0]).target), moved[ids[0]]);
        } else {
            if (ends > 0) crossing /= ends;
            else {
                double v0, v1;
                search.meet(places.at(ids[0]), places.at(ids[1]), v0, v1);
                moved[ids[0]] = v0;
                moved[ids[1]] = v1;
                crossing = 0.5 * (pointAt(target.stroke(places.at(ids[0]).target), v0) + pointAt(target.stroke(places.at(ids[1]).target), v1));
            }
            for (const auto& id : ids) {
                const Place& p = places.at(id);
                if (p.end) moved[id] = p.v;
                else if (!moved.count(id)) moved[id] = search.nearest(p, crossing);
            }
        }
        if (allHeld) continue;  // as in the key
        // Every stroke through the intersection must still pass through it (as closely as in the key).
        const double allowed = keyGap(key, pr, ids);
        for (const auto& id : ids) {
            const Place& p = places.at(id);
            const Stroke& ts = target.stroke(p.target);
            const double gap = (pointAt(ts, moved[id]) - crossing).norm();
            out.largestGap = std::max(out.largestGap, gap);
            if (gap > allowed + std::max(params.minTolerance, params.widthFraction * widthAt(ts, moved[id]))) {
                out.problem = "an intersection of " + frameName(key) + " came apart (stroke " + std::to_string(id.first) + " passes " +
                              std::to_string(gap).substr(0, 5) + " px from it)";
                return out;
            }
        }
    }

    // 3. w keeps its order along every stroke (OpenToonz links branches by it): crossings the search
    //    put out of order by less than a pixel (near-coincident ones, an autoclose point beside a
    //    crossing) are put back in the key's order; farther, the drawing changed and nothing is carried.
    //    Interior w stays inside (0, 1) (0 and 1 mean ends).
    std::map<int, std::vector<std::pair<double, std::pair<long, double>>>> along;  // target stroke → (key order, id)
    for (const auto& [id, p] : places) along[p.target].push_back({p.reversed ? 1 - id.second : id.second, id});
    for (auto& [stroke, list] : along) {
        std::sort(list.begin(), list.end());
        const double n = segments(target.stroke(stroke));
        auto param = [&](const std::pair<long, double>& id) -> double& {
            const Place& p = places.at(id);
            if (p.end) moved[id] = p.v;
            return moved[id];
        };
        for (size_t k = 1; k < list.size(); ++k) {
            double &prev = param(list[k - 1].second), &cur = param(list[k].second);
            if (list[k].first == list[k - 1].first || cur > prev) continue;
            if (search.arcAt(stroke, prev) - search.arcAt(stroke, cur) < 1.0 && !places.at(list[k].second).end) {
                cur = std::min(prev + 1e-7, n);
                continue;
            }
            out.problem = "the intersections along stroke " + std::to_string(list[k].second.first) + " of " + frameName(key) + " changed order";
            return out;
        }
    }
    // 4. The branches with their strokes renumbered and w moved.
    for (PliFillBranch b : key.fills) {
        if (b.stroke >= 0) {
            const Place& p = places.at({b.stroke, b.w});
            const double n = segments(target.stroke(p.target));
            const double w = p.end ? p.v / n : std::clamp(moved.at({b.stroke, b.w}) / n, 1e-9, 1 - 1e-9);
            b.stroke = p.target;
            b.w = w;
            if (p.reversed) b.intersection = -b.intersection;  // getting out along the stroke's new direction
        }
        out.fills.push_back(b);
    }
    return out;
}

}  // namespace toonalgo
