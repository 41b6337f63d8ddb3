// Pen chains, drawing sessions and containment (stroke_groups.h).
#include "toonalgo/segment/stroke_groups.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace toonalgo {
namespace {

constexpr size_t kPolygonSamples = 96;

// Crossing-number test against a closed polygon.
bool inside(const std::vector<Vec2>& poly, const Vec2& q)
{
    bool in = false;
    for (size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
        const Vec2 &a = poly[i], &b = poly[j];
        if ((a.y() > q.y()) != (b.y() > q.y()) && q.x() < (b.x() - a.x()) * (q.y() - a.y()) / (b.y() - a.y()) + a.x()) in = !in;
    }
    return in;
}

double shoelace(const std::vector<Vec2>& poly)
{
    double a = 0;
    for (size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) a += poly[j].x() * poly[i].y() - poly[i].x() * poly[j].y();
    return 0.5 * std::abs(a);
}

// Mean distance (px) from the samples of a to the closed polyline b.
double meanDistance(const std::vector<Vec2>& a, const std::vector<Vec2>& b)
{
    double sum = 0;
    for (const Vec2& q : a) {
        double best = 1e300;
        for (size_t i = 0, j = b.size() - 1; i < b.size(); j = i++) {
            const Vec2 e = b[i] - b[j];
            const double t = std::clamp((q - b[j]).dot(e) / std::max(e.squaredNorm(), 1e-12), 0.0, 1.0);
            best = std::min(best, (q - b[j] - t * e).squaredNorm());
        }
        sum += std::sqrt(best);
    }
    return a.empty() ? 0.0 : sum / static_cast<double>(a.size());
}

}  // namespace

StrokeGroups groupStrokes(const StrokeGraph& g, const std::vector<StrokeTiming>& timing, const GroupOptions& opt)
{
    const int n = g.strokeCount();
    StrokeGroups out;
    out.chainOf.assign(n, -1);
    std::vector<int> order(n);
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return timing[a].start < timing[b].start; });

    // Sessions: a pause far longer than the drawing's usual one (robust: the median) starts a new one.
    std::vector<double> pauses;
    for (size_t k = 1; k < order.size(); ++k) pauses.push_back(std::max(0.0, timing[order[k]].start - timing[order[k - 1]].end));
    double jump = opt.jump;
    if (!pauses.empty()) {
        std::vector<double> p = pauses;
        std::nth_element(p.begin(), p.begin() + static_cast<std::ptrdiff_t>(p.size() / 2), p.end());
        jump = std::max(jump, opt.jumpFactor * p[p.size() / 2]);
    }

    // Pen chains: the next stroke drawn starts where this one ended, after a short pause.
    int session = 0;
    for (size_t k = 0; k < order.size(); ++k) {
        const int s = order[k];
        if (g.stroke(s).size() < 1) continue;
        const double pause = k ? pauses[k - 1] : 0.0;
        if (k && pause >= jump) ++session;
        bool continues = false;
        if (k && !out.chains.empty() && out.chains.back().session == session) {
            const int prev = order[k - 1];
            continues = out.chainOf[prev] == static_cast<int>(out.chains.size()) - 1 && !g.stroke(prev).closed && !g.stroke(s).closed &&
                        pause <= opt.chainPause && (g.stroke(s).points.front() - g.stroke(prev).points.back()).norm() <= opt.chainGap;
        }
        if (!continues) {
            out.chains.emplace_back();
            out.chains.back().session = session;
            out.chains.back().start = timing[s].start;
        }
        out.chains.back().strokes.push_back(s);
        out.chains.back().end = timing[s].end;
        out.chainOf[s] = static_cast<int>(out.chains.size()) - 1;
    }

    for (PenChain& c : out.chains) {
        std::vector<Vec2> pts;
        for (int s : c.strokes) pts.insert(pts.end(), g.stroke(s).points.begin(), g.stroke(s).points.end());
        const size_t step = std::max<size_t>(1, (pts.size() + kPolygonSamples - 1) / kPolygonSamples);
        for (size_t i = 0; i < pts.size(); i += step) c.polygon.push_back(pts[i]);
        if (c.polygon.back() != pts.back()) c.polygon.push_back(pts.back());
        c.lo = c.hi = c.polygon.front();
        Vec2 sum(0, 0);
        for (const Vec2& q : c.polygon) {
            c.lo = c.lo.cwiseMin(q);
            c.hi = c.hi.cwiseMax(q);
            sum += q;
        }
        c.centroid = sum / static_cast<double>(c.polygon.size());
        // Closed: one closed stroke, or the chain's end comes back to its first quarter (a loop with overshoot).
        c.closed = c.strokes.size() == 1 && g.stroke(c.strokes[0]).closed;
        const size_t quarter = std::max<size_t>(1, pts.size() / 4);
        if (!c.closed && pts.size() >= 8 && (c.hi - c.lo).norm() > 3 * opt.closeGap)
            for (size_t i = 0; i < quarter && !c.closed; ++i) c.closed = (pts[i] - pts.back()).norm() <= opt.closeGap;
        if (c.closed) c.area = shoelace(c.polygon);
    }

    // Containment.
    const int m = static_cast<int>(out.chains.size());
    out.containerOf.assign(m, -1);
    out.insideShare.assign(m, 0.0);
    std::vector<int> closed;
    for (int i = 0; i < m; ++i)
        if (out.chains[i].closed && out.chains[i].area > 0) closed.push_back(i);
    std::vector<char> late(m, 0);  // the container was looked for in other sessions
    auto shareOf = [&](const PenChain& X, const PenChain& C) {
        if (X.lo.x() > C.hi.x() || X.lo.y() > C.hi.y() || X.hi.x() < C.lo.x() || X.hi.y() < C.lo.y()) return 0.0;
        if (X.closed && X.area >= opt.innerArea * C.area) return 0.0;
        int in = 0, all = 0;
        const size_t step = std::max<size_t>(1, X.polygon.size() / 12);
        for (size_t i = 0; i < X.polygon.size(); i += step, ++all) in += inside(C.polygon, X.polygon[i]);
        return all ? static_cast<double>(in) / all : 0.0;
    };
    for (int x = 0; x < m; ++x) {
        const PenChain& X = out.chains[x];
        auto share = [&](const PenChain& C) { return shareOf(X, C); };
        int best = -1;
        double bestShare = 0;
        // The most recent outline (a closed chain inside no other) drawn before X in its session over X's box:
        // X's container when it encloses X. An older outline is not looked at — the outline drawn last over a
        // place is the part being drawn there (an inner chain of a later part is not the earlier part's).
        for (auto it = closed.rbegin(); it != closed.rend(); ++it) {
            const PenChain& C = out.chains[*it];
            if (*it >= x || C.session != X.session || out.containerOf[*it] >= 0) continue;
            if (X.lo.x() > C.hi.x() || X.lo.y() > C.hi.y() || X.hi.x() < C.lo.x() || X.hi.y() < C.lo.y()) continue;
            if (X.closed && X.area >= opt.innerArea * C.area) continue;
            const double f = share(C);
            if (f >= opt.enclosedShare) {
                best = *it;
                bestShare = f;
            }
            break;
        }
        // Otherwise (nothing in its session encloses it: a part finished at another moment): the enclosing
        // outline of another session with the nearest centroid.
        if (best < 0) {
            late[x] = 1;
            double bestDistance = 1e300;
            for (int c : closed) {
                if (out.chains[c].session == X.session || out.containerOf[c] >= 0) continue;
                const double f = share(out.chains[c]);
                const double d = (out.chains[c].centroid - X.centroid).norm();
                if (f >= opt.enclosedShare && d < bestDistance) {
                    bestDistance = d;
                    best = c;
                    bestShare = f;
                }
            }
        }
        out.containerOf[x] = best;
        out.insideShare[x] = bestShare;
    }

    // Passes of one outline: the next outline of the session drawn over the previous one (its samples on average
    // within passGap of it) joins that one's passes (chains in between, drawn inside it, do not break the run).
    out.passesOf.assign(m, -1);
    int lastOutline = -1;
    for (int c : closed) {
        if (out.containerOf[c] >= 0) continue;
        const PenChain& C = out.chains[c];
        if (lastOutline >= 0) {
            const PenChain& P = out.chains[lastOutline];
            if (P.session == C.session && C.area <= 2 * P.area && P.area <= 2 * C.area && meanDistance(C.polygon, P.polygon) <= opt.passGap) {
                out.passesOf[c] = out.passesOf[lastOutline];
                out.passes[out.passesOf[c]].push_back(c);
                lastOutline = c;
                continue;
            }
        }
        out.passesOf[c] = static_cast<int>(out.passes.size());
        out.passes.push_back({c});
        lastOutline = c;
    }

    // A chain drawn at another moment (seed 5.5: a part finished later) goes back to an outline left empty — one with no
    // inner chain drawn in its own session, waiting for its details — when one encloses it; the nearest such by centroid.
    if (opt.preferEmpty) {
        std::vector<char> filled(out.passes.size(), 0);
        for (int x = 0; x < m; ++x)
            if (out.containerOf[x] >= 0 && !late[x]) filled[out.passesOf[out.containerOf[x]]] = 1;
        for (int x = 0; x < m; ++x) {
            if (!late[x]) continue;
            const PenChain& X = out.chains[x];
            int best = -1;
            double bestShare = 0, bestDistance = 1e300;
            for (int c : closed) {
                const PenChain& C = out.chains[c];
                if (C.session == X.session || out.containerOf[c] >= 0 || filled[out.passesOf[c]]) continue;
                const double f = shareOf(X, C), d = (C.centroid - X.centroid).norm();
                if (f >= opt.enclosedShare && d < bestDistance) {
                    bestDistance = d;
                    best = c;
                    bestShare = f;
                }
            }
            if (best >= 0) {
                out.containerOf[x] = best;
                out.insideShare[x] = bestShare;
            }
        }
    }
    return out;
}

}  // namespace toonalgo
