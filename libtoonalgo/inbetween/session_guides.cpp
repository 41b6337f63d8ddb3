// The artist's guide-stroke edits of BetweenIT (seed 6.4) on an inbetweening session: unmatch, split and
// merge at salient points, redrawn trajectories, occluded lines and the visibility of their pieces.
// Every edit rebuilds the session's models (session.cpp).
#include "session_state.h"

#include "guide_geometry.h"

#include "toonalgo/core/arc_length.h"
#include "toonalgo/core/error.h"
#include "toonalgo/core/graph_edit.h"
#include "toonalgo/core/resample.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>
#include <sstream>

namespace toonalgo {
using guide::closestOnStroke;
using guide::nearestStroke;
using inbetween_detail::IdPair;

namespace {

// Parameter u ∈ [0, 1] on segment p→q where it crosses a→b, if it does.
bool segmentsCross(const Vec2& p, const Vec2& q, const Vec2& a, const Vec2& b, double& u)
{
    const Vec2 r = q - p, s = b - a;
    const double den = r.x() * s.y() - r.y() * s.x();
    if (std::abs(den) < 1e-12) return false;
    const Vec2 ap = a - p;
    u = (ap.x() * s.y() - ap.y() * s.x()) / den;
    const double v = (ap.x() * r.y() - ap.y() * r.x()) / den;
    return u > 1e-9 && u < 1 - 1e-9 && v >= 0 && v <= 1;
}

// Polyline evaluated by arc-length fraction.
Vec2 alongPolyline(const Polyline& line, const std::vector<double>& cum, double f)
{
    const double s = std::clamp(f, 0.0, 1.0) * cum.back();
    const size_t k = std::min(line.size() - 2, static_cast<size_t>(std::upper_bound(cum.begin(), cum.end(), s) - cum.begin()) - 1);
    const double seg = cum[k + 1] - cum[k];
    const double t = seg > 0 ? (s - cum[k]) / seg : 0.0;
    return line[k] + t * (line[k + 1] - line[k]);
}

void updateHidden(Stroke& s)
{
    std::vector<double> breaks;
    std::stringstream ss(s.properties["occlusion"]);
    std::string item;
    while (std::getline(ss, item, ',')) breaks.push_back(std::strtod(item.c_str(), nullptr));
    const std::string& visible = s.properties["occlusion_visible"];
    std::string hidden;
    for (size_t k = 0; k + 1 < breaks.size(); ++k)
        if (k < visible.size() && visible[k] == '0') {
            if (!hidden.empty()) hidden += ',';
            hidden += std::to_string(breaks[k]) + ":" + std::to_string(breaks[k + 1]);
        }
    if (hidden.empty()) s.properties.erase("hidden");
    else s.properties["hidden"] = hidden;
}

}  // namespace

int InbetweenSession::unmatchAlong(Key key, const Polyline& guide, double radius)
{
    const StrokeGraph& g = d_->key(key);
    std::vector<int> ids;
    for (const Stroke& s : g.strokes()) {
        // Along the guide: most of the stroke lies within `radius` of it.
        if (guide::shareAlong(s, guide, radius) > 0.5) ids.push_back(s.id);
    }
    const size_t before = d_->pairs.size();
    d_->pairs.erase(std::remove_if(d_->pairs.begin(), d_->pairs.end(),
                                   [&](const IdPair& p) { return std::find(ids.begin(), ids.end(), key == Key::A ? p.a : p.b) != ids.end(); }),
                    d_->pairs.end());
    const int removed = static_cast<int>(before - d_->pairs.size());
    if (removed) d_->rebuild();
    return removed;
}

bool InbetweenSession::splitAlong(const Polyline& guide, double radius)
{
    if (guide.size() < 2) throw Error("split: the guide stroke needs two points");
    const Vec2 start = guide.front(), end = guide.back();
    int bestPair = -1;
    double bestD = std::numeric_limits<double>::infinity();
    for (size_t i = 0; i < d_->pairs.size(); ++i) {
        const int a = d_->A.findStroke(d_->pairs[i].a), b = d_->B.findStroke(d_->pairs[i].b);
        const double da = closestOnStroke(d_->A.stroke(a), start).first, db = closestOnStroke(d_->B.stroke(b), end).first;
        if (da <= radius && db <= radius && da + db < bestD) { bestD = da + db; bestPair = static_cast<int>(i); }
    }
    if (bestPair < 0) return false;
    const IdPair p = d_->pairs[bestPair];
    const int a = d_->A.findStroke(p.a), b = d_->B.findStroke(p.b);
    const double sa = closestOnStroke(d_->A.stroke(a), start).second, sb = closestOnStroke(d_->B.stroke(b), end).second;
    const double la = strokeLength(d_->A.stroke(a)), lb = strokeLength(d_->B.stroke(b));
    if (!(sa > 1e-6 && sa < la - 1e-6 && sb > 1e-6 && sb < lb - 1e-6)) return false;  // at an end already
    d_->A.node(splitStroke(d_->A, a, sa)).salient = true;
    d_->B.node(splitStroke(d_->B, b, sb)).salient = true;
    const int newA = d_->A.stroke(d_->A.strokeCount() - 1).id, newB = d_->B.stroke(d_->B.strokeCount() - 1).id;
    d_->pairs.erase(d_->pairs.begin() + bestPair);
    // The first part of A goes with B's first part, or with its second part when B runs the other way.
    d_->pairs.push_back({p.a, p.reversed ? newB : p.b, p.reversed, 0});
    d_->pairs.push_back({newA, p.reversed ? p.b : newB, p.reversed, 0});
    d_->rebuild();
    return true;
}

bool InbetweenSession::mergeAlong(Key key, const Polyline& guide, double radius)
{
    if (guide.size() < 2) throw Error("merge: the guide stroke needs two points");
    StrokeGraph& g = d_->key(key);
    const int s1 = nearestStroke(g, guide.front(), radius);
    const int s2 = s1 < 0 ? -1 : nearestStroke(g, guide.back(), radius, s1);
    if (s1 < 0 || s2 < 0) return false;
    int node = -1;
    for (int n1 : {g.stroke(s1).from, g.stroke(s1).to})
        for (int n2 : {g.stroke(s2).from, g.stroke(s2).to})
            if (n1 == n2) node = n1;
    if (node < 0) return false;
    const int id1 = g.stroke(s1).id, id2 = g.stroke(s2).id;
    d_->pairs.erase(std::remove_if(d_->pairs.begin(), d_->pairs.end(),
                                   [&](const IdPair& p) { const int id = key == Key::A ? p.a : p.b; return id == id1 || id == id2; }),
                    d_->pairs.end());
    mergeStrokes(g, node, s1, s2);
    // The merged stroke looks for its partner (earlier matches stay) — without the coverage splits of
    // autoMatch, which would cut it again where the other key is still split: the artist just joined it.
    Matching m = d_->toMatching();
    extendMatching(d_->A, d_->B, d_->mp, m);
    d_->fromMatching(m);
    d_->rebuild();
    return true;
}

bool InbetweenSession::redrawTrajectory(const Polyline& guide, double radius)
{
    if (guide.size() < 2) throw Error("trajectory: the guide stroke needs two points");
    const int best = trajectoryNodeNear(guide.front(), radius);
    if (best < 0) return false;
    const Vec2 a0 = d_->A.node(best).pos, a1 = d_->B.node(d_->model->partnerNode(best)).pos;
    // Retro-fit by the similarity taking the guide's ends onto the key positions.
    const Vec2 g0 = guide.front(), g1 = guide.back();
    const std::complex<double> gz(g1.x() - g0.x(), g1.y() - g0.y()), kz(a1.x() - a0.x(), a1.y() - a0.y());
    if (std::abs(gz) < 1e-9) return false;
    const std::complex<double> z = kz / gz;
    Polyline fitted;
    for (const Vec2& p : guide) {
        const std::complex<double> q = std::complex<double>(a0.x(), a0.y()) + z * std::complex<double>(p.x() - g0.x(), p.y() - g0.y());
        fitted.emplace_back(q.real(), q.imag());
    }
    fitted.front() = a0;
    fitted.back() = a1;
    const std::vector<double> cum = cumulativeArcLength(fitted, false);
    d_->trajectories[d_->A.node(best).id] = [fitted, cum](double t) { return alongPolyline(fitted, cum, t); };
    d_->rebuild();
    return true;
}

int InbetweenSession::trajectoryNodeNear(const Vec2& p, double radius) const
{
    int best = -1;
    double bestD = radius;
    for (int n : d_->model->movingNodes()) {
        const double dist = (d_->A.node(n).pos - p).norm();
        if (dist <= bestD) { bestD = dist; best = n; }
    }
    return best;
}

void InbetweenSession::setTrajectory(int nodeId, std::function<Vec2(double)> trajectory)
{
    if (d_->A.findNode(nodeId) < 0) throw Error("trajectory: no node " + std::to_string(nodeId) + " in key A");
    d_->trajectories[nodeId] = std::move(trajectory);
    d_->rebuild();
}

int InbetweenSession::extendOccluded(Key key, const Polyline& guide, double radius)
{
    if (guide.size() < 2) throw Error("occlusion: the guide stroke needs two points");
    StrokeGraph& g = d_->key(key);
    int si = -1;
    bool atStart = false;
    double bestD = radius;
    for (int i = 0; i < g.strokeCount(); ++i) {
        const Stroke& s = g.stroke(i);
        if (s.closed) continue;
        for (bool first : {true, false}) {
            const double dd = ((first ? s.points.front() : s.points.back()) - guide.front()).norm();
            if (dd <= bestD) { bestD = dd; si = i; atStart = first; }
        }
    }
    if (si < 0) return 0;
    if (atStart) reverseStroke(g, si);  // extend at the last vertex
    Stroke& s = g.stroke(si);
    const double originalLength = strokeLength(s);
    const double w = s.width.back();
    for (size_t k = 1; k < guide.size(); ++k) {
        s.points.push_back(guide[k]);
        s.width.push_back(w);
    }
    s.time.clear();
    s.pressure.clear();
    // The stroke now ends at the guide's end: a node of its own unless it was alone at its old end.
    if (g.node(s.to).valence() == 1) {
        g.node(s.to).pos = s.points.back();
    } else {
        const int fresh = g.addNode(s.points.back());
        g.stroke(si).to = fresh;
    }
    g.rebuildIncidence();
    Stroke& ext = g.stroke(si);
    // Cut the extension where it crosses the other strokes of the key.
    const std::vector<double> cum = cumulativeArcLength(ext.points, false);
    const double total = cum.back();
    const int first = static_cast<int>(std::upper_bound(cum.begin(), cum.end(), originalLength - 1e-9) - cum.begin()) - 1;
    std::vector<double> breaks{originalLength / total};
    for (int k = std::max(first, 0); k + 1 < ext.size(); ++k)
        for (int o = 0; o < g.strokeCount(); ++o) {
            if (o == si) continue;
            const Stroke& other = g.stroke(o);
            const int segs = other.closed ? other.size() : other.size() - 1;
            for (int j = 0; j < segs; ++j) {
                double u = 0;
                if (segmentsCross(ext.points[k], ext.points[k + 1], other.points[j], other.points[(j + 1) % other.size()], u)) {
                    const double at = (cum[k] + u * (cum[k + 1] - cum[k])) / total;
                    if (at > breaks.front() + 1e-9) breaks.push_back(at);
                }
            }
        }
    std::sort(breaks.begin() + 1, breaks.end());
    breaks.push_back(1.0);
    std::string list, visible;
    for (size_t k = 0; k < breaks.size(); ++k) list += (k ? "," : "") + std::to_string(breaks[k]);
    for (size_t k = 0; k + 1 < breaks.size(); ++k) visible += k % 2 ? '1' : '0';  // the first piece is hidden
    ext.properties["occlusion"] = list;
    ext.properties["occlusion_visible"] = visible;
    updateHidden(ext);
    d_->rebuild();
    return static_cast<int>(breaks.size()) - 1;
}

void InbetweenSession::setPieceVisible(Key key, int strokeId, int piece, bool visible)
{
    StrokeGraph& g = d_->key(key);
    const int si = g.findStroke(strokeId);
    if (si < 0) throw Error("visibility: no stroke " + std::to_string(strokeId));
    Stroke& s = g.stroke(si);
    std::string& bits = s.properties["occlusion_visible"];
    if (piece < 0 || piece >= static_cast<int>(bits.size())) throw Error("visibility: stroke " + std::to_string(strokeId) + " has no piece " + std::to_string(piece));
    bits[piece] = visible ? '1' : '0';
    updateHidden(s);
    d_->rebuild();
}

}  // namespace toonalgo
