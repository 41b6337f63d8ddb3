// The vectorization pipeline (seed chapter 4) with super-sampling (4.5) and stage timings.
#include "toonalgo/vectorize/vectorize.h"

#include "toonalgo/core/arc_length.h"
#include "toonalgo/core/transform.h"
#include "toonalgo/vectorize/topology.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <chrono>
#include <ctime>
#include <optional>

namespace toonalgo {

cv::Mat lineArtOnWhite(const cv::Mat& image)
{
    cv::Mat img = image;
    if (img.depth() != CV_8U) img.convertTo(img, CV_8U, img.depth() == CV_16U ? 1.0 / 257.0 : 255.0);
    cv::Mat gray;
    if (img.channels() == 4) {  // transparent paper is white
        cv::Mat bgr(img.size(), CV_8UC3);
        for (int y = 0; y < img.rows; ++y)
            for (int x = 0; x < img.cols; ++x) {
                const cv::Vec4b p = img.at<cv::Vec4b>(y, x);
                const double al = p[3] / 255.0;
                for (int k = 0; k < 3; ++k) bgr.at<cv::Vec3b>(y, x)[k] = static_cast<uchar>(std::lround(p[k] * al + 255 * (1 - al)));
            }
        cv::cvtColor(bgr, gray, cv::COLOR_BGR2GRAY);
    } else if (img.channels() == 3) {
        cv::cvtColor(img, gray, cv::COLOR_BGR2GRAY);
    } else {
        gray = img;
    }
    return gray;
}

namespace {

int supersamplingForWidth(double width) { return width < 1.5 ? 4 : width < 3.0 ? 2 : 1; }

}  // namespace

int chooseSupersampling(const cv::Mat& gray)
{
    cv::Mat ink;
    cv::threshold(gray, ink, 127, 255, cv::THRESH_BINARY_INV);
    if (cv::countNonZero(ink) == 0) return 1;
    cv::Mat dist;
    cv::distanceTransform(ink, dist, cv::DIST_L2, cv::DIST_MASK_PRECISE);
    // Ridge of the distance transform: pixels not smaller than any 8-neighbour (the inscribed radius).
    cv::Mat dilated;
    cv::dilate(dist, dilated, cv::Mat());
    std::vector<float> ridge;
    for (int y = 0; y < dist.rows; ++y)
        for (int x = 0; x < dist.cols; ++x) {
            const float d = dist.at<float>(y, x);
            if (d > 0 && d >= dilated.at<float>(y, x)) ridge.push_back(d);
        }
    std::nth_element(ridge.begin(), ridge.begin() + ridge.size() / 2, ridge.end());
    return supersamplingForWidth(2.0 * ridge[ridge.size() / 2]);
}

namespace {

constexpr double kPi = 3.14159265358979323846;

// Where segments a0–a1 and b0–b1 cross strictly inside both, or nothing.
std::optional<Vec2> segmentCrossing(const Vec2& a0, const Vec2& a1, const Vec2& b0, const Vec2& b1)
{
    const Vec2 r = a1 - a0, q = b1 - b0, w = b0 - a0;
    const double den = r.x() * q.y() - r.y() * q.x();
    if (std::abs(den) < 1e-12) return std::nullopt;
    const double t = (w.x() * q.y() - w.y() * q.x()) / den, u = (w.x() * r.y() - w.y() * r.x()) / den;
    if (t <= 0 || t >= 1 || u <= 0 || u >= 1) return std::nullopt;
    return a0 + t * r;
}

// A stroke of width w that crosses itself over a loop shorter than π·w draws no hole: the loop is all ink
// (a loop of diameter D shows paper only when D > w). The smoothing of eq. 4.1/4.2 and the reverse
// drawing's joins leave such knots at sharp corners (bench_vectorize widths: the macro icon's cup); each
// reads as a false crossing. Cut them out at the crossing, and drop loop strokes at a node that short.
void removeInvisibleLoops(StrokeGraph& g)
{
    std::vector<int> knots;
    for (int si = 0; si < g.strokeCount(); ++si) {
        Stroke& st = g.stroke(si);
        if (st.size() < 4) continue;
        std::vector<double> widths = st.width;
        std::nth_element(widths.begin(), widths.begin() + widths.size() / 2, widths.end());
        const double limit = kPi * widths[widths.size() / 2];
        if (!st.closed && st.from == st.to && strokeLength(st.points, false) < limit) {
            knots.push_back(si);
            continue;
        }
        for (bool cut = true; cut;) {
            cut = false;
            const std::vector<double> arc = cumulativeArcLength(st.points, false);
            for (int i = 0; i + 1 < st.size() && !cut; ++i)
                for (int j = i + 2; j + 1 < st.size() && arc[j] - arc[i + 1] < limit && !cut; ++j)
                    if (const auto x = segmentCrossing(st.points[i], st.points[i + 1], st.points[j], st.points[j + 1])) {
                        // points 0..i, the crossing, points j+1..: the loop between goes
                        st.points.erase(st.points.begin() + i + 1, st.points.begin() + j + 1);
                        st.points.insert(st.points.begin() + i + 1, *x);
                        const double wx = 0.5 * (st.width[i] + st.width[j + 1]);
                        st.width.erase(st.width.begin() + i + 1, st.width.begin() + j + 1);
                        st.width.insert(st.width.begin() + i + 1, wx);
                        if (!st.time.empty()) st.time.clear();
                        if (!st.pressure.empty()) st.pressure.clear();
                        cut = true;
                    }
        }
    }
    if (!knots.empty()) {
        g.removeStrokes(std::move(knots));
        g.removeIsolatedNodes();
    }
}

StrokeGraph finishCenterlines(const VectorizeResult& res, StrokeGraph g)
{
    removeInvisibleLoops(g);
    // A leg can shrink to a point (a guide ending a line right at its crossing, the centres moved onto
    // the ink's): no stroke of zero length leaves the vectorization.
    std::vector<int> empty;
    for (int i = 0; i < g.strokeCount(); ++i)
        if (strokeLength(g.stroke(i).points, g.stroke(i).closed) <= 0) empty.push_back(i);
    if (!empty.empty()) g.removeStrokes(std::move(empty));
    if (!res.inkDistance.empty()) {
        repairMergedLines(g, res.inkDistance, res.supersample, res.mergedLines);
        widthsFromInk(g, res.inkDistance, res.supersample);
    }
    addAreaStrokes(g, res.areas);
    return g;
}

}  // namespace

void reassembleCenterlines(VectorizeResult& res) { res.graph = finishCenterlines(res, assembleCenterlines(res.junctions)); }

VectorizeResult vectorizeImage(const cv::Mat& gray, const VectorizeParams& p, const ProgressFn& progress)
{
    using Clock = std::chrono::steady_clock;
    VectorizeResult res;
    res.mergedLines = p.mergedLines;
    auto t0 = Clock::now();
    std::clock_t c0 = std::clock();
    auto lap = [&](const char* stage) {
        const auto t1 = Clock::now();
        const std::clock_t c1 = std::clock();
        res.stageSeconds.emplace_back(stage, std::chrono::duration<double>(t1 - t0).count());
        res.stageCpuSeconds.emplace_back(stage, static_cast<double>(c1 - c0) / CLOCKS_PER_SEC);
        t0 = t1;
        c0 = c1;
    };
    AreaSplit split = separateAreas(gray, p.areas);
    res.areas = std::move(split.areas);
    lap("areas");
    const cv::Mat& lines = split.lines;
    // With no area cut out, the areas' distance transform is the lines' (the same ink), and its ridge
    // median the radius chooseSupersampling would find again.
    const bool sameInk = !split.inkDistance.empty();
    res.supersample = p.supersample > 0 ? p.supersample : sameInk ? supersamplingForWidth(2.0 * split.lineRadius) : chooseSupersampling(lines);
    cv::Mat work = lines;
    if (res.supersample > 1) {  // bicubic super-sampling for thin strokes (seed 4.5)
        cv::resize(lines, work, cv::Size(), res.supersample, res.supersample, cv::INTER_CUBIC);
        lap("supersample");
    }
    const PixelCluster cluster = clusterPixels(work, p.clustering, [&](double f, std::string_view s) { return !progress || progress(0.6 * f, s); });
    res.movingPixels = cluster.movingAtStart;
    res.clusteredPixels = static_cast<int>(cluster.points.size());
    lap("clustering");
    reportProgress(progress, 0.6, "topology");
    const Topology topo = extractTopology(cluster);
    res.endpoints = static_cast<int>(topo.endpoints.size());
    res.junctionCount = static_cast<int>(topo.junctions.size());
    lap("topology");
    reportProgress(progress, 0.75, "centerlines");
    StrokeGraph base = baseCenterlines(cluster, topo, work.cols, work.rows, p.centerlines);

    if (res.supersample > 1) {
        transformGraph(base, Eigen::Affine2d(Eigen::Scaling(1.0 / res.supersample)), true);
        base.canvasWidth = gray.cols;
        base.canvasHeight = gray.rows;
    }
    lap("centerlines");
    // The output's widths from the ink (CenterlineParams::inkWidths); the stages keep the clustering's
    // conservative radius, which sizes the ambiguous regions better (bench_vectorize widths).
    if (p.centerlines.inkWidths && sameInk && res.supersample == 1) {
        res.inkDistance = split.inkDistance;
    } else if (p.centerlines.inkWidths) {
        cv::Mat ink;
        cv::threshold(work, ink, 127, 255, cv::THRESH_BINARY_INV);
        cv::distanceTransform(ink, res.inkDistance, cv::DIST_L2, cv::DIST_MASK_PRECISE);
    }
    if (!p.reverseDrawing) {
        res.graph = finishCenterlines(res, std::move(base));
        res.inkDistance.release();  // no junctions to edit
        return res;
    }
    reportProgress(progress, 0.9, "reverse drawing");
    res.junctions = analyseJunctions(base, p.reverse);
    reassembleCenterlines(res);
    lap("reverse drawing");
    reportProgress(progress, 1.0, "reverse drawing");
    return res;
}

}  // namespace toonalgo
