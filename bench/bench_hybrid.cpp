// bench_hybrid — the vector–splats hybrid (seed 3.4.1): build and render speed on 1024² drawings, and the
// quality figures of manuals/hybrid.md on held-out procedural drawings (fit seeds 1–3, report seeds 4–9).
//
//   bench_hybrid [--speed] [--quality] [--sweep] [--repeat N]
// Speed: per-process CPU time (CLOCK_PROCESS_CPUTIME_ID) and wall time, median of N runs.
#include "toonalgo/core/transform.h"
#include "toonalgo/hybrid/ewa_render.h"
#include "toonalgo/hybrid/image_metrics.h"
#include "toonalgo/hybrid/centerline_frame.h"
#include "toonalgo/hybrid/textured_drawings.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <functional>
#include <string>
#include <vector>

using namespace toonalgo;

namespace {

double cpuSeconds()
{
    timespec t{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return t.tv_sec + 1e-9 * t.tv_nsec;
}
double wallSeconds()
{
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}
struct Timing {
    double cpu, wall;
};
Timing medianTiming(int repeat, const std::function<void()>& fn)
{
    std::vector<double> cpu, wall;
    for (int r = 0; r < repeat; ++r) {
        const double c0 = cpuSeconds(), w0 = wallSeconds();
        fn();
        cpu.push_back(cpuSeconds() - c0), wall.push_back(wallSeconds() - w0);
    }
    std::sort(cpu.begin(), cpu.end()), std::sort(wall.begin(), wall.end());
    return {cpu[cpu.size() / 2], wall[wall.size() / 2]};
}

const char* mediumName(Medium m)
{
    return m == Medium::Pencil ? "pencil" : m == Medium::Charcoal ? "charcoal" : "brush";
}

void speed(int repeat)
{
    std::printf("speed (median of %d; CPU = process CPU time over all threads)\n", repeat);
    std::printf("%-28s %9s %9s %10s %10s %10s %10s %12s\n", "drawing", "splats", "anchors", "build cpu", "build wall", "render cpu", "render wall",
                "Msplats/s/core");
    for (int strokes : {60, 400}) {
        const StrokeGraph g = clutterScene(1024, strokes, 42);
        const cv::Mat scan = drawTextured(g, Medium::Pencil, 42);
        HybridDrawing d;
        const Timing build = medianTiming(repeat, [&] { d = buildHybrid(scan, g); });
        const std::vector<PlacedSplat> placed = placeSplats(d);
        for (int threads : {1, 2}) {
            EwaRenderParams p;
            p.size = scan.size();
            p.threads = threads;
            const Timing render = medianTiming(repeat, [&] { renderSplats(placed, d.splats.kernel, p); });
            char name[64];
            std::snprintf(name, sizeof name, "1024² %d strokes, %d thr", strokes, threads);
            std::printf("%-28s %9d %9zu %9.0fms %9.0fms %9.0fms %9.0fms %12.2f\n", name, d.splats.size(), d.anchors.size(), 1e3 * build.cpu,
                        1e3 * build.wall, 1e3 * render.cpu, 1e3 * render.wall, placed.size() / render.cpu / 1e6);
        }
        // Deformation (a rigid motion through every stroke's frame) and a 4× zoom.
        StrokeGraph moved = g;
        transformGraph(moved, Eigen::Affine2d(Eigen::Rotation2Dd(0.05)), false);
        std::vector<PlacedSplat> deformed;
        const Timing place = medianTiming(repeat, [&] { deformed = placeSplats(d, moved); });
        std::printf("   deform (line edit of every stroke): cpu %.0f ms, wall %.0f ms\n", 1e3 * place.cpu, 1e3 * place.wall);
    }
}

struct Scores {
    double identity = 0, rigid = 0, blockiness = 0, bendNcc = 0;
};

// The four quality measures of one drawing (see tests/test_hybrid.cpp for the single-case versions).
Scores measure(const StrokeGraph& g, Medium m, std::uint32_t seed, const SplatKernel& kernel)
{
    const cv::Mat scan = drawTextured(g, m, seed);
    HybridBuildParams bp;
    bp.splats.kernel = kernel;
    const HybridDrawing d = buildHybrid(scan, g, bp);
    Scores s;
    const int W = scan.cols, H = scan.rows;
    s.identity = psnr(renderCanvas(placeSplats(d), kernel, W, H), scan, inkBox(scan, 2));
    const Vec2 c(W / 2.0, H / 2.0);
    const Eigen::Affine2d xf = Eigen::Translation2d(c + Vec2(2.3, -1.7)) * Eigen::Rotation2Dd(0.3) * Eigen::Translation2d(-c);
    StrokeGraph moved = g;
    transformGraph(moved, xf, false);
    const Eigen::Affine2d idx = Eigen::Translation2d(-0.5, -0.5) * xf * Eigen::Translation2d(0.5, 0.5);
    cv::Mat M(2, 3, CV_64F), ref;
    for (int r = 0; r < 2; ++r)
        for (int k = 0; k < 3; ++k) M.at<double>(r, k) = idx.matrix()(r, k);
    cv::warpAffine(scan, ref, M, scan.size(), cv::INTER_LANCZOS4, cv::BORDER_CONSTANT, cv::Scalar(255, 255, 255));
    s.rigid = psnr(renderCanvas(placeSplats(d, moved), kernel, W, H), ref, inkBox(ref, 2));
    const cv::Rect crop = inkBox(scan, 0) & cv::Rect(0, 0, std::min(W, 128), std::min(H, 128));
    cv::Mat zoomed = renderCanvas(placeSplats(d), kernel, W, H, 4.0);
    s.blockiness = blockiness(zoomed(cv::Rect(crop.x * 4, crop.y * 4, crop.width * 4, crop.height * 4)), 4);
    return s;
}

// Bend: a straight stroke of the medium, bent 45°; NCC of the texture in the stroke's coordinates.
double bendNcc(Medium m, std::uint32_t seed, const SplatKernel& kernel, double width)
{
    StrokeGraph g;
    g.canvasWidth = 160, g.canvasHeight = 112;
    Stroke s;
    for (int k = 0; k <= 12; ++k) s.points.emplace_back(20 + 10.0 * k, 20);
    s.width.assign(s.points.size(), width);
    g.addStrokeWithNodes(s);
    const cv::Mat scan = drawTextured(g, m, seed);
    HybridBuildParams bp;
    bp.splats.kernel = kernel;
    const HybridDrawing d = buildHybrid(scan, g, bp);
    StrokeGraph e = g;
    Stroke& b = e.stroke(0);
    b.points.clear();
    const double L = 120, R = L / (M_PI / 4);
    for (int k = 0; k < 49; ++k) b.points.emplace_back(20 + R * std::sin(L * k / 48 / R), 20 + R * (1 - std::cos(L * k / 48 / R)));
    b.width.assign(49, width);
    const cv::Mat after = renderCanvas(placeSplats(d, e), kernel, 160, 112);
    auto along = [](const cv::Mat& img, const Stroke& st, double hw) {
        const CenterlineFrame f(st);
        std::vector<double> v;
        for (double t = 3; t <= f.length() - 3; t += 0.5)
            for (double n = -hw; n <= hw; n += 0.5) {
                const auto c = f.at(t);
                cv::Mat patch;
                const Vec2 p = c.point + n * c.normal();
                cv::getRectSubPix(img, {1, 1}, cv::Point2f(float(p.x() - 0.5), float(p.y() - 0.5)), patch, CV_32F);
                v.push_back(patch.at<cv::Vec3f>(0, 0)[1]);
            }
        return v;
    };
    return ncc(along(scan, g.stroke(0), width / 2 - 1), along(after, b, width / 2 - 1));
}

void quality(const std::vector<std::uint32_t>& seeds, const SplatKernel& kernel, const char* label)
{
    double worst[4] = {1e9, 1e9, 0, 1e9}, sum[4] = {0, 0, 0, 0};
    int n = 0;
    for (std::uint32_t seed : seeds)
        for (Medium m : {Medium::Pencil, Medium::Charcoal, Medium::DryBrush}) {
            const StrokeGraph g = clutterScene(256, 14, seed);
            const Scores s = measure(g, m, seed, kernel);
            const double ncc = bendNcc(m, seed, kernel, 6 + seed % 3 * 3);
            const double v[4] = {s.identity, s.rigid, s.blockiness, ncc};
            for (int k = 0; k < 4; ++k) {
                sum[k] += v[k];
                worst[k] = k == 2 ? std::max(worst[k], v[k]) : std::min(worst[k], v[k]);
            }
            ++n;
            if (std::getenv("BENCH_VERBOSE"))
                std::printf("   seed %u %-8s identity %.1f dB rigid %.1f dB blockiness %.2f bend NCC %.3f\n", seed, mediumName(m), v[0], v[1], v[2], v[3]);
        }
    std::printf("%-34s identity %5.1f dB (worst %5.1f) | rigid %5.1f dB (worst %5.1f) | 4x blockiness %.2f (worst %.2f) | bend NCC %.3f (worst %.3f)\n",
                label, sum[0] / n, worst[0], sum[1] / n, worst[1], sum[2] / n, worst[2], sum[3] / n, worst[3]);
}

}  // namespace

int main(int argc, char** argv)
{
    bool doSpeed = false, doQuality = false, doSweep = false;
    int repeat = 5;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        if (a == "--speed") doSpeed = true;
        else if (a == "--quality") doQuality = true;
        else if (a == "--sweep") doSweep = true;
        else if (a == "--repeat" && i + 1 < argc) repeat = std::max(1, std::atoi(argv[++i]));
        else {
            std::fprintf(stderr, "usage: bench_hybrid [--speed] [--quality] [--sweep] [--repeat N]\n");
            return 2;
        }
    }
    if (!doSpeed && !doQuality && !doSweep) doSpeed = doQuality = true;
    if (doSweep) {  // on the fit seeds only
        std::printf("kernel sweep on the fit seeds 1-3 (clutter 256², three media)\n");
        for (double sr : {0.4, 0.5, 0.6, 0.7})
            for (double sh : {0.2, 0.3, 0.5}) {
                SplatKernel k;
                k.reconstructionSigma = sr, k.prefilterSigma = sh;
                char label[64];
                std::snprintf(label, sizeof label, "sigma_r %.1f sigma_h %.1f", sr, sh);
                quality({1, 2, 3}, k, label);
            }
        quality({1, 2, 3}, SplatKernel::literalEwa(), "literal EWA (sigma_h 1, no comp.)");
    }
    if (doQuality) {
        std::printf("quality on the held-out seeds 4-9 (clutter 256², 14 strokes; pencil, charcoal, brush)\n");
        quality({4, 5, 6, 7, 8, 9}, SplatKernel{}, "default (compensated)");
        quality({4, 5, 6, 7, 8, 9}, SplatKernel::literalEwa(), "literal EWA preset");
    }
    if (doSpeed) speed(repeat);
    return 0;
}
