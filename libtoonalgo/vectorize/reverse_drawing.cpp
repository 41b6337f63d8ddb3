// Reverse drawing at junctions (seed 4.4.3: ambiguous regions, Hermite candidates, stroke-curvature,
// Algorithm 1); the assembly of the final graph is junction_assembly.cpp.
#include "toonalgo/vectorize/reverse_drawing.h"

#include "toonalgo/core/arc_length.h"
#include "toonalgo/core/build_nodes.h"
#include "toonalgo/core/graph_edit.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <optional>

namespace toonalgo {
namespace {

constexpr double kPi = 3.14159265358979323846;

// Arc-length walker along one stroke, seen from one of its ends: distance u = 0 at the end.
struct EndWalk {
    const Stroke* stroke;
    std::vector<double> cum;
    double length;
    bool last;
    EndWalk(const Stroke& s, bool fromLast) : stroke(&s), cum(cumulativeArcLength(s.points, s.closed)), length(cum.back()), last(fromLast) {}
    StrokeSample at(double u) const { return sampleStroke(*stroke, cum, last ? length - u : u); }
    Vec2 point(double u) const { return at(std::clamp(u, 0.0, length)).point; }
    // First u in [0, maxU] where the stroke leaves the circle (centre, R); maxU when it never does.
    double exitDistance(const Vec2& centre, double R, double maxU, bool* capped) const
    {
        const double step = 0.25;
        double prevU = 0;
        Vec2 prev = point(0);
        for (double u = step;; u += step) {
            const double uu = std::min(u, maxU);
            const Vec2 p = point(uu);
            if ((p - centre).norm() >= R) {
                // Bisect between prevU and uu for the crossing.
                double lo = prevU, hi = uu;
                if ((prev - centre).norm() >= R) return prevU;
                for (int k = 0; k < 30; ++k) {
                    const double mid = 0.5 * (lo + hi);
                    ((point(mid) - centre).norm() >= R ? hi : lo) = mid;
                }
                *capped = false;
                return hi;
            }
            if (uu >= maxU) {
                *capped = true;
                return maxU;
            }
            prevU = uu;
            prev = p;
        }
    }
};

double endHalfWidth(const StrokeGraph& g, const StrokeEnd& e)
{
    const Stroke& s = g.stroke(e.stroke);
    return 0.5 * (e.last ? s.width.back() : s.width.front());
}

int find(std::vector<int>& parent, int i)
{
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
}

// Cubic Hermite from p0 (tangent t0) to p1 (tangent t1), tangents normalised and scaled to `scale` × the
// distance between the points (4.4.3, "Continuous centerline construction": one third).
// With `clampAtCrossing`, neither tangent reaches past three times the distance to where the two
// tangent lines cross ahead of the points (a Bézier control point never past that corner): a candidate
// between lines that meet near one entry keeps to them instead of bulging out of the ink.
Polyline hermite(const Vec2& p0, const Vec2& t0, const Vec2& p1, const Vec2& t1, int samples, double scale, bool clampAtCrossing = false)
{
    const double d = (p1 - p0).norm();
    double l0 = d * scale, l1 = d * scale;
    if (clampAtCrossing) {  // p0 + a·t0 = p1 − b·t1
        const double den = t0.x() * t1.y() - t0.y() * t1.x();
        if (std::abs(den) > 1e-9) {
            const Vec2 w = p1 - p0;
            const double a = (w.x() * t1.y() - w.y() * t1.x()) / den, b = (t0.x() * w.y() - t0.y() * w.x()) / den;
            if (a > 0 && b > 0) {
                l0 = std::min(l0, 3 * a);
                l1 = std::min(l1, 3 * b);
            }
        }
    }
    const Vec2 m0 = t0 * l0, m1 = t1 * l1;
    Polyline out;
    for (int i = 0; i <= samples; ++i) {
        const double s = static_cast<double>(i) / samples, s2 = s * s, s3 = s2 * s;
        out.push_back((2 * s3 - 3 * s2 + 1) * p0 + (s3 - 2 * s2 + s) * m0 + (-2 * s3 + 3 * s2) * p1 + (s3 - s2) * m1);
    }
    return out;
}

Polyline resamplePolyline(const Polyline& p, double spacing)
{
    const std::vector<double> cum = cumulativeArcLength(p, false);
    const double L = cum.back();
    const int n = std::max(1, static_cast<int>(std::lround(L / spacing)));
    Polyline out;
    size_t seg = 0;
    for (int i = 0; i <= n; ++i) {
        const double s = L * i / n;
        while (seg + 2 < cum.size() && cum[seg + 1] < s) ++seg;
        const double len = cum[seg + 1] - cum[seg];
        const double t = len > 0 ? std::clamp((s - cum[seg]) / len, 0.0, 1.0) : 0.0;
        out.push_back(p[seg] + t * (p[seg + 1] - p[seg]));
    }
    return out;
}

}  // namespace

double maxStrokeCurvature(const Polyline& points, double r)
{
    if (points.size() < 3 || r <= 0) return 0;
    const std::vector<double> cum = cumulativeArcLength(points, false);
    const double L = cum.back();
    auto at = [&](double s) {
        const size_t k = std::min<size_t>(std::upper_bound(cum.begin(), cum.end(), s) - cum.begin(), cum.size() - 1);
        const size_t i = k == 0 ? 0 : k - 1;
        const double len = cum[i + 1] - cum[i];
        const double t = len > 0 ? std::clamp((s - cum[i]) / len, 0.0, 1.0) : 0.0;
        return Vec2(points[i] + t * (points[i + 1] - points[i]));
    };
    double best = 0;
    // Every phase of the r-spaced sampling, so that a kink between two samples is not missed.
    for (double s = r; s <= L - r + 1e-9; s += std::min(0.25, r / 4)) {
        const Vec2 a = at(s - r), b = at(s), c = at(s + r);
        // Circumradius c of the three samples: |ab||bc||ca| / (4 · area).
        const double area2 = std::abs((b - a).x() * (c - a).y() - (b - a).y() * (c - a).x());
        if (area2 < 1e-12) continue;
        const double circ = (b - a).norm() * (c - b).norm() * (c - a).norm() / (2 * area2);
        const double alpha = 2 * std::asin(std::min(1.0, r / (2 * circ)));  // Fig. 4.9c
        // A turn sharper than 180° − (the chord triangle's angle) has its middle sample outside the arc
        // between the outer two: the circle formula would read it as gentle.
        const double chordTurn = std::acos(std::clamp((b - a).normalized().dot((c - b).normalized()), -1.0, 1.0));
        best = std::max(best, std::max(alpha, chordTurn));
    }
    return best * 180.0 / kPi;
}

JunctionConfiguration selectCenterlines(const AmbiguousRegion& region, double t)
{
    // Algorithm 1.
    std::vector<int> order;
    for (int i = 0; i < static_cast<int>(region.candidates.size()); ++i)
        if (region.candidates[i].strokeCurvature <= t) order.push_back(i);  // the rest are sharp turns
    std::stable_sort(order.begin(), order.end(), [&](int x, int y) { return region.candidates[x].strokeCurvature < region.candidates[y].strokeCurvature; });
    const int n = static_cast<int>(region.entries.size());
    std::vector<bool> connected(n, false);
    JunctionConfiguration c;
    for (int i : order) {
        if (std::all_of(connected.begin(), connected.end(), [](bool b) { return b; })) break;
        c.centerlines.push_back(i);
        connected[region.candidates[i].a] = connected[region.candidates[i].b] = true;
    }
    for (int e = 0; e < n; ++e)
        if (!connected[e]) c.extended.push_back(e);
    std::sort(c.centerlines.begin(), c.centerlines.end());
    return c;
}

ReverseDrawing analyseJunctions(const StrokeGraph& g, const ReverseDrawingParams& p)
{
    ReverseDrawing rd;
    rd.base = g;
    rd.params = p;
    const int nn = g.nodeCount();
    // Junctions joined by a stroke shorter than their combined radii overlap: one region (an X drawn as
    // two nearby valence-3 junctions is one valence-4 junction).
    std::vector<int> parent(nn);
    std::iota(parent.begin(), parent.end(), 0);
    std::vector<double> nodeRadius(nn, 0);
    for (int v = 0; v < nn; ++v)
        for (const StrokeEnd& e : g.node(v).ends) nodeRadius[v] = std::max(nodeRadius[v], endHalfWidth(g, e));
    auto isJunction = [&](int v) { return g.node(v).valence() >= 3; };
    for (int s = 0; s < g.strokeCount(); ++s) {
        const Stroke& st = g.stroke(s);
        if (st.closed || !isJunction(st.from) || !isJunction(st.to)) continue;
        if (strokeLength(st) < nodeRadius[st.from] + nodeRadius[st.to]) parent[find(parent, st.from)] = find(parent, st.to);
    }
    std::map<int, int> regionOf;
    for (int v = 0; v < nn; ++v) {
        if (!isJunction(v)) continue;
        const int root = find(parent, v);
        auto [it, fresh] = regionOf.emplace(root, static_cast<int>(rd.regions.size()));
        if (fresh) rd.regions.emplace_back();
        rd.regions[it->second].nodes.push_back(v);
    }
    std::vector<int> nodeRegion(nn, -1);
    for (int r = 0; r < static_cast<int>(rd.regions.size()); ++r)
        for (int v : rd.regions[r].nodes) nodeRegion[v] = r;

    for (int r = 0; r < static_cast<int>(rd.regions.size()); ++r) {
        AmbiguousRegion& reg = rd.regions[r];
        Vec2 centre(0, 0);
        double rmax = 0;
        for (int v : reg.nodes) {
            centre += g.node(v).pos;
            rmax = std::max(rmax, nodeRadius[v]);
        }
        centre /= static_cast<double>(reg.nodes.size());
        double spread = 0;
        for (int v : reg.nodes) spread = std::max(spread, (g.node(v).pos - centre).norm());
        reg.centre = centre;
        // The stroke ends that leave the region, with how far each may be cut.
        struct Branch {
            StrokeEnd end;
            EndWalk walk;
            double maxCut;
            bool tipAllowed;
        };
        std::vector<Branch> branches;
        for (int v : reg.nodes)
            for (const StrokeEnd& e : g.node(v).ends) {
                const Stroke& st = g.stroke(e.stroke);
                const int other = e.last ? st.from : st.to;
                const bool shortLink = strokeLength(st) < nodeRadius[st.from] + nodeRadius[st.to];  // the merging rule above
                if (!st.closed && other != v && nodeRegion[other] == r && shortLink) {  // inside the region
                    if (!e.last) reg.innerStrokes.push_back(e.stroke);
                    continue;
                }
                EndWalk walk(st, e.last);
                const bool toEndpoint = !st.closed && g.node(other).valence() == 1;
                // A stroke shared with another region (or a loop back here) keeps its middle.
                const double maxCut = toEndpoint ? walk.length : 0.45 * walk.length;
                branches.push_back({e, std::move(walk), maxCut, toEndpoint});
            }
        // Grow AR until the circles S_j (radius r at each intersection) are pairwise disjoint (4.4.3,
        // "Ambiguous region estimation").
        double R = std::max(rmax, 0.5) + spread;
        const double Rmax = p.maxGrowth * std::max(rmax, 0.5) + spread;
        std::vector<JunctionEntry> entries;
        for (;; R += p.growStep) {
            entries.clear();
            bool allCapped = true;
            for (const Branch& b : branches) {
                bool capped = false;
                JunctionEntry je;
                je.end = b.end;
                je.cut = b.walk.exitDistance(centre, R, b.maxCut, &capped);
                const StrokeSample smp = b.walk.at(je.cut);
                je.point = smp.point;
                je.radius = 0.5 * smp.width;
                je.tip = capped && b.tipAllowed;
                allCapped = allCapped && capped;
                // Tangent from the stroke outside the region, over 4r: the base centerline bends towards
                // the other branches near the junction, which would take up to 10° off a T's right angle.
                // On a curve the chord over 4r turns by half its arc, so the tangent is that at the entry
                // of the parabola through the entry and the points 2r and 4r out (Lagrange, by arc
                // length); the same three points give the stroke's curvature there (Menger).
                const double probe = std::max(2.0, 4 * je.radius);
                Vec2 dir = je.tip ? (b.walk.point(je.cut - probe) - je.point) : (je.point - b.walk.point(je.cut + probe));
                if (!je.tip) {
                    const Vec2 a = je.point, m = b.walk.point(je.cut + 0.5 * probe), z = b.walk.point(je.cut + probe);
                    const double s1 = (m - a).norm(), s2 = s1 + (z - m).norm();
                    if (s1 > 1e-9 && s2 - s1 > 1e-9) {
                        const Vec2 d0 = a * (-(s1 + s2) / (s1 * s2)) + m * (s2 / (s1 * (s2 - s1))) + z * (-s1 / (s2 * (s2 - s1)));
                        if (d0.norm() > 1e-9) dir = -d0;
                    }
                    const double sides = (m - a).norm() * (z - m).norm() * (z - a).norm();
                    const double area2 = std::abs((m - a).x() * (z - a).y() - (m - a).y() * (z - a).x());
                    je.curvature = sides > 1e-12 ? 2 * area2 / sides : 0.0;
                    // Signed along `inward`: the stroke runs z → m → a into the region; + turns left.
                    const double cross = (m - z).x() * (a - m).y() - (m - z).y() * (a - m).x();
                    je.bend = cross < 0 ? -je.curvature : je.curvature;
                }
                if (dir.norm() < 1e-9) dir = centre - je.point;
                je.inward = dir.norm() > 1e-9 ? Vec2(dir.normalized()) : Vec2(1, 0);
                entries.push_back(je);
            }
            bool overlap = false;
            for (size_t i = 0; i < entries.size() && !overlap; ++i)
                for (size_t j = i + 1; j < entries.size() && !overlap; ++j)
                    overlap = (entries[i].point - entries[j].point).norm() < entries[i].radius + entries[j].radius;
            if (!overlap || allCapped || R + p.growStep > Rmax) break;
        }
        reg.radius = R;
        reg.entries = std::move(entries);
        // Candidates for every pair of entries.
        const int ne = static_cast<int>(reg.entries.size());
        for (int a = 0; a < ne; ++a)
            for (int b = a + 1; b < ne; ++b) {
                const JunctionEntry &ea = reg.entries[a], &eb = reg.entries[b];
                ContinuousCenterline cc;
                cc.a = a;
                cc.b = b;
                const double spacing = std::min(p.spacing, std::max(0.25, (eb.point - ea.point).norm() / 4));
                const Polyline seedCurve = resamplePolyline(hermite(ea.point, ea.inward, eb.point, -eb.inward, 64, 1.0 / 3.0), spacing);
                // The drawn curve is as round as the strokes it joins: between the seed's third (two
                // straight lines meeting, a corner) and drawnTangentScale (entries on one circle, whose
                // curvature accounts for the whole turn between their tangents).
                const double turn = std::acos(std::clamp(ea.inward.dot(eb.inward) * -1.0, -1.0, 1.0));
                const double curved = turn > 1e-3 ? std::clamp(0.5 * (ea.curvature + eb.curvature) * (eb.point - ea.point).norm() / turn, 0.0, 1.0) : 0.0;
                const double scale = 1.0 / 3.0 + curved * (p.drawnTangentScale - 1.0 / 3.0);
                cc.points = scale == 1.0 / 3.0 ? seedCurve : resamplePolyline(hermite(ea.point, ea.inward, eb.point, -eb.inward, 64, scale, true), spacing);
                const std::vector<double> cum = cumulativeArcLength(cc.points, false);
                for (double s : cum) {
                    const double f = cum.back() > 0 ? s / cum.back() : 0.0;
                    cc.width.push_back(2 * ((1 - f) * ea.radius + f * eb.radius));
                }
                // Stroke-curvature over the candidate and a stretch r of the strokes it joins, r the local
                // stroke radius (Fig. 4.9c). The Hermite curve's short tangents (d/3) put its turn into two
                // bends near the entries, so α reads about half the turn between the entry tangents: a
                // right angle scores ≈ 40°. Hence t is calibrated for this α (reverse_drawing.h).
                const double rr = std::max(1.0, 0.5 * (ea.radius + eb.radius));
                Polyline ext;  // α on the seed's curve, whatever the drawn one (t is calibrated on it)
                ext.push_back(ea.point - rr * ea.inward);
                ext.insert(ext.end(), seedCurve.begin(), seedCurve.end());
                ext.push_back(eb.point - rr * eb.inward);
                cc.strokeCurvature = maxStrokeCurvature(ext, rr);
                reg.candidates.push_back(std::move(cc));
            }
        reg.automatic = reg.chosen = selectCenterlines(reg, p.turnThreshold);
    }
    return rd;
}

}  // namespace toonalgo
