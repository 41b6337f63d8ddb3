// bench_hybrid — the vector–splats hybrid (seed 3.4.1): build and render speed on 1024² drawings, and the
// quality figures of manuals/hybrid.md on held-out procedural drawings (fit seeds 1–3, report seeds 4–9).
//
//   bench_hybrid [--speed] [--quality] [--sweep] [--repeat N] [--figures DIR]   (DIR: the manual's pictures)
// Speed: per-process CPU time (CLOCK_PROCESS_CPUTIME_ID) and wall time, median of N runs.
#include "toonalgo/core/transform.h"
#include "toonalgo/hybrid/ewa_render.h"
#include "toonalgo/hybrid/image_metrics.h"
#include "toonalgo/hybrid/centerline_frame.h"
#include "toonalgo/hybrid/textured_drawings.h"

#include <opencv2/imgcodecs.hpp>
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
        // The build's two stages apart: pixels → splats with the compensation's solve, then the mapping.
        SplatSet splats;
        const Timing solve = medianTiming(repeat, [&] { splats = buildSplats(scan); });
        const Timing mapping = medianTiming(repeat, [&] { mapSplats(splats, g); });
        std::printf("   build stages: splats + compensation cpu %.0f ms, wall %.0f ms; mapping cpu %.0f ms, wall %.0f ms\n", 1e3 * solve.cpu,
                    1e3 * solve.wall, 1e3 * mapping.cpu, 1e3 * mapping.wall);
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
    const StrokeGraph g = straightStrokeScene(width, 112, 20);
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
        for (int k = 0; k < 240; ++k)  // the same fractions of arc length before and after the bend
            for (double n = -hw; n <= hw; n += 0.5) {
                const double t = 3 + (f.length() - 6) * k / 239.0;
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

cv::Mat labelled(const cv::Mat& img, const std::string& text)
{
    cv::Mat out;
    cv::copyMakeBorder(img, out, 22, 4, 4, 4, cv::BORDER_CONSTANT, cv::Scalar::all(255));
    cv::putText(out, text, {6, 16}, cv::FONT_HERSHEY_SIMPLEX, 0.45, cv::Scalar(40, 40, 40), 1, cv::LINE_AA);
    return out;
}

void figures(const std::string& dir)
{
    const StrokeGraph g = handScene();
    const cv::Mat scan = drawTextured(g, Medium::Charcoal, 8);
    const HybridDrawing d = buildHybrid(scan, g);
    StrokeGraph edited = g;
    const Vec2 base(162, 130);
    const Eigen::Affine2d bend = Eigen::Translation2d(base) * Eigen::Rotation2Dd(0.6) * Eigen::Translation2d(-base);
    for (Vec2& p : edited.stroke(3).points) p = bend * p;
    edited.node(edited.stroke(3).from).pos = edited.stroke(3).points.front();
    const cv::Mat after = renderCanvas(placeSplats(d, edited), d.splats.kernel, 240, 260);
    // Close-ups (3×) of the index finger's tip before and after.
    auto closeUp = [&](const std::vector<PlacedSplat>& s, Vec2 centre) {
        EwaRenderParams p;
        p.scale = 3, p.size = {150, 150}, p.origin = centre - Vec2(25, 25);
        return overPaper(renderSplats(s, d.splats.kernel, p));
    };
    const Vec2 tipBefore = base + 100 * Vec2(std::sin(0.22), -std::cos(0.22)) + Vec2(0, 8);
    const Vec2 tipAfter = bend * tipBefore;
    cv::Mat row1, row2;
    cv::hconcat(std::vector<cv::Mat>{labelled(scan, "drawing (procedural charcoal)"), labelled(after, "index finger edited")}, row1);
    cv::hconcat(std::vector<cv::Mat>{labelled(closeUp(placeSplats(d), tipBefore), "tip before, 3x"),
                                     labelled(closeUp(placeSplats(d, edited), tipAfter), "tip after, 3x")},
                row2);
    cv::Mat pad(row2.rows, row1.cols - row2.cols, CV_8UC3, cv::Scalar::all(255)), row2p, sheet;
    cv::hconcat(row2, pad, row2p);
    cv::vconcat(row1, row2p, sheet);
    cv::imwrite(dir + "/hybrid-finger-edit.png", sheet);
    // 4× zoom of the middle finger's tip: nearest, Lanczos, EWA.
    const cv::Rect crop(112, 12, 40, 40);
    cv::Mat nearest, lanczos;
    cv::resize(scan(crop), nearest, {}, 4, 4, cv::INTER_NEAREST);
    cv::resize(scan(crop), lanczos, {}, 4, 4, cv::INTER_LANCZOS4);
    EwaRenderParams p;
    p.scale = 4, p.size = {160, 160}, p.origin = Vec2(crop.x, crop.y);
    const cv::Mat ours = overPaper(renderSplats(placeSplats(d), d.splats.kernel, p));
    cv::Mat zoom;
    cv::hconcat(std::vector<cv::Mat>{labelled(nearest, "nearest 4x"), labelled(lanczos, "Lanczos 4x"), labelled(ours, "EWA splats 4x")}, zoom);
    cv::imwrite(dir + "/hybrid-zoom.png", zoom);
    // The three media.
    std::vector<cv::Mat> media;
    for (Medium m : {Medium::Pencil, Medium::Charcoal, Medium::DryBrush}) {
        const StrokeGraph s = clutterScene(200, 8, 5);
        media.push_back(labelled(drawTextured(s, m, 5), mediumName(m)));
    }
    cv::Mat strip;
    cv::hconcat(media, strip);
    cv::imwrite(dir + "/hybrid-media.png", strip);
    std::printf("wrote %s/hybrid-finger-edit.png, hybrid-zoom.png, hybrid-media.png\n", dir.c_str());
}

}  // namespace

int main(int argc, char** argv)
{
    std::setvbuf(stdout, nullptr, _IOLBF, 0);  // line by line, also into a file
    bool doSpeed = false, doQuality = false, doSweep = false;
    std::string figureDir;
    int repeat = 5;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        if (a == "--speed") doSpeed = true;
        else if (a == "--quality") doQuality = true;
        else if (a == "--sweep") doSweep = true;
        else if (a == "--repeat" && i + 1 < argc) repeat = std::max(1, std::atoi(argv[++i]));
        else if (a == "--figures" && i + 1 < argc) figureDir = argv[++i];
        else {
            std::fprintf(stderr, "usage: bench_hybrid [--speed] [--quality] [--sweep] [--repeat N] [--figures DIR]\n");
            return 2;
        }
    }
    if (!figureDir.empty()) {
        figures(figureDir);
        if (!doSpeed && !doQuality && !doSweep) return 0;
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
