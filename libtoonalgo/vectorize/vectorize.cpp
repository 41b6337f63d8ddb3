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
    const double width = 2.0 * ridge[ridge.size() / 2];
    return width < 1.5 ? 4 : width < 3.0 ? 2 : 1;
}

namespace {

StrokeGraph finishCenterlines(const VectorizeResult& res, StrokeGraph g)
{
    // A leg can shrink to a point (a guide ending a line right at its crossing, the centres moved onto
    // the ink's): no stroke of zero length leaves the vectorization.
    std::vector<int> empty;
    for (int i = 0; i < g.strokeCount(); ++i)
        if (strokeLength(g.stroke(i).points, g.stroke(i).closed) <= 0) empty.push_back(i);
    if (!empty.empty()) g.removeStrokes(std::move(empty));
    if (!res.inkDistance.empty()) widthsFromInk(g, res.inkDistance, res.supersample);
    addAreaStrokes(g, res.areas);
    return g;
}

}  // namespace

void reassembleCenterlines(VectorizeResult& res) { res.graph = finishCenterlines(res, assembleCenterlines(res.junctions)); }

VectorizeResult vectorizeImage(const cv::Mat& gray, const VectorizeParams& p, const ProgressFn& progress)
{
    using Clock = std::chrono::steady_clock;
    VectorizeResult res;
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
    res.supersample = p.supersample > 0 ? p.supersample : chooseSupersampling(lines);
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
    if (p.centerlines.inkWidths) {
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
