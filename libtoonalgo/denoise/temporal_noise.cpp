// Temporal noise control for sketchy animation (seed chapter 7).
#include "toonalgo/denoise/temporal_noise.h"

#include "toonalgo/core/arc_length.h"
#include "toonalgo/core/error.h"
#include "toonalgo/core/point_kdtree.h"
#include "toonalgo/core/resample.h"
#include "toonalgo/inbetween/composite_interpolation.h"


#include <algorithm>
#include <cmath>
#include <atomic>
#include <future>
#include <mutex>
#include <map>
#include <set>
#include <thread>

namespace toonalgo {
namespace {

// h(A, B) = max_a min_b |a − b| (the directed Hausdorff distance over vertices).
double directedHausdorff(const Polyline& a, const Polyline& b)
{
    double worst = 0;
    for (const Vec2& p : a) {
        double best = std::numeric_limits<double>::infinity();
        for (const Vec2& q : b) best = std::min(best, (p - q).squaredNorm());
        worst = std::max(worst, best);
    }
    return std::sqrt(worst);
}

Polyline samples(const Stroke& s)
{
    const double L = strokeLength(s);
    return resampleCount(s, std::clamp(static_cast<int>(L / 2.0) + 1, 2, 48)).points;
}

Vec2 centroid(const Polyline& p)
{
    Vec2 c(0, 0);
    for (const Vec2& q : p) c += q;
    return c / std::max<size_t>(1, p.size());
}

// Runs f(i) for i in [0, n) on up to all cores (the seed's per-frame work is independent).
template <class F> void parallelFor(int n, F f)
{
    const int workers = std::max(1, std::min(n, static_cast<int>(std::thread::hardware_concurrency())));
    std::vector<std::future<void>> jobs;
    std::atomic<int> next{0};
    std::exception_ptr failure;
    std::mutex failureMutex;
    for (int w = 0; w < workers; ++w)
        jobs.push_back(std::async(std::launch::async, [&] {
            for (int i = next++; i < n; i = next++) {
                try {
                    f(i);
                } catch (...) {
                    std::lock_guard<std::mutex> lock(failureMutex);
                    if (!failure) failure = std::current_exception();
                }
            }
        }));
    for (auto& j : jobs) j.get();
    if (failure) std::rethrow_exception(failure);
}

}  // namespace

std::vector<StrokeCorrespondence> pairStrokes(const StrokeGraph& d1, const StrokeGraph& f2)
{
    std::vector<Polyline> s1, s2;
    std::vector<Vec2> c2;
    for (const Stroke& s : d1.strokes()) s1.push_back(samples(s));
    for (const Stroke& s : f2.strokes()) {
        s2.push_back(samples(s));
        c2.push_back(centroid(s2.back()));
    }
    std::vector<Vec2> c1;
    for (const Polyline& p : s1) c1.push_back(centroid(p));
    auto measure = [&](int i, int j) { return directedHausdorff(s1[i], s2[j]) * directedHausdorff(s2[j], s1[i]); };
    auto orient = [&](int i, int j) {
        const Polyline &a = s1[i], &b = s2[j];
        const double same = (a.front() - b.front()).norm() + (a.back() - b.back()).norm();
        const double flipped = (a.front() - b.back()).norm() + (a.back() - b.front()).norm();
        return flipped < same;  // relative orientation, read while the frames overlap (7.5.2)
    };
    std::map<std::pair<int, int>, double> chosen;
    // Best partner of every stroke, in both directions (no stroke of either frame is lost). Candidates:
    // the strokes with the nearest centroids — the frames overlap after deformation.
    auto bestPartners = [&](const std::vector<Vec2>& from, const std::vector<Vec2>& to, bool forward) {
        if (to.empty()) return;
        const PointKdTree tree(to);
        for (size_t i = 0; i < from.size(); ++i) {
            int best = -1;
            double bestM = std::numeric_limits<double>::infinity();
            for (const auto& [j, d2] : tree.nearest(from[i], 12)) {
                const int a = forward ? static_cast<int>(i) : static_cast<int>(j);
                const int b = forward ? static_cast<int>(j) : static_cast<int>(i);
                const double m = measure(a, b);
                if (m < bestM) { bestM = m; best = static_cast<int>(j); }
            }
            if (best < 0) continue;
            const std::pair<int, int> key = forward ? std::pair{static_cast<int>(i), best} : std::pair{best, static_cast<int>(i)};
            chosen[key] = bestM;
        }
    };
    bestPartners(c1, c2, true);
    bestPartners(c2, c1, false);
    std::vector<StrokeCorrespondence> out;
    for (const auto& [ij, m] : chosen) out.push_back({ij.first, ij.second, orient(ij.first, ij.second), m});
    return out;
}

InbetweenPair prepareInbetween(const StrokeGraph& first, const StrokeGraph& second, const RegistrationParams& params, const std::vector<Pin>& pins)
{
    InbetweenPair p;
    p.first = first;
    p.second = second;
    p.motion = registerFrames(first, second, params, pins);
    p.pairs = pairStrokes(deformFrame(p.motion, first), second);
    return p;
}

StrokeGraph createInbetween(const InbetweenPair& pair, double t)
{
    // Algorithm 2: every pair interpolated on its own (each copy with its own nodes), with the
    // orientation stored by the correspondence.
    StrokeGraph a, b;
    a.canvasWidth = b.canvasWidth = std::max(pair.first.canvasWidth, pair.second.canvasWidth);
    a.canvasHeight = b.canvasHeight = std::max(pair.first.canvasHeight, pair.second.canvasHeight);
    Matching m;
    for (size_t k = 0; k < pair.pairs.size(); ++k) {
        const StrokeCorrespondence& c = pair.pairs[k];
        Stroke s1 = pair.first.stroke(c.first), s2 = pair.second.stroke(c.second);
        s1.time.clear();
        s2.time.clear();
        const int ia = a.addStrokeWithNodes(s1, static_cast<int>(k));
        const int ib = b.addStrokeWithNodes(s2, static_cast<int>(k));
        StrokeMatch sm;
        sm.a = ia;
        sm.b = ib;
        sm.reversed = c.reversed;
        m.pairs.push_back(sm);
    }
    InterpolationParams ip;
    ip.holdUnmatched = false;
    return InbetweenModel(a, b, m, ip).frame(t);
}

std::vector<int> representativeFrames(int n, const NoiseParams& p)
{
    std::vector<int> reps;
    if (n <= 0) return reps;
    if (!p.keys.empty()) {
        for (int k : p.keys)
            if (k >= 0 && k < n) reps.push_back(k);
    } else {
        const int w = std::max(1, p.window);
        for (int k = 0; k < n; k += w) reps.push_back(k);
    }
    reps.push_back(0);
    reps.push_back(n - 1);
    std::sort(reps.begin(), reps.end());
    reps.erase(std::unique(reps.begin(), reps.end()), reps.end());
    return reps;
}

std::vector<StrokeGraph> noiseFree(const std::vector<StrokeGraph>& frames, const NoiseParams& p, const ProgressFn& progress)
{
    const int n = static_cast<int>(frames.size());
    std::vector<StrokeGraph> out(frames);
    const std::vector<int> reps = representativeFrames(n, p);
    if (!p.timing.empty() && static_cast<int>(p.timing.size()) != n)
        throw Error("timing chart has " + std::to_string(p.timing.size()) + " values for " + std::to_string(n) + " frames");
    parallelFor(static_cast<int>(reps.size()) - 1, [&](int r) {
        const int ra = reps[r], rb = reps[r + 1];
        if (rb - ra < 2) return;
        auto pins = p.pins.find(ra);
        const InbetweenPair pair = prepareInbetween(frames[ra], frames[rb], p.registration, pins == p.pins.end() ? std::vector<Pin>{} : pins->second);
        for (int k = ra + 1; k < rb; ++k) {
            const double t = p.timing.empty() ? static_cast<double>(k - ra) / (rb - ra) : p.timing[k];
            out[k] = createInbetween(pair, std::clamp(t, 0.0, 1.0));
        }
    });
    reportProgress(progress, 1.0, "noise-free sequence");
    return out;
}

std::vector<StrokeGraph> reduceNoise(const std::vector<StrokeGraph>& frames, const std::vector<StrokeGraph>& nf, const std::vector<double>& levels,
                                     const RegistrationParams& params, const ProgressFn& progress)
{
    const int n = static_cast<int>(frames.size());
    if (static_cast<int>(nf.size()) != n || static_cast<int>(levels.size()) != n) throw Error("reduceNoise: frames, noise-free frames and levels differ in number");
    std::vector<StrokeGraph> out(n);
    parallelFor(n, [&](int k) {
        const double L = std::clamp(levels[k], 0.0, 1.0);
        if (L <= 0) out[k] = frames[k];        // the input, exactly
        else if (L >= 1) out[k] = nf[k];       // the noise-free frame, exactly
        else out[k] = createInbetween(prepareInbetween(frames[k], nf[k], params), L);
    });
    reportProgress(progress, 1.0, "noise level");
    return out;
}

std::vector<StrokeGraph> neighbourhoodAverage(const std::vector<StrokeGraph>& frames)
{
    const int n = static_cast<int>(frames.size());
    std::vector<std::vector<Vec2>> vertices(n);
    for (int f = 0; f < n; ++f)
        for (const Stroke& s : frames[f].strokes()) vertices[f].insert(vertices[f].end(), s.points.begin(), s.points.end());
    std::vector<PointKdTree> trees;
    for (int f = 0; f < n; ++f) trees.emplace_back(vertices[f]);
    std::vector<StrokeGraph> out(frames);
    for (int f = 0; f < n; ++f)
        for (int i = 0; i < out[f].strokeCount(); ++i)
            for (Vec2& p : out[f].stroke(i).points) {
                // p ← (p + nearest in frame f−1 + nearest in frame f+1) / 3 (7.4.2)
                Vec2 sum = p;
                int count = 1;
                for (int g : {f - 1, f + 1}) {
                    if (g < 0 || g >= n || vertices[g].empty()) continue;
                    sum += vertices[g][trees[g].nearest(p, 1).front().first];
                    ++count;
                }
                p = sum / count;
            }
    for (StrokeGraph& g : out) {
        for (int s = 0; s < g.strokeCount(); ++s) {
            g.node(g.stroke(s).from).pos = g.stroke(s).points.front();
            if (!g.stroke(s).closed) g.node(g.stroke(s).to).pos = g.stroke(s).points.back();
        }
        g.sortAllEnds();
    }
    return out;
}

std::vector<double> levelCurve(int n, const std::vector<std::pair<double, double>>& pts)
{
    std::vector<double> out(n, pts.empty() ? 0.0 : pts.front().second);
    if (pts.empty()) return out;
    std::vector<std::pair<double, double>> p = pts;
    std::sort(p.begin(), p.end());
    for (int f = 0; f < n; ++f) {
        if (f <= p.front().first) { out[f] = p.front().second; continue; }
        if (f >= p.back().first) { out[f] = p.back().second; continue; }
        for (size_t k = 0; k + 1 < p.size(); ++k)
            if (f >= p[k].first && f <= p[k + 1].first) {
                const double span = p[k + 1].first - p[k].first;
                const double u = span > 0 ? (f - p[k].first) / span : 0.0;
                out[f] = p[k].second + u * (p[k + 1].second - p[k].second);
                break;
            }
    }
    for (double& v : out) v = std::clamp(v, 0.0, 1.0);
    return out;
}

}  // namespace toonalgo
