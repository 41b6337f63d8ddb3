// Composite interpolation, evaluation (seed 6.3.3–6.3.4): the frame at t of a precomputed InbetweenModel —
// intrinsic shape interpolation, curve fitting and the twister warp for open strokes, the spiral for
// closed ones, the guard against wild inbetweens, occluded pieces and held strokes.
#include "composite_model.h"

#include "toonalgo/core/arc_length.h"
#include "toonalgo/core/build_nodes.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

namespace toonalgo {

using inbetween_detail::C;
using inbetween_detail::StrokePair;
using inbetween_detail::vec;
using inbetween_detail::wrapAngle;

// The open stroke at t, into scratch.I.
void InbetweenModel::Impl::openStroke(const StrokePair& sp, double t, Scratch& sc) const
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
void InbetweenModel::Impl::guardStroke(const StrokePair& sp, double t, Stroke& s, std::vector<GuardedStroke>* guarded) const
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
void InbetweenModel::Impl::closedStroke(const StrokePair& sp, double t, Scratch& sc) const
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

}  // namespace toonalgo
