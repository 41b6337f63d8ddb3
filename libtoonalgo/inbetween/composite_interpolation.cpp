// Composite interpolation (seed 6.3.3–6.3.4): spiral stroke motion, intrinsic shape interpolation,
// curve fitting and the twister warp.
#include "toonalgo/inbetween/composite_interpolation.h"

#include "toonalgo/core/arc_length.h"
#include "toonalgo/core/build_nodes.h"
#include "toonalgo/core/error.h"
#include "toonalgo/core/resample.h"
#include "toonalgo/core/smooth.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <limits>
#include <map>
#include <sstream>

namespace toonalgo {
namespace {

using C = std::complex<double>;
C cx(const Vec2& p) { return {p.x(), p.y()}; }
Vec2 vec(C z) { return {z.real(), z.imag()}; }
double wrapAngle(double a) { return std::remainder(a, 2 * M_PI); }  // (−π, π]

// A logarithmic spiral motion p ↦ F + ρ^t e^{iαt} (p − F) (eq. 6.3), or a translation.
struct Spiral {
    bool translation = true;
    C F{0, 0}, delta{0, 0};
    double alpha = 0, rho = 1;

    // The spiral taking p0 to p1 with rotation α and scale ρ: F solves F + ρe^{iα}(p0 − F) = p1 (eq. 6.2).
    static Spiral through(C p0, C p1, double alpha, double rho)
    {
        Spiral s;
        s.alpha = alpha;
        s.rho = rho;
        const C M = std::polar(rho, alpha);
        const C det = C(1, 0) - M;
        if (std::norm(det) < 1e-18) {  // pure translation: the fixed point is at infinity
            s.translation = true;
            s.delta = p1 - p0;
        } else {
            s.translation = false;
            s.F = (p1 - M * p0) / det;
        }
        return s;
    }
    C at(C p0, double t) const
    {
        if (translation) return p0 + t * delta;
        return F + std::polar(std::pow(rho, t), alpha * t) * (p0 - F);
    }
};

struct StrokePair {
    int a = -1, b = -1;
    bool closed = false;
    bool loopLike = false;             // closed, or open with both ends on one node: no chord to fit
    int nodeA0 = -1, nodeA1 = -1;      // key A nodes at the first / last vertex
    std::vector<C> pa, pb;             // corresponding vertices (B oriented like A)
    std::vector<double> wa, wb;        // widths
    std::vector<double> lenA, lenB;    // edge lengths
    std::vector<double> turnA, turnB;  // turning angles at interior vertices
    double startA = 0, startB = 0;     // absolute angle of the first edge
    double endA = 0, endB = 0;         // absolute angle of the last edge
    Polyline guardA, guardB;           // pa, pb as points, for the fallbacks
    StrokeGuard guard;                 // the checks every inbetween of this pair passes
    Spiral loop;                       // closed strokes: the spiral of their least-squares similarity
    C loopZ{1, 0}, loopT{0, 0};        // that similarity, A → B: z·p + T
};

void intrinsic(const std::vector<C>& p, std::vector<double>& len, std::vector<double>& turn, double& start, double& end)
{
    const size_t n = p.size();
    len.resize(n - 1);
    turn.assign(n >= 2 ? n - 2 : 0, 0.0);
    for (size_t k = 0; k + 1 < n; ++k) len[k] = std::abs(p[k + 1] - p[k]);
    for (size_t k = 1; k + 1 < n; ++k) turn[k - 1] = std::arg((p[k + 1] - p[k]) / (p[k] - p[k - 1]));
    start = std::arg(p[1] - p[0]);
    end = std::arg(p[n - 1] - p[n - 2]);
}

std::vector<C> points(const Stroke& s)
{
    std::vector<C> out;
    for (const Vec2& p : s.points) out.push_back(cx(p));
    return out;
}


// A closed stroke starting at the point of its polyline nearest p (inserted as its first vertex).
Stroke loopStartingAt(const Stroke& s, const Vec2& p)
{
    const int n = s.size();
    double best = std::numeric_limits<double>::infinity(), at = 0;
    int seg = 0;
    for (int i = 0; i < n; ++i) {
        const Vec2 a = s.points[i], ab = s.points[(i + 1) % n] - a;
        const double len2 = ab.squaredNorm();
        const double u = len2 > 0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
        const double d = (p - (a + u * ab)).squaredNorm();
        if (d < best) { best = d; seg = i; at = u; }
    }
    Stroke out = s;
    out.points.clear();
    out.width.clear();
    const auto widthAt = [&](int i) { return i < static_cast<int>(s.width.size()) ? s.width[i] : 1.0; };
    const int j = (seg + 1) % n;
    const Vec2 start = s.points[seg] + at * (s.points[j] - s.points[seg]);
    const double w = (1 - at) * widthAt(seg) + at * widthAt(j);
    out.points.push_back(start);
    out.width.push_back(w);
    for (int k = 0; k < n; ++k) {
        const int i = (j + k) % n;
        if (k == n - 1 && at <= 1e-12) break;  // the start is a vertex already: not twice
        if (k == 0 && at >= 1 - 1e-12) continue;
        out.points.push_back(s.points[i]);
        out.width.push_back(widthAt(i));
    }
    out.time.clear();
    out.pressure.clear();
    return out;
}

// Key B's loop oriented like key A's (resampled ra, n vertices) and starting at the point that corresponds
// to A's first vertex: the matching's shift is coarse (one of 32 samples), so the start is refined by
// the least-squares similarity of the two loops, projected onto B — exact for a similarity motion.
Stroke alignedLoop(const Stroke& ra, const Stroke& b, const StrokeMatch& m, int n, const GlobalMotion& motion)
{
    Stroke loop = b;
    loop.time.clear();
    loop.pressure.clear();
    if (loop.width.size() != loop.points.size()) loop.width.assign(loop.points.size(), 1.0);
    if (m.reversed) {
        std::reverse(loop.points.begin(), loop.points.end());
        std::reverse(loop.width.begin(), loop.width.end());
    }
    // Coarse start: B's sample `shift` (of 32, in B's own direction), as the matching measured it.
    const std::vector<double> cum = cumulativeArcLength(b.points, true);
    Vec2 start = b.points.front();
    if (m.shift != 0) start = sampleStroke(b, cum, cum.back() * m.shift / 32.0).point;
    // With the keys' global motion the start is where it takes A's (exact for a similarity, and the only
    // way for a symmetric loop such as a circle, whose own fit cannot tell its start).
    if (motion.share > 0) {
        const Stroke even = resampleCount(loop, n);  // arc-length centroids, comparable with ra's
        Vec2 ca(0, 0), cb(0, 0);
        for (const Vec2& p : ra.points) ca += p;
        for (const Vec2& p : even.points) cb += p;
        ca /= static_cast<double>(std::max<size_t>(1, ra.points.size()));
        cb /= static_cast<double>(std::max<size_t>(1, even.points.size()));
        const double size = strokeLength(ra) / (2 * M_PI);
        if ((motion.apply(ca) - cb).norm() <= 0.05 * size + 1e-9)  // this loop moves with the drawing
            return resampleCount(loopStartingAt(loop, motion.apply(ra.points.front())), n);
    }
    Stroke rb = resampleCount(loopStartingAt(loop, start), n);
    for (int iter = 0; iter < 3; ++iter) {
        C ca(0, 0), cb(0, 0);
        for (int k = 0; k < n; ++k) { ca += cx(ra.points[k]); cb += cx(rb.points[k]); }
        ca /= double(n);
        cb /= double(n);
        C num(0, 0);
        double den = 0;
        for (int k = 0; k < n; ++k) {
            num += (cx(rb.points[k]) - cb) * std::conj(cx(ra.points[k]) - ca);
            den += std::norm(cx(ra.points[k]) - ca);
        }
        if (den <= 1e-18) break;
        const C z = num / den;
        const Vec2 target = vec(z * (cx(ra.points[0]) - ca) + cb);
        if ((target - rb.points[0]).norm() < 1e-9) break;
        rb = resampleCount(loopStartingAt(loop, target), n);
    }
    return rb;
}

}  // namespace

struct InbetweenModel::Impl {
    StrokeGraph A, B;
    Matching matching;
    InterpolationParams params;
    std::vector<StrokePair> pairs;
    std::map<int, Spiral> spirals;  // per moving node of key A
    std::map<int, C> nodeStart;
    std::map<int, int> partnerNode;
    std::map<int, std::function<Vec2(double)>> custom;  // redrawn or blended trajectories

    C node(int n, double t) const
    {
        if (auto c = custom.find(n); c != custom.end()) return cx(c->second(t));
        auto it = spirals.find(n);
        if (it == spirals.end()) throw Error("node " + std::to_string(A.node(n).id) + " does not move with any matched stroke");
        return it->second.at(nodeStart.at(n), t);
    }

    // Buffers reused by every stroke of a frame (a frame of 505 strokes allocated ~50 k arrays before).
    struct Scratch {
        std::vector<C> I, W;
        std::vector<double> cum;
    };

    // The open stroke at t, into scratch.I.
    void openStroke(const StrokePair& sp, double t, Scratch& sc) const
    {
        const size_t n = sp.pa.size();
        const C At = node(sp.nodeA0, t), Bt = node(sp.nodeA1, t);
        // 1. Intrinsic shape interpolation (Sederberg & Greenwood): edge lengths and turning angles.
        std::vector<C>& I = sc.I;
        I.resize(n);
        I[0] = At;
        double dir = sp.startA + t * wrapAngle(sp.startB - sp.startA);
        for (size_t k = 0; k + 1 < n; ++k) {
            if (k > 0) dir += (1 - t) * sp.turnA[k - 1] + t * sp.turnB[k - 1];
            I[k + 1] = I[k] + std::polar((1 - t) * sp.lenA[k] + t * sp.lenB[k], dir);
        }
        // 2. Curve fitting: the similarity about A_t that takes I's end onto B_t.
        const C chord = I[n - 1] - At;
        if (std::abs(chord) > 1e-12) {
            const C z = (Bt - At) / chord;
            for (C& p : I) p = At + z * (p - At);
        }
        // 3. Twister warp (eq. 6.4): turn the end tangents to their polar interpolation.
        const double wantStart = sp.startA + t * wrapAngle(sp.startB - sp.startA);
        const double wantEnd = sp.endA + t * wrapAngle(sp.endB - sp.endA);
        const double a = wrapAngle(wantStart - std::arg(I[1] - I[0]));
        const double b = wrapAngle(wantEnd - std::arg(I[n - 1] - I[n - 2]));
        if (std::abs(a) > 1e-12 || std::abs(b) > 1e-12) {  // below that: rounding noise of an exact fit
            std::vector<double>& cum = sc.cum;
            cum.assign(n, 0.0);
            for (size_t k = 1; k < n; ++k) cum[k] = cum[k - 1] + std::abs(I[k] - I[k - 1]);
            const double L = cum.back();
            std::vector<C>& W = sc.W;
            W.resize(n);
            for (size_t k = 0; k < n; ++k) {
                const double c1 = std::cos(M_PI / 2 * cum[k] / L), c2 = std::cos(M_PI / 2 * (L - cum[k]) / L);
                const C PA = At + std::polar(1.0, a * c1 * c1) * (I[k] - At);
                const C PB = Bt + std::polar(1.0, b * c2 * c2) * (I[k] - Bt);
                W[k] = PA + (PB - I[k]);
            }
            I.swap(W);
        }
        I.front() = At;  // exactly on the nodes, so strokes sharing a node share it
        I.back() = Bt;
    }

    // No wild inbetweens: a stroke that fails its checks becomes the safe inbetween (ends on the nodes'
    // positions at t), or the linear one when that fails too.
    void guardStroke(const StrokePair& sp, double t, Stroke& s, std::vector<GuardedStroke>* guarded) const
    {
        const GuardVerdict verdict = sp.guard.check(s.points, sp.closed);
        if (verdict.ok()) return;
        const Vec2 start = vec(node(sp.nodeA0, t)), end = vec(node(sp.nodeA1, t));
        auto fallback = [&](bool linear) {
            Polyline out = sp.closed ? (linear ? linearInbetween(sp.guardA, sp.guardB, t) : safeInbetween(sp.guardA, sp.guardB, t))
                                     : (linear ? linearInbetween(sp.guardA, sp.guardB, t, &start, &end)
                                               : safeInbetween(sp.guardA, sp.guardB, t, &start, &end));
            if (sp.closed && !out.empty()) {  // a loop keeps its shape: shifted onto its node
                const Vec2 d = start - out.front();
                for (Vec2& p : out) p += d;
            }
            return out;
        };
        Polyline safe = fallback(false);
        std::string used = "safe";
        if (!sp.guard.check(safe, sp.closed).ok()) {
            safe = fallback(true);
            used = "linear";
        }
        s.points = std::move(safe);
        if (guarded) guarded->push_back({A.stroke(sp.a).id, B.stroke(sp.b).id, t, verdict.reason(), used});
    }

    // The closed (or loop-like) stroke at t, into scratch.I.
    void closedStroke(const StrokePair& sp, double t, Scratch& sc) const
    {
        // In A's frame, blend A with B mapped back by the inverse similarity; then move by the spiral,
        // whose factor at t is the same for every vertex.
        const size_t n = sp.pa.size();
        std::vector<C>& out = sc.I;
        out.resize(n);
        const Spiral& sp_ = sp.loop;
        const C Mt = sp_.translation ? C(1, 0) : std::polar(std::pow(sp_.rho, t), sp_.alpha * t);
        for (size_t k = 0; k < n; ++k) {
            const C back = (sp.pb[k] - sp.loopT) / sp.loopZ;
            const C p0 = (1 - t) * sp.pa[k] + t * back;
            out[k] = sp_.translation ? p0 + t * sp_.delta : sp_.F + Mt * (p0 - sp_.F);
        }
        // Keep the anchor on its node's spiral (exactly, so strokes sharing the node share it).
        const C anchor = node(sp.nodeA0, t);
        const C shift = anchor - out[0];
        for (C& p : out) p += shift;
        out.front() = anchor;
        if (!sp.closed) out.back() = anchor;
    }
};

InbetweenModel::InbetweenModel(const StrokeGraph& keyA, const StrokeGraph& keyB, Matching matching, InterpolationParams params)
    : d_(std::make_unique<Impl>())
{
    d_->A = keyA;
    d_->B = keyB;
    d_->matching = std::move(matching);
    d_->params = params;
    // Vertex correspondence (6.3.3): both strokes resampled uniformly in arc length to one count.
    for (const StrokeMatch& m : d_->matching.pairs) {
        const Stroke& sa = keyA.stroke(m.a);
        const Stroke& sb = keyB.stroke(m.b);
        StrokePair sp;
        sp.a = m.a;
        sp.b = m.b;
        sp.closed = sa.closed;
        const double L = std::max(strokeLength(sa), strokeLength(sb));
        const int n = std::clamp(static_cast<int>(std::ceil(L / params.spacing)) + 1, params.minVertices, params.maxVertices);
        auto smoothed = [&](const Stroke& s) { return params.smooth ? subdivideAdaptive(s, params.smoothTolerance * strokeLength(s)) : s; };
        const Stroke ra = resampleCount(smoothed(sa), n);
        Stroke rb;
        if (sb.closed && sa.closed) {
            rb = alignedLoop(ra, smoothed(sb), m, n, d_->matching.motion);
        } else {
            rb = resampleCount(smoothed(sb), n);
            if (m.reversed) {
                std::reverse(rb.points.begin(), rb.points.end());
                std::reverse(rb.width.begin(), rb.width.end());
            }
        }
        sp.pa = points(ra);
        sp.pb = points(rb);
        sp.wa = ra.width;
        sp.wb = rb.width;
        sp.nodeA0 = sa.from;
        sp.nodeA1 = sa.to;
        sp.loopLike = sp.closed || sa.from == sa.to;
        if (params.guard) {
            sp.guardA = ra.points;
            sp.guardB = rb.points;
            sp.guard = StrokeGuard(sp.guardA, sp.guardB, sp.closed, params.guardParams);
        }
        if (!sp.loopLike) {
            intrinsic(sp.pa, sp.lenA, sp.turnA, sp.startA, sp.endA);
            intrinsic(sp.pb, sp.lenB, sp.turnB, sp.startB, sp.endB);
        } else {
            // Least-squares similarity A → B and its spiral about the fixed point.
            C ca(0, 0), cb(0, 0);
            for (int k = 0; k < n; ++k) { ca += sp.pa[k]; cb += sp.pb[k]; }
            ca /= double(n);
            cb /= double(n);
            C num(0, 0);
            double den = 0;
            for (int k = 0; k < n; ++k) {
                num += (sp.pb[k] - cb) * std::conj(sp.pa[k] - ca);
                den += std::norm(sp.pa[k] - ca);
            }
            sp.loopZ = den > 0 ? num / den : C(1, 0);
            sp.loopT = cb - sp.loopZ * ca;
            sp.loop = Spiral::through(ca, cb, std::arg(sp.loopZ), std::abs(sp.loopZ));
        }
        d_->pairs.push_back(std::move(sp));
    }

    // Stroke motion (6.3.4): one spiral per node, from its incident matched strokes.
    struct Incident { C a0, a1, b0, b1; double weight; };
    std::map<int, std::vector<Incident>> incident;
    std::map<int, int>& partnerNode = d_->partnerNode;  // node of A → node of B
    std::map<int, C> nodeEndB;
    for (size_t i = 0; i < d_->pairs.size(); ++i) {
        const StrokePair& sp = d_->pairs[i];
        const StrokeMatch& m = d_->matching.pairs[i];
        const Stroke& sb = keyB.stroke(m.b);
        const int b0 = m.reversed ? sb.to : sb.from, b1 = m.reversed ? sb.from : sb.to;
        partnerNode.emplace(sp.nodeA0, b0);
        partnerNode.emplace(sp.nodeA1, b1);
        // Where the node lands in B: the pair's end (a loop's start is re-anchored, alignedLoop).
        nodeEndB.emplace(sp.nodeA0, sp.pb.front());
        nodeEndB.emplace(sp.nodeA1, sp.closed ? sp.pb.front() : sp.pb.back());
        const double w = strokeLength(keyA.stroke(m.a)) + strokeLength(sb);  // L^i of eq. 6.1
        if (sp.loopLike) continue;  // no chord: its node moves with the other strokes, or with the loop
        incident[sp.nodeA0].push_back({sp.pa.front(), sp.pb.front(), sp.pa.back(), sp.pb.back(), w});
        incident[sp.nodeA1].push_back({sp.pa.back(), sp.pb.back(), sp.pa.front(), sp.pb.front(), w});
    }
    for (const auto& [na, nb] : partnerNode) {
        (void)nb;
        const C p0 = cx(keyA.node(na).pos), p1 = nodeEndB.at(na);
        d_->nodeStart[na] = p0;
        auto it = incident.find(na);
        double alpha = 0, rho = 1;
        if (it != incident.end()) {
            double total = 0;
            for (const Incident& s : it->second) total += s.weight;
            alpha = 0;
            rho = 0;
            for (const Incident& s : it->second) {
                const C v0 = s.b0 - s.a0, v1 = s.b1 - s.a1;  // A0B0^i and A1B1^i
                const double w = total > 0 ? s.weight / total : 1.0 / it->second.size();
                if (std::abs(v0) < 1e-12 || std::abs(v1) < 1e-12) { rho += w; continue; }
                alpha += w * std::arg(v1 / v0);  // α^i, signed
                rho += w * std::abs(v1) / std::abs(v0);  // ρ^i
            }
        } else {
            // Only loops touch this node: move it with the first loop's similarity.
            for (const StrokePair& sp : d_->pairs)
                if (sp.loopLike && sp.nodeA0 == na) {
                    alpha = std::arg(sp.loopZ);
                    rho = std::abs(sp.loopZ);
                    break;
                }
        }
        d_->spirals[na] = Spiral::through(p0, p1, alpha, rho);
    }
}

InbetweenModel::~InbetweenModel() = default;
InbetweenModel::InbetweenModel(InbetweenModel&&) noexcept = default;

const Matching& InbetweenModel::matching() const { return d_->matching; }

Vec2 InbetweenModel::nodeAt(int node, double t) const { return vec(d_->node(node, t)); }

int InbetweenModel::partnerNode(int node) const
{
    auto it = d_->partnerNode.find(node);
    return it == d_->partnerNode.end() ? -1 : it->second;
}

void InbetweenModel::setNodeTrajectory(int node, std::function<Vec2(double)> trajectory)
{
    if (!d_->spirals.count(node)) throw Error("node " + std::to_string(d_->A.node(node).id) + " does not move with any matched stroke");
    d_->custom[node] = std::move(trajectory);
}

Vec2 InbetweenModel::nodeVelocity(int node, double t) const
{
    // Second-order differences: central inside, one-sided at the keys (t = 0, 1).
    const double h = 1e-4;
    const auto f = [&](double x) { return d_->node(node, x); };
    if (t - h < 0) return vec((-3.0 * f(t) + 4.0 * f(t + h) - f(t + 2 * h)) / (2 * h));
    if (t + h > 1) return vec((3.0 * f(t) - 4.0 * f(t - h) + f(t - 2 * h)) / (2 * h));
    return vec((f(t + h) - f(t - h)) / (2 * h));
}

std::function<Vec2(double)> InbetweenModel::trajectory(int node) const
{
    if (auto c = d_->custom.find(node); c != d_->custom.end()) return c->second;
    auto it = d_->spirals.find(node);
    if (it == d_->spirals.end()) throw Error("node " + std::to_string(d_->A.node(node).id) + " does not move with any matched stroke");
    const Spiral spiral = it->second;
    const C start = d_->nodeStart.at(node);
    return [spiral, start](double t) { return vec(spiral.at(start, t)); };
}

std::vector<int> InbetweenModel::movingNodes() const
{
    std::vector<int> out;
    for (const auto& kv : d_->spirals) out.push_back(kv.first);
    return out;
}

StrokeGraph InbetweenModel::frame(double t) const { return frame(t, nullptr); }

namespace {

// Arc-length fractions of a stroke's own vertices (a stroke held from a key).
std::vector<double> ownFractions(const Stroke& s)
{
    const std::vector<double> cum = cumulativeArcLength(s.points, s.closed);
    std::vector<double> f(s.points.size(), 0.0);
    for (size_t k = 0; k < f.size(); ++k) f[k] = cum.back() > 0 ? cum[k] / cum.back() : 0.0;
    return f;
}

}  // namespace

StrokeGraph InbetweenModel::frame(double t, std::vector<StrokeOrigin>* origins) const { return frame(t, origins, nullptr); }

StrokeGraph InbetweenModel::frame(double t, std::vector<StrokeOrigin>* origins, std::vector<GuardedStroke>* guarded) const
{
    const Impl& m = *d_;
    std::vector<Stroke> strokes;
    std::vector<StrokeOrigin> from;
    int maxId = 0;
    for (const Stroke& s : m.A.strokes()) maxId = std::max(maxId, s.id);
    const bool wantOrigins = origins != nullptr;
    strokes.reserve(m.pairs.size() + m.matching.unmatchedA.size() + m.matching.unmatchedB.size());
    Impl::Scratch scratch;
    for (size_t pi = 0; pi < m.pairs.size(); ++pi) {
        const StrokePair& sp = m.pairs[pi];
        const Stroke& src = m.A.stroke(sp.a);
        Stroke s;
        s.id = src.id;
        s.label = src.label;
        s.layer = src.layer;
        s.color = src.color;
        s.closed = sp.closed;
        if (sp.loopLike) m.closedStroke(sp, t, scratch);
        else m.openStroke(sp, t, scratch);
        const std::vector<C>& pts = scratch.I;
        s.points.resize(pts.size());
        s.width.resize(pts.size());
        for (size_t k = 0; k < pts.size(); ++k) {
            s.points[k] = vec(pts[k]);
            s.width[k] = (1 - t) * sp.wa[k] + t * sp.wb[k];
        }
        if (m.params.guard) m.guardStroke(sp, t, s, guarded);
        // Vertex k sits at fraction k / divisions of both resampled keys (6.3.3); B's were reversed
        // (closed: and rotated by one) and shifted as in the constructor.
        StrokeOrigin origin;
        origin.strokeA = src.id;
        origin.strokeB = m.B.stroke(sp.b).id;
        if (wantOrigins) {
            const StrokeMatch& match = m.matching.pairs[pi];
            const int n = static_cast<int>(pts.size());
            const int divisions = s.closed ? n : n - 1;
            const int shift = s.closed && match.shift != 0 ? static_cast<int>(std::lround(static_cast<double>(match.shift) * n / 32.0)) % n : 0;
            origin.fractionA.reserve(static_cast<size_t>(n));
            origin.fractionB.reserve(static_cast<size_t>(n));
            for (int k = 0; k < n; ++k) {
                origin.fractionA.push_back(static_cast<double>(k) / divisions);
                int kb = s.closed ? (k + shift) % n : k;  // index into B's reversed, rotated samples
                if (match.reversed) kb = s.closed ? (n - kb) % n : n - 1 - kb;
                origin.fractionB.push_back(static_cast<double>(kb) / divisions);
            }
        }
        // Occluded parts come from the nearer key (B's flipped into A's direction when reversed).
        const bool fromB = t >= 0.5;
        const Stroke& occ = fromB ? m.B.stroke(sp.b) : src;
        auto hidden = occ.properties.find("hidden");
        if (hidden == occ.properties.end()) {
            strokes.push_back(std::move(s));
            if (wantOrigins) from.push_back(std::move(origin));
            continue;
        }
        // Keep the visible runs of vertices (uniform resampling: index ∝ arc length).
        std::vector<std::pair<double, double>> intervals;
        std::stringstream list(hidden->second);
        std::string item;
        const bool flip = fromB && m.matching.pairs[pi].reversed;
        while (std::getline(list, item, ',')) {
            double f0 = 0, f1 = 0;
            if (std::sscanf(item.c_str(), "%lf:%lf", &f0, &f1) == 2) {
                if (flip) intervals.emplace_back(1 - f1, 1 - f0);
                else intervals.emplace_back(f0, f1);
            }
        }
        const int n = s.size();
        int piece = 0;
        Stroke run = s;
        run.points.clear();
        run.width.clear();
        run.closed = false;
        StrokeOrigin runOrigin{origin.strokeA, origin.strokeB, {}, {}};
        auto flush = [&] {
            if (run.size() >= 2) {
                Stroke out = run;
                out.id = piece == 0 ? src.id : maxId + 1 + 4096 * (1 + piece) + src.id;
                out.properties.erase("hidden");
                strokes.push_back(std::move(out));
                if (wantOrigins) from.push_back(runOrigin);
                ++piece;
            }
            run.points.clear();
            run.width.clear();
            runOrigin.fractionA.clear();
            runOrigin.fractionB.clear();
        };
        for (int k = 0; k < n; ++k) {
            const double f = n > 1 ? static_cast<double>(k) / (n - 1) : 0.0;
            const bool isHidden = std::any_of(intervals.begin(), intervals.end(), [&](const auto& iv) { return f > iv.first && f < iv.second; });
            if (isHidden) { flush(); continue; }
            run.points.push_back(s.points[k]);
            run.width.push_back(s.width[k]);
            if (!wantOrigins) continue;
            runOrigin.fractionA.push_back(origin.fractionA[static_cast<size_t>(k)]);
            runOrigin.fractionB.push_back(origin.fractionB[static_cast<size_t>(k)]);
        }
        flush();
    }
    if (m.params.holdUnmatched) {
        // Unmatched strokes are held from the nearer key.
        const bool fromA = t < 0.5;
        const StrokeGraph& key = fromA ? m.A : m.B;
        for (int i : fromA ? m.matching.unmatchedA : m.matching.unmatchedB) {
            Stroke s = key.stroke(i);
            if (wantOrigins) {
                StrokeOrigin origin;
                (fromA ? origin.strokeA : origin.strokeB) = s.id;
                (fromA ? origin.fractionA : origin.fractionB) = ownFractions(s);
                from.push_back(std::move(origin));
            }
            if (!fromA) s.id = maxId + 1 + s.id;  // keep ids unique
            s.time.clear();
            strokes.push_back(std::move(s));
        }
    }
    if (origins) *origins = std::move(from);
    const double w = std::max(m.A.canvasWidth, m.B.canvasWidth), h = std::max(m.A.canvasHeight, m.B.canvasHeight);
    return graphFromStrokes(std::move(strokes), w, h, 1e-9 * std::max(1.0, std::hypot(w, h)), true);
}

std::vector<double> uniformTiming(int n)
{
    std::vector<double> t;
    for (int i = 1; i <= n; ++i) t.push_back(static_cast<double>(i) / (n + 1));
    return t;
}

double applyEase(double t, Ease ease)
{
    switch (ease) {
    case Ease::In: return t * t;
    case Ease::Out: return 1 - (1 - t) * (1 - t);
    case Ease::InOut: return t * t * (3 - 2 * t);
    case Ease::Linear: break;
    }
    return t;
}

}  // namespace toonalgo
