// Reverse drawing, the assembly (seed 4.4.3, "Centerline selection" and Algorithm 1's last loop): the
// base centerlines trimmed at the regions, the chosen candidates joined to them, prolonged entries
// ending on the accepted centerline they meet. Split from reverse_drawing.cpp, which finds the regions.
#include "toonalgo/vectorize/reverse_drawing.h"

#include "toonalgo/core/arc_length.h"
#include "toonalgo/core/build_nodes.h"
#include "toonalgo/core/graph_edit.h"

#include <algorithm>
#include <cmath>
#include <optional>

namespace toonalgo {
namespace {

constexpr double kPi = 3.14159265358979323846;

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

// An entry's base centerline prolonged into its region over `reach` px (Algorithm 1's last loop): a
// straight line as the seed does, or, when `curved`, on the circle of the entry's curvature — the
// higher-order extrapolation of Fig. 4.21c. A line running into a circle tangentially (Tabler's
// forklift: a wheel's arc and the body's side) meets it where the arc really reaches it, not where its
// tangent at the region's edge does, 20 px off at 8 px lines. At most a quarter turn; straight where
// the entry hardly bends.
Polyline prolongation(const JunctionEntry& e, double reach, bool curved)
{
    const double turn = std::abs(e.bend) * reach;
    if (!curved || turn < 0.02) return {e.point, e.point + reach * e.inward};
    const double length = std::min(reach, 0.5 * kPi / std::abs(e.bend));
    const int steps = std::max(2, static_cast<int>(std::ceil(length / 0.5)));
    Polyline out = {e.point};
    const double heading = std::atan2(e.inward.y(), e.inward.x()), step = length / steps;
    for (int k = 1; k <= steps; ++k) {  // exact points of the circle, chords of ≤ 0.5 px
        const double a = heading + e.bend * step * k;
        const double a0 = heading;
        const Vec2 centreOffset = Vec2(-std::sin(a0), std::cos(a0)) / e.bend;
        const Vec2 centre = e.point + centreOffset;
        out.push_back(centre + Vec2(std::sin(a), -std::cos(a)) / e.bend);
    }
    if (length < reach) out.push_back(out.back() + (reach - length) * Vec2(std::cos(heading + e.bend * length), std::sin(heading + e.bend * length)));
    return out;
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
            Polyline path;  // the prolongation, from the entry point
            if (meeting) {
                end = *meeting;
                path = {e.point, end};
            } else {
                const double reach = 3 * reg.radius + 2 * e.radius;
                const Polyline way = prolongation(e, reach, rd.params.curvedProlongation);
                int hitPiece = -1;
                double hitArc = 0;
                size_t hitStep = 0;
                // The first accepted centerline the prolongation crosses.
                double bestT = 1e300;
                for (size_t k = 0; k + 1 < way.size() && hitPiece < 0; ++k) {
                    const Vec2 d = way[k + 1] - way[k];
                    const double len = d.norm();
                    if (len < 1e-12) continue;
                    for (int pi : accepted) {
                        const auto hit = rayHit(way[k], d / len, pieces[pi].points, k == 0 ? 1e-6 : 0.0);
                        if (hit && hit->first <= len && hit->first < bestT) {
                            bestT = hit->first;
                            hitPiece = pi;
                            hitArc = hit->second;
                            hitStep = k;
                        }
                    }
                }
                if (hitPiece < 0) {  // grazing an accepted centerline (a line tangent to a circle): meet it where it passes closest
                    const std::vector<double> wayCum = cumulativeArcLength(way, false);
                    double bestGap = e.radius, bestAlong = 0;
                    for (int pi : accepted) {
                        const Polyline& pl = pieces[pi].points;
                        double arc = 0;
                        for (size_t i = 0; i < pl.size(); ++i) {
                            if (i) arc += (pl[i] - pl[i - 1]).norm();
                            const auto [gap, along] = nearestOnPolyline(pl[i], way);
                            if (along > 1e-9 && along < wayCum.back() - 1e-9 && gap < bestGap) {
                                bestGap = gap;
                                bestAlong = along;
                                hitPiece = pi;
                                hitArc = arc;
                            }
                        }
                    }
                    // The prolongation up to its closest approach, then across to the centerline.
                    for (size_t k = 0; k < way.size() && (k == 0 || wayCum[k] < bestAlong); ++k) path.push_back(way[k]);
                } else {
                    path.assign(way.begin(), way.begin() + hitStep + 1);
                }
                if (hitPiece < 0) {  // the prolongation misses: join the nearest accepted centerline
                    double bestD = 1e300;
                    for (int pi : accepted) {
                        const auto [dd, arc] = nearestOnPolyline(e.point, pieces[pi].points);
                        if (dd < bestD) {
                            bestD = dd;
                            hitPiece = pi;
                            hitArc = arc;
                        }
                    }
                    path = {e.point};
                }
                end = pointAt(pieces[hitPiece].points, hitArc);
                path.push_back(end);
                const double L = strokeLength(pieces[hitPiece].points, false);
                if (hitArc > 1e-6 && hitArc < L - 1e-6) pieces[hitPiece].splits.emplace_back(hitArc, end);
            }
            Piece ext;
            for (const Vec2& q : path)
                if (ext.points.empty() || (q - ext.points.back()).norm() > 1e-9) ext.points.push_back(q);
            ext.width.assign(ext.points.size(), 2 * e.radius);
            if (ext.points.size() < 2 || (end - e.point).norm() < 1e-6) continue;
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
