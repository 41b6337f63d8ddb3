// The keys' global motion from confident stroke matches (position-aware correspondence, issue 14).
#include "toonalgo/inbetween/global_motion.h"

#include "toonalgo/core/point_kdtree.h"
#include "stroke_samples.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace toonalgo {
namespace {

using namespace detail;

struct Shape {
    double straightness = 0, turning = 0;  // chord / length and signed total turning: similarity-invariant
};

Shape shapeOf(const Sampled& s)
{
    Shape d;
    const int n = static_cast<int>(s.p.size());
    if (n < 3 || s.length <= 0) return d;
    d.straightness = s.closed ? 0.0 : std::abs(s.p.back() - s.p.front()) / s.length;
    for (int k = 1; k + 1 < n; ++k) {
        const C e0 = s.p[k] - s.p[k - 1], e1 = s.p[k + 1] - s.p[k];
        if (std::norm(e0) > 1e-18 && std::norm(e1) > 1e-18) d.turning += std::arg(e1 / e0);
    }
    return d;
}

// The least-squares similarity taking a's samples onto b's (oriented and shifted): b ≈ z·a + c.
void fitSimilarity(const Sampled& a, const Sampled& b, bool reversed, int shift, C& z, C& c)
{
    leastSquaresSimilarity(a.p, oriented(b, reversed, shift), 1e-18, z, c);
}

struct Scene {
    const std::vector<Sampled>& a;
    const std::vector<Sampled>& b;
    std::vector<C> centroidA;
    std::vector<Vec2> centroidB;
    double totalLength = 0, diag = 1;
    C middle{0, 0};  // key A's centre (length-weighted centroid)
};

// Soft inliers: strokes of A (from `which`) whose moved centroid lands within tol of a centroid of B
// belonging to a stroke of the right length and kind; each counts its length·(1 − d/tol).
double score(const Scene& s, const PointKdTree& tree, C z, C c, const std::vector<int>& which, double tol, std::vector<std::pair<int, int>>* pairs = nullptr,
             double* explained = nullptr)
{
    double total = 0, length = 0;
    std::vector<std::pair<size_t, double>> near;
    const double scale = std::abs(z);
    for (int i : which) {
        const C m = z * s.centroidA[i] + c;
        tree.within({m.real(), m.imag()}, tol, near);
        double best = -1;
        int bestB = -1;
        for (const auto& [j, d2] : near) {
            const Sampled& sb = s.b[j];
            if (sb.closed != s.a[i].closed) continue;
            const double want = scale * s.a[i].length;
            if (std::abs(sb.length - want) > 0.15 * want + 1.0) continue;
            const double w = s.a[i].length * (1 - std::sqrt(d2) / tol);
            if (w > best) { best = w; bestB = static_cast<int>(j); }
        }
        if (bestB < 0) continue;
        total += best;
        length += s.a[i].length;
        if (pairs) pairs->push_back({i, bestB});
    }
    if (explained) *explained = length;
    return total;
}

}  // namespace

GlobalMotion estimateGlobalMotion(const StrokeGraph& A, const StrokeGraph& B, int samples)
{
    std::vector<Sampled> a, b;
    for (const Stroke& st : A.strokes()) a.push_back(sample(st, samples));
    for (const Stroke& st : B.strokes()) b.push_back(sample(st, samples));
    const double diag = std::max(1.0, std::hypot(std::max(A.canvasWidth, B.canvasWidth), std::max(A.canvasHeight, B.canvasHeight)));
    return detail::globalMotionOf(a, b, diag);
}

GlobalMotion detail::globalMotionOf(const std::vector<Sampled>& sampledA, const std::vector<Sampled>& sampledB, double diag)
{
    GlobalMotion out;
    if (sampledA.empty() || sampledB.empty()) return out;
    Scene s{sampledA, sampledB, {}, {}, 0, diag, {0, 0}};
    for (const Sampled& x : s.a) {
        s.centroidA.push_back(centroidOf(x));
        s.totalLength += x.length;
        s.middle += x.length * s.centroidA.back();
    }
    if (s.totalLength <= 0) return out;
    s.middle /= s.totalLength;
    for (const Sampled& x : s.b) {
        const C c = centroidOf(x);
        s.centroidB.push_back({c.real(), c.imag()});
    }
    const PointKdTree tree(s.centroidB);
    std::vector<Shape> shapeB;
    for (const Sampled& x : s.b) shapeB.push_back(shapeOf(x));

    const int na = static_cast<int>(s.a.size()), nb = static_cast<int>(s.b.size());
    std::vector<int> order(na);
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(), [&](int x, int y) {
        if (s.a[x].closed != s.a[y].closed) return !s.a[x].closed;
        return s.a[x].length > s.a[y].length;
    });
    // Scoring subsets: at most 128 strokes of A, evenly spread, and 16 of those for a first cut.
    std::vector<int> subset, tiny;
    for (int k = 0; k < std::min(na, 128); ++k) subset.push_back(static_cast<int>(static_cast<long>(k) * na / std::min(na, 128)));
    for (int k = 0; k < std::min<int>(static_cast<int>(subset.size()), 16); ++k) tiny.push_back(subset[static_cast<size_t>(k) * subset.size() / std::min<size_t>(subset.size(), 16)]);
    std::vector<int> all(na);
    std::iota(all.begin(), all.end(), 0);
    // B's strokes that look like A's stroke i (similarity-invariant shape, plausible scale), most alike first.
    auto lookAlikes = [&](int i, size_t cap) {
        const Shape da = shapeOf(s.a[i]);
        std::vector<std::pair<double, int>> list;
        for (int j = 0; j < nb; ++j) {
            const Sampled& sb = s.b[j];
            if (sb.closed != s.a[i].closed || !(sb.length > 0.4 * s.a[i].length && sb.length < 2.5 * s.a[i].length)) continue;
            const double d = std::abs(shapeB[j].straightness - da.straightness) + std::abs(std::abs(shapeB[j].turning) - std::abs(da.turning)) / M_PI;
            if (d < 0.05) list.push_back({d, j});
        }
        std::sort(list.begin(), list.end());
        if (list.size() > cap) list.resize(cap);
        return list;
    };
    // Hypothesis sources: open strokes (loops are no sources: a symmetric loop such as a circle fits its
    // partner at any turn, so its own similarity says nothing of the rotation; the pairs below handle
    // drawings of loops) — the 4 longest, and the 4 with the fewest look-alikes in B among the subset
    // (in a crowded scene of repeated motifs the rarest shapes have the fewest wrong partners).
    std::vector<int> sources;
    for (int i : order)
        if (!s.a[i].closed && sources.size() < 4) sources.push_back(i);
    {
        std::vector<std::pair<size_t, int>> rarity;
        for (int i : subset)
            if (!s.a[i].closed && s.a[i].length > 0) rarity.push_back({lookAlikes(i, 1u << 30).size(), i});
        std::stable_sort(rarity.begin(), rarity.end(), [&](const auto& x, const auto& y) {
            if (x.first != y.first) return x.first < y.first;
            return s.a[x.second].length > s.a[y.second].length;
        });
        for (const auto& [count, i] : rarity)
            if (count > 0 && sources.size() < 8 && std::find(sources.begin(), sources.end(), i) == sources.end()) sources.push_back(i);
    }

    struct Hypothesis { C z, c; double score = 0, motion = 0; };
    std::vector<Hypothesis> hyps;
    const double tol = 0.02 * s.diag;
    for (int i : sources) {
        const Sampled& sa = s.a[i];
        if (sa.length <= 0) continue;
        for (const auto& [d, j] : lookAlikes(i, 64)) {
            const Sampled& sb = s.b[j];
            for (bool rev : {false, true}) {
                if (!(errorOf(sa, sb, rev, 0) < 0.1)) continue;  // only confident shape matches vote
                Hypothesis h;
                fitSimilarity(sa, sb, rev, 0, h.z, h.c);
                h.score = score(s, tree, h.z, h.c, tiny, tol);
                hyps.push_back(h);
            }
        }
    }
    // The best 32 of the first cut are scored on the whole subset.
    std::stable_sort(hyps.begin(), hyps.end(), [](const Hypothesis& x, const Hypothesis& y) { return x.score > y.score; });
    if (hyps.size() > 32) hyps.resize(32);
    for (Hypothesis& h : hyps) h.score = score(s, tree, h.z, h.c, subset, tol);
    // Loops alone (a grid of circles, say) give no rotation of their own: when no single-stroke hypothesis
    // explains most of the drawing, pairs of strokes do — two of A's strokes far apart, each with few
    // look-alikes, and any look-alikes of theirs in B fix a similarity by their centroids.
    double bestSingle = 0;
    for (const Hypothesis& h : hyps) bestSingle = std::max(bestSingle, h.score);
    double subsetLength = 0;
    for (int i : subset) subsetLength += s.a[i].length;
    if (bestSingle < 0.999 * subsetLength && na >= 2) {
        // a1: the longest stroke; a2: the one farthest from it.
        const int a1 = order.front();
        int a2 = -1;
        double far = -1;
        for (int i = 0; i < na; ++i)
            if (std::abs(s.centroidA[i] - s.centroidA[a1]) > far && s.a[i].length > 0.25 * s.a[a1].length) { far = std::abs(s.centroidA[i] - s.centroidA[a1]); a2 = i; }
        std::vector<int> small(subset.begin(), subset.begin() + std::min<size_t>(subset.size(), 32));
        if (a2 >= 0 && far > 1e-9) {
            const auto l1 = lookAlikes(a1, 24), l2 = lookAlikes(a2, 24);
            for (const auto& [d1, b1] : l1)
                for (const auto& [d2, b2] : l2) {
                    if (b1 == b2) continue;
                    const C cb1(s.centroidB[b1].x(), s.centroidB[b1].y()), cb2(s.centroidB[b2].x(), s.centroidB[b2].y());
                    Hypothesis h;
                    h.z = (cb2 - cb1) / (s.centroidA[a2] - s.centroidA[a1]);
                    const double want = s.b[b1].length / s.a[a1].length;
                    if (std::abs(std::abs(h.z) - want) > 0.15 * want) continue;
                    h.c = cb1 - h.z * s.centroidA[a1];
                    h.score = score(s, tree, h.z, h.c, small, tol) * (subsetLength / std::max(1e-9, [&] { double l = 0; for (int i : small) l += s.a[i].length; return l; }()));
                    hyps.push_back(h);
                }
        }
    }
    if (hyps.empty()) return out;
    // Ties (symmetric drawings, boards of identical strokes) go to the smaller motion of A's centre.
    auto motion = [&](const Hypothesis& h) {
        return std::abs(std::arg(h.z)) * s.diag + std::abs(std::log(std::abs(h.z))) * s.diag + std::abs(h.z * s.middle + h.c - s.middle);
    };
    const double tieScore = 1e-6 * s.totalLength;
    for (Hypothesis& h : hyps) h.motion = motion(h);
    std::sort(hyps.begin(), hyps.end(), [&](const Hypothesis& x, const Hypothesis& y) {
        if (std::abs(x.score - y.score) > tieScore) return x.score > y.score;
        return x.motion < y.motion;
    });
    // The same similarity found from several pairs counts once.
    std::vector<Hypothesis> distinct;
    for (const Hypothesis& h : hyps) {
        bool seen = false;
        for (const Hypothesis& d : distinct) seen = seen || (std::abs(d.z - h.z) < 1e-6 && std::abs(d.c - h.c) < 1e-3 * s.diag);
        if (!seen) distinct.push_back(h);
        if (distinct.size() == 8) break;
    }
    Hypothesis best = distinct.front();
    double bestFull = -1;
    for (size_t k = 0; k < distinct.size(); ++k) {
        const double full = score(s, tree, distinct[k].z, distinct[k].c, all, tol);
        const bool tie = std::abs(full - bestFull) <= tieScore;
        if (full > bestFull + tieScore || (tie && distinct[k].motion < best.motion)) {
            bestFull = std::max(full, bestFull);
            best = distinct[k];
        }
    }
    // Refinement: least squares on the inliers' centroids (weighted by length), twice, tightening.
    C z = best.z, c = best.c;
    double explained = 0;
    for (double t : {tol, 0.5 * tol}) {
        std::vector<std::pair<int, int>> pairs;
        score(s, tree, z, c, all, t, &pairs, &explained);
        if (pairs.size() < 2) break;
        C ca(0, 0), cb(0, 0);
        double w = 0;
        for (const auto& [i, j] : pairs) {
            const double wi = s.a[i].length;
            ca += wi * s.centroidA[i];
            cb += wi * C(s.centroidB[j].x(), s.centroidB[j].y());
            w += wi;
        }
        ca /= w;
        cb /= w;
        C num(0, 0);
        double den = 0;
        for (const auto& [i, j] : pairs) {
            const double wi = s.a[i].length;
            num += wi * (C(s.centroidB[j].x(), s.centroidB[j].y()) - cb) * std::conj(s.centroidA[i] - ca);
            den += wi * std::norm(s.centroidA[i] - ca);
        }
        if (den < 1e-12 * w) break;  // all centroids at one place: keep the hypothesis
        z = num / den;
        c = cb - z * ca;
    }
    std::vector<std::pair<int, int>> pairs;
    score(s, tree, z, c, all, 0.5 * tol, &pairs, &explained);
    out.z = z;
    out.c = c;
    out.share = explained / s.totalLength;
    out.inliers = static_cast<int>(pairs.size());
    return out;
}

}  // namespace toonalgo
