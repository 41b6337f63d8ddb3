// Junction choices by guide stroke (seed Fig. 4.20, guide strokes of 6.4).
#include "toonalgo/vectorize/junction_guides.h"

#include "toonalgo/core/error.h"

#include <algorithm>
#include <cmath>
#include <set>

namespace toonalgo {
namespace {

// The guide with samples at most `step` px apart, so a crossing of a small circle is never jumped over.
Polyline densify(const Polyline& guide, double step)
{
    Polyline out{guide.front()};
    for (size_t i = 1; i < guide.size(); ++i) {
        const Vec2 a = guide[i - 1], b = guide[i];
        const int n = std::max(1, static_cast<int>(std::ceil((b - a).norm() / step)));
        for (int k = 1; k <= n; ++k) out.push_back(a + (b - a) * (static_cast<double>(k) / n));
    }
    return out;
}

// Per entry: the entries it is joined to (candidates chosen) and whether it is prolonged.
std::vector<std::set<int>> connections(const AmbiguousRegion& r)
{
    std::vector<std::set<int>> c(r.entries.size());
    for (int i : r.chosen.centerlines) {
        c[r.candidates[i].a].insert(r.candidates[i].b);
        c[r.candidates[i].b].insert(r.candidates[i].a);
    }
    for (int e : r.chosen.extended) c[e].insert(-1);
    return c;
}

int candidateBetween(const AmbiguousRegion& r, int a, int b)
{
    for (int i = 0; i < static_cast<int>(r.candidates.size()); ++i)
        if ((r.candidates[i].a == a && r.candidates[i].b == b) || (r.candidates[i].a == b && r.candidates[i].b == a)) return i;
    return -1;
}

double influenceMargin(const AmbiguousRegion& r, const JunctionGuideParams& p)
{
    double widest = 0;
    for (const JunctionEntry& e : r.entries) widest = std::max(widest, 2 * e.radius);
    return std::max(p.margin, p.widthFactor * widest);
}

// The entry whose base centerline passes nearest to `q` (a guide point outside the region, at most
// `margin` beyond its circle); the centerline is taken as straight from the entry point outwards. -1 when
// none is within `margin`.
int entryAt(const AmbiguousRegion& r, const Vec2& q, double margin)
{
    int best = -1;
    double bestD = std::max(margin, r.radius);
    const double beyond = std::max(0.0, (q - r.centre).norm() - r.radius);
    for (int k = 0; k < static_cast<int>(r.entries.size()); ++k) {
        const JunctionEntry& e = r.entries[k];
        if (e.tip) continue;  // a twig wholly inside: no centerline leaves the region
        const double d = (q - (e.point - e.inward * beyond)).norm();
        if (d < bestD) {
            best = k;
            bestD = d;
        }
    }
    return best;
}

struct Pass {
    size_t at;  // guide sample where the pass starts
    int junction, from, to;
};

}  // namespace

std::vector<int> pinJunctionPair(AmbiguousRegion& r, int a, int b, double t)
{
    const int n = static_cast<int>(r.entries.size());
    if (a < 0 || a >= n || b >= n || a == b) throw Error("junction guide: entries " + std::to_string(a) + " and " + std::to_string(b) + " cannot be paired");
    const int c = b >= 0 ? candidateBetween(r, a, b) : -1;
    if (b >= 0 && c < 0) throw Error("junction guide: no candidate joins entries " + std::to_string(a) + " and " + std::to_string(b));
    const std::vector<std::set<int>> before = connections(r);
    JunctionConfiguration& cfg = r.chosen;
    auto touches = [&](int i) { return r.candidates[i].a == a || r.candidates[i].b == a || (b >= 0 && (r.candidates[i].a == b || r.candidates[i].b == b)); };
    cfg.centerlines.erase(std::remove_if(cfg.centerlines.begin(), cfg.centerlines.end(), touches), cfg.centerlines.end());
    cfg.extended.erase(std::remove_if(cfg.extended.begin(), cfg.extended.end(), [&](int e) { return e == a || e == b; }), cfg.extended.end());
    if (c >= 0) cfg.centerlines.push_back(c);
    else cfg.extended.push_back(a);
    // Algorithm 1 among the entries left unconnected (the pinned pair takes no further branch).
    std::vector<bool> linked(n, false);
    for (int i : cfg.centerlines) linked[r.candidates[i].a] = linked[r.candidates[i].b] = true;
    for (int e : cfg.extended) linked[e] = true;
    std::vector<int> order;
    for (int i = 0; i < static_cast<int>(r.candidates.size()); ++i) {
        const ContinuousCenterline& cc = r.candidates[i];
        if (cc.strokeCurvature <= t && !touches(i) && (!linked[cc.a] || !linked[cc.b])) order.push_back(i);
    }
    std::stable_sort(order.begin(), order.end(), [&](int x, int y) { return r.candidates[x].strokeCurvature < r.candidates[y].strokeCurvature; });
    for (int i : order) {
        const ContinuousCenterline& cc = r.candidates[i];
        if (linked[cc.a] && linked[cc.b]) continue;
        cfg.centerlines.push_back(i);
        linked[cc.a] = linked[cc.b] = true;
    }
    for (int e = 0; e < n; ++e)
        if (!linked[e]) cfg.extended.push_back(e);
    std::sort(cfg.centerlines.begin(), cfg.centerlines.end());
    std::sort(cfg.extended.begin(), cfg.extended.end());
    const std::vector<std::set<int>> after = connections(r);
    std::vector<int> changed;
    for (int e = 0; e < n; ++e)
        if (e != a && before[e] != after[e]) changed.push_back(e);
    return changed;
}

JunctionGuideResult applyJunctionGuide(ReverseDrawing& d, const Polyline& guide, const JunctionGuideParams& p)
{
    JunctionGuideResult out;
    if (guide.size() < 2) {
        out.reason = "a guide needs at least two points";
        return out;
    }
    if (d.regions.empty()) {
        out.reason = "the drawing has no ambiguous junction";
        return out;
    }
    const Polyline g = densify(guide, 0.5);
    std::vector<Pass> passes;
    std::string why = "the guide passes through no ambiguous junction";
    for (int j = 0; j < static_cast<int>(d.regions.size()); ++j) {
        const AmbiguousRegion& r = d.regions[j];
        const double margin = influenceMargin(r, p), R = r.radius + margin;
        for (size_t i = 0; i < g.size();) {
            if ((g[i] - r.centre).norm() >= R) {
                ++i;
                continue;
            }
            size_t i1 = i;
            double closest = 1e300;
            while (i1 < g.size() && (g[i1] - r.centre).norm() < R) closest = std::min(closest, (g[i1++] - r.centre).norm());
            const size_t i0 = i;
            i = i1;
            --i1;
            if (closest > r.radius + 0.5 * margin) continue;  // grazes the outer circle only
            // A guide starting (ending) in the margin, outside the region itself, still comes in (goes out)
            // along a line: short branches between close junctions leave no room to start farther out.
            const bool enters = i0 > 0 || (g[i0] - r.centre).norm() > r.radius, leaves = i1 + 1 < g.size() || (g[i1] - r.centre).norm() > r.radius;
            const int from = enters ? entryAt(r, g[i0], margin) : -1, to = leaves ? entryAt(r, g[i1], margin) : -1;
            if (enters && leaves) {
                if (from < 0 || to < 0) why = "junction " + std::to_string(j) + ": the guide crosses it away from its lines";
                else if (from == to) why = "junction " + std::to_string(j) + ": the guide leaves by the line it came in on";
                else passes.push_back({i0, j, from, to});
            } else if ((enters ? (g.back() - r.centre) : (g.front() - r.centre)).norm() <= r.radius) {
                // The guide starts or stops inside the junction itself (not just near it): that line ends
                // here (prolonged). Near is not enough: a guide ending by the next junction means nothing there.
                const int e = enters ? from : to;
                if (e >= 0) passes.push_back({i0, j, e, -1});
            }
        }
    }
    // Ending a line is the meaning of a guide that pairs nothing; a guide that pairs entries somewhere and
    // merely starts or stops in another junction leaves that one alone.
    if (std::any_of(passes.begin(), passes.end(), [](const Pass& x) { return x.to >= 0; }))
        passes.erase(std::remove_if(passes.begin(), passes.end(), [](const Pass& x) { return x.to < 0; }), passes.end());
    std::stable_sort(passes.begin(), passes.end(), [](const Pass& x, const Pass& y) { return x.at < y.at; });
    for (const Pass& ps : passes) {
        AmbiguousRegion& r = d.regions[ps.junction];
        JunctionGuideChoice c;
        c.junction = ps.junction;
        c.from = ps.from;
        c.to = ps.to;
        c.changed = pinJunctionPair(r, ps.from, ps.to, d.params.turnThreshold);
        if (ps.to >= 0) {
            c.candidate = candidateBetween(r, ps.from, ps.to);
            c.strokeCurvature = r.candidates[c.candidate].strokeCurvature;
            c.sharp = c.strokeCurvature > d.params.turnThreshold;
        }
        out.choices.push_back(std::move(c));
    }
    if (out.choices.empty()) out.reason = why;
    return out;
}

JunctionGuideResult applyJunctionGuide(VectorizeResult& result, const Polyline& guide, const JunctionGuideParams& params)
{
    JunctionGuideResult r = applyJunctionGuide(result.junctions, guide, params);
    if (!r.choices.empty()) reassembleCenterlines(result);
    return r;
}

}  // namespace toonalgo
