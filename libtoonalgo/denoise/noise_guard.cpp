// The noise band of a sequence and the per-frame check against it (issue 15: no level may make a
// frame worse than its input).
#include "toonalgo/core/resample.h"
#include "toonalgo/core/spatial_index.h"
#include "toonalgo/denoise/temporal_noise.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace toonalgo {
namespace {

// Median distance of a frame's vertices to the ink of another frame drawn at the same time.
// Re-sketched lines (per-stroke offsets of σ px, wobble) give about medianPerJitter·σ: fit on the
// development half of bench_denoise's families (manuals/denoising.md).
constexpr double medianPerJitter = 0.47;

double median(std::vector<double> v)
{
    if (v.empty()) return 0;
    std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
    return v[v.size() / 2];
}

}  // namespace

double registeredNoise(const StrokeGraph& deformed, const StrokeGraph& target)
{
    if (target.strokeCount() == 0) return 0;
    const StrokeIndex ink(target);
    std::vector<double> d;
    for (const Stroke& s : deformed.strokes())
        for (const Vec2& p : s.points) d.push_back(ink.nearest(p).distance);
    const double m = median(d);
    return std::isfinite(m) ? m : 0.0;
}

double chamferDistance(const StrokeGraph& a, const StrokeGraph& b)
{
    auto directedMean = [](const StrokeGraph& from, const StrokeGraph& to) {
        const StrokeIndex ink(to);
        double sum = 0;
        long n = 0;
        for (const Stroke& s : from.strokes())
            for (const Vec2& p : resampleSpacing(s, 1.0).points) {
                sum += ink.nearest(p).distance;
                ++n;
            }
        return n ? sum / n : 0.0;
    };
    return 0.5 * (directedMean(a, b) + directedMean(b, a));
}

namespace {

// Mean distance of a's vertices to b's ink and of b's to a's (px).
double vertexChamfer(const StrokeGraph& a, const StrokeGraph& b, const StrokeIndex& inkB)
{
    const StrokeIndex inkA(a);
    double sa = 0, sb = 0;
    long na = 0, nb = 0;
    for (const Stroke& s : a.strokes())
        for (const Vec2& p : s.points) { sa += std::min(inkB.nearest(p).distance, 50.0); ++na; }
    for (const Stroke& s : b.strokes())
        for (const Vec2& p : s.points) { sb += std::min(inkA.nearest(p).distance, 50.0); ++nb; }
    return (na ? sa / na : 0.0) + (nb ? sb / nb : 0.0);
}

}  // namespace

double fitTime(const InbetweenPair& pair, const StrokeGraph& frame)
{
    if (frame.strokeCount() == 0) return 0.5;
    const StrokeIndex ink(frame);
    auto cost = [&](double t) { return vertexChamfer(createInbetween(pair, t), frame, ink); };
    constexpr int steps = 10;
    double best = 0, bestCost = std::numeric_limits<double>::infinity();
    for (int i = 0; i <= steps; ++i) {
        const double c = cost(static_cast<double>(i) / steps);
        if (c < bestCost) { bestCost = c; best = static_cast<double>(i) / steps; }
    }
    // Golden section inside the neighbouring steps.
    double lo = std::max(0.0, best - 1.0 / steps), hi = std::min(1.0, best + 1.0 / steps);
    const double g = 0.5 * (std::sqrt(5.0) - 1);
    double x1 = hi - g * (hi - lo), x2 = lo + g * (hi - lo), c1 = cost(x1), c2 = cost(x2);
    for (int it = 0; it < 8; ++it) {
        if (c1 < c2) { hi = x2; x2 = x1; c2 = c1; x1 = hi - g * (hi - lo); c1 = cost(x1); }
        else { lo = x1; x1 = x2; c1 = c2; x2 = lo + g * (hi - lo); c2 = cost(x2); }
    }
    const double refined = c1 < c2 ? x1 : x2;
    return std::min(c1, c2) < bestCost ? refined : best;
}

double farthestFromInk(const StrokeGraph& out, const StrokeGraph& input)
{
    if (out.strokeCount() == 0) return 0;
    if (input.strokeCount() == 0) return std::numeric_limits<double>::infinity();
    const StrokeIndex ink(input);
    double worst = 0;
    for (const Stroke& s : out.strokes())
        for (const Vec2& p : s.points) worst = std::max(worst, ink.nearest(p).distance);
    return worst;
}

double farShare(const StrokeGraph& out, const StrokeGraph& input, double band)
{
    if (input.strokeCount() == 0) return out.strokeCount() ? 1.0 : 0.0;
    const StrokeIndex ink(input);
    long far = 0, all = 0;
    for (const Stroke& s : out.strokes())
        for (const Vec2& p : s.points) {
            far += ink.nearest(p).distance > band;
            ++all;
        }
    return all ? static_cast<double>(far) / all : 0.0;
}

int pullIntoBand(StrokeGraph& g, const StrokeGraph& input, double band)
{
    if (input.strokeCount() == 0 || g.strokeCount() == 0) return 0;
    const StrokeIndex ink(input);
    int outside = 0;
    for (int i = 0; i < g.strokeCount(); ++i) {
        Polyline& pts = g.stroke(i).points;
        const int n = static_cast<int>(pts.size());
        std::vector<Vec2> need(n, Vec2(0, 0));
        bool any = false;
        for (int k = 0; k < n; ++k) {
            const NearestHit h = ink.nearest(pts[k]);
            if (h.distance > band) {
                need[k] = (h.point - pts[k]) * ((h.distance - 0.95 * band) / h.distance);
                any = true;
                ++outside;
            }
        }
        if (!any) continue;
        std::vector<Vec2> pull(n, Vec2(0, 0));
        for (int k = 0; k < n; ++k)
            for (int j = std::max(0, k - 3); j <= std::min(n - 1, k + 3); ++j) pull[j] += need[k] * (1.0 - std::abs(j - k) / 4.0);
        for (int k = 0; k < n; ++k) {
            Vec2 p = pts[k] + pull[k];
            const NearestHit h = ink.nearest(p);
            if (h.distance > band) p = h.point + (p - h.point) * (0.999 * band / h.distance);  // what is left, clamped
            pts[k] = p;
        }
        Stroke& s = g.stroke(i);
        g.node(s.from).pos = s.points.front();
        if (!s.closed) g.node(s.to).pos = s.points.back();
    }
    g.sortAllEnds();
    return outside;
}

double estimateJitter(const std::vector<StrokeGraph>& frames, const std::vector<StrokeGraph>& nf)
{
    std::vector<double> perFrame;
    for (size_t k = 0; k < frames.size() && k < nf.size(); ++k) {
        if (frames[k].strokeCount() == 0 || nf[k].strokeCount() == 0) continue;
        const StrokeIndex ink(frames[k]);
        std::vector<double> d;
        for (const Stroke& s : nf[k].strokes())
            for (const Vec2& p : s.points) d.push_back(ink.nearest(p).distance);
        const double m = median(d);
        if (m > 1e-9) perFrame.push_back(m);  // representative frames are their input: not a measure
    }
    return median(perFrame) / medianPerJitter;
}

}  // namespace toonalgo
