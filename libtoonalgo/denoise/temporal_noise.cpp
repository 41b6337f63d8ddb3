// Temporal noise control for sketchy animation (seed chapter 7).
#include "toonalgo/denoise/temporal_noise.h"

#include "toonalgo/denoise/inbetween_pull.h"
#include "toonalgo/denoise/window_mean.h"

#include "toonalgo/core/error.h"
#include "toonalgo/core/point_kdtree.h"
#include "toonalgo/inbetween/composite_interpolation.h"


#include <algorithm>
#include <cmath>
#include <atomic>
#include <future>
#include <mutex>
#include <map>
#include <thread>

namespace toonalgo {
namespace {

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

// A representative frame is its own noise-free frame: every level gives the input.
bool sameStrokes(const StrokeGraph& a, const StrokeGraph& b)
{
    if (a.strokeCount() != b.strokeCount()) return false;
    for (int i = 0; i < a.strokeCount(); ++i)
        if (a.stroke(i).points != b.stroke(i).points) return false;
    return true;
}

}  // namespace

InbetweenPair prepareInbetween(const StrokeGraph& first, const StrokeGraph& second, const RegistrationParams& params, const std::vector<Pin>& pins,
                               const InbetweenOptions& options)
{
    InbetweenPair p;
    p.first = first;
    p.second = second;
    p.literal = options.literal;
    p.motion = registerFrames(first, second, params, pins);
    if (p.literal) p.pairs = pairEveryStroke(deformFrame(p.motion, first), second);
    else p.tracks = buildTracks(first, second, p.motion, options.tracks);
    return p;
}

InbetweenPair prepareInbetween(const StrokeGraph& first, const StrokeGraph& second, MotionField motion, const InbetweenOptions& options)
{
    InbetweenPair p;
    p.first = first;
    p.second = second;
    p.literal = options.literal;
    p.motion = std::move(motion);
    if (p.literal) p.pairs = pairEveryStroke(deformFrame(p.motion, first), second);
    else p.tracks = buildTracks(first, second, p.motion, options.tracks);
    return p;
}

StrokeGraph createInbetween(const InbetweenPair& pair, double t)
{
    const double W = std::max(pair.first.canvasWidth, pair.second.canvasWidth), H = std::max(pair.first.canvasHeight, pair.second.canvasHeight);
    if (!pair.literal) return trackFrame(pair.tracks, t, W, H);
    // The literal preset, Algorithm 2: every pair interpolated on its own (each copy with its own
    // nodes), with the orientation stored by the correspondence.
    StrokeGraph a, b;
    a.canvasWidth = b.canvasWidth = W;
    a.canvasHeight = b.canvasHeight = H;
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

std::vector<StrokeGraph> noiseFree(const std::vector<StrokeGraph>& frames, const NoiseParams& p, const ProgressFn& progress, double* jitter)
{
    const int n = static_cast<int>(frames.size());
    std::vector<StrokeGraph> out(frames);
    const std::vector<int> reps = representativeFrames(n, p);
    if (!p.timing.empty() && static_cast<int>(p.timing.size()) != n)
        throw Error("timing chart has " + std::to_string(p.timing.size()) + " values for " + std::to_string(n) + " frames");
    // Intervals whose motion is composed from consecutive frames, and those registrations (in parallel).
    auto chained = [&](int ra, int rb) { return p.chainRegistration && !p.inbetween.literal && rb - ra >= 2 && !p.pins.count(ra); };
    std::vector<MotionField> step(std::max(0, n - 1));
    std::vector<int> steps;
    for (size_t r = 0; r + 1 < reps.size(); ++r)
        if (chained(reps[r], reps[r + 1]))
            for (int k = reps[r]; k < reps[r + 1]; ++k) steps.push_back(k);
    // Each step's registered noise too (the median distance of D(M, F_k)'s vertices to F_k+1's ink): the
    // sketch jitter is read from these consecutive pairs, each moved little, rather than from the few
    // representative pairs, whose registration error grows with the motion between them.
    const bool meanKeys = p.meanRepresentatives && !p.inbetween.literal;
    if (meanKeys) {
        // The windows of the representative frames need their consecutive pairs too (e.g. the last
        // interval, one frame long, is not chained).
        std::vector<char> want(std::max(0, n - 1), 0);
        for (int k : steps) want[k] = 1;
        for (int r = 0; r < n; ++r)
            if (p.inbetweenPull > 0 || std::binary_search(reps.begin(), reps.end(), r))
                for (int k = std::max(0, r - p.windowMean.halfWindow); k < std::min(n - 1, r + p.windowMean.halfWindow); ++k)
                    if (!want[k]) want[k] = 1, steps.push_back(k);
    }
    std::vector<double> stepNoise(steps.size(), 0.0);
    std::vector<char> haveStep(std::max(0, n - 1), 0);
    for (int k : steps) haveStep[k] = 1;
    parallelFor(static_cast<int>(steps.size()), [&](int i) {
        const int k = steps[i];
        step[k] = registerFrames(frames[k], frames[k + 1], p.registration);
        if (jitter || meanKeys) stepNoise[i] = registeredNoise(deformFrame(step[k], frames[k]), frames[k + 1]);
    });
    auto medianOf = [](const std::vector<double>& values) {
        std::vector<double> v;
        for (double x : values)
            if (x > 0) v.push_back(x);
        std::sort(v.begin(), v.end());
        return v.empty() ? 0.0 : v[v.size() / 2];
    };
    constexpr double stepMedianPerJitter = 0.36;  // fit on bench_denoise's development drawings (0.35–0.37)
    const double stepJitter = medianOf(stepNoise) / stepMedianPerJitter;
    // The representative frames denoised by their window (window_mean.h): each neighbour moved onto
    // it through the consecutive registrations (backwards through their inverse), so the noise-free
    // sequence interpolates means of several sketches rather than single ones.
    std::vector<StrokeGraph> keys(frames.size());
    for (int r : reps) keys[r] = frames[r];
    // The input frames of c's window (c itself excluded), each moved onto frame c.
    auto windowAround = [&](int c, double motionScale) {
        const int h = std::max(0, p.windowMean.halfWindow);
        std::vector<StrokeGraph> around;
        // Each composed field smoothed at motionScale (window_mean.h), across the ink of the frame it starts from.
        auto smoothed = [&](const MotionField& m, const StrokeGraph& from) {
            return p.windowMean.acrossInk ? smoothMotionAcrossInk(m, motionScale, from, p.windowMean.alongInkShare) : smoothMotion(m, motionScale);
        };
        for (int k = c - 1; k >= std::max(0, c - h) && haveStep[k]; --k)
            around.push_back(deformFrame(smoothed(composeMotions(std::vector<MotionField>(step.begin() + k, step.begin() + c)), frames[k]), frames[k]));
        for (int k = c + 1; k <= std::min(n - 1, c + h) && haveStep[k - 1]; ++k)
            around.push_back(deformFrameBack(smoothed(composeMotions(std::vector<MotionField>(step.begin() + c, step.begin() + k)), frames[c]), frames[k]));
        return around;
    };
    if (meanKeys && stepJitter > 0)
        parallelFor(static_cast<int>(reps.size()), [&](int ri) {
            const int c = reps[ri];
            const std::vector<StrokeGraph> around = windowAround(c, p.windowMean.motionScale);
            if (!around.empty()) keys[c] = windowMean(frames[c], around, stepJitter, p.windowMean);
        });
    for (int r : reps) out[r] = keys[r];
    std::vector<double> pairNoise(reps.size(), 0.0);
    // Per inbetween: its interval and the track each of its strokes shows (for the pull's smoothing over time).
    std::vector<int> intervalOf(n, -1);
    std::vector<std::vector<int>> trackOf(n);
    // The composed motion carries every step's registration error; registering the representative
    // frames once more, after it, leaves only one step's.
    auto refinedChain = [&](int ra, int rb) {
        const MotionField chain = composeMotions(std::vector<MotionField>(step.begin() + ra, step.begin() + rb));
        return composeMotions({chain, registerFrames(deformFrame(chain, keys[ra]), keys[rb], p.registration)});
    };
    parallelFor(static_cast<int>(reps.size()) - 1, [&](int r) {
        const int ra = reps[r], rb = reps[r + 1];
        if (rb - ra < 2) return;
        auto pins = p.pins.find(ra);
        const InbetweenPair pair =
            chained(ra, rb) ? prepareInbetween(keys[ra], keys[rb], refinedChain(ra, rb), p.inbetween)
                            : prepareInbetween(keys[ra], keys[rb], p.registration, pins == p.pins.end() ? std::vector<Pin>{} : pins->second, p.inbetween);
        std::vector<double> t(rb - ra - 1);
        for (int k = ra + 1; k < rb; ++k) {
            const double uniform = static_cast<double>(k - ra) / (rb - ra);
            t[k - ra - 1] = !p.timing.empty() ? p.timing[k] : p.fitTiming && !p.inbetween.literal ? fitTime(pair, frames[k]) : uniform;
        }
        if (p.timing.empty() && p.fitTiming && !p.inbetween.literal) {
            // One curve per interval, t(u) = u + c·u(1 − u) (monotonic for |c| < 1), fit to the frames'
            // own t by least squares: the input's ease in or out without the noise of single fits.
            double num = 0, den = 0;
            for (int k = ra + 1; k < rb; ++k) {
                const double u = static_cast<double>(k - ra) / (rb - ra), b = u * (1 - u);
                num += (t[k - ra - 1] - u) * b;
                den += b * b;
            }
            const double c = den > 0 ? std::clamp(num / den, -0.9, 0.9) : 0.0;
            for (int k = ra + 1; k < rb; ++k) {
                const double u = static_cast<double>(k - ra) / (rb - ra);
                t[k - ra - 1] = u + c * u * (1 - u);
            }
        }
        const bool alongPath = chained(ra, rb) && p.followRegisteredPath;
        const double W = std::max(pair.first.canvasWidth, pair.second.canvasWidth), H = std::max(pair.first.canvasHeight, pair.second.canvasHeight);
        const std::vector<Vec2> bulges = alongPath ? pathBulges(pair.tracks, &step[ra], rb - ra, t) : std::vector<Vec2>{};
        for (int k = ra + 1; k < rb; ++k) {
            const double tk = std::clamp(t[k - ra - 1], 0.0, 1.0);
            out[k] = alongPath ? trackFrame(pair.tracks, tk, W, H, &bulges) : createInbetween(pair, tk);
            intervalOf[k] = static_cast<int>(r);
            if (!pair.literal) trackOf[k] = shownTracks(pair.tracks, tk);
        }
        pairNoise[r] = pair.literal ? 0.0 : pair.tracks.noise;
    });
    if (jitter) {
        // Registered frames differ by their sketches' noise alone (the motion removed): consecutive
        // pairs where the intervals are chained, else the representative pairs.
        constexpr double registeredMedianPerJitter = 0.41;  // fit on bench_denoise's development drawings
        *jitter = stepJitter > 0 ? stepJitter : medianOf(pairNoise) / registeredMedianPerJitter;
    }
    if (meanKeys && p.inbetweenPull > 0 && stepJitter > 0) {
        WindowMeanParams pull = p.windowMean;
        // Smoothed over time (inbetween_pull.h): each frame's full correction, then their average per track.
        pull.strength = p.pullSmoothing > 0 ? 1.0 : p.inbetweenPull;
        // Every inbetween pulled onto the mode of its own window's ink (the input frames around it moved
        // onto it): where the spiral and the timing leave it off the drawing's path, by what the window's
        // sketches agree on; its strokes (the representatives') and their coherence are kept.
        std::vector<StrokeGraph> refined(out);
        parallelFor(n, [&](int c) {
            if (std::binary_search(reps.begin(), reps.end(), c)) return;
            std::vector<StrokeGraph> around = windowAround(c, p.pullMotionScale);
            around.push_back(frames[c]);
            refined[c] = windowMean(out[c], around, stepJitter, pull, false);
        });
        out = p.pullSmoothing > 0 ? pullOverTime(out, refined, trackOf, intervalOf, p.inbetweenPull, p.pullSmoothing) : std::move(refined);
    }
    reportProgress(progress, 1.0, "noise-free sequence");
    return out;
}

std::vector<StrokeGraph> reduceNoise(const std::vector<StrokeGraph>& frames, const std::vector<StrokeGraph>& nf, const std::vector<double>& levels,
                                     const LevelParams& params, LevelReport* report, const ProgressFn& progress)
{
    const int n = static_cast<int>(frames.size());
    if (static_cast<int>(nf.size()) != n || static_cast<int>(levels.size()) != n) throw Error("reduceNoise: frames, noise-free frames and levels differ in number");
    LevelReport rep;
    rep.jitter = params.jitter > 0 ? params.jitter : estimateJitter(frames, nf);
    rep.band = params.noiseBand > 0 ? params.noiseBand : params.bandPerJitter * rep.jitter * (1 - params.jitterSpread);
    rep.levelUsed.assign(n, 0.0);
    rep.inkDistance.assign(n, 0.0);
    rep.pulledVertices.assign(n, 0);
    std::vector<StrokeGraph> out(n);
    parallelFor(n, [&](int k) {
        double L = std::clamp(levels[k], 0.0, 1.0);
        std::optional<InbetweenPair> pair;  // input → noise-free, registered only when needed
        const bool representative = sameStrokes(frames[k], nf[k]);
        auto build = [&](double level) {
            if (level <= 0 || representative) return frames[k];  // the input, exactly
            if (level >= 1) return nf[k];      // the noise-free frame, exactly
            if (!pair) pair = prepareInbetween(frames[k], nf[k], params.registration, {}, params.inbetween);
            if (pair->literal) return createInbetween(*pair, level);
            return levelFrame(pair->tracks, level, params.blend, std::max(frames[k].canvasWidth, nf[k].canvasWidth),
                              std::max(frames[k].canvasHeight, nf[k].canvasHeight));
        };
        out[k] = build(L);
        // The guard. Isolated vertices outside the band are pulled in; a frame with many is rebuilt at a
        // lower level — the level that would bring its vertices inside if distances shrank with it, then
        // lower — down to the input itself, which is always inside.
        auto tooFar = [&](const StrokeGraph& g) { return L > 0 && farShare(g, frames[k], rep.band) > params.maxPulledShare; };
        for (int attempt = 0; params.guard && tooFar(out[k]); ++attempt) {
            L = attempt < 4 ? L * std::clamp(0.9 * rep.band / farthestFromInk(out[k], frames[k]), 0.25, 0.75) : 0.0;
            if (L < 0.05) L = 0;
            out[k] = build(L);
        }
        if (params.guard && L > 0) rep.pulledVertices[k] = pullIntoBand(out[k], frames[k], rep.band);
        rep.levelUsed[k] = L;
        rep.inkDistance[k] = L > 0 ? farthestFromInk(out[k], frames[k]) : 0.0;
    });
    for (int k = 0; k < n; ++k)
        if (rep.levelUsed[k] < std::clamp(levels[k], 0.0, 1.0)) rep.guarded.push_back(k);
    if (report) *report = rep;
    reportProgress(progress, 1.0, "noise level");
    return out;
}

std::vector<StrokeGraph> reduceNoise(const std::vector<StrokeGraph>& frames, const std::vector<StrokeGraph>& nf, const std::vector<double>& levels,
                                     const RegistrationParams& params, const ProgressFn& progress)
{
    LevelParams lp;
    lp.registration = params;
    return reduceNoise(frames, nf, levels, lp, nullptr, progress);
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
