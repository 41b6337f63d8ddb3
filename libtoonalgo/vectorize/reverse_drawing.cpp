// Reverse drawing at junctions (seed 4.4.3: ambiguous regions, Hermite candidates, stroke-curvature,
// Algorithm 1).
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

// Cubic Hermite from p0 (tangent t0) to p1 (tangent t1), tangents normalised and scaled to one third of
// the distance between the points (4.4.3, "Continuous centerline construction").
Polyline hermite(const Vec2& p0, const Vec2& t0, const Vec2& p1, const Vec2& t1, int samples)
{
    const double d = (p1 - p0).norm();
    const Vec2 m0 = t0 * (d / 3.0), m1 = t1 * (d / 3.0);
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
                cc.points = resamplePolyline(hermite(ea.point, ea.inward, eb.point, -eb.inward, 64), spacing);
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
                Polyline ext;
                ext.push_back(ea.point - rr * ea.inward);
                ext.insert(ext.end(), cc.points.begin(), cc.points.end());
                ext.push_back(eb.point - rr * eb.inward);
                cc.strokeCurvature = maxStrokeCurvature(ext, rr);
                reg.candidates.push_back(std::move(cc));
            }
        reg.automatic = reg.chosen = selectCenterlines(reg, p.turnThreshold);
    }
    return rd;
}

namespace {

struct Piece {
    Polyline points;
    std::vector<double> width;
    std::vector<std::pair<double, Vec2>> splits;  // arc length, point: where a prolonged entry meets it
};

// Nearest crossing of the ray (o, d) with a polyline, beyond `minT` along the ray.
std::optional<std::pair<double, double>> rayHit(const Vec2& o, const Vec2& d, const Polyline& pl, double minT)
{
    std::optional<std::pair<double, double>> best;  // ray t, arc length along pl
    double arc = 0;
    for (size_t i = 0; i + 1 < pl.size(); ++i) {
        const Vec2 a = pl[i], e = pl[i + 1] - pl[i];
        const double den = d.x() * e.y() - d.y() * e.x();
        const double len = e.norm();
        if (std::abs(den) > 1e-12) {
            const Vec2 w = a - o;
            const double t = (w.x() * e.y() - w.y() * e.x()) / den;
            const double u = (w.x() * d.y() - w.y() * d.x()) / den;
            if (t > minT && u >= 0 && u <= 1 && (!best || t < best->first)) best = std::make_pair(t, arc + u * len);
        }
        arc += len;
    }
    return best;
}

std::pair<double, double> nearestOnPolyline(const Vec2& q, const Polyline& pl)  // distance, arc length
{
    double bestD = 1e300, bestS = 0, arc = 0;
    for (size_t i = 0; i + 1 < pl.size(); ++i) {
        const Vec2 e = pl[i + 1] - pl[i];
        const double len2 = e.squaredNorm();
        const double t = len2 > 0 ? std::clamp((q - pl[i]).dot(e) / len2, 0.0, 1.0) : 0.0;
        const double dd = (pl[i] + t * e - q).norm();
        if (dd < bestD) {
            bestD = dd;
            bestS = arc + t * std::sqrt(len2);
        }
        arc += std::sqrt(len2);
    }
    return {bestD, bestS};
}

Vec2 pointAt(const Polyline& pl, double s)
{
    double arc = 0;
    for (size_t i = 0; i + 1 < pl.size(); ++i) {
        const double len = (pl[i + 1] - pl[i]).norm();
        if (arc + len >= s) return pl[i] + (len > 0 ? (s - arc) / len : 0.0) * (pl[i + 1] - pl[i]);
        arc += len;
    }
    return pl.back();
}

// Splits a piece at its recorded split points into several pieces (widths interpolated).
std::vector<Piece> splitPiece(const Piece& pc)
{
    if (pc.splits.empty()) return {pc};
    std::vector<std::pair<double, Vec2>> cuts = pc.splits;
    std::sort(cuts.begin(), cuts.end(), [](const auto& x, const auto& y) { return x.first < y.first; });
    const std::vector<double> cum = cumulativeArcLength(pc.points, false);
    std::vector<Piece> out(1);
    size_t k = 0;
    auto widthAt = [&](size_t i, double s) {
        const double len = cum[i + 1] - cum[i];
        const double t = len > 0 ? (s - cum[i]) / len : 0.0;
        return (1 - t) * pc.width[i] + t * pc.width[i + 1];
    };
    for (size_t i = 0; i < pc.points.size(); ++i) {
        out.back().points.push_back(pc.points[i]);
        out.back().width.push_back(pc.width[i]);
        if (i + 1 == pc.points.size()) break;
        while (k < cuts.size() && cuts[k].first < cum[i + 1]) {
            const double s = cuts[k].first;
            if (s > cum[i] + 1e-9) {
                const double w = widthAt(i, s);
                out.back().points.push_back(cuts[k].second);
                out.back().width.push_back(w);
                out.emplace_back();
                out.back().points.push_back(cuts[k].second);
                out.back().width.push_back(w);
            } else if (out.back().points.size() > 1) {
                out.emplace_back();
                out.back().points.push_back(pc.points[i]);
                out.back().width.push_back(pc.width[i]);
            }
            ++k;
        }
    }
    std::vector<Piece> kept;
    for (Piece& q : out)
        if (q.points.size() >= 2) kept.push_back(std::move(q));
    return kept;
}

}  // namespace

StrokeGraph assembleCenterlines(const ReverseDrawing& rd)
{
    const StrokeGraph& g = rd.base;
    // How much of each stroke end the regions remove.
    std::vector<double> cutFirst(g.strokeCount(), 0), cutLast(g.strokeCount(), 0);
    std::vector<bool> dropped(g.strokeCount(), false);
    for (const AmbiguousRegion& reg : rd.regions) {
        for (int s : reg.innerStrokes) dropped[s] = true;
        for (const JunctionEntry& e : reg.entries) (e.end.last ? cutLast : cutFirst)[e.end.stroke] = e.cut;
    }
    std::vector<Piece> pieces;
    std::vector<int> trimmedPiece(g.strokeCount(), -1);
    std::vector<Stroke> untouched;  // strokes no region touches keep all their attributes
    for (int s = 0; s < g.strokeCount(); ++s) {
        if (dropped[s]) continue;
        const Stroke& st = g.stroke(s);
        if (cutFirst[s] == 0 && cutLast[s] == 0) {
            Stroke copy = st;
            copy.from = copy.to = -1;
            untouched.push_back(std::move(copy));
            continue;
        }
        // Open the loop at its node, then trim both ends.
        Stroke open = st;
        if (open.closed) {
            open.points.push_back(open.points.front());
            open.width.push_back(open.width.front());
            open.closed = false;
            open.time.clear();
            open.pressure.clear();
        }
        const std::vector<double> cum = cumulativeArcLength(open.points, false);
        const double L = cum.back(), s0 = cutFirst[s], s1 = L - cutLast[s];
        if (s1 - s0 < 1e-6) continue;  // a tip branch wholly inside its region
        Piece pc;
        const StrokeSample a = sampleStroke(open, cum, s0), b = sampleStroke(open, cum, s1);
        pc.points.push_back(a.point);
        pc.width.push_back(a.width);
        for (size_t i = 0; i < open.points.size(); ++i)
            if (cum[i] > s0 + 1e-6 && cum[i] < s1 - 1e-6) {
                pc.points.push_back(open.points[i]);
                pc.width.push_back(open.width[i]);
            }
        pc.points.push_back(b.point);
        pc.width.push_back(b.width);
        trimmedPiece[s] = static_cast<int>(pieces.size());
        pieces.push_back(std::move(pc));
    }
    for (const AmbiguousRegion& reg : rd.regions) {
        std::vector<int> accepted;  // piece indices of the accepted centerlines inside this region
        for (int ci : reg.chosen.centerlines) {
            const ContinuousCenterline& cc = reg.candidates.at(ci);
            accepted.push_back(static_cast<int>(pieces.size()));
            pieces.push_back({cc.points, cc.width, {}});
        }
        // Prolonged entries: linearly until they cross an accepted centerline (Algorithm 1, last loop).
        // With none accepted, they all meet at the point nearest to their lines (Fig. 4.6a).
        std::optional<Vec2> meeting;
        if (accepted.empty() && !reg.chosen.extended.empty()) {
            Eigen::Matrix2d A = Eigen::Matrix2d::Zero();
            Eigen::Vector2d bb = Eigen::Vector2d::Zero();
            for (int ei : reg.chosen.extended) {
                const JunctionEntry& e = reg.entries.at(ei);
                const Eigen::Matrix2d P = Eigen::Matrix2d::Identity() - e.inward * e.inward.transpose();
                A += P;
                bb += P * e.point;
            }
            Vec2 q = reg.centre;
            if (std::abs(A.determinant()) > 1e-6) q = A.ldlt().solve(bb);
            // Meet at the base junction instead where straight prolongations cannot say where the strokes
            // meet: lines that do not pass near one point, near-parallel ones, or a stroke curving so much
            // that its line leaves it by more than half its radius before the meeting point (a line on a
            // small circle: the circle's tangents cross outside it).
            double spreadSq = 0, radius = 0;
            bool curved = false;
            for (int ei : reg.chosen.extended) {
                const JunctionEntry& e = reg.entries.at(ei);
                const Vec2 off = q - e.point;
                spreadSq += (off - off.dot(e.inward) * e.inward).squaredNorm();
                radius += e.radius;
                curved = curved || 0.5 * e.curvature * off.squaredNorm() > 0.5 * e.radius;
            }
            const double k = static_cast<double>(reg.chosen.extended.size());
            if (curved || (q - reg.centre).norm() > reg.radius || std::sqrt(spreadSq / k) > radius / k) q = reg.centre;
            meeting = q;
        }
        for (int ei : reg.chosen.extended) {
            const JunctionEntry& e = reg.entries.at(ei);
            Vec2 end;
            if (meeting) {
                end = *meeting;
            } else {
                double bestT = 1e300;
                int hitPiece = -1;
                double hitArc = 0;
                for (int pi : accepted) {
                    const auto hit = rayHit(e.point, e.inward, pieces[pi].points, 1e-6);
                    if (hit && hit->first < bestT && hit->first < 3 * reg.radius + 2 * e.radius) {
                        bestT = hit->first;
                        hitPiece = pi;
                        hitArc = hit->second;
                    }
                }
                if (hitPiece < 0) {  // a ray grazing an accepted centerline (a line tangent to a circle) meets it where it passes closest
                    double bestGap = e.radius;
                    for (int pi : accepted) {
                        const Polyline& pl = pieces[pi].points;
                        double arc = 0;
                        for (size_t i = 0; i < pl.size(); ++i) {
                            if (i) arc += (pl[i] - pl[i - 1]).norm();
                            const Vec2 off = pl[i] - e.point;
                            const double along = off.dot(e.inward), gap = std::abs(off.x() * e.inward.y() - off.y() * e.inward.x());
                            if (along > 0 && along < 3 * reg.radius + 2 * e.radius && gap < bestGap) {
                                bestGap = gap;
                                hitPiece = pi;
                                hitArc = arc;
                            }
                        }
                    }
                }
                if (hitPiece < 0) {  // the ray misses: join the nearest accepted centerline
                    double bestD = 1e300;
                    for (int pi : accepted) {
                        const auto [dd, arc] = nearestOnPolyline(e.point, pieces[pi].points);
                        if (dd < bestD) {
                            bestD = dd;
                            hitPiece = pi;
                            hitArc = arc;
                        }
                    }
                }
                end = pointAt(pieces[hitPiece].points, hitArc);
                const double L = strokeLength(pieces[hitPiece].points, false);
                if (hitArc > 1e-6 && hitArc < L - 1e-6) pieces[hitPiece].splits.emplace_back(hitArc, end);
            }
            Piece ext;
            ext.points = {e.point, end};
            ext.width = {2 * e.radius, 2 * e.radius};
            if ((end - e.point).norm() < 1e-6) continue;
            accepted.push_back(static_cast<int>(pieces.size()));
            pieces.push_back(std::move(ext));
        }
    }
    std::vector<Stroke> strokes = std::move(untouched);
    for (const Piece& pc : pieces)
        for (Piece& q : splitPiece(pc)) {
            Stroke s;
            s.points = std::move(q.points);
            s.width = std::move(q.width);
            strokes.push_back(std::move(s));
        }
    StrokeGraph out = graphFromStrokes(std::move(strokes), g.canvasWidth, g.canvasHeight, 1e-4);
    // Join trimmed base centerlines and their accepted candidates into continuous strokes.
    for (int v = 0; v < out.nodeCount();) {
        const Node& nd = out.node(v);
        if (nd.valence() == 2 && nd.ends[0].stroke != nd.ends[1].stroke && !nd.salient) {
            mergeAtNode(out, v);  // removes node v: the next node now has index v
            continue;
        }
        ++v;
    }
    out.removeIsolatedNodes();
    return out;
}

}  // namespace toonalgo
