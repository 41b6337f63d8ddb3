// bench_denoise families — issue 15's sequences, every one reported (manuals/denoising.md).
//
// Drawings: tabler icons with 3–8 strokes, two or more of them closed outlines, 10× on a 512 px
// canvas; every other one is development data (parameters were fit there), the rest is reported as
// held out. Motions: a smooth (eased) rotation + translation over the sequence, "turn" 0.6 rad and
// (80, 30) px, "large" 1.2 rad and (160, 60) px. Every frame re-sketched with roughResketch: 2–3 passes
// per line, 1–3 pieces cut at random, loops started anywhere, neighbouring lines merged now and then,
// a time per vertex; offsets σ = 1.2 px (the sketch jitter), wobble 0.35 px.
// flicker  = mean over consecutive frames of chamfer(frame i moved by the true motion to i+1, frame i+1)
// fidelity = mean over frames of chamfer(frame i, the clean drawing at that time)
// far      = the farthest output vertex from its input frame's ink, over the sequence, in σ
#include "denoise_metrics.h"

#include "toonalgo/core/arc_length.h"
#include "toonalgo/core/build_nodes.h"
#include "toonalgo/core/resample.h"
#include "toonalgo/core/spatial_index.h"
#include "toonalgo/core/transform.h"
#include "toonalgo/denoise/resketch.h"
#include "toonalgo/denoise/temporal_noise.h"
#include "toonalgo/io/graph_file.h"
#include "toonalgo/render/render.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>

using namespace toonalgo;
using namespace toonalgo::bench;
namespace fs = std::filesystem;

namespace {

constexpr double kJitter = 1.2;  // px: roughResketch's offset σ

struct Rigid {
    double angle = 0;
    Vec2 shift{0, 0}, centre{180, 180};
    // Position at τ ∈ [0, 1] of a clean point, eased in and out.
    Vec2 at(const Vec2& p, double tau) const
    {
        const double s = tau * tau * (3 - 2 * tau);
        return centre + Eigen::Rotation2Dd(angle * s) * (p - centre) + s * shift;
    }
    Vec2 back(const Vec2& q, double tau) const
    {
        const double s = tau * tau * (3 - 2 * tau);
        return centre + Eigen::Rotation2Dd(-angle * s) * (q - centre - s * shift);
    }
};

struct Measure {
    double flicker = 0, fidelity = 0, far = 0, strokes = 0, maxStrokes = 0;
};

Measure measure(const std::vector<StrokeGraph>& out, const std::vector<StrokeGraph>& input, const std::vector<StrokeGraph>& clean,
                const Rigid& motion, const std::vector<double>& tau)
{
    Measure m;
    const int n = static_cast<int>(out.size());
    for (int i = 0; i < n; ++i) {
        m.fidelity += chamfer(out[i], clean[i]) / n;
        m.far = std::max(m.far, farthestFromInk(out[i], input[i]) / kJitter);
        m.strokes += static_cast<double>(out[i].strokeCount()) / n;
        m.maxStrokes = std::max(m.maxStrokes, static_cast<double>(out[i].strokeCount()));
        if (i + 1 < n) {
            const StrokeGraph moved = moveGraph(out[i], [&](const Vec2& q) { return motion.at(motion.back(q, tau[i]), tau[i + 1]); });
            m.flicker += chamfer(moved, out[i + 1]) / (n - 1);
        }
    }
    return m;
}

// Tabler draws circles and outlines as paths that end where they start: those are closed outlines.
StrokeGraph withClosedOutlines(const StrokeGraph& g)
{
    std::vector<Stroke> strokes;
    for (Stroke s : g.strokes()) {
        if (!s.closed && s.size() > 3 && (s.points.front() - s.points.back()).norm() < 1e-3 * (1 + strokeLength(s))) {
            s.points.pop_back();
            s.width.pop_back();
            s.time.clear();
            s.pressure.clear();
            s.closed = true;
        }
        strokes.push_back(std::move(s));
    }
    return graphFromStrokes(std::move(strokes), g.canvasWidth, g.canvasHeight, 1e-9);
}

std::vector<fs::path> familyIcons(const std::string& dir, double pickOffset)
{
    std::vector<fs::path> all;
    for (const auto& e : fs::directory_iterator(dir))
        if (e.path().extension() == ".svg") all.push_back(e.path());
    std::sort(all.begin(), all.end());
    std::vector<fs::path> fit;
    for (const fs::path& p : all) {
        try {
            const StrokeGraph g = withClosedOutlines(loadGraph(p.string()));
            int closed = 0;
            for (const Stroke& s : g.strokes()) closed += s.closed;
            if (g.strokeCount() >= 3 && g.strokeCount() <= 8 && closed >= 2) fit.push_back(p);
        } catch (...) {
        }
    }
    std::vector<fs::path> chosen;  // 12 spread over the alphabet
    for (int k = 0; k < 12 && !fit.empty(); ++k)
        chosen.push_back(fit[std::min(fit.size() - 1, (k * fit.size()) / 12 + static_cast<size_t>(pickOffset * fit.size() / 12))]);
    return chosen;
}

}  // namespace

// Whether v moves monotonically from its first value to its last (ties allowed; a step back of at most
// `tolerance` too).
bool monotonic(const std::vector<double>& v, double tolerance = 0)
{
    const double sign = v.back() >= v.front() ? 1.0 : -1.0;
    for (size_t k = 1; k < v.size(); ++k)
        if (sign * (v[k] - v[k - 1]) < -tolerance) return false;
    return true;
}

// Mean distance (px) of 1-px samples of `from`'s stroke (all strokes when stroke < 0) to `to`'s ink.
double directed(const StrokeGraph& from, const StrokeGraph& to, int stroke = -1)
{
    const StrokeIndex ink(to);
    double sum = 0;
    long n = 0;
    for (int s = 0; s < from.strokeCount(); ++s)
        if (stroke < 0 || s == stroke)
            for (const Vec2& p : resampleSpacing(from.stroke(s), 1.0).points) sum += ink.nearest(p).distance, ++n;
    return n ? sum / n : 0.0;
}

std::vector<int> reps(int n, const NoiseParams& p) { return representativeFrames(n, p); }

// Where fidelity at L = 1 is worse than at .75: per frame, both directions of the chamfer (the output's
// samples to the clean drawing: off the line; the clean drawing's to the output: not covered), and for
// the frames that lost most, the noise-free strokes farthest from the clean drawing.
void diagnoseLevels(const std::vector<StrokeGraph>& frames, const std::vector<StrokeGraph>& nf, const std::vector<StrokeGraph>& clean,
                    const LevelParams& lp, const std::vector<int>& representatives)
{
    const int n = static_cast<int>(frames.size());
    const auto at75 = reduceNoise(frames, nf, std::vector<double>(n, 0.75), lp);
    const auto at1 = reduceNoise(frames, nf, std::vector<double>(n, 1.0), lp);
    std::vector<std::pair<double, int>> loss;
    double offSum[3] = {0, 0, 0}, coverSum[3] = {0, 0, 0};
    std::printf("    diagnose: frame (r = representative): off-line / uncovered at L = 0, .75, 1 (px)\n");
    for (int f = 0; f < n; ++f) {
        const StrokeGraph* seq[3] = {&frames[f], &at75[f], &at1[f]};
        double off[3], cover[3];
        for (int k = 0; k < 3; ++k) {
            off[k] = directed(*seq[k], clean[f]);
            cover[k] = directed(clean[f], *seq[k]);
            offSum[k] += off[k] / n;
            coverSum[k] += cover[k] / n;
        }
        const double d = 0.5 * (off[2] + cover[2]) - 0.5 * (off[1] + cover[1]);
        loss.push_back({d, f});
        std::printf("      %2d%s %.3f / %.3f  %.3f / %.3f  %.3f / %.3f  (1 − .75: %+.3f)\n", f,
                    std::binary_search(representatives.begin(), representatives.end(), f) ? "r" : " ", off[0], cover[0], off[1], cover[1], off[2],
                    cover[2], d);
    }
    std::printf("    diagnose: mean off-line / uncovered: input %.3f / %.3f, L = .75 %.3f / %.3f, L = 1 %.3f / %.3f\n", offSum[0], coverSum[0],
                offSum[1], coverSum[1], offSum[2], coverSum[2]);
    std::sort(loss.rbegin(), loss.rend());
    for (int k = 0; k < 3 && k < n; ++k) {
        const int f = loss[k].second;
        std::printf("    diagnose: frame %d, noise-free strokes off the line (px, vertices):", f);
        std::vector<std::pair<double, int>> worst;
        for (int s = 0; s < nf[f].strokeCount(); ++s) worst.push_back({directed(nf[f], clean[f], s), s});
        std::sort(worst.rbegin(), worst.rend());
        for (int j = 0; j < 6 && j < static_cast<int>(worst.size()); ++j) {
            const Stroke& st = nf[f].stroke(worst[j].second);
            const Vec2 mid = st.points[st.size() / 2];
            // Which line of the clean drawing it sketches (the clean stroke nearest its middle) and how long that is.
            const NearestHit near = StrokeIndex(clean[f]).nearest(mid);
            std::printf(" s%d %.2f (%d v, %.0f px, on clean stroke %d of %.0f px)", worst[j].second, worst[j].first, st.size(), strokeLength(st),
                        near.stroke, near.stroke >= 0 ? strokeLength(clean[f].stroke(near.stroke)) : 0.0);
        }
        std::printf("\n    diagnose: frame %d, clean strokes uncovered at L = .75 → 1 (px):", f);
        for (int c = 0; c < clean[f].strokeCount(); ++c)
            std::printf(" c%d %.2f → %.2f", c, directed(clean[f], at75[f], c), directed(clean[f], at1[f], c));
        std::printf("\n");
    }
}

int runDenoiseFamilies(const std::string& dir, const FamilyOptions& fo)
{
    const int frameCount = fo.frames;
    NoiseParams oursParams;
    oursParams.followRegisteredPath = !fo.spiralPlacement;
    oursParams.meanRepresentatives = !fo.seedKeys;
    oursParams.windowMean = fo.windowMean;
    oursParams.inbetweenPull = fo.inbetweenPull;
    oursParams.pullSmoothing = fo.pullSmoothing;
    oursParams.pullMotionScale = fo.pullMotionScale;
    std::vector<fs::path> icons = familyIcons(dir, fo.pickOffset);
    if (!fo.icons.empty()) {
        // Named drawings, every one development data (so each is run, with seeds from --seed-base).
        icons.clear();
        for (const std::string& name : fo.icons) icons.push_back(fs::path(dir) / (name + ".svg")), icons.push_back({});
    }
    if (fo.maxIcons > 0 && static_cast<int>(icons.size()) > fo.maxIcons) icons.resize(fo.maxIcons);
    const std::map<std::string, Rigid> motions = {{"turn", {0.6, Vec2(80, 30)}}, {"large", {1.2, Vec2(160, 60)}}};
    const std::vector<double> levels = {0.25, 0.5, 0.75, 1.0};
    std::printf("%d-frame sequences, 512 px canvas, rough re-sketching (σ = %.1f px), window 7, %s levels (crossing %.2f, %.0f px); flicker / "
                "fidelity in px, far in σ (every level)\n",
                frameCount, kJitter, fo.blend.mode == LevelBlend::uniform ? "uniform" : "staggered", fo.blend.crossing, fo.blend.wavelength);
    std::printf("%-24s %-6s %-5s | %-13s | %-13s | %-13s | %-18s | %-17s | %-17s | mono | far  | strokes in/out(max) | guarded\n", "drawing", "motion",
                "set", "input", "baseline", "literal L=1", "ours L=1", "flicker .25 .5 .75", "fidelity .25 .5 .75");
    std::map<std::string, std::vector<Measure>> all;
    int index = 0, worstSeq = -1, notMonotonic = 0, notStrict = 0;
    double worstRatio = -1;
    unsigned seed = fo.seedBase;
    std::vector<std::vector<StrokeGraph>> worstRows;
    for (const fs::path& icon : icons) {
        const bool dev = index++ % 2 == 0;
        if (icon.empty()) continue;  // --icons: the held-out place beside each named drawing
        if ((fo.split == "dev" && !dev) || (fo.split == "test" && dev)) { seed += 100; continue; }
        if (!fo.only.empty() && icon.stem().string() != fo.only) { seed += 2 * frameCount; continue; }
        StrokeGraph drawing = withClosedOutlines(loadGraph(icon.string()));
        transformGraph(drawing, Eigen::Affine2d(Eigen::Translation2d(60, 60) * Eigen::Scaling(10.0)));
        drawing.canvasWidth = drawing.canvasHeight = 512;
        for (int i = 0; i < drawing.strokeCount(); ++i)
            for (double& w : drawing.stroke(i).width) w = 2.5;
        for (const auto& [name, motion] : motions) {
            if (!fo.motion.empty() && name != fo.motion) { seed += frameCount; continue; }
            std::vector<StrokeGraph> frames, clean;
            std::vector<double> tau;
            for (int f = 0; f < frameCount; ++f) {
                tau.push_back(static_cast<double>(f) / (frameCount - 1));
                clean.push_back(moveGraph(drawing, [&](const Vec2& p) { return motion.at(p, tau.back()); }));
                frames.push_back(resketch(clean.back(), roughResketch(seed++)));
            }
            auto score = [&](const std::vector<StrokeGraph>& out) { return measure(out, frames, clean, motion, tau); };
            const Measure in = score(frames), base = fo.quick ? Measure{} : score(neighbourhoodAverage(frames));
            NoiseParams literal;
            literal.inbetween.literal = true;
            const std::vector<StrokeGraph> nfLiteral = fo.quick ? frames : noiseFree(frames, literal);
            const Measure lit = fo.quick ? Measure{} : score(nfLiteral);
            LevelParams lp;
            lp.blend = fo.blend;
            const std::vector<StrokeGraph> nf = noiseFree(frames, oursParams, {}, &lp.jitter);
            std::vector<Measure> ours;
            LevelReport report;
            std::vector<StrokeGraph> one;
            size_t guardedAtAnyLevel = 0;
            for (double L : levels) {
                LevelReport r;
                auto out = reduceNoise(frames, nf, std::vector<double>(frames.size(), L), lp, &r);
                ours.push_back(score(out));
                guardedAtAnyLevel = std::max(guardedAtAnyLevel, r.guarded.size());
                if (L == 1.0) { report = r; one = std::move(out); }
            }
            if (fo.why) {
                // Where the noise-free sequence's own error is: its representative frames against the others.
                const std::vector<int> reps = representativeFrames(frameCount, oursParams);
                double repFid = 0, midFid = 0;
                for (int f = 0; f < frameCount; ++f) (std::count(reps.begin(), reps.end(), f) ? repFid : midFid) += chamfer(nf[f], clean[f]);
                std::printf("    why noise-free fidelity: representative frames %.3f px, the others %.3f px; each representative (input → ours):",
                            repFid / reps.size(), midFid / (frameCount - reps.size()));
                for (int r : reps) std::printf(" %d: %.2f → %.2f", r, chamfer(frames[r], clean[r]), chamfer(nf[r], clean[r]));
                std::printf("\n");
                // The farthest vertex at L = 1 from its input frame's ink, with the guard and without it.
                LevelParams unguarded = lp;
                unguarded.guard = false;
                const std::vector<StrokeGraph> raw = reduceNoise(frames, nf, std::vector<double>(frames.size(), 1.0), unguarded);
                for (const auto& [label, seq] : {std::pair<const char*, const std::vector<StrokeGraph>*>("guarded", &one), {"unguarded", &raw}}) {
                    double worst = 0;
                    int wf = -1, ws = -1, wv = -1;
                    for (int f = 0; f < frameCount; ++f) {
                        const StrokeIndex ink(frames[f]);
                        for (int si = 0; si < (*seq)[f].strokeCount(); ++si)
                            for (int v = 0; v < (*seq)[f].stroke(si).size(); ++v) {
                                const double d = ink.nearest((*seq)[f].stroke(si).points[v]).distance;
                                if (d > worst) { worst = d; wf = f; ws = si; wv = v; }
                            }
                    }
                    if (wf < 0) continue;
                    const Stroke& s = (*seq)[wf].stroke(ws);
                    std::printf("    why %s: %.2f σ (band %.2f σ) at frame %d stroke %d vertex %d of %d%s, level used %.2f, %d pulled; clean drawing %.2f px away\n",
                                label, worst / kJitter, report.band / kJitter, wf, ws, wv, s.size(), s.closed ? " (closed)" : "",
                                report.levelUsed[wf], report.pulledVertices[wf], StrokeIndex(clean[wf]).nearest(s.points[wv]).distance);
                }
            }
            if (fo.diagnose) diagnoseLevels(frames, nf, clean, lp, reps(frameCount, oursParams));
            Measure o = ours.back();
            std::vector<double> flickers = {in.flicker}, fidelities = {in.fidelity};
            for (const Measure& m : ours) {
                flickers.push_back(m.flicker);
                fidelities.push_back(m.fidelity);
                o.far = std::max(o.far, m.far);
            }
            // Fidelity may step back by 1 % of the input's (the measure's own spread between seeds is larger).
            const bool strict = monotonic(flickers) && monotonic(fidelities);
            const bool mono = monotonic(flickers) && monotonic(fidelities, 0.01 * in.fidelity);
            notMonotonic += !mono;
            notStrict += !strict;
            std::printf("%-24s %-6s %-5s | %5.2f / %5.2f | %5.2f / %5.2f | %5.2f / %5.2f | %5.2f / %5.2f %s | %5.3f %5.3f %5.3f | %5.3f %5.3f %5.3f | %s | %4.2f | %4.1f / "
                        "%4.1f (%2.0f)    | %zu (band %.2f px)\n",
                        icon.stem().string().c_str(), name.c_str(), dev ? "dev" : "test", in.flicker, in.fidelity, base.flicker, base.fidelity,
                        lit.flicker, lit.fidelity, o.flicker, o.fidelity,
                        o.flicker <= 0.5 * in.flicker && o.fidelity <= 1.2 * in.fidelity ? "ok  " : "MISS", ours[0].flicker, ours[1].flicker,
                        ours[2].flicker, ours[0].fidelity, ours[1].fidelity, ours[2].fidelity, strict ? "ok  " : mono ? "1%  " : "MISS", o.far, in.strokes,
                        o.strokes, o.maxStrokes, guardedAtAnyLevel, report.band);
            std::fflush(stdout);
            all["input"].push_back(in);
            all["baseline"].push_back(base);
            all["literal"].push_back(lit);
            for (size_t l = 0; l < levels.size(); ++l) all["ours " + std::to_string(l)].push_back(ours[l]);
            const double ratio = o.flicker / in.flicker;
            if (ratio > worstRatio) {
                worstRatio = ratio;
                worstSeq = static_cast<int>(all["input"].size()) - 1;
                worstRows = {frames, one, nfLiteral};
            }
        }
    }
    auto summary = [&](const std::string& key, const char* label) {
        const auto& v = all[key];
        if (v.empty()) return;
        Measure mean, worst;
        for (const Measure& m : v) {
            mean.flicker += m.flicker / v.size();
            mean.fidelity += m.fidelity / v.size();
            mean.far += m.far / v.size();
            worst.flicker = std::max(worst.flicker, m.flicker);
            worst.fidelity = std::max(worst.fidelity, m.fidelity);
            worst.far = std::max(worst.far, m.far);
        }
        std::printf("  %-16s mean flicker %.3f fidelity %.3f far %.2f σ | worst flicker %.3f fidelity %.3f far %.2f σ\n", label, mean.flicker,
                    mean.fidelity, mean.far, worst.flicker, worst.fidelity, worst.far);
    };
    std::printf("over %zu sequences (%s), %d not monotonic in the level within 1 %% of the input's fidelity (%d strictly):\n", all["input"].size(),
                fo.split.c_str(), notMonotonic, notStrict);
    summary("input", "input");
    if (!fo.quick) {
        summary("baseline", "baseline");
        summary("literal", "literal L=1");
    }
    for (size_t l = 0; l < levels.size(); ++l) summary("ours " + std::to_string(l), ("ours L=" + std::to_string(levels[l]).substr(0, 4)).c_str());
    const std::string& pictures = fo.pictures;
    if (!pictures.empty() && worstSeq >= 0) {
        // The sequence where ours gains least: input, ours and the literal preset, frames 7–14.
        fs::create_directories(pictures);
        RenderOptions opt;
        opt.scale = 0.375;
        std::vector<Raster> tiles;
        std::vector<std::string> captions;
        const char* rows[] = {"in", "ours", "literal"};
        for (int r = 0; r < 3; ++r)
            for (int f = 7; f < std::min(frameCount, 15); ++f) {
                tiles.push_back(renderGraph(worstRows[r][f], opt));
                captions.push_back(std::string(rows[r]) + " " + std::to_string(f));
            }
        writePng((fs::path(pictures) / "denoise_families_worst.png").string(), contactSheet(tiles, captions, std::min(frameCount, 15) - 7));
    }
    return 0;
}
