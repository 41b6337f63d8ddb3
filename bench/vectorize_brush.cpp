// bench_vectorize brush — brush ink whose width varies along the stroke (issue 16): our own
// pressure-varying strokes, cubic curves 256 px across whose width swells and tapers to a point at one or
// both ends (the way a brush or a pressure pen leaves them). Against the exact centerlines: CE (% of the
// stroke's mean width), how far each true tip is from the nearest free end of the result (in widths,
// the stroke's largest), the width profile's error, for reverse drawing, the base method and thinning.
#include "toonalgo/core/arc_length.h"
#include "toonalgo/core/resample.h"
#include "toonalgo/core/spatial_index.h"
#include "toonalgo/vectorize/vectorize.h"
#include "vectorize_icons.h"
#include "vectorize_metrics.h"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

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

// Where along the true stroke the CE comes from: each output sample by the arc fraction of its nearest
// true point — past an end (the nearest true point is the end itself), in a tapered fifth, or the
// body — and, in the body, whether the true stroke is sharply curved there (radius of curvature under
// the local width: the medial axis of a thick curved stroke is not its ink's ridge).
enum CePart { kBeyondEnd, kTaper, kBodyCurved, kBodyStraight, kCeParts };
constexpr const char* kCePartNames[kCeParts] = {"past an end", "tapered fifth", "body (curved)", "body"};

struct BrushTally {
    const char* name = "";
    double ce = 0, tip = 0, widthErr = 0, worstCe = 0, worstTip = 0;
    double part[kCeParts] = {0, 0, 0, 0}, partSamples[kCeParts] = {0, 0, 0, 0};
    int n = 0, tips = 0, tipsWithin = 0, worstCeStroke = -1, hidden = 0, hiddenWithin = 0;
    void print(const char* label) const
    {
        std::printf("%-16s CE %5.2f%% (worst %5.1f%%, stroke %d)  tip distance %.2f widths (worst %.2f), within one width %d of %d (of the visible: %d of %d)  width error %.1f%%\n",
                    label, ce / n, worstCe, worstCeStroke, tip / std::max(1, tips), worstTip, tipsWithin, tips, tipsWithin - hiddenWithin, tips - hidden, widthErr / n);
        if (!std::getenv("BENCH_VERBOSE")) return;
        std::printf("%-16s CE by part:", "");
        for (int k = 0; k < kCeParts; ++k) std::printf("  %s %.2f%% (%.0f%% of samples)", kCePartNames[k], part[k] / n, 100 * partSamples[k] / n);
        std::printf("\n");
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

// Signed curvature radius of the true stroke at vertex k (px; +inf where straight).
double curvatureRadius(const Stroke& s, int k)
{
    const int a = std::max(0, k - 3), b = std::min(s.size() - 1, k + 3);
    if (b - a < 2) return 1e9;
    const Vec2 p = s.points[a], q = s.points[k], r = s.points[b];
    const double twiceArea = std::abs((q - p).x() * (r - p).y() - (q - p).y() * (r - p).x());
    if (twiceArea < 1e-12) return 1e9;
    return (q - p).norm() * (r - q).norm() * (r - p).norm() / (2 * twiceArea);
}

void ceByPart(const StrokeGraph& out, const StrokeGraph& truth, double meanWidth, bool tailTapers, BrushTally& t)
{
    const StrokeIndex gt(truth);
    const Stroke& ts = truth.stroke(0);
    const std::vector<double> cum = cumulativeArcLength(ts.points, false);
    double sum[kCeParts] = {0, 0, 0, 0}, count[kCeParts] = {0, 0, 0, 0};
    int samples = 0;
    for (const Stroke& st : out.strokes())
        for (const Vec2& p : resampleSpacing(st, 0.5).points) {
            const NearestHit h = gt.nearest(p);
            const int k = h.segment;
            const double arc = cum[k] + h.t * (cum[k + 1] - cum[k]), f = arc / cum.back();
            const int v = std::clamp(static_cast<int>(std::lround(k + h.t)), 0, ts.size() - 1);
            CePart part = kBodyStraight;
            if ((f <= 1e-9 || f >= 1 - 1e-9) && h.distance > 0.5) part = kBeyondEnd;
            else if (f < 0.2 || (tailTapers && f > 0.8)) part = kTaper;
            else if (curvatureRadius(ts, v) < ts.width[v]) part = kBodyCurved;
            sum[part] += h.distance;
            count[part] += 1;
            ++samples;
        }
    for (int k = 0; k < kCeParts; ++k) {
        t.part[k] += samples ? 100 * sum[k] / samples / meanWidth : 0;
        t.partSamples[k] += samples ? count[k] / samples : 0;
    }
}

void scoreBrush(const StrokeGraph& out, const StrokeGraph& truth, double meanWidth, double maxWidth, bool tailTapers, int index, BrushTally& t)
{
    const bench::Score sc = bench::score(out, truth, meanWidth);
    t.ce += sc.ce;
    if (sc.ce > t.worstCe) t.worstCe = sc.ce, t.worstCeStroke = index;
    ceByPart(out, truth, meanWidth, tailTapers, t);
    const Stroke& s = truth.stroke(0);
    std::vector<Vec2> ends;
    for (const Node& nd : out.nodes())
        if (nd.valence() == 1) ends.push_back(nd.pos);
    const std::vector<double> cum = cumulativeArcLength(s.points, false);
    for (const Vec2& tip : {s.points.front(), s.points.back()}) {
        // A tip under the stroke's own ink elsewhere (a hook folded back, a tail ending on the body: a
        // part more than two widths of arc away covers it) shows no end in the image.
        const bool atStart = tip == s.points.front();
        bool covered = false;
        for (int i = 0; i < s.size() && !covered; ++i)
            covered = std::abs(cum[i] - (atStart ? 0.0 : cum.back())) > 2 * maxWidth && (s.points[i] - tip).norm() < 0.5 * s.width[i];
        t.hidden += covered;
        double d = 1e9;
        for (const Vec2& e : ends) d = std::min(d, (e - tip).norm());
        const double inWidths = std::min(d, 4 * maxWidth) / maxWidth;
        t.tip += inWidths;
        t.worstTip = std::max(t.worstTip, inWidths);
        t.tipsWithin += inWidths <= 1.0;
        t.hiddenWithin += covered && inWidths <= 1.0;
        if (std::getenv("BENCH_VERBOSE") && inWidths > 1.0)
            std::printf("  %s missed tip (%.1f, %.1f)%s, max width %.0f px: nearest free end %.1f px away\n", t.name, tip.x(), tip.y(), covered ? " under its own ink" : "", maxWidth, d);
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

// BENCH_SAVE's picture of one stroke: the ink in gray, at 3×, the true centerline green, thinning's
// blue, ours red, our free ends as red rings (BGR).
void saveOverlay(const std::string& file, const cv::Mat& gray, const StrokeGraph& truth, const StrokeGraph& ours, const StrokeGraph& thin)
{
    constexpr int margin = 6;
    cv::Mat inkMask = gray < 128;
    const cv::Rect box = (cv::boundingRect(inkMask) + cv::Point(-margin, -margin) + cv::Size(2 * margin, 2 * margin)) & cv::Rect(0, 0, gray.cols, gray.rows);
    const int k = std::max(4, 900 / std::max(box.width, box.height));
    const Vec2 origin(box.x, box.y);
    cv::Mat big, bgr;
    cv::resize(gray(box), big, cv::Size(), k, k, cv::INTER_NEAREST);
    big = 255 - (255 - big) / 3;  // the ink light, so the lines show
    cv::cvtColor(big, bgr, cv::COLOR_GRAY2BGR);
    auto draw = [&](const StrokeGraph& g, const cv::Scalar& colour) {
        for (const Stroke& s : g.strokes()) {
            std::vector<cv::Point> pts;
            for (const Vec2& p : s.points) pts.emplace_back(static_cast<int>(std::lround(k * (p.x() - origin.x()))), static_cast<int>(std::lround(k * (p.y() - origin.y()))));
            cv::polylines(bgr, pts, s.closed, colour, 1, cv::LINE_AA);
        }
    };
    draw(truth, {0, 170, 0});
    draw(thin, {220, 90, 0});
    draw(ours, {0, 0, 230});
    for (const Node& nd : ours.nodes())
        if (nd.valence() == 1) cv::circle(bgr, cv::Point(static_cast<int>(k * (nd.pos.x() - origin.x())), static_cast<int>(k * (nd.pos.y() - origin.y()))), 5, {0, 0, 230}, 1, cv::LINE_AA);
    cv::imwrite(file, bgr);
}

}  // namespace

int brushMode(int count, const std::string& half, const VectorizeParams& ours)
{
    using namespace toonalgo::bench;
    // The fit strokes (seed 16) are the ones the parameters were chosen on; the held-out ones (seed
    // 1016) were drawn once the defaults were fixed.
    const bool heldOut = half == "test";
    std::mt19937 rng(heldOut ? 1016 : 16);
    BrushTally o, b, th;
    o.name = "reverse drawing", b.name = "base method", th.name = "thinning";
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
        const double ce0 = o.ce, thin0 = th.ce;
        const StrokeGraph mine = vectorizeImage(gray, ours).graph;
        if (const char* save = std::getenv("BENCH_SAVE")) saveOverlay(std::string(save) + "/brush-" + std::to_string(k) + "-lines.png", gray, truth, mine, thinningBaseline(gray));
        scoreBrush(mine, truth, meanWidth, maxWidth, taper == 2, k, o);
        scoreBrush(vectorizeImage(gray, base).graph, truth, meanWidth, maxWidth, taper == 2, k, b);
        if (haveThinning()) scoreBrush(thinningBaseline(gray), truth, meanWidth, maxWidth, taper == 2, k, th);
        if (std::getenv("BENCH_VERBOSE")) std::printf("  CE %.2f%% (thinning %.2f%%), largest width %.0f px\n", o.ce - ce0, th.ce - thin0, maxWidth);
    }
    std::printf("%d pressure-varying strokes at 256 px (%s; largest widths 6/10/14 px; one or both ends tapered)\n", count, heldOut ? "held out, seed 1016" : "fit, seed 16");
    o.print(o.name);
    b.print(b.name);
    if (th.n) th.print("thinning (Z-S)");
    return 0;
}

}  // namespace toonalgo
