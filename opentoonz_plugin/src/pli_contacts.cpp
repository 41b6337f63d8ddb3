// Keeping the contacts that close a key's fill regions where an inbetween broke them by a near miss.
#include "pli_fill_places.h"

namespace toonalgo {

using namespace fill_places;

ContactRepair keepContacts(const PliFrame& key, StrokeGraph& target, const std::vector<StrokeDescent>& descent,
                           const ContactParams& contacts, const FillTransferParams& params)
{
    ContactRepair out;
    if (key.fills.empty()) return out;
    const Prediction pr = predict(key, target, descent);
    if (!pr.problem.empty()) return out;
    Crossings search(target, params.slideWeight);
    for (const auto& ids : intersections(key)) {
        if (ids.size() != 2 || ids[0].first == ids[1].first) continue;  // two strokes meeting
        const Place &a = pr.places.at(ids[0]), &b = pr.places.at(ids[1]);
        if (a.held && b.held) continue;
        // Still meeting?
        double va = a.v, vb = b.v;
        if (a.end) vb = search.nearest(b, pointAt(target.stroke(a.target), a.v));
        else if (b.end) va = search.nearest(a, pointAt(target.stroke(b.target), b.v));
        else search.meet(a, b, va, vb);
        const double gap = (pointAt(target.stroke(a.target), va) - pointAt(target.stroke(b.target), vb)).norm();
        const double width = std::max(widthAt(target.stroke(a.target), va), widthAt(target.stroke(b.target), vb));
        if (gap <= keyGap(key, pr, ids) + std::max(params.minTolerance, params.widthFraction * width)) continue;
        if (gap > std::max(contacts.maxMove, contacts.maxMoveWidths * width)) continue;  // a real separation
        // The stroke whose free end is there moves (the nearer end, if both are).
        auto endDistance = [&](const Place& p) {
            const Stroke& s = target.stroke(p.target);
            if (s.closed) return std::numeric_limits<double>::infinity();
            const double total = search.arcAt(p.target, segments(s)), at = search.arcAt(p.target, p.v);
            const bool last = at > 0.5 * total;
            const Node& n = target.node(last ? s.to : s.from);
            if (n.ends.size() != 1 || std::min(at, total - at) > contacts.endShare * total) return std::numeric_limits<double>::infinity();
            return std::min(at, total - at);
        };
        const double da = endDistance(a), db = endDistance(b);
        if (!std::isfinite(da) && !std::isfinite(db)) continue;
        const Place& e = da <= db ? a : b;
        const Place& o = da <= db ? b : a;
        // Bring the key's crossing point of e onto o, with its overshoot.
        Stroke& s = target.stroke(e.target);
        const Vec2 from = pointAt(s, e.v);
        const Vec2 d = pointAt(target.stroke(o.target), search.nearest(o, from)) - from;
        const double total = search.arcAt(e.target, segments(s)), at = search.arcAt(e.target, e.v);
        const bool last = at > 0.5 * total;
        const double fade = std::max(3 * d.norm(), contacts.fade * total);
        for (int k = 0; k < s.size(); ++k) {
            const double ak = search.arcAt(e.target, k);
            const double beyond = last ? ak - at : at - ak;  // > 0: between the crossing and the end
            const double weight = beyond >= 0 ? 1.0 : std::max(0.0, 1 + beyond / fade);
            s.points[k] += weight * d;
        }
        const int node = last ? s.to : s.from;
        target.node(node).pos = last ? s.points.back() : s.points.front();
        target.sortEnds(node);
        search.strokeMoved(e.target);
        ++out.moved;
        out.largestMove = std::max(out.largestMove, d.norm());
    }
    return out;
}

}  // namespace toonalgo
