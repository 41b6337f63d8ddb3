// Carrying fill regions (INTERSECTION_DATA) from a key frame onto a drawing made from it.
#include "toonalgo/opentoonz/pli_fills.h"
#include "pli_fill_places.h"

namespace toonalgo {

using namespace fill_places;

std::vector<StrokeDescent> descentFrom(const std::vector<StrokeOrigin>& origins, bool fromA)
{
    std::vector<StrokeDescent> descent;
    for (const StrokeOrigin& o : origins) descent.push_back({fromA ? o.strokeA : o.strokeB, fromA ? o.fractionA : o.fractionB});
    return descent;
}

std::vector<StrokeDescent> sameStrokes(const StrokeGraph& target)
{
    std::vector<StrokeDescent> d(static_cast<size_t>(target.strokeCount()));
    for (int i = 0; i < target.strokeCount(); ++i) {
        const Stroke& s = target.stroke(i);
        d[i].keyStroke = s.id;
        const std::vector<double> cum = cumulativeArcLength(s.points, s.closed);
        for (int k = 0; k < s.size(); ++k) d[i].keyFraction.push_back(cum.back() > 0 ? cum[k] / cum.back() : 0.0);
    }
    return d;
}

FillTransfer transferFills(const PliFrame& key, const StrokeGraph& target, const FillTransferParams& params)
{
    return transferFills(key, target, sameStrokes(target), params);
}

FillTransfer transferFills(const PliFrame& key, const StrokeGraph& target, const std::vector<StrokeDescent>& descent,
                           const FillTransferParams& params)
{
    FillTransfer out;
    if (key.fills.empty()) return out;
    const Prediction pr = predict(key, target, descent);
    if (!pr.problem.empty()) {
        out.problem = pr.problem;
        return out;
    }
    const auto& places = pr.places;

    // 2. Per intersection, find the crossing on the target and move every interior w there: the
    //    stroke end through it when there is one; else where the first two strokes cross (or come
    //    closest), among all their crossings the one that slid least from where the key had it.
    Crossings search(target, params.slideWeight);
    std::map<std::pair<long, double>, double> moved;  // (stroke, key w) → target vertex parameter
    for (const auto& ids : intersections(key)) {
        if (ids.empty()) continue;
        bool allHeld = true;
        Vec2 crossing(0, 0);
        int ends = 0;
        for (const auto& id : ids) {
            const Place& p = places.at(id);
            allHeld = allHeld && p.held;
            if (p.end) { crossing += pointAt(target.stroke(p.target), p.v); ++ends; }
        }
        if (allHeld || ids.size() == 1) {
            for (const auto& id : ids) moved[id] = places.at(id).v;
            crossing = pointAt(target.stroke(places.at(ids[0]).target), moved[ids[0]]);
        } else {
            if (ends > 0) crossing /= ends;
            else {
                double v0, v1;
                search.meet(places.at(ids[0]), places.at(ids[1]), v0, v1);
                moved[ids[0]] = v0;
                moved[ids[1]] = v1;
                crossing = 0.5 * (pointAt(target.stroke(places.at(ids[0]).target), v0) + pointAt(target.stroke(places.at(ids[1]).target), v1));
            }
            for (const auto& id : ids) {
                const Place& p = places.at(id);
                if (p.end) moved[id] = p.v;
                else if (!moved.count(id)) moved[id] = search.nearest(p, crossing);
            }
        }
        if (allHeld) continue;  // as in the key
        // Every stroke through the intersection must still pass through it (as closely as in the key).
        const double allowed = keyGap(key, pr, ids);
        for (const auto& id : ids) {
            const Place& p = places.at(id);
            const Stroke& ts = target.stroke(p.target);
            const double gap = (pointAt(ts, moved[id]) - crossing).norm();
            out.largestGap = std::max(out.largestGap, gap);
            if (gap > allowed + std::max(params.minTolerance, params.widthFraction * widthAt(ts, moved[id]))) {
                out.problem = "an intersection of " + frameName(key) + " came apart (stroke " + std::to_string(id.first) + " passes " +
                              std::to_string(gap).substr(0, 5) + " px from it)";
                return out;
            }
        }
    }

    // 3. w keeps its order along every stroke (OpenToonz links branches by it): crossings the search
    //    put out of order by less than a pixel (near-coincident ones, an autoclose point beside a
    //    crossing) are put back in the key's order; farther, the drawing changed and nothing is carried.
    //    Interior w stays inside (0, 1) (0 and 1 mean ends).
    std::map<int, std::vector<std::pair<double, std::pair<long, double>>>> along;  // target stroke → (key order, id)
    for (const auto& [id, p] : places) along[p.target].push_back({p.reversed ? 1 - id.second : id.second, id});
    for (auto& [stroke, list] : along) {
        std::sort(list.begin(), list.end());
        const double n = segments(target.stroke(stroke));
        auto param = [&](const std::pair<long, double>& id) -> double& {
            const Place& p = places.at(id);
            if (p.end) moved[id] = p.v;
            return moved[id];
        };
        for (size_t k = 1; k < list.size(); ++k) {
            double &prev = param(list[k - 1].second), &cur = param(list[k].second);
            if (list[k].first == list[k - 1].first || cur > prev) continue;
            if (search.arcAt(stroke, prev) - search.arcAt(stroke, cur) < 1.0 && !places.at(list[k].second).end) {
                cur = std::min(prev + 1e-7, n);
                continue;
            }
            out.problem = "the intersections along stroke " + std::to_string(list[k].second.first) + " of " + frameName(key) + " changed order";
            return out;
        }
    }
    // 4. The branches with their strokes renumbered and w moved.
    for (PliFillBranch b : key.fills) {
        if (b.stroke >= 0) {
            const Place& p = places.at({b.stroke, b.w});
            const double n = segments(target.stroke(p.target));
            const double w = p.end ? p.v / n : std::clamp(moved.at({b.stroke, b.w}) / n, 1e-9, 1 - 1e-9);
            b.stroke = p.target;
            b.w = w;
            if (p.reversed) b.intersection = -b.intersection;  // getting out along the stroke's new direction
        }
        out.fills.push_back(b);
    }
    return out;
}

}  // namespace toonalgo
