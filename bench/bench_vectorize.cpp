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
//   bench_vectorize speed ICON_DIR
//       grids of icons at 1024² and 2048² (a few hundred strokes): time per stage, single-threaded, the
//       median of five runs.
//   bench_vectorize selection ICON_DIR [--max N]
//       Algorithm 1's selection accuracy against continuations labelled from the exact centerlines, and
//       its misclassification as a function of t (the seed's Fig. 4.13), in vectorize_selection.cpp.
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

#include <nlohmann/json.hpp>

#ifdef TOONALGO_HAVE_XIMGPROC
#include <opencv2/ximgproc.hpp>
#endif

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <set>
#include <string>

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

StrokeGraph iconAt(const fs::path& file, double scale, double width)
{
    StrokeGraph g = loadGraph(file.string());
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
}

namespace {

VectorizeParams oursParams;  // reverse drawing; --turn-threshold sets its t

// Salient points the same way for ground truth and output: nodes of valence ≠ 2 and crossings of
// strokes (an X vectorized as two continuous strokes has no node), merged within 1 px.
std::vector<Vec2> salientPoints(const StrokeGraph& g)
{
    std::vector<Vec2> pts;
    for (const Node& n : g.nodes())
        if (n.valence() != 2) pts.push_back(n.pos);
    std::vector<std::pair<Vec2, Vec2>> segs;
    std::vector<int> owner;
    for (int s = 0; s < g.strokeCount(); ++s) {
        const Stroke& st = g.stroke(s);
        for (int i = 0; i + 1 < st.size(); ++i) {
            segs.emplace_back(st.points[i], st.points[i + 1]);
            owner.push_back(s);
        }
    }
    for (size_t i = 0; i < segs.size(); ++i)
        for (size_t j = i + 2; j < segs.size(); ++j) {
            if (owner[i] == owner[j] && j == i + 1) continue;
            const Vec2 a = segs[i].first, r = segs[i].second - a, b = segs[j].first, q = segs[j].second - b;
            const double den = r.x() * q.y() - r.y() * q.x();
            if (std::abs(den) < 1e-12) continue;
            const double t = ((b - a).x() * q.y() - (b - a).y() * q.x()) / den, u = ((b - a).x() * r.y() - (b - a).y() * r.x()) / den;
            if (t <= 0 || t >= 1 || u <= 0 || u >= 1) continue;
            const Vec2 x = a + t * r;
            bool nearNode = false;
            for (const Node& n : g.nodes()) nearNode = nearNode || ((n.pos - x).norm() < 1.0 && n.valence() != 2);
            if (!nearNode) pts.push_back(x);
        }
    std::vector<Vec2> merged;
    for (const Vec2& p : pts)
        if (std::none_of(merged.begin(), merged.end(), [&](const Vec2& m) { return (m - p).norm() < 1.0; })) merged.push_back(p);
    return merged;
}

double nearestOf(const Vec2& p, const std::vector<Vec2>& set)
{
    double d = 1e9;
    for (const Vec2& q : set) d = std::min(d, (p - q).norm());
    return d;
}

struct Score {
    double ce = 0, spe = 0, chamfer = 0;
    double f[5] = {0, 0, 0, 0, 0};
    int salient = 0, salientTruth = 0;
};

Score score(const StrokeGraph& out, const StrokeGraph& truth, double width)
{
    Score s;
    const StrokeIndex gt(truth), mine(out);
    std::vector<double> dOut, dTruth;
    for (const Stroke& st : out.strokes())
        for (const Vec2& p : resampleSpacing(st, 0.5).points) dOut.push_back(gt.nearest(p).distance);
    for (const Stroke& st : truth.strokes())
        for (const Vec2& p : resampleSpacing(st, 0.5).points) dTruth.push_back(out.strokeCount() ? mine.nearest(p).distance : 1e9);
    auto mean = [](const std::vector<double>& v) {
        double m = 0;
        for (double x : v) m += x;
        return v.empty() ? 1e9 : m / v.size();
    };
    s.ce = 100 * mean(dOut) / width;  // seed 4.5.1: % of the stroke thickness
    s.chamfer = 0.5 * (mean(dOut) + mean(dTruth));
    for (int d = 1; d <= 5; ++d) {
        const double p = dOut.empty() ? 0 : std::count_if(dOut.begin(), dOut.end(), [&](double x) { return x <= d; }) / double(dOut.size());
        const double r = std::count_if(dTruth.begin(), dTruth.end(), [&](double x) { return x <= d; }) / double(dTruth.size());
        s.f[d - 1] = p + r > 0 ? 2 * p * r / (p + r) : 0;
    }
    const std::vector<Vec2> so = salientPoints(out), st = salientPoints(truth);
    double sum = 0;
    for (const Vec2& p : so) sum += std::min(nearestOf(p, st), 4 * width);  // a spurious point costs at most 4 widths
    for (const Vec2& p : st) sum += std::min(nearestOf(p, so), 4 * width);
    s.spe = st.empty() ? 0 : 100 * sum / (2.0 * st.size()) / width;
    s.salient = static_cast<int>(so.size());
    s.salientTruth = static_cast<int>(st.size());
    return s;
}

struct Tally {
    double ce = 0, spe = 0, chamfer = 0, f[5] = {0, 0, 0, 0, 0}, worstCe = 0, worstSpe = 0, countErr = 0;
    std::string worstCeName, worstSpeName;
    int n = 0;
    void add(const Score& s, const std::string& name)
    {
        ce += s.ce;
        spe += s.spe;
        chamfer += s.chamfer;
        for (int i = 0; i < 5; ++i) f[i] += s.f[i];
        countErr += std::abs(s.salient - s.salientTruth);
        if (s.ce > worstCe) worstCe = s.ce, worstCeName = name;
        if (s.spe > worstSpe) worstSpe = s.spe, worstSpeName = name;
        ++n;
    }
    void print(const char* label) const
    {
        std::printf("%-16s CE %5.2f%% (worst %6.2f%% %s)  SPE %6.2f%% (worst %6.1f%% %s)  |#salient−truth| %.2f  F@1..5 %.3f %.3f %.3f %.3f %.3f  chamfer %.3f px\n",
                    label, ce / n, worstCe, worstCeName.c_str(), spe / n, worstSpe, worstSpeName.c_str(), countErr / n, f[0] / n, f[1] / n, f[2] / n, f[3] / n,
                    f[4] / n, chamfer / n);
    }
};

#ifdef TOONALGO_HAVE_XIMGPROC
// The thinning baseline: Zhang–Suen thinning (OpenCV ximgproc) of the ink (gray < 128), traced into
// polylines between skeleton pixels of 8-valence ≠ 2; widths from the distance transform.
StrokeGraph thinningBaseline(const cv::Mat& gray)
{
    cv::Mat ink, skel, dist;
    cv::threshold(gray, ink, 127, 255, cv::THRESH_BINARY_INV);
    cv::ximgproc::thinning(ink, skel, cv::ximgproc::THINNING_ZHANGSUEN);
    cv::distanceTransform(ink, dist, cv::DIST_L2, cv::DIST_MASK_PRECISE);
    const int w = gray.cols, h = gray.rows;
    auto on = [&](int x, int y) { return x >= 0 && y >= 0 && x < w && y < h && skel.at<uchar>(y, x) != 0; };
    auto neighbours = [&](int x, int y) {
        std::vector<int> out;
        for (int dy = -1; dy <= 1; ++dy)
            for (int dx = -1; dx <= 1; ++dx)
                if ((dx || dy) && on(x + dx, y + dy)) out.push_back((y + dy) * w + x + dx);
        return out;
    };
    // Rutovitz crossing number (0→1 transitions around the 8-neighbourhood): 1 an end, 2 a line, ≥ 3 a
    // junction; plain neighbour counts call every stair step of a skeleton a junction.
    auto crossings = [&](int x, int y) {
        static const int ox[8] = {1, 1, 0, -1, -1, -1, 0, 1}, oy[8] = {0, 1, 1, 1, 0, -1, -1, -1};
        int n = 0;
        for (int k = 0; k < 8; ++k) n += !on(x + ox[k], y + oy[k]) && on(x + ox[(k + 1) % 8], y + oy[(k + 1) % 8]);
        return n;
    };
    std::vector<char> isNode(static_cast<size_t>(w) * h, 0);
    std::vector<int> pixels;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            if (on(x, y)) {
                pixels.push_back(y * w + x);
                isNode[y * w + x] = crossings(x, y) != 2;
            }
    std::set<std::pair<int, int>> used;
    std::vector<Stroke> strokes;
    auto trace = [&](int from, int first) {
        Stroke s;
        int prev = from, cur = first;
        auto add = [&](int p) {
            s.points.emplace_back(p % w + 0.5, p / w + 0.5);
            s.width.push_back(2.0 * dist.at<float>(p / w, p % w));
        };
        add(from);
        used.insert({std::min(from, first), std::max(from, first)});
        while (true) {
            add(cur);
            if (isNode[cur] || cur == from) break;
            int next = -1;  // 4-neighbours first: a diagonal step past one would skip a pixel of the line
            for (int q : neighbours(cur % w, cur / w))
                if (q != prev && !used.count({std::min(cur, q), std::max(cur, q)}) && (next < 0 || (q % w == cur % w || q / w == cur / w))) next = q;
            if (next < 0) break;
            used.insert({std::min(cur, next), std::max(cur, next)});
            prev = cur;
            cur = next;
        }
        // Links of a pixel or two between junction pixels are the junction itself, not strokes.
        if (s.points.size() >= 2 && !(s.points.size() <= 3 && isNode[from] && isNode[cur])) strokes.push_back(std::move(s));
    };
    for (int p : pixels)
        if (isNode[p])
            for (int q : neighbours(p % w, p / w))
                if (!used.count({std::min(p, q), std::max(p, q)})) trace(p, q);
    for (int p : pixels)  // cycles without nodes
        for (int q : neighbours(p % w, p / w))
            if (!used.count({std::min(p, q), std::max(p, q)})) trace(p, q);
    StrokeGraph g = graphFromStrokes(std::move(strokes), w, h, 1.5);  // ends on neighbouring junction pixels meet
    // Spur pruning, as thinning pipelines do: a branch from a junction to a free end that is shorter
    // than the stroke is wide is boundary noise.
    std::vector<int> spurs;
    for (int i = 0; i < g.strokeCount(); ++i) {
        const Stroke& st = g.stroke(i);
        if (st.closed) continue;
        const int a = g.node(st.from).valence(), b = g.node(st.to).valence();
        const double wide = std::max(st.width.front(), st.width.back());
        if (((a == 1 && b >= 3) || (b == 1 && a >= 3)) && strokeLength(st) < wide) spurs.push_back(i);
    }
    g.removeStrokes(spurs);
    g.removeIsolatedNodes();
    return g;
}
#endif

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
#ifdef TOONALGO_HAVE_XIMGPROC
                thin.add(score(thinningBaseline(gray), truth, width), name);
#endif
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
#ifdef TOONALGO_HAVE_XIMGPROC
        thin.add(score(thinningBaseline(gray), truth, width), f.stem().string());
#endif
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

int speedMode(const std::string& dir)
{
    const std::vector<fs::path> all = icons(dir, 100000);
    for (int size : {1024, 2048}) {
        // A grid of icons at 8 px per unit (192 px cells), 4 px lines.
        std::vector<Stroke> strokes;
        const int cells = size / 200;
        size_t k = 0;
        for (int cy = 0; cy < cells; ++cy)
            for (int cx = 0; cx < cells; ++cx, ++k) {
                StrokeGraph g = iconAt(all[k % all.size()], 8, 4);
                transformGraph(g, Eigen::Affine2d(Eigen::Translation2d(cx * 200.0 + 4, cy * 200.0 + 4)), false);
                for (const Stroke& s : g.strokes()) {
                    Stroke c = s;
                    c.from = c.to = -1;
                    strokes.push_back(std::move(c));
                }
            }
        const size_t n = strokes.size();
        const cv::Mat gray = grayOf(graphFromStrokes(std::move(strokes), size, size, 1e-6));
        // This is a shared virtual machine whose speed drifts by ±20 % over minutes: five runs, and the
        // one of median total time is reported, with the fastest.
        std::vector<std::pair<double, VectorizeResult>> runs;
        for (int rep = 0; rep < 5; ++rep) {
            const auto t0 = std::chrono::steady_clock::now();
            VectorizeResult r = vectorizeImage(gray);
            runs.emplace_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), std::move(r));
        }
        std::sort(runs.begin(), runs.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
        const auto& [total, r] = runs[runs.size() / 2];
        std::printf("%d² with %zu strokes (%d ink pixels moving): median %.2f s (fastest %.2f s) —", size, n, r.movingPixels, total, runs.front().first);
        for (const auto& [stage, s] : r.stageSeconds) std::printf(" %s %.0f ms", stage.c_str(), 1000 * s);
        std::printf("; %d output strokes\n", r.graph.strokeCount());
    }
    return 0;
}

}  // namespace

int main(int argc, char** argv)
{
    if (argc < 3) {
        std::fprintf(stderr, "usage: bench_vectorize icons|hanzi|speed|selection DIR [--max N]\n");
        return 2;
    }
    const std::string mode = argv[1], dir = argv[2];
    int max = 60;
    for (int i = 3; i + 1 < argc; ++i)
        if (std::string(argv[i]) == "--max") max = std::stoi(argv[i + 1]);
        else if (std::string(argv[i]) == "--turn-threshold") oursParams.reverse.turnThreshold = std::stod(argv[i + 1]);
    try {
        if (mode == "icons") return iconsMode(dir, max);
        if (mode == "speed") return speedMode(dir);
        if (mode == "hanzi") return hanziMode(dir, max);
        if (mode == "selection") return selectionMode(dir, max);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "error: %s\n", e.what());
        return 1;
    }
    std::fprintf(stderr, "unknown mode %s\n", mode.c_str());
    return 2;
}
