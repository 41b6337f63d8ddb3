// An inbetweening session of BetweenIT (seed 6.4): two keys, their matching as the artist corrects it
// (automatic, in drawing order, seeds, lassos), a breakdown, the timing, and the frames. The guide-stroke
// edits are in session_guides.cpp.
#include "session_state.h"

#include "toonalgo/inbetween/coverage.h"

#include "toonalgo/core/arc_length.h"
#include "toonalgo/core/build_nodes.h"
#include "toonalgo/core/error.h"
#include "toonalgo/core/polygon.h"
#include "toonalgo/core/resample.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <unordered_map>

namespace toonalgo {
using inbetween_detail::IdPair;

Matching InbetweenSession::Impl::toMatching() const
{
    Matching m;
    m.motion = motion;
    for (const IdPair& p : pairs) {
        const int a = A.findStroke(p.a), b = B.findStroke(p.b);
        if (a < 0 || b < 0) continue;
        StrokeMatch s;
        s.a = a;
        s.b = b;
        s.reversed = p.reversed;
        s.shift = A.stroke(a).closed && B.stroke(b).closed ? p.shift : 0;
        s.error = strokeError(A.stroke(a), B.stroke(b), p.reversed, s.shift, mp.samples);
        m.pairs.push_back(s);
    }
    listUnmatched(A, B, m);
    return m;
}
void InbetweenSession::Impl::fromMatching(const Matching& m)
{
    pairs.clear();
    for (const StrokeMatch& s : m.pairs) pairs.push_back({A.stroke(s.a).id, B.stroke(s.b).id, s.reversed, s.shift});
}

void InbetweenSession::Impl::rebuild()
{
    Matching m = toMatching();
    before.reset();
    after.reset();
    coveredA.clear();
    breakdownToA.clear();
    if (haveBreakdown) {
        // The breakdown takes over the strokes it matches in both keys.
        const Matching ma = matchStrokes(A, breakdown, mp), mb = matchStrokes(breakdown, B, mp);
        Matching first, second;
        for (const StrokeMatch& p : ma.pairs) {
            const int partner = mb.partner(p.b);
            if (partner < 0) continue;
            first.pairs.push_back(p);
            second.pairs.push_back(mb.pairs[partner]);
            coveredA.push_back(A.stroke(p.a).id);
            breakdownToA[breakdown.stroke(p.b).id] = A.stroke(p.a).id;
        }
        listUnmatched(A, breakdown, first);
        listUnmatched(breakdown, B, second);
        InterpolationParams noHold = ip;
        noHold.holdUnmatched = false;
        before = std::make_unique<InbetweenModel>(A, breakdown, first, noHold);
        after = std::make_unique<InbetweenModel>(breakdown, B, second, noHold);
        m.pairs.erase(std::remove_if(m.pairs.begin(), m.pairs.end(),
                                     [&](const StrokeMatch& p) {
                                         return std::find(coveredA.begin(), coveredA.end(), A.stroke(p.a).id) != coveredA.end();
                                     }),
                      m.pairs.end());
        listUnmatched(A, B, m);
        // Covered strokes are drawn by the breakdown models, not held.
        auto drop = [&](std::vector<int>& list, const StrokeGraph& g, const std::vector<int>& ids) {
            list.erase(std::remove_if(list.begin(), list.end(), [&](int i) { return std::find(ids.begin(), ids.end(), g.stroke(i).id) != ids.end(); }), list.end());
        };
        std::vector<int> coveredB;
        for (const StrokeMatch& p : second.pairs) coveredB.push_back(B.stroke(p.b).id);
        drop(m.unmatchedA, A, coveredA);
        drop(m.unmatchedB, B, coveredB);
    }
    model = std::make_unique<InbetweenModel>(A, B, m, ip);
    for (const auto& [nodeId, f] : trajectories) {
        const int n = A.findNode(nodeId);
        if (n >= 0 && model->partnerNode(n) >= 0) model->setNodeTrajectory(n, f);
    }
}


InbetweenSession::InbetweenSession(StrokeGraph keyA, StrokeGraph keyB, MatchParams match, InterpolationParams interpolation)
    : d_(std::make_unique<Impl>())
{
    d_->A = std::move(keyA);
    d_->B = std::move(keyB);
    d_->mp = match;
    d_->ip = interpolation;
    const Matching m = matchWithCoverage(d_->A, d_->B, d_->mp);
    d_->motion = m.motion;
    d_->fromMatching(m);
    d_->rebuild();
}

InbetweenSession::~InbetweenSession() = default;

void InbetweenSession::autoMatch()
{
    Matching m = d_->toMatching();
    extendMatching(d_->A, d_->B, d_->mp, m);
    // A stroke whole in one key and split in the other: split it too and match the pieces (coverage.h).
    if (d_->mp.coverSplits && coverStrokeSplits(d_->A, d_->B, m, d_->mp) > 0) extendMatching(d_->A, d_->B, d_->mp, m);
    d_->fromMatching(m);
    d_->rebuild();
}

namespace {

// How far a matching moves the strokes: the mean over its pairs of their displacement. px.
double meanDisplacement(const StrokeGraph& A, const StrokeGraph& B, const Matching& m)
{
    if (m.pairs.empty()) return std::numeric_limits<double>::infinity();
    double total = 0;
    for (const StrokeMatch& p : m.pairs) total += strokeDisplacement(A.stroke(p.a), B.stroke(p.b), p.reversed, p.shift);
    return total / static_cast<double>(m.pairs.size());
}

}  // namespace

int InbetweenSession::matchInOrder()
{
    Matching m;
    for (int i = 0; i < std::min(d_->A.strokeCount(), d_->B.strokeCount()); ++i) {
        const StrokeMatch s = bestAlignment(d_->A, i, d_->B, i, d_->mp.samples);
        if (s.error < d_->mp.threshold) m.pairs.push_back(s);
    }
    const int inOrder = static_cast<int>(m.pairs.size());
    listUnmatched(d_->A, d_->B, m);
    extendMatching(d_->A, d_->B, d_->mp, m);
    // Stroke order is evidence only when it explains the keys with less motion than the automatic
    // matching: order that says nothing (E is blind to position) pairs strokes far apart.
    if (meanDisplacement(d_->A, d_->B, m) > meanDisplacement(d_->A, d_->B, d_->toMatching()) + 0.5) return 0;
    d_->fromMatching(m);
    d_->rebuild();
    return inOrder;
}

bool InbetweenSession::addSeed(int idA, int idB)
{
    const int a = d_->A.findStroke(idA), b = d_->B.findStroke(idB);
    if (a < 0 || b < 0) throw Error("seed: no stroke " + std::to_string(a < 0 ? idA : idB) + " in key " + (a < 0 ? "A" : "B"));
    Matching m = d_->toMatching();
    const size_t before = m.pairs.size();
    traceFromSeed(d_->A, d_->B, bestAlignment(d_->A, a, d_->B, b, d_->mp.samples), d_->mp, m);
    if (m.pairs.size() == before) return false;
    d_->fromMatching(m);
    d_->rebuild();
    return true;
}

bool InbetweenSession::addLassoSeed(const Polyline& lasso)
{
    if (lasso.size() < 3) throw Error("lasso: needs at least 3 points");
    Matching m = d_->toMatching();
    auto inside = [&](const Stroke& s) {
        Vec2 c(0, 0);
        for (const Vec2& p : s.points) c += p;
        return insidePolygon(lasso, c / s.size());
    };
    StrokeMatch best;
    best.error = std::numeric_limits<double>::infinity();
    for (int a : m.unmatchedA) {
        if (!inside(d_->A.stroke(a))) continue;
        for (int b : m.unmatchedB) {
            if (!inside(d_->B.stroke(b))) continue;
            const StrokeMatch s = bestAlignment(d_->A, a, d_->B, b, d_->mp.samples);
            if (s.error < best.error) best = s;
        }
    }
    if (!(best.error < d_->mp.threshold)) return false;
    traceFromSeed(d_->A, d_->B, best, d_->mp, m);
    d_->fromMatching(m);
    d_->rebuild();
    return true;
}

void InbetweenSession::addBreakdown(StrokeGraph breakdown, double t)
{
    if (!(t > 0 && t < 1)) throw Error("breakdown: t must lie strictly between 0 and 1");
    d_->breakdown = std::move(breakdown);
    d_->breakdownT = t;
    d_->haveBreakdown = true;
    d_->rebuild();
}

void InbetweenSession::setTiming(std::vector<double> t)
{
    for (double x : t)
        if (!(x >= 0 && x <= 1)) throw Error("timing: t values must lie in [0, 1]");
    d_->timing = std::move(t);
}

const std::vector<double>& InbetweenSession::timing() const { return d_->timing; }
const StrokeGraph& InbetweenSession::key(Key k) const { return k == Key::A ? d_->A : d_->B; }
Matching InbetweenSession::matching() const { return d_->toMatching(); }
const InbetweenModel& InbetweenSession::model() const { return *d_->model; }

void blendTrajectoriesAcrossKeys(std::vector<InbetweenSession*>& chain)
{
    struct Plan { int node; std::function<Vec2(double)> base; Vec2 d0, d1; };
    std::vector<std::vector<Plan>> plans(chain.size());
    // All velocities first: the corrections must not see each other.
    for (size_t k = 0; k < chain.size(); ++k) {
        const InbetweenModel& m = chain[k]->model();
        for (int u : m.movingNodes()) {
            const Vec2 v0 = m.nodeVelocity(u, 0), v1 = m.nodeVelocity(u, 1);
            Vec2 target0 = v0, target1 = v1;
            if (k > 0) {  // the node that arrives here in the previous interval
                const InbetweenModel& prev = chain[k - 1]->model();
                for (int w : prev.movingNodes())
                    if (prev.partnerNode(w) == u) { target0 = 0.5 * (prev.nodeVelocity(w, 1) + v0); break; }
            }
            const int p = m.partnerNode(u);
            if (k + 1 < chain.size() && p >= 0) {
                const InbetweenModel& next = chain[k + 1]->model();
                const std::vector<int> moving = next.movingNodes();
                if (std::find(moving.begin(), moving.end(), p) != moving.end()) target1 = 0.5 * (v1 + next.nodeVelocity(p, 0));
            }
            plans[k].push_back({u, m.trajectory(u), target0 - v0, target1 - v1});
        }
    }
    for (size_t k = 0; k < chain.size(); ++k)
        for (const Plan& p : plans[k]) {
            if (p.d0.norm() < 1e-12 && p.d1.norm() < 1e-12) continue;
            const auto base = p.base;
            const Vec2 d0 = p.d0, d1 = p.d1;
            chain[k]->setTrajectory(chain[k]->key(Key::A).node(p.node).id, [base, d0, d1](double t) {
                const double h0 = t * (1 - t) * (1 - t), h1 = t * t * (t - 1);
                return Vec2(base(t) + h0 * d0 + h1 * d1);
            });
        }
}

StrokeGraph InbetweenSession::frame(double t) const { return frame(t, nullptr); }

StrokeGraph InbetweenSession::frame(double t, std::vector<StrokeOrigin>* origins) const { return frame(t, origins, nullptr); }

StrokeGraph InbetweenSession::frame(double t, std::vector<StrokeOrigin>* origins, std::vector<GuardedStroke>* guarded) const
{
    StrokeGraph f = d_->model->frame(t, origins, guarded);
    if (!d_->haveBreakdown) return f;
    // Strokes the breakdown covers: A → breakdown before it, breakdown → B after it.
    const double tb = d_->breakdownT;
    StrokeGraph part = t <= tb ? d_->before->frame(t / tb, nullptr, guarded) : d_->after->frame((t - tb) / (1 - tb), nullptr, guarded);
    std::vector<Stroke> strokes(f.strokes().begin(), f.strokes().end());
    for (Stroke s : part.strokes()) {
        if (t > tb) {  // the breakdown's ids → key A's
            auto it = d_->breakdownToA.find(s.id);
            if (it == d_->breakdownToA.end()) continue;
            s.id = it->second;
        }
        strokes.push_back(std::move(s));
        if (origins) origins->emplace_back();  // drawn by the breakdown, not by a key
    }
    return graphFromStrokes(std::move(strokes), f.canvasWidth, f.canvasHeight, 1e-9 * std::max(1.0, f.canvasDiagonal()), true);
}

std::vector<StrokeGraph> InbetweenSession::frames() const
{
    std::vector<StrokeGraph> out;
    for (double t : d_->timing) out.push_back(frame(t));
    return out;
}

}  // namespace toonalgo
