// bench_denoise — temporal noise control against a ground truth by construction (issue 6; figures in
// manuals/denoising.md).
//
//   bench_denoise quality ICON_DIR [--max N] [--frames F]
//       clean icons moved by a known smooth motion (rigid, bending, stretching), every frame re-sketched
//       with fresh noise; flicker and fidelity of the input, the neighbourhood-averaging baseline and ours
//       at L = 0.25 … 1 (uniform sampling w = 7, and keyframes), plus the registration's end-point error.
//   bench_denoise families ICON_DIR [--frames F] [--split dev|test|all] [--pictures DIR] [--quick] [--only NAME]
//                 [--blend uniform|staggered] [--crossing X] [--wavelength PX] [--seed-keys] [--mean-inbetweens X]
//                 [--pull-smoothing FRAMES] [--pick-offset X] [--seed-base N] [--icons A,B,…] [--motion turn|large] [--diagnose]
//       (--icons: those drawings, all as dev data; --diagnose: per frame, where L = 1 is worse than .75)
//       (--pick-offset 0 --seed-base 9001: the fifth session's fresh held-out drawings and noise, used
//       for no choice; the defaults 0.5 and 1 are the sets sessions 1–4 ran)
//       issue 15's sequences: drawings with closed outlines, re-sketched roughly (2–3 passes, broken and
//       merged strokes changing per frame, loops started anywhere), larger motions; every sequence
//       reported (bench/denoise_families.cpp).
//   bench_denoise speed ICON_DIR
//       a 1024×1024 canvas with ~300 strokes per frame: registration + correspondence per frame pair
//
// flicker  = mean over consecutive output frames of chamfer(frame i moved by the true motion, frame i+1)
// fidelity = mean over frames of chamfer(frame i, the clean drawing at that time)
// chamfer(A, B) = mean of both directed mean distances between 1-px samples and the other's strokes.
#include "toonalgo/core/arc_length.h"
#include "toonalgo/core/build_nodes.h"
#include "toonalgo/core/resample.h"
#include "toonalgo/core/spatial_index.h"
#include "toonalgo/core/transform.h"
#include "toonalgo/denoise/resketch.h"
#include "toonalgo/denoise/temporal_noise.h"
#include "toonalgo/io/graph_file.h"

#include "denoise_metrics.h"

#include <algorithm>
#include <chrono>
#include <ctime>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <map>
#include <thread>

using namespace toonalgo;
using namespace toonalgo::bench;
namespace fs = std::filesystem;

namespace {

struct Sequence {
    std::vector<StrokeGraph> frames, clean;
    std::vector<double> tau;
    Motion motion;
};

Sequence makeSequence(const StrokeGraph& icon, const Motion& motion, int frameCount, unsigned seed)
{
    Sequence s;
    s.motion = motion;
    for (int f = 0; f < frameCount; ++f) {
        const double tau = static_cast<double>(f) / (frameCount - 1);
        s.tau.push_back(tau);
        StrokeGraph c = moveGraph(icon, [&](const Vec2& p) { return motion(p, tau); });
        s.clean.push_back(c);
        ResketchParams rp;
        rp.seed = seed * 1000 + f;
        s.frames.push_back(resketch(c, rp));
    }
    return s;
}

struct Score {
    double flicker = 0, fidelity = 0;
    int n = 0;
};

void score(const Sequence& seq, const std::vector<StrokeGraph>& out, Score& sc)
{
    double flick = 0, fid = 0;
    for (size_t i = 0; i < out.size(); ++i) {
        fid += chamfer(out[i], seq.clean[i]);
        if (i + 1 < out.size()) {
            const StrokeGraph moved = moveGraph(out[i], [&](const Vec2& q) { return seq.motion(inverse(seq.motion, q, seq.tau[i]), seq.tau[i + 1]); });
            flick += chamfer(moved, out[i + 1]);
        }
    }
    sc.flicker += flick / (out.size() - 1);
    sc.fidelity += fid / out.size();
    ++sc.n;
}

StrokeGraph loadIcon(const fs::path& f)
{
    StrokeGraph g = loadGraph(f.string());
    transformGraph(g, Eigen::Affine2d(Eigen::Translation2d(40, 40) * Eigen::Scaling(10.0)));
    g.canvasWidth = g.canvasHeight = 400;
    for (int i = 0; i < g.strokeCount(); ++i)
        for (double& w : g.stroke(i).width) w = 2.5;
    return g;
}

std::vector<fs::path> icons(const std::string& dir, int max)
{
    std::vector<fs::path> out;
    for (const auto& e : fs::directory_iterator(dir))
        if (e.path().extension() == ".svg") out.push_back(e.path());
    std::sort(out.begin(), out.end());
    std::vector<fs::path> chosen;
    for (const fs::path& p : out) {  // icons with a few strokes
        try {
            if (loadGraph(p.string()).strokeCount() >= 3) chosen.push_back(p);
        } catch (...) {
        }
        if (static_cast<int>(chosen.size()) >= max) break;
    }
    return chosen;
}

int quality(const std::string& dir, int max, int frameCount)
{
    const Vec2 c(160, 160);
    const std::map<std::string, Motion> motions = {
        {"rigid", [c](const Vec2& p, double t) { return Vec2(c + Eigen::Rotation2Dd(0.5 * t) * (p - c) + Vec2(60 * t, 20 * t)); }},
        {"bending", [c](const Vec2& p, double t) { return Vec2(c + Eigen::Rotation2Dd(0.6 * t * (p.x() - c.x()) / 240) * (p - c)); }},
        {"stretching", [c](const Vec2& p, double t) { return Vec2(c.x() + (1 + 0.4 * t) * (p.x() - c.x()), p.y()); }},
    };
    std::map<std::string, Score> scores;
    double epe = 0;
    long epeN = 0;
    unsigned seed = 1;
    for (const fs::path& f : icons(dir, max)) {
        const StrokeGraph icon = loadIcon(f);
        for (const auto& [name, motion] : motions) {
            const Sequence seq = makeSequence(icon, motion, frameCount, seed++);
            score(seq, seq.frames, scores["input"]);
            score(seq, neighbourhoodAverage(seq.frames), scores["neighbourhood averaging"]);
            for (int mode = 0; mode < 2; ++mode) {
                NoiseParams np;
                np.window = 7;
                if (mode == 1) np.keys = {0, frameCount / 3, 2 * frameCount / 3, frameCount - 1};
                const std::vector<StrokeGraph> nf = noiseFree(seq.frames, np);
                for (double L : {0.25, 0.5, 0.75, 1.0}) {
                    const auto out = reduceNoise(seq.frames, nf, std::vector<double>(seq.frames.size(), L));
                    char key[64];
                    std::snprintf(key, sizeof key, "ours, %s, L = %.2f", mode ? "4 keyframes" : "uniform w = 7", L);
                    score(seq, out, scores[key]);
                }
            }
            // Registration accuracy between consecutive input frames.
            for (size_t i = 0; i + 1 < seq.frames.size(); i += 4) {
                const MotionField m = registerFrames(seq.frames[i], seq.frames[i + 1]);
                for (const Stroke& s : seq.clean[i].strokes())
                    for (const Vec2& q : s.points) {
                        const Vec2 truth = seq.motion(inverse(seq.motion, q, seq.tau[i]), seq.tau[i + 1]);
                        epe += (q + m.at(q) - truth).norm();
                        ++epeN;
                    }
            }
            std::fprintf(stderr, ".");
        }
    }
    std::fprintf(stderr, "\n");
    std::printf("%d-frame sequences (rigid, bending, stretching of %d icons, 400 px canvas):\n", frameCount, max);
    for (const auto& [name, s] : scores)
        std::printf("  %-34s flicker %.3f px   fidelity %.3f px\n", name.c_str(), s.flicker / s.n, s.fidelity / s.n);
    std::printf("registration, consecutive input frames: mean end-point error %.3f px\n", epe / std::max(1L, epeN));
    return 0;
}

int speed(const std::string& dir)
{
    // ~300 strokes on a 1024×1024 canvas: a grid of re-sketched icons.
    std::vector<Stroke> strokes;
    int k = 0;
    for (const fs::path& f : icons(dir, 60)) {
        StrokeGraph g = loadGraph(f.string());
        transformGraph(g, Eigen::Affine2d(Eigen::Translation2d(20 + 120 * (k % 8), 20 + 120 * (k / 8)) * Eigen::Scaling(4.0)));
        for (const Stroke& s : g.strokes()) strokes.push_back(s);
        if (++k == 64 || strokes.size() >= 150) break;
    }
    StrokeGraph clean = graphFromStrokes(strokes, 1024, 1024, 1e-9);
    ResketchParams rp;
    const StrokeGraph f1 = resketch(clean, rp);
    rp.seed = 2;
    const StrokeGraph f2 = resketch(moveGraph(clean, [](const Vec2& p) { return Vec2(p + Vec2(5, 3)); }), rp);
    // One core: CPU time of this process (the pair runs on one thread), minimum of five runs, with wall time.
    auto cpuMs = [] {
        timespec ts{};
        clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
        return ts.tv_sec * 1e3 + ts.tv_nsec / 1e6;
    };
    auto ms = [](auto d) { return std::chrono::duration<double, std::milli>(d).count(); };
    double bestCpu = 1e18, bestWall = 1e18, bestMidCpu = 1e18;
    InbetweenPair pair;
    for (int run = 0; run < 5; ++run) {
        const double c0 = cpuMs();
        const auto t0 = std::chrono::steady_clock::now();
        pair = prepareInbetween(f1, f2);
        const auto t1 = std::chrono::steady_clock::now();
        const double c1 = cpuMs();
        const StrokeGraph mid = createInbetween(pair, 0.5);
        bestMidCpu = std::min(bestMidCpu, cpuMs() - c1);
        bestCpu = std::min(bestCpu, c1 - c0);
        bestWall = std::min(bestWall, ms(t1 - t0));
    }
    std::printf("1024x1024 canvas, %d and %d strokes: registration + correspondence %.0f ms CPU (%.0f ms wall; %d pairs, %d + %d held),"
                " one inbetween %.0f ms CPU (minimum of 5)\n",
                f1.strokeCount(), f2.strokeCount(), bestCpu, bestWall, pair.tracks.paired, pair.tracks.heldFirst, pair.tracks.heldSecond, bestMidCpu);
    // Both cores across frames: a 9-frame noise-free sequence.
    std::vector<StrokeGraph> frames;
    for (int f = 0; f < 9; ++f) {
        rp.seed = 10 + f;
        frames.push_back(resketch(moveGraph(clean, [f](const Vec2& p) { return Vec2(p + Vec2(2.0 * f, 1.0 * f)); }), rp));
    }
    NoiseParams np;
    np.window = 2;  // 4 frame pairs, run two at a time
    const double c3 = cpuMs();
    const auto t3 = std::chrono::steady_clock::now();
    const auto nf = noiseFree(frames, np);
    const auto t4 = std::chrono::steady_clock::now();
    const double c4 = cpuMs();
    std::printf("noise-free sequence of 9 frames (4 pairs, on %u threads): %.0f ms wall, %.0f ms per pair; %.0f ms CPU (all threads)\n",
                std::thread::hardware_concurrency(), ms(t4 - t3), ms(t4 - t3) / 4, c4 - c3);
    // The same without the window means (the seed's noise-free sequence), for their cost.
    np.meanRepresentatives = false;
    const double c5 = cpuMs();
    const auto seedFrames = noiseFree(frames, np);
    std::printf("  without the window means: %.0f ms CPU (all threads)\n", cpuMs() - c5);
    return 0;
}

}  // namespace

int main(int argc, char** argv)
{
    const std::string mode = argc > 1 ? argv[1] : "";
    int max = 0, frames = 24;
    std::string split = "all", pictures;
    for (int i = 1; i + 1 < argc; ++i) {
        if (std::string(argv[i]) == "--max") max = std::atoi(argv[i + 1]);
        if (std::string(argv[i]) == "--frames") frames = std::atoi(argv[i + 1]);
        if (std::string(argv[i]) == "--split") split = argv[i + 1];
        if (std::string(argv[i]) == "--pictures") pictures = argv[i + 1];
    }
    FamilyOptions fo;
    fo.frames = std::max(3, frames);
    fo.split = split;
    fo.pictures = pictures;
    fo.maxIcons = max;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        fo.spiralPlacement = fo.spiralPlacement || a == "--spiral";
        fo.quick = fo.quick || a == "--quick";
        fo.why = fo.why || a == "--why";
        fo.seedKeys = fo.seedKeys || a == "--seed-keys";
        fo.diagnose = fo.diagnose || a == "--diagnose";
        if (i + 1 >= argc) continue;
        if (a == "--only") fo.only = argv[i + 1];
        if (a == "--motion") fo.motion = argv[i + 1];
        if (a == "--icons")
            for (std::string rest = argv[i + 1]; !rest.empty();) {
                const size_t comma = rest.find(',');
                fo.icons.push_back(rest.substr(0, comma));
                rest = comma == std::string::npos ? "" : rest.substr(comma + 1);
            }
        if (a == "--blend") fo.blend.mode = std::string(argv[i + 1]) == "staggered" ? LevelBlend::staggered : LevelBlend::uniform;
        if (a == "--crossing") fo.blend.crossing = std::atof(argv[i + 1]);
        if (a == "--wavelength") fo.blend.wavelength = std::atof(argv[i + 1]);
        if (a == "--mean-half") fo.windowMean.halfWindow = std::atoi(argv[i + 1]);
        if (a == "--mean-radius") fo.windowMean.radius = std::atof(argv[i + 1]);
        if (a == "--mean-smoothing") fo.windowMean.smoothing = std::atof(argv[i + 1]);
        if (a == "--mean-inbetweens") fo.inbetweenPull = std::atof(argv[i + 1]);
        if (a == "--mean-motion") fo.windowMean.motionScale = std::atof(argv[i + 1]);
        if (a == "--motion-fit") fo.windowMean.acrossInk = std::string(argv[i + 1]) == "across";
        if (a == "--along-share") fo.windowMean.alongInkShare = std::atof(argv[i + 1]);
        if (a == "--pull-smoothing") fo.pullSmoothing = std::atof(argv[i + 1]);
        if (a == "--pull-motion") fo.pullMotionScale = std::atof(argv[i + 1]);
        if (a == "--pick-offset") fo.pickOffset = std::atof(argv[i + 1]);
        if (a == "--seed-base") fo.seedBase = static_cast<unsigned>(std::atol(argv[i + 1]));
    }
    if (mode == "families" && argc > 2) return runDenoiseFamilies(argv[2], fo);
    if (mode == "quality" && argc > 2) return quality(argv[2], max > 0 ? max : 5, std::max(3, frames));
    if (mode == "speed" && argc > 2) return speed(argv[2]);
    std::fprintf(stderr, "usage: bench_denoise quality ICON_DIR [--max N] [--frames F] | families ICON_DIR [--frames F] [--split dev|test|all]"
                         " [--pictures DIR] [--spiral] [--quick] [--only NAME] [--blend uniform|staggered] [--crossing X] [--wavelength PX]"
                         " [--seed-keys] [--mean-half H] [--mean-radius X] [--mean-smoothing PX] [--mean-motion PX] [--mean-inbetweens X]"
                         " [--pull-smoothing FRAMES] [--pick-offset X] [--seed-base N] [--icons A,B] [--motion turn|large] [--diagnose] [--motion-fit across|plain] [--along-share X] [--pull-motion PX] | speed ICON_DIR\n");
    return 2;
}
