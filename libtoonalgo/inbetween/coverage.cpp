// Many-to-one matches: split-in-one-key, whole-in-the-other strokes (issue 14; seed 6.4 salient points).
#include "toonalgo/inbetween/coverage.h"

#include "toonalgo/core/arc_length.h"
#include "toonalgo/core/graph_edit.h"
#include "stroke_samples.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <tuple>

namespace toonalgo {
namespace {

using namespace detail;

// The two strokes at a valence-2 node joined through it: x1 runs into the node, x2 out of it.
Stroke joined(const StrokeGraph& g, int node, int x1, int x2, bool& forward1, bool& forward2)
{
    const Stroke& s1 = g.stroke(x1);
    const Stroke& s2 = g.stroke(x2);
    forward1 = s1.to == node;
    forward2 = s2.from == node;
    Stroke out;
    std::vector<Vec2> p1 = s1.points, p2 = s2.points;
    std::vector<double> w1 = s1.width, w2 = s2.width;
    w1.resize(p1.size(), 1.0);
    w2.resize(p2.size(), 1.0);
    if (!forward1) { std::reverse(p1.begin(), p1.end()); std::reverse(w1.begin(), w1.end()); }
    if (!forward2) { std::reverse(p2.begin(), p2.end()); std::reverse(w2.begin(), w2.end()); }
    out.points = p1;
    out.width = w1;
    out.points.insert(out.points.end(), p2.begin() + 1, p2.end());
    out.width.insert(out.width.end(), w2.begin() + 1, w2.end());
    return out;
}

struct Sides {
    StrokeGraph* X;
    StrokeGraph* Y;
    bool xIsA;
};

// One pass over the valence-2 nodes of X; returns the splits made.
int coverOnce(const Sides& side, Matching& m, const MatchParams& p, const GlobalMotion& motion, double diag)
{
    StrokeGraph& X = *side.X;
    StrokeGraph& Y = *side.Y;
    std::vector<int> partnerX(X.strokeCount(), -1), partnerY(Y.strokeCount(), -1);  // index into m.pairs
    for (size_t i = 0; i < m.pairs.size(); ++i) {
        const int x = side.xIsA ? m.pairs[i].a : m.pairs[i].b, y = side.xIsA ? m.pairs[i].b : m.pairs[i].a;
        partnerX[x] = static_cast<int>(i);
        partnerY[y] = static_cast<int>(i);
    }
    // Moves X's samples into Y's frame: the global motion (A → B) or its inverse.
    const C z = side.xIsA ? motion.z : 1.0 / motion.z, c = side.xIsA ? motion.c : -motion.c / motion.z;
    auto score = [&](const Sampled& sx, const Sampled& sy, bool rev) { return errorOf(moved(sx, z, c), sy, rev, 0) + p.proximity * residual(sx, sy, rev, 0, z, c, diag); };
    std::vector<Sampled> sampledX(X.strokeCount()), sampledY(Y.strokeCount());
    std::vector<char> haveX(X.strokeCount(), 0), haveY(Y.strokeCount(), 0);
    auto ofX = [&](int x) -> const Sampled& { if (!haveX[x]) { sampledX[x] = sample(X.stroke(x), p.samples); haveX[x] = 1; } return sampledX[x]; };
    auto ofY = [&](int y) -> const Sampled& { if (!haveY[y]) { sampledY[y] = sample(Y.stroke(y), p.samples); haveY[y] = 1; } return sampledY[y]; };
    int splits = 0;
    for (int n = 0; n < X.nodeCount(); ++n) {
        const Node& node = X.node(n);
        if (node.valence() != 2) continue;
        const int x1 = node.ends[0].stroke, x2 = node.ends[1].stroke;
        if (x1 == x2 || X.stroke(x1).closed || X.stroke(x2).closed) continue;
        if (partnerX[x1] >= 0 && partnerX[x2] >= 0) continue;
        bool f1 = true, f2 = true;
        const Stroke whole = joined(X, n, x1, x2, f1, f2);
        const Sampled sw = sample(whole, p.samples);
        // Candidates: what x1 or x2 is matched to, else every unmatched stroke of Y.
        std::vector<int> candidates;
        for (int x : {x1, x2})
            if (partnerX[x] >= 0) candidates.push_back(side.xIsA ? m.pairs[partnerX[x]].b : m.pairs[partnerX[x]].a);
        if (candidates.empty())
            for (int y = 0; y < Y.strokeCount(); ++y)
                if (partnerY[y] < 0 && !Y.stroke(y).closed) candidates.push_back(y);
        int bestY = -1;
        bool bestRev = false;
        double best = std::numeric_limits<double>::infinity();
        for (int y : candidates) {
            const Sampled& sy = ofY(y);
            for (bool rev : {false, true}) {
                const double e = errorOf(sw, sy, rev, 0);
                if (!(e < p.threshold)) continue;
                const double sc = score(sw, sy, rev);
                if (sc < best) { best = sc; bestY = y; bestRev = rev; }
            }
        }
        if (bestY < 0) continue;
        // Better than what the matching has for that stroke of Y (a piece matched to the whole)?
        if (partnerY[bestY] >= 0) {
            const StrokeMatch& cur = m.pairs[partnerY[bestY]];
            const int xc = side.xIsA ? cur.a : cur.b;
            if (!(best < score(ofX(xc), ofY(bestY), cur.reversed))) continue;
        }
        const double l1 = strokeLength(X.stroke(x1)), l2 = strokeLength(X.stroke(x2)), ly = strokeLength(Y.stroke(bestY));
        const double f = l1 / (l1 + l2);
        const double at = bestRev ? (1 - f) * ly : f * ly;
        if (!(at > 1e-6 && at < ly - 1e-6)) continue;
        // Drop the pairs that used x1, x2 or y, then split y and match the pieces.
        std::vector<int> drop;
        for (int x : {x1, x2})
            if (partnerX[x] >= 0) drop.push_back(partnerX[x]);
        if (partnerY[bestY] >= 0) drop.push_back(partnerY[bestY]);
        std::sort(drop.begin(), drop.end());
        drop.erase(std::unique(drop.begin(), drop.end()), drop.end());
        for (auto it = drop.rbegin(); it != drop.rend(); ++it) m.pairs.erase(m.pairs.begin() + *it);
        const int newNode = splitStroke(Y, bestY, at);
        Y.node(newNode).salient = true;
        X.node(n).salient = true;
        const int y1 = bestY, y2 = Y.strokeCount() - 1;
        // y1 runs from y's start to the split: x1's piece when y runs like the joined stroke, else x2's.
        const int firstX = bestRev ? x2 : x1, secondX = bestRev ? x1 : x2;
        const bool firstRev = bestRev ? f2 : !f1, secondRev = bestRev ? f1 : !f2;
        for (const auto& [x, y, rev] : {std::tuple<int, int, bool>{firstX, y1, firstRev}, std::tuple<int, int, bool>{secondX, y2, secondRev}}) {
            StrokeMatch s;
            s.a = side.xIsA ? x : y;
            s.b = side.xIsA ? y : x;
            s.reversed = rev;
            s.error = strokeError(side.xIsA ? X.stroke(x) : Y.stroke(y), side.xIsA ? Y.stroke(y) : X.stroke(x), rev, 0, p.samples);
            m.pairs.push_back(s);
        }
        return splits + 1;  // indices changed: the caller starts a new pass
    }
    return splits;
}

}  // namespace

int coverStrokeSplits(StrokeGraph& A, StrokeGraph& B, Matching& m, const MatchParams& p)
{
    const double diag = std::max(1.0, std::hypot(std::max(A.canvasWidth, B.canvasWidth), std::max(A.canvasHeight, B.canvasHeight)));
    GlobalMotion motion;
    if (p.globalMotion) motion = estimateGlobalMotion(A, B, p.samples);
    if (!motion.confident(p.minMotionShare)) motion = GlobalMotion{};
    int splits = 0;
    // Each pass makes at most one split; a drawing has few such places, so a bound keeps it cheap.
    for (int pass = 0; pass < 4 * (A.strokeCount() + B.strokeCount()) + 8; ++pass) {
        const int made = coverOnce({&A, &B, true}, m, p, motion, diag) + coverOnce({&B, &A, false}, m, p, motion, diag);
        if (made == 0) break;
        splits += made;
    }
    listUnmatched(A, B, m);
    return splits;
}

Matching matchWithCoverage(StrokeGraph& A, StrokeGraph& B, const MatchParams& p)
{
    Matching m = matchStrokes(A, B, p);
    if (!p.coverSplits || coverStrokeSplits(A, B, m, p) == 0) return m;
    m = matchStrokes(A, B, p);
    coverStrokeSplits(A, B, m, p);
    return m;
}

}  // namespace toonalgo
