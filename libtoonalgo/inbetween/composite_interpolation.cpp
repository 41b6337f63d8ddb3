// Composite interpolation, precomputation (seed 6.3.3–6.3.4): from two keys and their matching, the
// vertex correspondence and intrinsic shapes of every matched pair and one spiral per moving node.
// The frames at t are evaluated in composite_frames.cpp.
#include "composite_model.h"
#include "loop_alignment.h"

#include "toonalgo/core/arc_length.h"
#include "toonalgo/core/resample.h"
#include "toonalgo/core/smooth.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <map>

namespace toonalgo {

using namespace inbetween_detail;

namespace {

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

}  // namespace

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
