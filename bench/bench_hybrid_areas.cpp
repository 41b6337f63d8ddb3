// bench_hybrid_areas — centerlines of areas drawn as knotty strokes (seed 3.4.2, Fig. 3.11): the medial
// axis pruned by the scale axis (Giesen et al. 2009) against the raw medial axis and a twig-pruned one, on
// procedural hatched areas and thick strokes in three media. s is chosen on seeds 1–4, reported on 5–16.
//
//   bench_hybrid_areas [--figure OUT.png | --deform-figure OUT.png]   (the manual's pictures)
// Per drawing: strokes (the truth is one), the output's mean distance to the true centerline (px),
// coverage (share of the true centerline within max(2 px, w/4) of the output) and the IoU of the output's
// discs with the ink.
#include "toonalgo/core/build_nodes.h"
#include "toonalgo/hybrid/centerline_frame.h"
#include "toonalgo/hybrid/ewa_render.h"
#include "toonalgo/hybrid/medial_axis.h"
#include "toonalgo/hybrid/space_deformation.h"
#include "toonalgo/hybrid/splat_set.h"
#include "toonalgo/hybrid/textured_drawings.h"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

using namespace toonalgo;

namespace {

struct Case {
    StrokeGraph drawn;
    Polyline truth;
    double width;  // the area's full width, px
    Medium medium;
};

// One thick S stroke (width 8–20 px) of the given seed; its centerline is the truth.
StrokeGraph thickStroke(std::uint32_t seed, Polyline& truth, double& width)
{
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> U(0, 1);
    width = 8 + 12 * U(rng);
    const double a = 10 + 15 * U(rng), f = 30 + 30 * U(rng), ph = 6.28 * U(rng);
    StrokeGraph g;
    g.canvasWidth = 200, g.canvasHeight = 128;
    Stroke s;
    for (double u = 0; u <= 140; u += 4) s.points.emplace_back(30 + u, 64 + a * std::sin(u / f + ph) - a * std::sin(ph));
    s.width.assign(s.points.size(), width);
    truth.clear();
    const CenterlineFrame fr(s);
    for (double t = 0; t <= fr.length(); t += 1) truth.push_back(fr.at(t).point);
    g.addStrokeWithNodes(s);
    return g;
}

Case makeCase(int kind, std::uint32_t seed, Medium m)
{
    Case c;
    c.medium = m;
    if (kind == 0) {
        c.drawn = hatchedAreaScene(seed, &c.truth);
        c.width = 2 * 10 + c.drawn.stroke(0).width.front();
    } else {
        c.drawn = thickStroke(seed, c.truth, c.width);
    }
    return c;
}

double distanceTo(const Vec2& p, const Polyline& line)
{
    double best = 1e300;
    for (size_t k = 0; k + 1 < line.size(); ++k) {
        const Vec2 ab = line[k + 1] - line[k];
        const double t = std::clamp((p - line[k]).dot(ab) / std::max(ab.squaredNorm(), 1e-12), 0.0, 1.0);
        best = std::min(best, (p - (line[k] + t * ab)).norm());
    }
    return best;
}

// Leaf strokes shorter than the width at their junction dropped, once (the usual twig pruning, seed 4.4.2).
StrokeGraph prunedTwigs(const StrokeGraph& g)
{
    std::vector<Stroke> kept;
    for (int k = 0; k < g.strokeCount(); ++k) {
        const Stroke& s = g.stroke(k);
        const int vf = g.node(s.from).valence(), vt = g.node(s.to).valence();
        const bool leaf = (vf == 1) != (vt == 1);
        const double junctionWidth = vf == 1 ? s.width.back() : s.width.front();
        if (leaf && CenterlineFrame(s).length() < junctionWidth) continue;
        Stroke copy = s;
        copy.from = copy.to = -1;
        kept.push_back(copy);
    }
    return graphFromStrokes(kept, g.canvasWidth, g.canvasHeight, 1e-6);
}

struct Score {
    int strokes = 0;
    double offset = 0, coverage = 0, iou = 0;
};

Score score(const StrokeGraph& out, const Case& c, const cv::Mat& mask)
{
    Score s;
    s.strokes = out.strokeCount();
    std::vector<Vec2> samples;
    cv::Mat area(mask.size(), CV_8U, cv::Scalar(0));
    for (const Stroke& st : out.strokes()) {
        const CenterlineFrame f(st);
        for (double t = 0; t <= f.length(); t += 0.5) {
            const CenterlineFrame::Sample x = f.at(t);
            samples.push_back(x.point);
            cv::circle(area, cv::Point2d(x.point.x() - 0.5, x.point.y() - 0.5), static_cast<int>(std::lround(0.5 * x.width)), cv::Scalar(255), cv::FILLED);
        }
    }
    for (const Vec2& p : samples) s.offset += distanceTo(p, c.truth);
    s.offset /= std::max<size_t>(samples.size(), 1);
    const double reach = std::max(2.0, c.width / 4);
    int covered = 0;
    for (const Vec2& q : c.truth) {
        bool near = false;
        for (const Vec2& p : samples)
            if ((p - q).squaredNorm() <= reach * reach) {
                near = true;
                break;
            }
        covered += near;
    }
    // The band's ends lie half a width inside the pen's reach: the true centerline's ends are not axis.
    s.coverage = static_cast<double>(covered) / c.truth.size();
    s.iou = static_cast<double>(cv::countNonZero(area & mask)) / std::max(1, cv::countNonZero(area | mask));
    return s;
}

const char* mediumName(Medium m)
{
    return m == Medium::Pencil ? "pencil" : m == Medium::Charcoal ? "charcoal" : "brush";
}

struct Summary {
    double strokes = 0, worstStrokes = 0, offset = 0, worstOffset = 0, coverage = 0, worstCoverage = 1, iou = 0, worstIou = 1;
    int n = 0;
    void add(const Score& s)
    {
        ++n;
        strokes += s.strokes, worstStrokes = std::max<double>(worstStrokes, s.strokes);
        offset += s.offset, worstOffset = std::max(worstOffset, s.offset);
        coverage += s.coverage, worstCoverage = std::min(worstCoverage, s.coverage);
        iou += s.iou, worstIou = std::min(worstIou, s.iou);
    }
    void print(const char* label) const
    {
        std::printf("  %-26s strokes %5.1f / %3.0f   offset %5.2f / %5.2f px   coverage %.3f / %.3f   IoU %.3f / %.3f\n", label, strokes / n, worstStrokes,
                    offset / n, worstOffset, coverage / n, worstCoverage, iou / n, worstIou);
    }
};

// Every method on the seeds, one summary per method (s = 0: twig-pruned raw axis).
void run(const std::vector<std::uint32_t>& seeds, const std::vector<double>& scales, int kind)
{
    std::vector<Summary> sums(scales.size());
    for (std::uint32_t seed : seeds)
        for (Medium m : {Medium::Pencil, Medium::Charcoal, Medium::DryBrush}) {
            const Case c = makeCase(kind, seed, m);
            const cv::Mat rgba = inkRgba(drawTextured(c.drawn, m, seed));
            const cv::Mat mask = inkMask(rgba, 64);
            for (size_t k = 0; k < scales.size(); ++k) {
                ScaleAxisParams p;
                p.scale = scales[k] > 0 ? scales[k] : 1.0;
                StrokeGraph out = centerlinesFromArea(rgba, p);
                if (scales[k] <= 0) out = prunedTwigs(out);
                sums[k].add(score(out, c, mask));
            }
        }
    for (size_t k = 0; k < scales.size(); ++k) {
        char label[64];
        if (scales[k] <= 0) std::snprintf(label, sizeof label, "raw + twig pruning");
        else if (scales[k] == 1) std::snprintf(label, sizeof label, "raw medial axis (s = 1)");
        else std::snprintf(label, sizeof label, "scale axis s = %.2f", scales[k]);
        sums[k].print(label);
    }
}

void figure(const std::string& path)
{
    std::vector<cv::Mat> tiles;
    for (int kind : {0, 1}) {
        const Case c = makeCase(kind, 7, kind == 0 ? Medium::Charcoal : Medium::DryBrush);
        const cv::Mat scan = drawTextured(c.drawn, c.medium, 7);
        const cv::Mat rgba = inkRgba(scan);
        for (double s : {1.0, 1.5}) {
            ScaleAxisParams p;
            p.scale = s;
            const StrokeGraph out = centerlinesFromArea(rgba, p);
            cv::Mat big;
            cv::resize(scan, big, {}, 2, 2, cv::INTER_NEAREST);
            for (const Stroke& st : out.strokes())
                for (int v = 0; v + 1 < st.size(); ++v)
                    cv::line(big, cv::Point2d(2 * st.points[v].x(), 2 * st.points[v].y()), cv::Point2d(2 * st.points[v + 1].x(), 2 * st.points[v + 1].y()),
                             cv::Scalar(40, 40, 230), 2, cv::LINE_AA);
            char label[80];
            std::snprintf(label, sizeof label, "%s, %s: %d strokes", s == 1 ? "raw medial axis" : "scale axis s = 1.5", mediumName(c.medium), out.strokeCount());
            cv::putText(big, label, {6, 18}, cv::FONT_HERSHEY_SIMPLEX, 0.5, cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
            tiles.push_back(big);
        }
    }
    cv::Mat top, bottom, sheet;
    cv::hconcat(std::vector<cv::Mat>{tiles[0], tiles[1]}, top);
    cv::hconcat(std::vector<cv::Mat>{tiles[2], tiles[3]}, bottom);
    cv::vconcat(top, bottom, sheet);
    cv::imwrite(path, sheet);
    std::printf("wrote %s\n", path.c_str());
}

// The space-deformation flow on a pencil T: the input, φ on the splats alone, the drawing re-mapped after φ,
// then a line edit of the re-mapped drawing (the stem moved).
void deformFigure(const std::string& path)
{
    const StrokeGraph g = crossingScene();
    const cv::Mat scan = drawTextured(g, Medium::Pencil, 6);
    const LinesAreasDrawing before = buildLinesAreas(scan, g);
    const PlaneMap phi = bendField(Vec2(64, 64), 0.35 / 64, 1.12, 0.9);
    const LinesAreasDrawing after = spaceDeformed(before, phi);
    const HybridDrawing& d = after.drawing;
    StrokeGraph moved = d.graph;
    for (Vec2& p : moved.stroke(1).points) p += Vec2(12, 8);
    const int W = d.splats.width, H = d.splats.height;
    auto tile = [](const cv::Mat& img, const char* label) {
        cv::Mat big;
        cv::resize(img, big, {}, 2, 2, cv::INTER_NEAREST);
        cv::putText(big, label, {6, 18}, cv::FONT_HERSHEY_SIMPLEX, 0.45, cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
        return big;
    };
    const cv::Mat remapped = renderCanvas(placeSplats(d), d.splats.kernel, W, H);
    cv::Mat sheet;
    cv::hconcat(std::vector<cv::Mat>{tile(scan, "input (pencil)"),
                                     tile(renderCanvas(placeSplats(before.drawing, phi), d.splats.kernel, W, H), "splats through phi"),
                                     tile(remapped, "re-mapped"), tile(renderCanvas(placeSplats(d, moved), d.splats.kernel, W, H), "then the stem moved")},
                sheet);
    // The re-mapped boundary in red on the third tile.
    for (const auto& ring : after.boundary)
        for (const BoundaryPoint& b : ring) cv::circle(sheet, cv::Point2d(2 * 256 + 2 * b.point.x(), 2 * b.point.y()), 1, cv::Scalar(40, 40, 230), cv::FILLED);
    cv::imwrite(path, sheet);
    std::printf("wrote %s\n", path.c_str());
}

}  // namespace

int main(int argc, char** argv)
{
    std::setvbuf(stdout, nullptr, _IOLBF, 0);
    if (argc == 3 && std::string(argv[1]) == "--figure") {
        figure(argv[2]);
        return 0;
    }
    if (argc == 3 && std::string(argv[1]) == "--deform-figure") {
        deformFigure(argv[2]);
        return 0;
    }
    if (argc != 1) {
        std::fprintf(stderr, "usage: bench_hybrid_areas [--figure OUT.png | --deform-figure OUT.png]\n");
        return 2;
    }
    const std::vector<double> scales{0, 1.0, 1.1, 1.2, 1.3, 1.5, 1.8};
    std::vector<std::uint32_t> fit{1, 2, 3, 4}, held;
    for (std::uint32_t s = 5; s <= 16; ++s) held.push_back(s);
    for (int kind : {0, 1}) {
        const char* name = kind == 0 ? "hatched areas" : "thick strokes (8-20 px)";
        std::printf("%s, fit seeds 1-4 x 3 media (mean / worst):\n", name);
        run(fit, scales, kind);
        std::printf("%s, held-out seeds 5-16 x 3 media (mean / worst):\n", name);
        run(held, scales, kind);
    }
    return 0;
}
