// bench_vectorize — vectorization quality against exact centerlines, and speed (issue 3; figures in
// manuals/vectorization.md).
//
//   bench_vectorize icons ICON_DIR [--max N]
//       Tabler outline icons (exact centerlines) rendered as line art at 3 scales × 2 stroke widths, then
//       vectorized with reverse drawing and with --base. Seed 4.5.1 metrics: Centerline Error and Salient
//       Points Error as % of the stroke width, salient point counts, precision/recall/F at 1–5 px, chamfer.
//   bench_vectorize hanzi HANZI_DIR [--max N]
//       hanzi-writer-data glyphs: the stroke outlines filled at 256 px, the medians as approximate
//       centerlines (stroke width = ink area / median length); the same metrics.
//   bench_vectorize speed ICON_DIR [--size S] [--width W] [--threads T] [--reps N]
//       grids of icons at 1024² and 2048² (or S²; a few hundred strokes, W px lines): CPU time per stage,
//       the median of N runs (5). BENCH_DUMP=DIR writes each page (speed-S-W.png) and its graph
//       (speed-S-W.json), to compare the output of two builds byte for byte.
//   bench_vectorize selection ICON_DIR [--max N]
//       Algorithm 1's selection accuracy against continuations labelled from the exact centerlines, and
//       its misclassification as a function of t (the seed's Fig. 4.13), in vectorize_selection.cpp.
//   bench_vectorize widths ICON_DIR [--max N] [--half fit|test|all] [--widths 3,5,8] [--only ICON,ICON] [--pick-offset K]
//       icons with ≥ 2 junctions at 512 px, lines 2–16 px wide: CE, SPE and count error per width
//       (vectorize_widths.cpp); --pick-offset K takes the K-th icon after each of the usual picks (fresh drawings);
//       --arc-tolerance PX flattens the icons' arcs to PX at the drawing's scale (default 0.1 icon units,
//       2.1 px at 512 px: a circle of radius 2 is a decagon, in the truth and in the ink).
//   bench_vectorize brush - [--max N] [--half fit|test]
//       N pressure-varying strokes (tapered ends, swells): CE, tip distance, width error (vectorize_brush.cpp);
//       fit (and all): the strokes parameters were chosen on; test: fresh strokes of another seed.
// ICON_DIR: @tabler/icons' icons/outline (scripts/fetch-datasets.sh) or samples/tabler.
#include "toonalgo/core/arc_length.h"
#include "toonalgo/core/atomic_file.h"
#include "toonalgo/core/build_nodes.h"
#include "toonalgo/core/resample.h"
#include "toonalgo/core/spatial_index.h"
#include "toonalgo/core/transform.h"
#include "toonalgo/io/graph_file.h"
#include "toonalgo/render/render.h"
#include "toonalgo/io/svg_read.h"
#include "toonalgo/vectorize/vectorize.h"
#include "vectorize_icons.h"
#include "vectorize_metrics.h"

#include <nlohmann/json.hpp>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <chrono>
#include <ctime>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <set>
#include <string>
#include <tuple>

using namespace toonalgo;
namespace fs = std::filesystem;

namespace toonalgo::bench {

std::vector<fs::path> icons(const std::string& dir, int max)
{
    std::vector<fs::path> out;
    for (const auto& e : fs::directory_iterator(dir))
        if (e.path().extension() == ".svg") out.push_back(e.path());
    std::sort(out.begin(), out.end());
    if (static_cast<int>(out.size()) > max) {  // an even spread over the alphabet
        std::vector<fs::path> spread;
        for (int i = 0; i < max; ++i) spread.push_back(out[i * out.size() / max]);
        out = spread;
    }
    return out;
}

cv::Mat grayOf(const StrokeGraph& g)
{
    RenderOptions o;
    o.ink = {0, 0, 0, 1};
    cv::Mat gray;
    cv::cvtColor(renderGraph(g, o).toBgra8(), gray, cv::COLOR_BGRA2GRAY);
    return gray;
}

double arcTolerance = 0;  // px of the drawing; 0: the reader's 0.1 icon units (see vectorize_icons.h)

StrokeGraph iconAt(const fs::path& file, double scale, double width)
{
    SvgReadOptions svg;
    if (arcTolerance > 0) svg.tolerance = arcTolerance / scale;
    StrokeGraph g = loadGraph(file.string(), svg);
    transformGraph(g, Eigen::Affine2d(Eigen::Scaling(scale)), false);
    g.canvasWidth = g.canvasHeight = 24 * scale;
    for (int i = 0; i < g.strokeCount(); ++i)
        for (double& w : g.stroke(i).width) w = width;
    return g;
}

}  // namespace toonalgo::bench

using namespace toonalgo::bench;

namespace toonalgo {
int selectionMode(const std::string& dir, int max);  // vectorize_selection.cpp
int widthsMode(const std::string& dir, int max, const std::string& half, const VectorizeParams& ours, const std::vector<double>& widths,
               const std::string& only, int pickOffset);  // vectorize_widths.cpp
int guidesMode(const std::string& dir, int max, const std::string& half, double width, double offsetShare, double jitterPx);  // vectorize_guides.cpp
int brushMode(int count, const std::string& half, const VectorizeParams& ours);  // vectorize_brush.cpp
}

namespace {

VectorizeParams oursParams;  // reverse drawing; --turn-threshold sets its t

int iconsMode(const std::string& dir, int max)
{
    Tally ours, base, thin;
    int betterCe = 0, betterSpe = 0, muchWorse = 0, runs = 0;
    for (const fs::path& f : icons(dir, max))
        for (double scale : {8.0, 12.0, 16.0})
            for (double width : {4.0, 8.0}) {
                StrokeGraph truth;
                try {
                    truth = iconAt(f, scale, width);
                } catch (const std::exception&) {
                    continue;  // icons with elements our SVG reader skips
                }
                if (truth.strokeCount() == 0) continue;
                const cv::Mat gray = grayOf(truth);
                if (const char* save = std::getenv("BENCH_SAVE"))  // the inputs, to look at with toonalgo vectorize --preview
                    cv::imwrite((fs::path(save) / (f.stem().string() + "@" + std::to_string(int(scale)) + "-" + std::to_string(int(width)) + ".png")).string(), gray);
                VectorizeParams bp;
                bp.reverseDrawing = false;
                const Score so = score(vectorizeImage(gray, oursParams).graph, truth, width), sb = score(vectorizeImage(gray, bp).graph, truth, width);
                const std::string name = f.stem().string() + "@" + std::to_string(int(scale)) + "/" + std::to_string(int(width));
                ours.add(so, name);
                base.add(sb, name);
                if (haveThinning()) thin.add(score(thinningBaseline(gray), truth, width), name);
                betterCe += so.ce < sb.ce;
                betterSpe += so.spe < sb.spe;
                muchWorse += so.ce > 1.25 * sb.ce + 0.5 || so.spe > 1.25 * sb.spe + 5;
                if (std::getenv("BENCH_VERBOSE")) std::printf("%-28s CE %6.2f / %6.2f  SPE %7.1f / %7.1f  F@2 %.3f / %.3f\n", name.c_str(), so.ce, sb.ce, so.spe, sb.spe, so.f[1], sb.f[1]);
                ++runs;
            }
    std::printf("%d drawings (%zu icons × 3 scales × 2 widths)\n", runs, icons(dir, max).size());
    ours.print("reverse drawing");
    base.print("base method");
    if (thin.n) thin.print("thinning (Z-S)");
    std::printf("reverse drawing better than base: CE on %d of %d, SPE on %d of %d; much worse (CE > 1.25× + 0.5%% or SPE > 1.25× + 5%%) on %d\n", betterCe,
                runs, betterSpe, runs, muchWorse);
    return 0;
}

// A glyph of hanzi-writer-data: outlines (SVG paths in a 1024-unit box, y up from 900) and medians.
bool hanziGlyph(const fs::path& file, double size, cv::Mat& gray, StrokeGraph& truth, double& width)
{
    const nlohmann::json j = nlohmann::json::parse(readFile(file.string()));
    if (!j.contains("strokes") || !j.contains("medians")) return false;
    const double k = size / 1024.0;
    std::string svg = "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + std::to_string(size) + "\" height=\"" + std::to_string(size) +
                      "\" viewBox=\"0 0 1024 1024\"><g transform=\"translate(0,900) scale(1,-1)\">";
    for (const auto& d : j["strokes"]) svg += "<path fill=\"#000\" d=\"" + d.get<std::string>() + "\"/>";
    svg += "</g></svg>";
    SvgReadOptions o;
    o.includeUnstroked = true;
    const StrokeGraph outlines = readSvg(svg, o);
    gray = cv::Mat(static_cast<int>(size), static_cast<int>(size), CV_8U, cv::Scalar(255));
    for (const Stroke& s : outlines.strokes()) {
        std::vector<cv::Point> poly;
        for (const Vec2& p : s.points) poly.emplace_back(static_cast<int>(std::lround(p.x() * 16)), static_cast<int>(std::lround(p.y() * 16)));
        cv::fillPoly(gray, std::vector<std::vector<cv::Point>>{poly}, cv::Scalar(0), cv::LINE_AA, 4);
    }
    truth = StrokeGraph();
    truth.canvasWidth = truth.canvasHeight = size;
    double length = 0;
    for (const auto& m : j["medians"]) {
        Stroke s;
        for (const auto& p : m) s.points.emplace_back(p[0].get<double>() * k, (900.0 - p[1].get<double>()) * k);
        if (s.points.size() < 2) continue;
        s.width.assign(s.points.size(), 1.0);
        length += strokeLength(s);
        truth.addStrokeWithNodes(std::move(s));
    }
    const double ink = static_cast<double>(cv::countNonZero(gray < 128));
    width = length > 0 ? ink / length : 0;
    return truth.strokeCount() > 0 && width > 0;
}

int hanziMode(const std::string& dir, int max)
{
    std::vector<fs::path> files;
    for (const auto& e : fs::directory_iterator(dir))
        if (e.path().extension() == ".json" && e.path().filename() != "package.json") files.push_back(e.path());
    std::sort(files.begin(), files.end());
    std::vector<fs::path> picked;
    for (int i = 0; i < max && !files.empty(); ++i) picked.push_back(files[i * files.size() / max]);
    Tally ours, base, thin;
    int betterCe = 0, betterSpe = 0, runs = 0;
    double widthSum = 0;
    for (const fs::path& f : picked) {
        cv::Mat gray;
        StrokeGraph truth;
        double width = 0;
        if (!hanziGlyph(f, 256, gray, truth, width)) continue;
        if (const char* dump = std::getenv("BENCH_DUMP")) {  // the line art and its truth, for a look
            cv::imwrite(std::string(dump) + "/" + f.stem().string() + ".png", gray);
            saveGraph(std::string(dump) + "/" + f.stem().string() + ".truth.json", truth);
        }
        VectorizeParams bp;
        bp.reverseDrawing = false;
        const Score so = score(vectorizeImage(gray, oursParams).graph, truth, width), sb = score(vectorizeImage(gray, bp).graph, truth, width);
        ours.add(so, f.stem().string());
        base.add(sb, f.stem().string());
        if (haveThinning()) thin.add(score(thinningBaseline(gray), truth, width), f.stem().string());
        betterCe += so.ce < sb.ce;
        betterSpe += so.spe < sb.spe;
        widthSum += width;
        ++runs;
        if (std::getenv("BENCH_VERBOSE")) std::printf("%-10s width %.1f  CE %6.2f / %6.2f  SPE %7.1f / %7.1f\n", f.stem().string().c_str(), width, so.ce, sb.ce, so.spe, sb.spe);
    }
    std::printf("%d glyphs at 256 px (mean stroke width %.1f px; medians are approximate centerlines)\n", runs, runs ? widthSum / runs : 0.0);
    ours.print("reverse drawing");
    base.print("base method");
    if (thin.n) thin.print("thinning (Z-S)");
    std::printf("reverse drawing better than base: CE on %d of %d, SPE on %d of %d\n", betterCe, runs, betterSpe, runs);
    return 0;
}

int speedMode(const std::string& dir, int threads, const std::vector<int>& sizes, double lineWidth, int reps)
{
    const std::vector<fs::path> all = icons(dir, 100000);
    for (int size : sizes) {
        // A grid of icons at 8 px per unit (192 px cells).
        std::vector<Stroke> strokes;
        const int cells = size / 200;
        size_t k = 0;
        for (int cy = 0; cy < cells; ++cy)
            for (int cx = 0; cx < cells; ++cx, ++k) {
                StrokeGraph g = iconAt(all[k % all.size()], 8, lineWidth);
                transformGraph(g, Eigen::Affine2d(Eigen::Translation2d(cx * 200.0 + 4, cy * 200.0 + 4)), false);
                for (const Stroke& s : g.strokes()) {
                    Stroke c = s;
                    c.from = c.to = -1;
                    strokes.push_back(std::move(c));
                }
            }
        const size_t n = strokes.size();
        const cv::Mat gray = grayOf(graphFromStrokes(std::move(strokes), size, size, 1e-6));
        // This machine is shared: wall time is inflated by other work, so the runs are ordered by the
        // process's CPU time (std::clock, all threads) and the median run is reported, with the fastest.
        VectorizeParams params = oursParams;
        params.clustering.threads = threads;
        params.centerlines.threads = threads;
        std::vector<std::tuple<double, double, VectorizeResult>> runs;
        for (int rep = 0; rep < std::max(1, reps); ++rep) {
            const auto t0 = std::chrono::steady_clock::now();
            const std::clock_t c0 = std::clock();
            VectorizeResult r = vectorizeImage(gray, params);
            const double cpu = static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC;
            runs.emplace_back(cpu, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), std::move(r));
        }
        std::sort(runs.begin(), runs.end(), [](const auto& a, const auto& b) { return std::get<0>(a) < std::get<0>(b); });
        const auto& [cpu, wall, r] = runs[runs.size() / 2];
        if (const char* dump = std::getenv("BENCH_DUMP")) {
            char name[64];
            std::snprintf(name, sizeof name, "/speed-%d-%g", size, lineWidth);
            cv::imwrite(std::string(dump) + name + ".png", gray);
            saveGraph(std::string(dump) + name + ".json", r.graph);
        }
        std::printf("%d² with %zu strokes %.0f px wide (%d ink pixels moving, %d threads): CPU median %.3f s (fastest %.3f s), wall %.3f s —", size, n, lineWidth,
                    r.movingPixels, threads, cpu, std::get<0>(runs.front()), wall);
        for (const auto& [stage, s] : r.stageCpuSeconds) std::printf(" %s %.0f ms", stage.c_str(), 1000 * s);
        std::printf("; %d output strokes\n", r.graph.strokeCount());
        std::fflush(stdout);
    }
    return 0;
}

}  // namespace

int main(int argc, char** argv)
{
    if (argc < 3) {
        std::fprintf(stderr, "usage: bench_vectorize icons|hanzi|speed|selection|widths|brush|guides DIR [--max N] [--half fit|test|all]\n");
        return 2;
    }
    const std::string mode = argv[1], dir = argv[2];
    int max = 60, threads = 2, reps = 5;
    double lineWidth = 4, guideWidth = 6, guideOffset = 0.5, guideJitter = 1.0;
    std::vector<int> sizes = {1024, 2048};
    std::string half = "all", only;
    int pickOffset = 0;
    std::vector<double> widths = {2, 3, 4, 5, 6, 8, 10, 12, 16};
    for (int i = 3; i + 1 < argc; ++i)
        if (std::string(argv[i]) == "--max") max = std::stoi(argv[i + 1]);
        else if (std::string(argv[i]) == "--half") half = argv[i + 1];
        else if (std::string(argv[i]) == "--threads") threads = std::stoi(argv[i + 1]);
        else if (std::string(argv[i]) == "--reps") reps = std::stoi(argv[i + 1]);
        else if (std::string(argv[i]) == "--ink-widths") oursParams.centerlines.inkWidths = std::stoi(argv[i + 1]) != 0;
        else if (std::string(argv[i]) == "--step") oursParams.clustering.step = std::stod(argv[i + 1]);
        else if (std::string(argv[i]) == "--ray-rounds") oursParams.clustering.rayRounds = std::stoi(argv[i + 1]);
        else if (std::string(argv[i]) == "--merge-cell") oursParams.clustering.mergeCell = std::stod(argv[i + 1]);
        else if (std::string(argv[i]) == "--centre-refinement") oursParams.clustering.centreRefinement = std::stod(argv[i + 1]);
        else if (std::string(argv[i]) == "--clustering") oursParams.clustering.method = std::string(argv[i + 1]) == "simulated" ? ClusteringMethod::Simulated : ClusteringMethod::Rays;
        else if (std::string(argv[i]) == "--width") lineWidth = guideWidth = std::stod(argv[i + 1]);
        else if (std::string(argv[i]) == "--size") sizes = {std::stoi(argv[i + 1])};
        else if (std::string(argv[i]) == "--offset") guideOffset = std::stod(argv[i + 1]);
        else if (std::string(argv[i]) == "--jitter") guideJitter = std::stod(argv[i + 1]);
        else if (std::string(argv[i]) == "--turn-threshold") oursParams.reverse.turnThreshold = std::stod(argv[i + 1]);
        else if (std::string(argv[i]) == "--drawn-tangents") oursParams.reverse.drawnTangentScale = std::stod(argv[i + 1]);
        else if (std::string(argv[i]) == "--smoothing-along") oursParams.centerlines.smoothingAlong = std::stod(argv[i + 1]);
        else if (std::string(argv[i]) == "--curved-prolongation") oursParams.reverse.curvedProlongation = std::stoi(argv[i + 1]) != 0;
        else if (std::string(argv[i]) == "--smoothing-along-min") oursParams.centerlines.smoothingAlongMin = std::stod(argv[i + 1]);
        else if (std::string(argv[i]) == "--arc-tolerance") arcTolerance = std::stod(argv[i + 1]);
        else if (std::string(argv[i]) == "--pick-offset") pickOffset = std::stoi(argv[i + 1]);
        else if (std::string(argv[i]) == "--only") only = argv[i + 1];
        else if (std::string(argv[i]) == "--join-ends") oursParams.mergedLines.joinEnds = std::stoi(argv[i + 1]) != 0;
        else if (std::string(argv[i]) == "--collapse-trunks") oursParams.mergedLines.collapseTrunks = std::stoi(argv[i + 1]) != 0;
        else if (std::string(argv[i]) == "--trunk-cone") oursParams.mergedLines.trunkConeDegrees = std::stod(argv[i + 1]);
        else if (std::string(argv[i]) == "--trunk-widths") oursParams.mergedLines.trunkWidths = std::stod(argv[i + 1]);
        else if (std::string(argv[i]) == "--follow-clusters") oursParams.centerlines.followClusters = std::stoi(argv[i + 1]) != 0;
        else if (std::string(argv[i]) == "--follow-ridge") oursParams.mergedLines.followRidge = std::stoi(argv[i + 1]) != 0;
        else if (std::string(argv[i]) == "--end-reach") oursParams.mergedLines.endReachWidths = std::stod(argv[i + 1]);
        else if (std::string(argv[i]) == "--smoothing") oursParams.centerlines.smoothingIterations = std::stoi(argv[i + 1]);
        else if (std::string(argv[i]) == "--junction-smoothing") oursParams.centerlines.junctionSmoothingRadii = std::stod(argv[i + 1]);
        else if (std::string(argv[i]) == "--smoothing-sigma") oursParams.centerlines.smoothingSigma = std::stod(argv[i + 1]);
        else if (std::string(argv[i]) == "--widths") {  // comma-separated, px
            widths.clear();
            for (size_t at = 0, next; at < std::string(argv[i + 1]).size(); at = next + 1) {
                const std::string list = argv[i + 1];
                next = std::min(list.find(',', at), list.size());
                widths.push_back(std::stod(list.substr(at, next - at)));
            }
        }
    try {
        if (mode == "icons") return iconsMode(dir, max);
        if (mode == "speed") return speedMode(dir, threads, sizes, lineWidth, reps);
        if (mode == "hanzi") return hanziMode(dir, max);
        if (mode == "selection") return selectionMode(dir, max);
        if (mode == "widths") return widthsMode(dir, max, half, oursParams, widths, only, pickOffset);
        if (mode == "brush") return brushMode(max, half, oursParams);
        if (mode == "guides") return guidesMode(dir, max, half, guideWidth, guideOffset, guideJitter);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "error: %s\n", e.what());
        return 1;
    }
    std::fprintf(stderr, "unknown mode %s\n", mode.c_str());
    return 2;
}
