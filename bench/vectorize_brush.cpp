// bench_vectorize brush — brush ink whose width varies along the stroke (issue 16): our own
// pressure-varying strokes, cubic curves 256 px across whose width swells and tapers to a point at one or
// both ends (the way a brush or a pressure pen leaves them). Against the exact centerlines: CE (% of the
// stroke's mean width), how far each true tip is from the nearest free end of the result (in widths,
// the stroke's largest), the width profile's error, for reverse drawing, the base method and thinning.
#include "toonalgo/core/arc_length.h"
#include "toonalgo/core/spatial_index.h"
#include "toonalgo/vectorize/vectorize.h"
#include "vectorize_icons.h"
#include "vectorize_metrics.h"

#include <opencv2/imgcodecs.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>
#include <vector>

namespace toonalgo {
namespace {

struct BrushTally {
    double ce = 0, tip = 0, widthErr = 0, worstCe = 0, worstTip = 0;
    int n = 0, tips = 0, tipsWithin = 0;
    void print(const char* label) const
    {
        std::printf("%-16s CE %5.2f%% (worst %5.1f%%)  tip distance %.2f widths (worst %.2f), within one width %d of %d  width error %.1f%%\n", label, ce / n, worstCe,
                    tip / std::max(1, tips), worstTip, tipsWithin, tips, widthErr / n);
    }
};

// A stroke of the set: a cubic through four random points, `taper` 1 (start tapers) / 2 (both).
Stroke brushStroke(std::mt19937& rng, double size, double maxWidth, int taper)
{
    std::uniform_real_distribution<double> u(0.15 * size, 0.85 * size), phase(0, 6.283);
    const Vec2 p0(u(rng), u(rng)), p1(u(rng), u(rng)), p2(u(rng), u(rng)), p3(u(rng), u(rng));
    const double ph = phase(rng);
    Stroke s;
    const int n = 200;
    for (int i = 0; i <= n; ++i) {
        const double t = static_cast<double>(i) / n, m = 1 - t;
        s.points.push_back(m * m * m * p0 + 3 * m * m * t * p1 + 3 * m * t * t * p2 + t * t * t * p3);
        // Pressure: a swell along the stroke, the tapered ends going to a point over their fifth.
        const double swell = 0.8 + 0.2 * std::sin(2 * 3.14159265 * 1.5 * t + ph);
        const double head = std::min(1.0, t / 0.2), tail = taper == 2 ? std::min(1.0, (1 - t) / 0.2) : 1.0;
        s.width.push_back(std::max(0.8, maxWidth * swell * std::sqrt(head * tail)));
    }
    return s;
}

void scoreBrush(const StrokeGraph& out, const StrokeGraph& truth, double meanWidth, double maxWidth, BrushTally& t)
{
    const bench::Score sc = bench::score(out, truth, meanWidth);
    t.ce += sc.ce;
    t.worstCe = std::max(t.worstCe, sc.ce);
    const Stroke& s = truth.stroke(0);
    std::vector<Vec2> ends;
    for (const Node& nd : out.nodes())
        if (nd.valence() == 1) ends.push_back(nd.pos);
    for (const Vec2& tip : {s.points.front(), s.points.back()}) {
        double d = 1e9;
        for (const Vec2& e : ends) d = std::min(d, (e - tip).norm());
        const double inWidths = std::min(d, 4 * maxWidth) / maxWidth;
        t.tip += inWidths;
        t.worstTip = std::max(t.worstTip, inWidths);
        t.tipsWithin += inWidths <= 1.0;
        if (std::getenv("BENCH_VERBOSE") && inWidths > 1.0)
            std::printf("  missed tip (%.1f, %.1f), max width %.0f px: nearest free end %.1f px away\n", tip.x(), tip.y(), maxWidth, d);
        ++t.tips;
    }
    // Width profile: every output vertex against the width of the nearest true point.
    const StrokeIndex gt(truth);
    double err = 0;
    int m = 0;
    for (const Stroke& o : out.strokes())
        for (int i = 0; i < o.size(); ++i) {
            const auto hit = gt.nearest(o.points[i]);
            const Stroke& ts = truth.stroke(hit.stroke);
            const int k = std::clamp(static_cast<int>(std::lround(hit.segment + hit.t)), 0, ts.size() - 1);
            err += std::abs(o.width[i] - ts.width[k]);
            ++m;
        }
    t.widthErr += m ? 100 * err / m / meanWidth : 100;
    ++t.n;
}

}  // namespace

int brushMode(int count, const VectorizeParams& ours)
{
    using namespace toonalgo::bench;
    std::mt19937 rng(16);
    BrushTally o, b, th;
    VectorizeParams base = ours;
    base.reverseDrawing = false;
    for (int k = 0; k < count; ++k) {
        const double maxWidth = std::array<double, 3>{6, 10, 14}[k % 3];
        const int taper = 1 + (k / 3) % 2;
        StrokeGraph truth;
        truth.canvasWidth = truth.canvasHeight = 256;
        Stroke s = brushStroke(rng, 256, maxWidth, taper);
        if (strokeLength(s) < 6 * maxWidth) { --k; continue; }  // long enough to have a middle
        truth.addStrokeWithNodes(s);
        const cv::Mat gray = grayOf(truth);
        if (const char* save = std::getenv("BENCH_SAVE")) cv::imwrite(std::string(save) + "/brush-" + std::to_string(k) + ".png", gray);
        if (std::getenv("BENCH_VERBOSE")) std::printf("stroke %d\n", k);
        const double meanWidth = truth.stroke(0).meanWidth();
        scoreBrush(vectorizeImage(gray, ours).graph, truth, meanWidth, maxWidth, o);
        scoreBrush(vectorizeImage(gray, base).graph, truth, meanWidth, maxWidth, b);
        if (haveThinning()) scoreBrush(thinningBaseline(gray), truth, meanWidth, maxWidth, th);
    }
    std::printf("%d pressure-varying strokes at 256 px (largest widths 6/10/14 px; one or both ends tapered)\n", count);
    o.print("reverse drawing");
    b.print("base method");
    if (th.n) th.print("thinning (Z-S)");
    return 0;
}

}  // namespace toonalgo
