// Where the branches of a key frame's fill data lie on a drawing made from it (see pli_fill_places.h).
#include "pli_fill_places.h"
#include "stroke_w.h"

namespace toonalgo::fill_places {
namespace {

// The key stroke's vertex parameter and arc-length fraction at OpenToonz's parameter w.
void keyPosition(const Stroke& s, std::vector<double> ws, double w, double& vertexParam, double& fraction)
{
    if (s.closed) ws.push_back(1.0);  // the closing segment ends where w = 1
    const std::vector<double> cum = cumulativeArcLength(s.points, s.closed);
    size_t j;
    double t;
    segmentAtW(ws, w, j, t);
    vertexParam = static_cast<double>(j) + t;
    fraction = cum.back() > 0 ? (cum[j] + t * (cum[j + 1] - cum[j])) / cum.back() : 0.0;
}

bool sameVertices(const Stroke& a, const Stroke& b)
{
    if (a.size() != b.size() || a.closed != b.closed) return false;
    for (int k = 0; k < a.size(); ++k)
        if ((a.points[k] - b.points[k]).norm() > 1e-6) return false;
    return true;
}

// Unwrapped descent fractions per target segment end: F[0..segments], increasing; closed strokes wrap
// once (F spans one unit). Empty when they run backwards (the stroke was reversed).
std::vector<double> unwrappedFractions(const Stroke& ts, const std::vector<double>& fr)
{
    std::vector<double> F;
    double lift = 0;
    const int n = segments(ts);
    for (int k = 0; k <= n; ++k) {
        double f = fr[static_cast<size_t>(k % ts.size())] + lift;
        if (!F.empty() && f < F.back() - 0.5) { lift += 1; f += 1; }  // past the start of a loop
        if (!F.empty() && f < F.back() - 1e-9) return {};
        F.push_back(f);
    }
    return F;
}

}  // namespace

int segments(const Stroke& s) { return s.closed ? s.size() : s.size() - 1; }

Vec2 vertex(const Stroke& s, int k) { return s.points[static_cast<size_t>(k % s.size())]; }

Vec2 pointAt(const Stroke& s, double v)
{
    const int n = segments(s);
    v = std::clamp(v, 0.0, static_cast<double>(n));
    const int j = std::min(static_cast<int>(v), n - 1);
    const double t = v - j;
    return (1 - t) * vertex(s, j) + t * vertex(s, j + 1);
}

double widthAt(const Stroke& s, double v)
{
    const int n = segments(s);
    const int j = std::clamp(static_cast<int>(v), 0, n - 1);
    const double t = std::clamp(v - j, 0.0, 1.0);
    return (1 - t) * s.width[static_cast<size_t>(j % s.size())] + t * s.width[static_cast<size_t>((j + 1) % s.size())];
}

double project(const Stroke& s, const Vec2& p, double lo, double hi)
{
    const int n = segments(s);
    lo = std::clamp(lo, 0.0, static_cast<double>(n));
    hi = std::clamp(hi, 0.0, static_cast<double>(n));
    double best = lo, bestD = (pointAt(s, lo) - p).squaredNorm();
    for (int j = static_cast<int>(lo); j < n && j <= static_cast<int>(hi); ++j) {
        const Vec2 a = vertex(s, j), d = vertex(s, j + 1) - a;
        const double len2 = d.squaredNorm();
        double t = len2 > 0 ? std::clamp((p - a).dot(d) / len2, 0.0, 1.0) : 0.0;
        const double v = std::clamp(j + t, lo, hi);
        const double dist = (pointAt(s, v) - p).squaredNorm();
        if (dist < bestD) { bestD = dist; best = v; }
    }
    return best;
}

std::string frameName(const PliFrame& f) { return "frame " + std::to_string(f.number) + f.suffix; }

Prediction predict(const PliFrame& key, const StrokeGraph& target, const std::vector<StrokeDescent>& descent)
{
    const std::string frameName = fill_places::frameName(key);
    Prediction out;
    if (!key.hasSourceChains()) {
        out.problem = frameName + " was not read from a level (or its strokes changed since)";
        return out;
    }
    if (static_cast<int>(descent.size()) != target.strokeCount()) {
        out.problem = "the drawing's strokes have no descent from " + frameName;
        return out;
    }
    for (size_t i = 0; i < key.loadIndex.size(); ++i) out.byLoadIndex[key.loadIndex[i]] = static_cast<int>(i);

    for (const PliFillBranch& b : key.fills) {
        if (b.stroke < 0 || out.places.count({b.stroke, b.w})) continue;  // autoclose strokes: OpenToonz rebuilds them
        const std::string name = "stroke " + std::to_string(b.stroke) + " of " + frameName;
        auto k = out.byLoadIndex.find(b.stroke);
        if (k == out.byLoadIndex.end()) {
            out.problem = frameName + ": a fill region names stroke " + std::to_string(b.stroke) + ", which was not read";
            return out;
        }
        const Stroke& ks = key.drawing.stroke(k->second);
        Place p;
        for (int i = 0; i < target.strokeCount(); ++i)
            if (descent[i].keyStroke == ks.id) {
                if (p.target >= 0) {
                    out.problem = name + " is split into pieces";
                    return out;
                }
                p.target = i;
            }
        if (p.target < 0) {
            out.problem = name + " has no counterpart";
            return out;
        }
        const Stroke& ts = target.stroke(p.target);
        const std::vector<double>& fr = descent[p.target].keyFraction;
        if (ts.closed != ks.closed || ts.size() < 2 || fr.size() != ts.points.size()) {
            out.problem = name + " changed from open to closed or back";
            return out;
        }
        // A target stroke running the other way (B matched reversed) is read through 1 − fraction.
        std::vector<double> F = unwrappedFractions(ts, fr);
        if (F.empty()) {
            std::vector<double> back(fr.size());
            for (size_t q = 0; q < fr.size(); ++q) back[q] = 1 - fr[q];
            F = unwrappedFractions(ts, back);
            p.reversed = true;
            if (F.empty()) {
                out.problem = name + " runs back and forth";
                return out;
            }
        }
        double vertexParam = 0, u = 0;
        keyPosition(ks, key.vertexW[static_cast<size_t>(k->second)], b.w, vertexParam, u);
        if (p.reversed) u = 1 - u;
        p.held = !p.reversed && sameVertices(ks, ts);
        p.end = b.w == 0.0 || b.w == 1.0;
        const int n = segments(ts);
        if (p.end) {
            // Its ends stay its ends (a loop keeps its start).
            if (std::abs(F.front()) > 1e-9 || std::abs(F.back() - 1) > 1e-9) {
                out.problem = name + " lost an end";
                return out;
            }
            p.v = (b.w == 1.0) != p.reversed ? n : 0.0;
        } else if (p.held) {
            p.v = vertexParam;
        } else {
            if (u < F.front()) u += 1;  // a loop whose samples start past the key's start
            size_t j = static_cast<size_t>(std::upper_bound(F.begin(), F.end(), u) - F.begin());
            if (j == 0 || (j == F.size() && u > F.back() + 1e-9)) {
                out.problem = name + " is hidden where its fill region meets it";
                return out;
            }
            j = std::min(j, F.size() - 1);
            const double span = F[j] - F[j - 1];
            p.v = static_cast<double>(j - 1) + (span > 0 ? std::clamp((u - F[j - 1]) / span, 0.0, 1.0) : 0.0);
        }
        out.places[{b.stroke, b.w}] = p;
    }
    return out;
}

std::vector<std::vector<std::pair<long, double>>> intersections(const PliFrame& key)
{
    std::vector<std::vector<std::pair<long, double>>> out;
    for (size_t i = 0; i < key.fills.size();) {
        size_t j = i;
        while (j < key.fills.size() && std::labs(key.fills[j].intersection) == std::labs(key.fills[i].intersection)) ++j;
        std::vector<std::pair<long, double>> ids;
        for (size_t b = i; b < j; ++b)
            if (key.fills[b].stroke >= 0 && std::find(ids.begin(), ids.end(), std::make_pair(key.fills[b].stroke, key.fills[b].w)) == ids.end())
                ids.emplace_back(key.fills[b].stroke, key.fills[b].w);
        out.push_back(std::move(ids));
        i = j;
    }
    return out;
}

double keyGap(const PliFrame& key, const Prediction& pr, const std::vector<std::pair<long, double>>& ids)
{
    Vec2 mean(0, 0);
    std::vector<Vec2> pts;
    for (const auto& id : ids) {
        const int k = pr.byLoadIndex.at(id.first);
        double vertexParam = 0, fraction = 0;
        keyPosition(key.drawing.stroke(k), key.vertexW[static_cast<size_t>(k)], id.second, vertexParam, fraction);
        pts.push_back(pointAt(key.drawing.stroke(k), vertexParam));
        mean += pts.back();
    }
    mean /= static_cast<double>(pts.size());
    double gap = 0;
    for (const Vec2& q : pts) gap = std::max(gap, 2 * (q - mean).norm());
    return gap;
}

}  // namespace toonalgo::fill_places
