// The frame at a noise level between its input and its noise-free counterpart (seed 7.3.1 second pass,
// 7.4.4; issue 15: monotonic levels). See level_blend.h.
#include "toonalgo/denoise/level_blend.h"

#include "toonalgo/core/build_nodes.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace toonalgo {
namespace {

// A smooth field over the canvas: four plane waves of one wavelength in directions 45° apart, with fixed
// phases (the same field for every frame, so a region crosses at the same level all along the sequence).
double staggerField(const Vec2& p, double wavelength)
{
    constexpr double kPi = 3.14159265358979323846;
    constexpr double angle[4] = {0.31, 0.31 + kPi / 4, 0.31 + kPi / 2, 0.31 + 3 * kPi / 4};
    constexpr double phase[4] = {0.0, 2.1, 4.4, 1.3};
    const double k = 2 * kPi / std::max(1e-6, wavelength);
    double v = 0;
    for (int m = 0; m < 4; ++m) v += std::cos(k * (std::cos(angle[m]) * p.x() + std::sin(angle[m]) * p.y()) + phase[m]);
    return v;
}

}  // namespace

std::vector<double> staggerOrder(const std::vector<Vec2>& points, const std::vector<double>& weights, double wavelength)
{
    const size_t n = points.size();
    std::vector<double> raw(n);
    double total = 0;
    for (size_t i = 0; i < n; ++i) {
        raw[i] = staggerField(points[i], wavelength);
        total += weights[i];
    }
    std::vector<size_t> order(n);
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) { return raw[a] < raw[b]; });
    std::vector<double> tau(n, 0.0);
    double before = 0;
    for (size_t i : order) {
        tau[i] = total > 0 ? (before + 0.5 * weights[i]) / total : 0.0;
        before += weights[i];
    }
    return tau;
}

double crossingT(double level, double tau, double crossing)
{
    if (crossing >= 1) return std::clamp(level, 0.0, 1.0);
    const double d = std::max(1e-6, crossing);
    return std::clamp((level - tau * (1 - d)) / d, 0.0, 1.0);
}

StrokeGraph levelFrame(const StrokeTracks& tracks, double level, const LevelBlendParams& params, double canvasWidth, double canvasHeight)
{
    const double L = std::clamp(level, 0.0, 1.0);
    const bool uniform = params.mode == LevelBlend::uniform || params.crossing >= 1;
    // Each pair's place in the level range: the stagger field at its centroid, ranked over the pairs by
    // their vertex counts (so at level L a share L of the frame's paired vertices has crossed).
    const size_t n = tracks.tracks.size();
    std::vector<size_t> placed;
    std::vector<Vec2> centroids;
    std::vector<double> weights, tau(n, 0.0);
    for (size_t i = 0; i < n && !uniform; ++i) {
        const StrokeTrack& tr = tracks.tracks[i];
        if (tr.first < 0 || tr.second < 0 || tr.start.empty()) continue;
        Vec2 c(0, 0);
        for (const Vec2& p : tr.start) c += p / static_cast<double>(tr.start.size());
        placed.push_back(i);
        centroids.push_back(c);
        weights.push_back(static_cast<double>(tr.start.size()));
    }
    const std::vector<double> order = staggerOrder(centroids, weights, params.wavelength);
    for (size_t k = 0; k < placed.size(); ++k) tau[placed[k]] = order[k];
    std::vector<Stroke> strokes;
    for (size_t i = 0; i < n; ++i) {
        const StrokeTrack& tr = tracks.tracks[i];
        const bool pair = tr.first >= 0 && tr.second >= 0;
        // A pair crosses as a whole in its own part of the range. Held strokes (no partner in the other
        // frame) switch at the middle of the range, all together as in the uniform blend, each at its own
        // frame's place: held strokes of the two frames cover the ink differently (a merged line against
        // two pieces), and switched region by region they left gaps and lines drawn twice (measured:
        // fidelity 0.79 px at L = .75 where the ends have 0.71 and 0.67 px).
        const double t = uniform ? L : pair ? crossingT(L, tau[i], params.crossing) : tr.second < 0 ? 0.0 : 1.0;
        const bool shown = uniform || pair ? t >= tr.shownFrom && (t < tr.shownTo || (tr.shownTo >= 1 && t >= 1))
                                           : (tr.second < 0 ? L < tr.shownTo : L >= tr.shownFrom);
        if (!shown || tr.start.size() < 2) continue;
        strokes.push_back(trackStrokeAt(tr, t));
    }
    return graphFromStrokes(std::move(strokes), canvasWidth, canvasHeight, 1e-9);
}

}  // namespace toonalgo
