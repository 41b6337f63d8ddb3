// Fill regions of closed shapes that stand alone, and of redrawn frames (see pli_shape_fills.h).
#include "toonalgo/opentoonz/pli_shape_fills.h"

#include "toonalgo/core/arc_length.h"
#include "toonalgo/core/polygon.h"
#include "toonalgo/opentoonz/pli_fills.h"
#include "toonalgo/opentoonz/pli_regions.h"

#include <algorithm>
#include <limits>

namespace toonalgo {
namespace {

// Twice the signed area in px (y down): negative for a loop counter-clockwise with y up.
double signedArea2(const Polyline& p)
{
    double a = 0;
    for (size_t i = 0; i < p.size(); ++i) {
        const Vec2 &u = p[i], &v = p[(i + 1) % p.size()];
        a += u.x() * v.y() - v.x() * u.y();
    }
    return a;
}

bool segmentsMeet(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d)
{
    auto cross = [](const Vec2& o, const Vec2& p, const Vec2& q) { return (p - o).x() * (q - o).y() - (p - o).y() * (q - o).x(); };
    const double d1 = cross(c, d, a), d2 = cross(c, d, b), d3 = cross(a, b, c), d4 = cross(a, b, d);
    if (((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0))) return true;
    auto on = [](const Vec2& p, const Vec2& q, const Vec2& r) {  // r on segment pq, given collinear
        return std::min(p.x(), q.x()) <= r.x() && r.x() <= std::max(p.x(), q.x()) && std::min(p.y(), q.y()) <= r.y() && r.y() <= std::max(p.y(), q.y());
    };
    return (d1 == 0 && on(c, d, a)) || (d2 == 0 && on(c, d, b)) || (d3 == 0 && on(a, b, c)) || (d4 == 0 && on(a, b, d));
}

bool boxesMeet(const Box2& a, const Box2& b)
{
    return !a.empty() && !b.empty() && a.min.x() <= b.max.x() && b.min.x() <= a.max.x() && a.min.y() <= b.max.y() && b.min.y() <= a.max.y();
}

bool strokesMeet(const Stroke& s, const Stroke& t)
{
    const size_t ns = s.closed ? s.points.size() : s.points.size() - 1, nt = t.closed ? t.points.size() : t.points.size() - 1;
    for (size_t i = 0; i < ns; ++i) {
        const Vec2 &a = s.points[i], &b = s.points[(i + 1) % s.points.size()];
        for (size_t j = 0; j < nt; ++j)
            if (segmentsMeet(a, b, t.points[j], t.points[(j + 1) % t.points.size()])) return true;
    }
    return false;
}

}  // namespace

ShapeFills closedShapeFills(StrokeGraph& g, const std::vector<unsigned>& fillStyle)
{
    ShapeFills out;
    std::vector<Box2> boxes;
    for (const Stroke& s : g.strokes()) {
        Box2 b;
        for (const Vec2& p : s.points) b.add(p);
        boxes.push_back(b);
    }
    const int n = g.strokeCount();
    auto styleOf = [&](int i) { return i < static_cast<int>(fillStyle.size()) ? fillStyle[static_cast<size_t>(i)] : 0u; };
    std::vector<bool> alone(static_cast<size_t>(n), false);
    for (int i = 0; i < n; ++i) {
        const Stroke& s = g.stroke(i);
        bool a = s.closed && s.points.size() >= 3;
        for (int j = 0; a && j < n; ++j)
            if (j != i && boxesMeet(boxes[static_cast<size_t>(i)], boxes[static_cast<size_t>(j)]) && strokesMeet(s, g.stroke(j))) a = false;
        alone[static_cast<size_t>(i)] = a;
    }
    // An unfilled loop inside a filled one is its hole. OpenToonz computes the regions of a loaded frame
    // that has fill data from that data alone (setFillData marks every stroke old for fill, so
    // tcomputeregions.cpp's computeIntersections adds nothing), so the hole's loop is written too,
    // unfilled: OpenToonz then nests it as a sub-region (addRegion) and leaves it out of the outer fill.
    auto isHole = [&](int i) {
        if (styleOf(i) != 0 || !alone[static_cast<size_t>(i)]) return false;
        const Vec2& p = g.stroke(i).points.front();
        for (int j = 0; j < n; ++j)
            if (j != i && styleOf(j) != 0 && alone[static_cast<size_t>(j)] && boxes[static_cast<size_t>(j)].contains(p) && insidePolygon(g.stroke(j).points, p)) return true;
        return false;
    };
    for (int i = 0; i < n; ++i) {
        if (styleOf(i) == 0 && !isHole(i)) continue;
        Stroke& s = g.stroke(i);
        if (!alone[static_cast<size_t>(i)]) {
            out.notFilled.push_back(i);
            continue;
        }
        if (signedArea2(s.points) > 0) {  // clockwise with y up: run it the other way, from the same vertex
            std::reverse(s.points.begin() + 1, s.points.end());
            std::reverse(s.width.begin() + 1, s.width.end());
            if (s.time.size() == s.points.size()) std::reverse(s.time.begin() + 1, s.time.end());
            if (s.pressure.size() == s.points.size()) std::reverse(s.pressure.begin() + 1, s.pressure.end());
        }
        const unsigned long first = out.fills.size();
        const unsigned style = styleOf(i);
        // One intersection per loop (indices counted from 1, the sign telling in or out).
        const long intersection = static_cast<long>(first / 2 + 1);
        out.fills.push_back({i, intersection, first + 1, style, 0.0});
        out.fills.push_back({i, -intersection, first, style, 1.0});
    }
    return out;
}

}  // namespace toonalgo

// ---- fillsForRedrawn -------------------------------------------------------------------------------

namespace toonalgo {
namespace {

// The closest point of `p` on a polyline: distance and arc length there.
std::pair<double, double> closestOnPolyline(const Polyline& pts, bool closed, const std::vector<double>& cum, const Vec2& p)
{
    double best = std::numeric_limits<double>::infinity(), at = 0;
    const size_t n = pts.size(), segs = closed ? n : n - 1;
    for (size_t i = 0; i < segs; ++i) {
        const Vec2 a = pts[i], ab = pts[(i + 1) % n] - a;
        const double len2 = ab.squaredNorm();
        const double t = len2 > 0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
        const double d = (p - (a + t * ab)).norm();
        if (d < best) {
            best = d;
            at = cum[i] + t * (cum[i + 1] - cum[i]);
        }
    }
    return {best, at};
}

}  // namespace

RedrawnFills fillsForRedrawn(const PliFrame& source, StrokeGraph& target, double maxDistance)
{
    RedrawnFills out;
    if (source.fills.empty()) return out;
    const StrokeGraph& src = source.drawing;
    std::vector<std::vector<double>> cums;
    std::vector<Box2> boxes;
    for (const Stroke& s : src.strokes()) {
        cums.push_back(cumulativeArcLength(s.points, s.closed));
        Box2 b;
        for (const Vec2& p : s.points) b.add(p);
        b.inflate(maxDistance);
        boxes.push_back(b);
    }
    // Descent by geometry.
    std::vector<StrokeDescent> descent(static_cast<size_t>(target.strokeCount()));
    for (int t = 0; t < target.strokeCount(); ++t) {
        const Stroke& ts = target.stroke(t);
        double bestMean = maxDistance;
        for (int s = 0; s < src.strokeCount(); ++s) {
            if (!boxes[static_cast<size_t>(s)].contains(ts.points.front()) && !boxes[static_cast<size_t>(s)].contains(ts.points.back())) continue;
            const Stroke& ss = src.stroke(s);
            const std::vector<double>& cum = cums[static_cast<size_t>(s)];
            double sum = 0;
            std::vector<double> fraction;
            for (const Vec2& p : ts.points) {
                const auto [d, at] = closestOnPolyline(ss.points, ss.closed, cum, p);
                sum += d;
                fraction.push_back(cum.back() > 0 ? at / cum.back() : 0.0);
            }
            const double mean = sum / static_cast<double>(ts.points.size());
            if (mean <= bestMean) {
                // Ends stay ends: a redrawn open stroke runs from end to end of the one it follows (either
                // way, without going back); a loop keeps its start. The way is the one most of its steps
                // go, not the ends' order: the ends of a stroke drawn round (bubb2.pli's bubble, its ends
                // 5 px apart) may each lie nearest the other end of the stroke it follows.
                if (!ts.closed && fraction.size() >= 2) {
                    double along = 0;
                    for (size_t k = 1; k < fraction.size(); ++k)
                        if (std::abs(fraction[k] - fraction[k - 1]) < 0.5) along += fraction[k] - fraction[k - 1];
                    const bool forward = along >= 0;
                    fraction.front() = forward ? 0.0 : 1.0;
                    fraction.back() = forward ? 1.0 : 0.0;
                    for (size_t k = 1; k < fraction.size(); ++k)
                        fraction[k] = forward ? std::max(fraction[k], fraction[k - 1]) : std::min(fraction[k], fraction[k - 1]);
                } else if (ts.closed && !fraction.empty() && (fraction.front() < 0.05 || fraction.front() > 0.95)) {
                    fraction.front() = 0.0;
                }
                bestMean = mean;
                descent[static_cast<size_t>(t)].keyStroke = ss.id;
                descent[static_cast<size_t>(t)].keyFraction = std::move(fraction);
            }
        }
    }
    out.contactsKept = keepContacts(source, target, descent).moved;
    FillTransfer carried = transferFills(source, target, descent);
    if (carried.problem.empty() && !carried.fills.empty()) {
        out.fills = std::move(carried.fills);
        out.carried = true;
        return out;
    }
    out.problem = carried.problem.empty() ? "no region survived" : carried.problem;
    // Computed: closed strokes standing alone, in the style of the source area around their centre.
    // A stroke whose ends meet (within its width, or 2 px) is closed first: drawn round, it is a loop.
    const std::vector<PliRegion> regions = fillRegions(source);
    std::vector<unsigned> styles(static_cast<size_t>(target.strokeCount()), 0);
    for (int t = 0; t < target.strokeCount(); ++t) {
        Stroke& ts = target.stroke(t);
        if (!ts.closed && ts.points.size() >= 4 && (ts.points.front() - ts.points.back()).norm() <= std::max(2.0, ts.width.empty() ? 0.0 : ts.width.back())) {
            if ((ts.points.front() - ts.points.back()).norm() < 1e-9) {
                ts.points.pop_back();
                ts.width.pop_back();
                if (ts.time.size() > ts.points.size()) ts.time.pop_back();
                if (ts.pressure.size() > ts.points.size()) ts.pressure.pop_back();
            }
            ts.closed = true;
            ts.to = ts.from;
        }
        if (!ts.closed || ts.points.size() < 3) continue;
        Vec2 centre(0, 0);
        for (const Vec2& p : ts.points) centre += p;
        centre /= static_cast<double>(ts.points.size());
        double smallest = std::numeric_limits<double>::infinity();
        for (const PliRegion& r : regions)
            if (r.style != 0 && r.area < smallest && insidePolygon(r.polygon, centre)) {
                smallest = r.area;
                styles[static_cast<size_t>(t)] = r.style;
            }
    }
    ShapeFills shapes = closedShapeFills(target, styles);
    out.fills = std::move(shapes.fills);
    out.computed = static_cast<int>(out.fills.size() / 2);
    return out;
}

}  // namespace toonalgo
