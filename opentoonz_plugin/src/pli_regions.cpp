// Fill regions traced from a frame's fill data as OpenToonz traces them on load.
#include "toonalgo/opentoonz/pli_regions.h"
#include "stroke_w.h"

#include "toonalgo/core/polygon.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

namespace toonalgo {
namespace {

// A branch of the region graph, linked as OpenToonz links it after loading.
struct Branch {
    long stroke = 0;
    double w = 0;
    bool out = false;  // getting out of the intersection along increasing w
    unsigned style = 0;
    int intersection = 0;
    int next = -1;  // the branch this one's edge leads to (−1: none)
    bool visited = false;
};

// Positions on a frame's strokes by OpenToonz's parameter w (read frames: the vertices' w).
class FrameGeometry {
public:
    explicit FrameGeometry(const PliFrame& f) : f_(f)
    {
        for (size_t i = 0; i < f.loadIndex.size(); ++i) byLoad_[f.loadIndex[i]] = static_cast<int>(i);
    }
    bool has(long stroke) const { return byLoad_.count(stroke) != 0; }
    int index(long stroke) const { return byLoad_.at(stroke); }
    Vec2 point(long stroke, double w) const
    {
        std::vector<Vec2> run = points(stroke, w, w);
        return run.front();
    }
    // The stroke's polyline from w0 to w1 (either way), both ends included.
    std::vector<Vec2> points(long stroke, double w0, double w1) const
    {
        const int g = byLoad_.at(stroke);
        const Stroke& s = f_.drawing.stroke(g);
        std::vector<double> ws = f_.vertexW[static_cast<size_t>(g)];
        std::vector<Vec2> pts(s.points.begin(), s.points.end());
        if (s.closed) {
            ws.push_back(1.0);
            pts.push_back(pts.front());
        }
        auto at = [&](double w) {
            size_t j;
            double t;
            segmentAtW(ws, w, j, t);
            return (1 - t) * pts[j] + t * pts[j + 1];
        };
        std::vector<Vec2> run{at(w0)};
        if (w0 <= w1) {
            for (size_t j = 0; j < ws.size(); ++j)
                if (ws[j] > w0 && ws[j] < w1) run.push_back(pts[j]);
        } else {
            for (size_t j = ws.size(); j-- > 0;)
                if (ws[j] < w0 && ws[j] > w1) run.push_back(pts[j]);
        }
        run.push_back(at(w1));
        return run;
    }

private:
    const PliFrame& f_;
    std::map<long, int> byLoad_;
};

// A piece of a region's boundary: stroke `stroke` (load index; < 0: autoclose) from w0 to w1.
struct Edge {
    long stroke = 0;
    double w0 = 0, w1 = 0;
    bool operator==(const Edge& e) const
    {
        return stroke == e.stroke && ((w0 == e.w0 && w1 == e.w1) || (w0 == e.w1 && w1 == e.w0));
    }
};

// The first of n control points (w = i / (n − 1), increasing) whose w satisfies `past`, n if none: a
// binary search, as OpenToonz's std::lower_bound / upper_bound over m_parameterValueAtControlPoint.
template <class Past>
size_t firstControlPoint(size_t n, Past past)
{
    size_t lo = 0, hi = n;
    while (lo < hi) {
        const size_t mid = (lo + hi) / 2;
        if (past(static_cast<double>(mid) / static_cast<double>(n - 1))) hi = mid;
        else lo = mid + 1;
    }
    return lo;
}

// TStroke::getPoint(w) on a chain of n control points, control point i at w = i / (n − 1)
// (tstroke.cpp computeParameterInControlPoint, retrieveChunkAndItsParamameter): the quadratic of the
// first control point at or after w, t linear in w within it.
Vec2 chainPoint(const std::vector<Vec2>& cp, double w)
{
    const size_t n = cp.size();
    if (w < 0) return cp.front();
    if (w > 1) return cp.back();
    const size_t at = firstControlPoint(n, [&](double wi) { return wi >= w; });  // lower_bound
    size_t c = at + (at & 1);
    c >>= 1;
    c = c ? c - 1 : 0;
    const double w0 = static_cast<double>(2 * c) / static_cast<double>(n - 1), w1 = static_cast<double>(2 * c + 2) / static_cast<double>(n - 1);
    const double t = (w < w0 || w > w1) ? 0.5 * (w0 + w1) : (w - w0) / (w1 - w0);
    return (1 - t) * (1 - t) * cp[2 * c] + 2 * t * (1 - t) * cp[2 * c + 1] + t * t * cp[2 * c + 2];
}

// TStroke::getControlPointIndexAfterParameter: the first control point whose w exceeds w (n if none).
int controlPointAfter(size_t n, double w)
{
    return static_cast<int>(firstControlPoint(n, [&](double wi) { return wi > w; }));  // upper_bound
}

// isValidArea (tcomputeregions.cpp): OpenToonz keeps a traced region when its "quasi area"
// Σ (y₁ + y₀)(x₀ − x₁) (stage units, y up: twice the signed area, positive counter-clockwise) exceeds
// 0.1, summed over a coarse outline (computeRegionFeature): per edge its start, then the chain's
// on-curve control points between its ends — or, when at most 2 control points lie between, the
// points at 2/3 and then 1/3 of the way from w0 (OpenToonz's order) — then its end. Each edge is a
// chain of control points in stage units and its [w0, w1]; consecutive edges of one stroke with
// thickness were merged first (TRegion::addEdge, minimizeEdges).
struct QuasiEdge {
    const std::vector<Vec2>* chain;
    double w0, w1;
};
double quasiArea(const std::vector<QuasiEdge>& edges)
{
    if (edges.empty()) return 0;
    double sum = 0;
    Vec2 old = chainPoint(*edges.back().chain, edges.back().w1);
    auto to = [&](const Vec2& p) {
        sum += (p.y() + old.y()) * (old.x() - p.x());
        old = p;
    };
    for (const QuasiEdge& e : edges) {
        const std::vector<Vec2>& cp = *e.chain;
        int first = controlPointAfter(cp.size(), e.w0), last = controlPointAfter(cp.size(), e.w1);
        to(chainPoint(cp, e.w0));
        auto twoSamples = [&] {
            to(chainPoint(cp, 0.333333 * e.w0 + 0.666666 * e.w1));
            to(chainPoint(cp, 0.666666 * e.w0 + 0.333333 * e.w1));
        };
        if (first <= last) {
            if (first & 1) ++first;
            if (last - first <= 2) twoSamples();
            else
                for (int j = first; j < last; j += 2) to(cp[static_cast<size_t>(j)]);
        } else {
            --first;
            --last;
            if (first & 1) --first;
            if (first - last <= 2) twoSamples();
            else
                for (int j = first; j > last; j -= 2) to(cp[static_cast<size_t>(j)]);
        }
        to(chainPoint(cp, e.w1));
    }
    return sum;
}

// A region while the nesting is built: its outline, edges, box and direct sub-regions.
struct Traced {
    int output = -1;  // index in the regions returned
    std::vector<Vec2> polygon;
    std::vector<Edge> edges;
    Vec2 probe = Vec2(0, 0);  // the middle of its first edge
    Box2 box;
    std::vector<int> children;
};

// TRegion::Imp::contains(const TRegion::Imp&) (tregion.cpp): `outer` contains `inner` when its box holds
// inner's box, they share no edge, and the middle of inner's first edge lies inside outer.
bool regionContains(const Traced& outer, const Traced& inner)
{
    if (!outer.box.contains(inner.box.min) || !outer.box.contains(inner.box.max)) return false;
    for (const Edge& e : inner.edges)
        if (std::find(outer.edges.begin(), outer.edges.end(), e) != outer.edges.end()) return false;
    return insidePolygon(outer.polygon, inner.probe);
}

// TVectorImage::Imp::addRegion and TRegion::Imp::addSubregion (tcomputeregions.cpp, tregion.cpp): a new
// region that contains earlier siblings adopts all of them that it contains; one that an earlier sibling
// contains goes down into it; otherwise it is a sibling.
void addRegion(std::vector<Traced>& all, std::vector<int>& siblings, int region)
{
    for (size_t k = 0; k < siblings.size(); ++k) {
        const int other = siblings[k];
        if (regionContains(all[static_cast<size_t>(region)], all[static_cast<size_t>(other)])) {
            std::vector<int> kept(siblings.begin(), siblings.begin() + static_cast<long>(k));
            for (size_t j = k; j < siblings.size(); ++j) {
                const int s = siblings[j];
                if (regionContains(all[static_cast<size_t>(region)], all[static_cast<size_t>(s)]))
                    addRegion(all, all[static_cast<size_t>(region)].children, s);
                else
                    kept.push_back(s);
            }
            kept.push_back(region);
            siblings = std::move(kept);
            return;
        }
        if (regionContains(all[static_cast<size_t>(other)], all[static_cast<size_t>(region)])) {
            addRegion(all, all[static_cast<size_t>(other)].children, region);
            return;
        }
    }
    siblings.push_back(region);
}

}  // namespace

std::vector<PliRegion> fillRegions(const PliFrame& frame)
{
    std::vector<PliRegion> regions;
    if (frame.fills.empty() || !frame.hasSourceChains()) return regions;
    const FrameGeometry geometry(frame);
    // Branches by intersection (runs of one |index|), as setFillData rebuilds them.
    std::vector<Branch> b;
    std::vector<std::pair<size_t, size_t>> inters;  // [first, last) branch of each intersection
    for (size_t i = 0; i < frame.fills.size(); ++i) {
        const PliFillBranch& f = frame.fills[i];
        if (i == 0 || std::labs(f.intersection) != std::labs(frame.fills[i - 1].intersection)) inters.emplace_back(i, i);
        inters.back().second = i + 1;
        b.push_back({f.stroke, f.w, f.intersection > 0, f.style, static_cast<int>(inters.size()) - 1});
    }
    // Where each intersection lies: its last branch on a real stroke (setFillData).
    std::vector<Vec2> where(inters.size(), Vec2(0, 0));
    for (size_t k = 0; k < inters.size(); ++k)
        for (size_t j = inters[k].second; j-- > inters[k].first;)
            if (b[j].stroke >= 0 && geometry.has(b[j].stroke)) { where[k] = geometry.point(b[j].stroke, b[j].w); break; }
    // An autoclose stroke runs straight from its w = 0 intersection to its w = 1 one.
    std::map<long, std::pair<Vec2, Vec2>> autoclose;
    for (const Branch& x : b)
        if (x.stroke < 0 && (x.w == 0.0 || x.w == 1.0)) (x.w == 0.0 ? autoclose[x.stroke].first : autoclose[x.stroke].second) = where[x.intersection];
    auto edgePoints = [&](const Branch& from, const Branch& to) -> std::vector<Vec2> {
        if (from.stroke >= 0) return geometry.points(from.stroke, from.w, to.w);
        const auto& ends = autoclose[from.stroke];
        return {(1 - from.w) * ends.first + from.w * ends.second, (1 - to.w) * ends.first + to.w * ends.second};
    };
    // Links (findNearestIntersection): along the same stroke, the nearest branch of opposite direction
    // in this branch's direction, searched from this branch on.
    for (size_t i = 0; i < b.size(); ++i) {
        if (b[i].next >= 0) continue;
        const double versus = b[i].out ? 1 : -1;
        double best = std::numeric_limits<double>::max();
        int found = -1;
        for (size_t j = i + 1; j < b.size(); ++j) {
            if (b[j].stroke != b[i].stroke || b[j].out == b[i].out || b[j].next >= 0) continue;
            const double delta = versus * (b[j].w - b[i].w);
            if (delta > 0 && delta < best) { best = delta; found = static_cast<int>(j); }
        }
        if (found >= 0) {
            b[i].next = found;
            b[found].next = static_cast<int>(i);
        }
    }
    auto pointOn = [&](const Branch& from, double w) -> Vec2 {
        if (from.stroke >= 0) return geometry.point(from.stroke, w);
        const auto& ends = autoclose[from.stroke];
        return (1 - w) * ends.first + w * ends.second;
    };
    // isValidArea on OpenToonz's own outline of the region: the chains in stage units (autoclose strokes
    // are TStroke(v) of their two intersections: one straight quadratic, no thickness).
    std::map<long, std::vector<Vec2>> chains;
    const double k = frame.pxPerUnit > 0 ? frame.pxPerUnit : 1;
    auto units = [&](const Vec2& px) { return Vec2((px.x() - frame.pxCentre.x()) / k, -(px.y() - frame.pxCentre.y()) / k); };
    auto chainOf = [&](long stroke) -> const std::vector<Vec2>& {
        auto c = chains.find(stroke);
        if (c != chains.end()) return c->second;
        std::vector<Vec2> cp;
        if (stroke >= 0)
            for (const PliControlPoint& p : frame.controlPoints[static_cast<size_t>(geometry.index(stroke))]) cp.emplace_back(p.x, p.y);
        else {
            const auto& ends = autoclose[stroke];
            cp = {units(ends.first), units(0.5 * (ends.first + ends.second)), units(ends.second)};
        }
        return chains.emplace(stroke, std::move(cp)).first->second;
    };
    auto thick = [&](long stroke) {
        if (stroke < 0) return false;
        for (const PliControlPoint& p : frame.controlPoints[static_cast<size_t>(geometry.index(stroke))])
            if (p.thickness > 0) return true;
        return false;
    };
    auto validArea = [&](const std::vector<Edge>& edges, double areaPx) {
        // Without the chains (a frame not read by readPli): the true area against the same 0.1.
        if (frame.pxPerUnit <= 0 || frame.controlPoints.size() != frame.loadIndex.size()) return 2 * areaPx / (2.25 * 2.25) > 0.1;
        std::vector<QuasiEdge> merged;
        long lastStroke = 0;
        for (const Edge& e : edges) {
            if (!merged.empty() && lastStroke == e.stroke && thick(e.stroke) && std::abs(merged.back().w1 - e.w0) <= 1e-5) {
                merged.back().w1 = e.w1;
                continue;
            }
            merged.push_back({&chainOf(e.stroke), e.w0, e.w1});
            lastStroke = e.stroke;
        }
        return quasiArea(merged) > 0.1;
    };
    // Walks (findRegion).
    std::vector<Traced> traced;
    for (size_t k = 0; k < inters.size(); ++k)
        for (size_t start = inters[k].first; start < inters[k].second; ++start) {
            if (b[start].next < 0 || b[start].visited) continue;
            PliRegion r;
            Traced t;
            unsigned style = 0;
            size_t p = start, at = k;
            bool closed = false;
            while (!b[p].visited) {
                b[p].visited = true;
                // The next linked branch of this intersection, cyclically.
                size_t q = p;
                do { q = q + 1 < inters[at].second ? q + 1 : inters[at].first; } while (b[q].next < 0 && q != p);
                if (b[q].next < 0) break;
                if (b[q].style != 0) style = b[q].style;
                const Branch& to = b[static_cast<size_t>(b[q].next)];
                if (b[q].stroke >= 0 && !geometry.has(b[q].stroke)) break;
                const std::vector<Vec2> run = edgePoints(b[q], to);
                if (t.edges.empty()) t.probe = pointOn(b[q], 0.5 * (b[q].w + to.w));
                t.edges.push_back({b[q].stroke, b[q].w, to.w});
                r.polygon.insert(r.polygon.end(), run.begin(), run.end());
                p = static_cast<size_t>(b[q].next);
                at = static_cast<size_t>(b[p].intersection);
                if (p == start) { closed = true; break; }
            }
            if (!closed || r.polygon.size() < 3) continue;
            double twice = 0;  // the shoelace sum in px (y down): negative for OpenToonz's positive area
            for (size_t i = 0; i < r.polygon.size(); ++i) {
                const Vec2 &u = r.polygon[i], &v = r.polygon[(i + 1) % r.polygon.size()];
                twice += u.x() * v.y() - v.x() * u.y();
            }
            r.area = -0.5 * twice;
            if (!validArea(t.edges, r.area)) continue;
            r.style = style;
            t.output = static_cast<int>(regions.size());
            t.polygon = r.polygon;
            for (const Vec2& v : r.polygon) t.box.add(v);
            regions.push_back(std::move(r));
            traced.push_back(std::move(t));
        }
    std::vector<int> top;
    for (size_t i = 0; i < traced.size(); ++i) addRegion(traced, top, static_cast<int>(i));
    // A region's fill leaves out its direct sub-regions (TRegionOutline's interior boundaries).
    for (const Traced& t : traced)
        if (t.output >= 0)
            for (const int c : t.children) regions[static_cast<size_t>(t.output)].holes.push_back(traced[static_cast<size_t>(c)].polygon);
    std::sort(regions.begin(), regions.end(), [](const PliRegion& x, const PliRegion& y) { return x.area > y.area; });
    return regions;
}

}  // namespace toonalgo
