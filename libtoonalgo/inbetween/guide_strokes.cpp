// Guide strokes by mode (seed 6.4): the guide's geometry picks the key and the operation, then the
// session's tool applies it.
#include "toonalgo/inbetween/guide_strokes.h"

#include "guide_geometry.h"

#include "toonalgo/core/arc_length.h"
#include "toonalgo/core/error.h"
#include "toonalgo/core/resample.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace toonalgo {
namespace {

using guide::closestOnStroke;
using guide::nearestStroke;

const char* keyName(Key k) { return k == Key::A ? "A" : "B"; }

std::string px(double v)
{
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.1f px", v);
    return buf;
}

std::string idList(const std::vector<int>& ids)
{
    std::string out;
    for (int id : ids) out += (out.empty() ? "" : ", ") + std::to_string(id);
    return out;
}

// Mean distance of a stroke's 16 samples to the guide: how closely the guide follows it (px).
double meanDistance(const Stroke& s, const Polyline& guide)
{
    const Stroke r = resampleCount(s, 16);
    double total = 0;
    for (const Vec2& p : r.points) total += guide::distanceToPolyline(guide, p);
    return total / std::max(1, r.size());
}

Polyline reversed(Polyline g)
{
    std::reverse(g.begin(), g.end());
    return g;
}

// Correspondence editing: "to remove strokes from the matched set, the user draws a guide stroke along
// them on one of the keys. To extend the matched set, the user draws a guide stroke, providing a new
// seed for the next round of CTA."
void correspondence(InbetweenSession& s, const Polyline& g, const GuideParams& p, GuideResult& r)
{
    const Matching m = s.matching();
    // Unmatch: of the keys with matched strokes the guide runs along, the one it follows most closely.
    struct Along { Key key; std::vector<int> matchedIds, allIds; double fit; };
    std::vector<Along> along;
    for (Key k : {Key::A, Key::B}) {
        const StrokeGraph& key = s.key(k);
        Along a{k, {}, {}, 0.0};
        for (int i = 0; i < key.strokeCount(); ++i) {
            if (guide::shareAlong(key.stroke(i), g, p.alongRadius) <= 0.5) continue;
            a.allIds.push_back(key.stroke(i).id);
            a.fit += meanDistance(key.stroke(i), g);
            const bool matched = std::any_of(m.pairs.begin(), m.pairs.end(), [&](const StrokeMatch& pm) { return (k == Key::A ? pm.a : pm.b) == i; });
            if (matched) a.matchedIds.push_back(key.stroke(i).id);
        }
        if (!a.allIds.empty()) a.fit /= static_cast<double>(a.allIds.size());
        along.push_back(a);
    }
    const Along* best = nullptr;
    for (const Along& a : along)
        if (!a.matchedIds.empty() && (!best || a.fit < best->fit)) best = &a;
    if (best) {
        r.op = "unmatch";
        r.key = best->key;
        r.guide = g;
        r.count = s.unmatchAlong(best->key, g, p.alongRadius);
        r.applied = r.count > 0;
        r.detail = "unmatched " + std::to_string(r.count) + " stroke(s) of key " + keyName(best->key) + " (ids " + idList(best->matchedIds) + ")";
        return;
    }
    // Seed: from a stroke of A to a stroke of B, drawn either way round.
    const StrokeGraph &A = s.key(Key::A), &B = s.key(Key::B);
    Polyline oriented = g;
    int a = nearestStroke(A, g.front(), p.radius), b = nearestStroke(B, g.back(), p.radius);
    if (a < 0 || b < 0) {
        oriented = reversed(g);
        a = nearestStroke(A, oriented.front(), p.radius);
        b = nearestStroke(B, oriented.back(), p.radius);
    }
    if (a < 0 || b < 0) {
        for (const Along& al : along)
            if (!al.allIds.empty()) {
                r.op = "unmatch";
                r.key = al.key;
                r.detail = std::string("runs along stroke(s) ") + idList(al.allIds) + " of key " + keyName(al.key) + ", unmatched already";
                return;
            }
        r.detail = "neither along matched strokes of one key nor from a stroke of A to a stroke of B (within " + px(p.radius) + ")";
        return;
    }
    r.op = "seed";
    r.guide = oriented;
    r.strokeA = A.stroke(a).id;
    r.strokeB = B.stroke(b).id;
    for (const StrokeMatch& pm : m.pairs) {
        if (pm.a == a && pm.b == b) { r.detail = "strokes " + std::to_string(r.strokeA) + " (A) and " + std::to_string(r.strokeB) + " (B) are matched already"; return; }
        if (pm.a == a || pm.b == b) {
            r.detail = "stroke " + std::to_string(pm.a == a ? r.strokeA : r.strokeB) + " of key " + (pm.a == a ? "A" : "B") +
                       " is matched to another stroke: unmatch it first (a CTA round keeps earlier matches)";
            return;
        }
    }
    const size_t before = m.pairs.size();
    r.applied = s.addSeed(r.strokeA, r.strokeB);
    r.count = static_cast<int>(s.matching().pairs.size() - before);
    r.detail = r.applied ? "seeded a CTA round from strokes " + std::to_string(r.strokeA) + " (A) and " + std::to_string(r.strokeB) + " (B): " +
                               std::to_string(r.count) + " new pair(s)"
                         : "strokes " + std::to_string(r.strokeA) + " (A) and " + std::to_string(r.strokeB) + " (B) are not similar (E ≥ T_E)";
}

// Salient-point editing: "a guide stroke that passes through the matching stroke pair … splits each
// stroke"; "connecting two adjacent strokes with a guide stroke" merges them.
void salient(InbetweenSession& s, const Polyline& g, const GuideParams& p, GuideResult& r)
{
    const StrokeGraph &A = s.key(Key::A), &B = s.key(Key::B);
    const Matching m = s.matching();
    double bestSplit = std::numeric_limits<double>::infinity();
    int splitPair = -1;
    Polyline splitGuide;
    for (const Polyline& o : {g, reversed(g)})
        for (size_t i = 0; i < m.pairs.size(); ++i) {
            const Stroke &sa = A.stroke(m.pairs[i].a), &sb = B.stroke(m.pairs[i].b);
            const auto [da, at] = closestOnStroke(sa, o.front());
            const auto [db, bt] = closestOnStroke(sb, o.back());
            const bool interior = at > 1e-6 && at < strokeLength(sa) - 1e-6 && bt > 1e-6 && bt < strokeLength(sb) - 1e-6;
            if (da <= p.radius && db <= p.radius && interior && da + db < bestSplit) {
                bestSplit = da + db;
                splitPair = static_cast<int>(i);
                splitGuide = o;
            }
        }
    double bestMerge = std::numeric_limits<double>::infinity();
    Key mergeKey = Key::A;
    int merge1 = -1, merge2 = -1;
    for (Key k : {Key::A, Key::B}) {
        const StrokeGraph& key = s.key(k);
        const int s1 = nearestStroke(key, g.front(), p.radius);
        const int s2 = s1 < 0 ? -1 : nearestStroke(key, g.back(), p.radius, s1);
        if (s2 < 0) continue;
        const Stroke &t1 = key.stroke(s1), &t2 = key.stroke(s2);
        const bool adjacent = t1.from == t2.from || t1.from == t2.to || t1.to == t2.from || t1.to == t2.to;
        const double d = closestOnStroke(t1, g.front()).first + closestOnStroke(t2, g.back()).first;
        if (adjacent && d < bestMerge) { bestMerge = d; mergeKey = k; merge1 = s1; merge2 = s2; }
    }
    if (splitPair >= 0 && bestSplit <= bestMerge) {
        r.op = "split";
        r.guide = splitGuide;
        r.strokeA = A.stroke(m.pairs[splitPair].a).id;
        r.strokeB = B.stroke(m.pairs[splitPair].b).id;
        r.applied = s.splitAlong(splitGuide, p.radius);
        r.detail = r.applied ? "split stroke " + std::to_string(r.strokeA) + " (A) and its partner " + std::to_string(r.strokeB) + " (B): a new salient point"
                             : "the guide's ends fall on the ends of strokes " + std::to_string(r.strokeA) + " (A) / " + std::to_string(r.strokeB) + " (B)";
        return;
    }
    if (merge1 >= 0) {
        const StrokeGraph& key = s.key(mergeKey);
        const int id1 = key.stroke(merge1).id, id2 = key.stroke(merge2).id;
        r.op = "merge";
        r.key = mergeKey;
        r.guide = g;
        r.applied = s.mergeAlong(mergeKey, g, p.radius);
        const StrokeGraph& after = s.key(mergeKey);
        r.strokeA = after.findStroke(id1) >= 0 ? id1 : id2;
        r.detail = r.applied ? "merged strokes " + std::to_string(id1) + " and " + std::to_string(id2) + " of key " + keyName(mergeKey) + " into stroke " +
                                   std::to_string(r.strokeA)
                             : "strokes " + std::to_string(id1) + " and " + std::to_string(id2) + " of key " + keyName(mergeKey) + " could not be merged";
        return;
    }
    r.detail = "neither across a matched pair (start on a stroke of A, end on its partner in B) nor joining two adjacent strokes of one key (within " +
               px(p.radius) + ")";
}

// Trajectory drawing: the node's new path, "retrofit through a similarity transformation … to meet
// the end constraints".
void trajectory(InbetweenSession& s, const Polyline& g, const GuideParams& p, GuideResult& r)
{
    r.op = "trajectory";
    r.guide = g;
    const int n = s.trajectoryNodeNear(g.front(), p.radius);
    if (n < 0) { r.detail = "no moving node of key A within " + px(p.radius) + " of the guide's start"; return; }
    r.node = s.key(Key::A).node(n).id;
    if ((g.back() - g.front()).norm() < 1e-9) { r.detail = "the guide's ends coincide: no path to fit"; return; }
    const Vec2 target = s.key(Key::B).node(s.model().partnerNode(n)).pos;
    const double off = (g.back() - target).norm();
    r.applied = s.redrawTrajectory(g, p.radius);
    r.detail = "node " + std::to_string(r.node) + " follows the guide (its end lay " + px(off) + " from the node's place in key B)";
}

// Occluded lines: "the user may extend a stroke past its occlusion point by drawing a guide stroke".
void occlusion(InbetweenSession& s, const Polyline& g, const GuideParams& p, GuideResult& r)
{
    r.op = "occlusion";
    r.guide = g;
    double best = p.radius;
    int si = -1;
    for (Key k : {Key::A, Key::B}) {
        const StrokeGraph& key = s.key(k);
        for (int i = 0; i < key.strokeCount(); ++i) {
            const Stroke& st = key.stroke(i);
            if (st.closed) continue;
            for (const Vec2& end : {st.points.front(), st.points.back()})
                if ((end - g.front()).norm() <= best) { best = (end - g.front()).norm(); si = i; r.key = k; }
        }
    }
    if (si < 0) { r.detail = "no stroke end of either key within " + px(p.radius) + " of the guide's start"; return; }
    r.strokeA = s.key(r.key).stroke(si).id;
    r.count = s.extendOccluded(r.key, g, p.radius);
    r.applied = r.count > 0;
    r.detail = "stroke " + std::to_string(r.strokeA) + " of key " + keyName(r.key) + " extended by " + px(strokeLength(g, false)) + ": " + std::to_string(r.count) +
               " piece(s), the first hidden";
}

}  // namespace

GuideMode guideModeFromName(const std::string& name)
{
    for (GuideMode m : {GuideMode::Correspondence, GuideMode::Salient, GuideMode::Trajectory, GuideMode::Occlusion})
        if (name == guideModeName(m)) return m;
    throw Error("unknown guide mode '" + name + "' (correspondence, salient, trajectory, occlusion)");
}

const char* guideModeName(GuideMode mode)
{
    switch (mode) {
    case GuideMode::Correspondence: return "correspondence";
    case GuideMode::Salient: return "salient";
    case GuideMode::Trajectory: return "trajectory";
    case GuideMode::Occlusion: return "occlusion";
    }
    return "";
}

GuideResult applyGuide(InbetweenSession& session, GuideMode mode, const Polyline& guide, const GuideParams& params)
{
    if (guide.size() < 2) throw Error(std::string(guideModeName(mode)) + " guide: needs at least 2 points");
    GuideResult r;
    r.mode = mode;
    switch (mode) {
    case GuideMode::Correspondence: correspondence(session, guide, params, r); break;
    case GuideMode::Salient: salient(session, guide, params, r); break;
    case GuideMode::Trajectory: trajectory(session, guide, params, r); break;
    case GuideMode::Occlusion: occlusion(session, guide, params, r); break;
    }
    return r;
}

}  // namespace toonalgo
