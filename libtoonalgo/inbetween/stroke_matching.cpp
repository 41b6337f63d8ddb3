// Stroke similarity and the Correspondence Tracing Algorithm (seed 6.3.2).
#include "toonalgo/inbetween/stroke_matching.h"

#include "toonalgo/core/arc_length.h"
#include "toonalgo/core/point_kdtree.h"
#include "toonalgo/core/resample.h"
#include "stroke_samples.h"

#include <algorithm>
#include <cmath>
#include <complex>

namespace toonalgo {
namespace {

using namespace detail;

// The best orientation (and loop shift) of b against a, by E + proximity·(residual displacement once a is
// moved by the global motion z·p + c)/diag²; *score gets that sum.
StrokeMatch align(const Sampled& a, const Sampled& b, int ia, int ib, bool anchored, double diag, double proximity, double* score = nullptr,
                  C z = C(1, 0), C c = C(0, 0))
{
    StrokeMatch best;
    best.a = ia;
    best.b = ib;
    best.error = std::numeric_limits<double>::infinity();
    double bestScore = std::numeric_limits<double>::infinity();
    if (score) *score = bestScore;
    if (a.closed != b.closed) return best;
    const int shifts = a.closed && !anchored ? static_cast<int>(a.p.size()) : 1;
    // Ranked under the global motion: E of A moved (its scale change is the drawing's, not a difference)
    // plus the residual displacement; the match keeps E itself.
    const bool movedA = z != C(1, 0) || c != C(0, 0);
    const Sampled am = movedA ? moved(a, z, c) : Sampled{};
    for (bool rev : {false, true})
        for (int s = 0; s < shifts; ++s) {
            // E ≥ 0: an alignment whose displacement alone reaches the best score cannot win.
            const double near = proximity * residual(a, b, rev, s, z, c, diag);
            if (!(near < bestScore)) continue;
            const double sc = errorOf(movedA ? am : a, b, rev, s) + near;
            if (sc < bestScore) {
                bestScore = sc;
                best.reversed = rev;
                best.shift = s;
            }
        }
    // E itself only for the winner (under a motion the ranking's E is the moved stroke's).
    if (bestScore < std::numeric_limits<double>::infinity()) best.error = errorOf(a, b, best.reversed, best.shift);
    if (score) *score = bestScore;
    return best;
}

Vec2 centroid(const Stroke& s)
{
    Vec2 c(0, 0);
    for (const Vec2& p : s.points) c += p;
    return c / std::max(1, s.size());
}

}  // namespace

int Matching::partner(int a) const
{
    for (size_t i = 0; i < pairs.size(); ++i)
        if (pairs[i].a == a) return static_cast<int>(i);
    return -1;
}

double strokeError(const Stroke& a, const Stroke& b, bool reversed, int shift, int samples)
{
    return errorOf(sample(a, samples), sample(b, samples), reversed, shift);
}

double strokeDisplacement(const Stroke& a, const Stroke& b, bool reversed, int shift, int samples)
{
    return std::sqrt(displacement(sample(a, samples), sample(b, samples), reversed, shift, 1.0));
}

StrokeMatch bestAlignment(const StrokeGraph& A, int a, const StrokeGraph& B, int b, int samples)
{
    const double diag = std::max(1.0, std::hypot(A.canvasWidth, A.canvasHeight));
    return align(sample(A.stroke(a), samples), sample(B.stroke(b), samples), a, b, false, diag, MatchParams().proximity);
}

void traceFromSeed(const StrokeGraph& A, const StrokeGraph& B, const StrokeMatch& seed, const MatchParams& p, Matching& m)
{
    std::vector<char> usedA(A.strokeCount(), 0), usedB(B.strokeCount(), 0);
    for (const StrokeMatch& s : m.pairs) {
        usedA[s.a] = 1;
        usedB[s.b] = 1;
    }
    if (usedA[seed.a] || usedB[seed.b] || !(seed.error < p.threshold)) return;
    std::vector<StrokeMatch> stack{seed};
    usedA[seed.a] = usedB[seed.b] = 1;
    m.pairs.push_back(seed);
    while (!stack.empty()) {
        const StrokeMatch cur = stack.back();
        stack.pop_back();
        for (bool lastA : {false, true}) {
            const Stroke& sa = A.stroke(cur.a);
            const Stroke& sb = B.stroke(cur.b);
            const bool lastB = cur.reversed ? !lastA : lastA;
            const int na = lastA ? sa.to : sa.from;
            const int nb = lastB ? sb.to : sb.from;
            const Node& NA = A.node(na);
            const Node& NB = B.node(nb);
            if (NA.valence() != NB.valence() || NA.valence() < 2) continue;  // incompatible connectivity: stop here
            const auto ia = std::find(NA.ends.begin(), NA.ends.end(), StrokeEnd{cur.a, lastA}) - NA.ends.begin();
            const auto ib = std::find(NB.ends.begin(), NB.ends.end(), StrokeEnd{cur.b, lastB}) - NB.ends.begin();
            const int v = NA.valence();
            // The k-th end counter-clockwise from the current stroke corresponds on both sides.
            for (int k = 1; k < v; ++k) {
                const StrokeEnd ea = NA.ends[(ia + k) % v];
                const StrokeEnd eb = NB.ends[(ib + k) % v];
                if (usedA[ea.stroke] || usedB[eb.stroke]) continue;
                if (A.stroke(ea.stroke).closed != B.stroke(eb.stroke).closed) continue;
                StrokeMatch next;
                next.a = ea.stroke;
                next.b = eb.stroke;
                next.reversed = ea.last != eb.last;
                next.error = strokeError(A.stroke(next.a), B.stroke(next.b), next.reversed, 0, p.samples);
                if (!(next.error < p.threshold)) continue;
                usedA[next.a] = usedB[next.b] = 1;
                m.pairs.push_back(next);
                stack.push_back(next);
            }
        }
    }
}

Matching matchStrokes(const StrokeGraph& A, const StrokeGraph& B, const MatchParams& p, const std::vector<std::pair<int, int>>& seedIds)
{
    Matching m;
    const double diag = std::max(1.0, std::hypot(std::max(A.canvasWidth, B.canvasWidth), std::max(A.canvasHeight, B.canvasHeight)));
    for (const auto& [ida, idb] : seedIds) {
        const int a = A.findStroke(ida), b = B.findStroke(idb);
        if (a < 0 || b < 0) continue;
        traceFromSeed(A, B, align(sample(A.stroke(a), p.samples), sample(B.stroke(b), p.samples), a, b, false, diag, p.proximity), p, m);
    }
    extendMatching(A, B, p, m);
    return m;
}

void listUnmatched(const StrokeGraph& A, const StrokeGraph& B, Matching& m)
{
    std::vector<char> usedA(A.strokeCount(), 0), usedB(B.strokeCount(), 0);
    for (const StrokeMatch& s : m.pairs) usedA[s.a] = usedB[s.b] = 1;
    m.unmatchedA.clear();
    m.unmatchedB.clear();
    for (int a = 0; a < A.strokeCount(); ++a)
        if (!usedA[a]) m.unmatchedA.push_back(a);
    for (int b = 0; b < B.strokeCount(); ++b)
        if (!usedB[b]) m.unmatchedB.push_back(b);
}

void extendMatching(const StrokeGraph& A, const StrokeGraph& B, const MatchParams& p, Matching& m)
{
    std::vector<Sampled> sa, sb;
    for (const Stroke& s : A.strokes()) sa.push_back(sample(s, p.samples));
    for (const Stroke& s : B.strokes()) sb.push_back(sample(s, p.samples));
    const double diag = std::max(1.0, std::hypot(std::max(A.canvasWidth, B.canvasWidth), std::max(A.canvasHeight, B.canvasHeight)));
    // Position-aware seeds (issue 14): the keys' global motion, when most of key A moves by one
    // similarity, predicts where each stroke went; otherwise (articulated, non-rigid keys) plain proximity.
    GlobalMotion motion;
    if (p.globalMotion) motion = globalMotionOf(sa, sb, diag);
    if (!motion.confident(p.minMotionShare)) motion = GlobalMotion{};
    if (motion.confident(p.minMotionShare)) m.motion = motion;
    // Automatic seeds: every nearby pair scored once, then CTA from the best unmatched one, repeatedly.
    std::vector<Vec2> cb;
    for (const Stroke& s : B.strokes()) cb.push_back(centroid(s));
    struct Candidate { double score; StrokeMatch match; };
    std::vector<Candidate> candidates;
    const PointKdTree tree(cb);
    const size_t k = static_cast<size_t>(std::max(1, p.seedCandidates));
    for (int a = 0; a < A.strokeCount(); ++a) {
        const Vec2 ca = motion.apply(centroid(A.stroke(a)));
        for (const auto& [nb, d2] : tree.nearest(ca, k)) {
            const int b = static_cast<int>(nb);
            const double d = (cb[b] - ca).norm() / diag;
            if (d > p.seedRadius) continue;
            const double la = sa[a].length, lb = sb[b].length;
            // E ≥ E_L²/(L_A + L_B)²: skip pairs whose lengths alone rule them out.
            if ((la - lb) * (la - lb) >= p.threshold * (la + lb) * (la + lb)) continue;
            double score = 0;
            const StrokeMatch s = align(sa[a], sb[b], a, b, false, diag, p.proximity, &score, motion.z, motion.c);
            if (s.error < p.threshold) candidates.push_back({score, s});
        }
    }
    std::stable_sort(candidates.begin(), candidates.end(), [](const Candidate& x, const Candidate& y) { return x.score < y.score; });
    std::vector<char> usedA(A.strokeCount(), 0), usedB(B.strokeCount(), 0);
    for (const StrokeMatch& s : m.pairs) usedA[s.a] = usedB[s.b] = 1;
    for (const Candidate& c : candidates) {
        if (usedA[c.match.a] || usedB[c.match.b]) continue;
        const size_t before = m.pairs.size();
        traceFromSeed(A, B, c.match, p, m);
        for (size_t i = before; i < m.pairs.size(); ++i) usedA[m.pairs[i].a] = usedB[m.pairs[i].b] = 1;
    }
    listUnmatched(A, B, m);
}

}  // namespace toonalgo
