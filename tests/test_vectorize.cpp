// Vectorization, stage 1 (seed 4.4.1): gradient clustering contracts the ink onto its centerlines.
#include "test_support.h"

#include "toonalgo/core/build_nodes.h"
#include "toonalgo/core/transform.h"
#include "toonalgo/io/graph_file.h"
#include "toonalgo/render/render.h"
#include "toonalgo/core/resample.h"
#include "toonalgo/core/spatial_index.h"
#include "toonalgo/core/validate.h"
#include "toonalgo/vectorize/base_centerlines.h"
#include "toonalgo/vectorize/gradient_clustering.h"
#include "toonalgo/vectorize/topology.h"
#include "toonalgo/vectorize/vectorize.h"

#include <QTest>

#include <opencv2/imgproc.hpp>

using namespace toonalgo;
using toonalgo::test::makeStroke;

namespace {

cv::Mat grayOf(const StrokeGraph& g)
{
    RenderOptions o;
    o.ink = {0, 0, 0, 1};
    const cv::Mat bgra = renderGraph(g, o).toBgra8();
    cv::Mat gray;
    cv::cvtColor(bgra, gray, cv::COLOR_BGRA2GRAY);
    return gray;
}

// The building-bridge icon (Tabler, MIT) as 6 px line art at 240 px, as `toonalgo demo` draws it.
StrokeGraph bridgeAt6px()
{
    StrokeGraph truth = loadGraph(std::string(TOONALGO_SAMPLES) + "/tabler/building-bridge.svg");
    transformGraph(truth, Eigen::Affine2d(Eigen::Scaling(10.0)), false);
    truth.canvasWidth = truth.canvasHeight = 240;
    for (int i = 0; i < truth.strokeCount(); ++i)
        for (double& w : truth.stroke(i).width) w = 6;
    return truth;
}

}  // namespace

class TestVectorize : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void clusteringFindsTheCenterlineAndTheRadius()
    {
        // A line 8 px wide along y = 40.5: the cluster lies on it, and the radius is about 4 px.
        const StrokeGraph g = graphFromStrokes({makeStroke({Vec2(20, 40.5), Vec2(180, 40.5)}, 8)}, 200, 80, 1e-9);
        const PixelCluster c = clusterPixels(grayOf(g));
        QVERIFY(c.points.size() > 200);
        int inside = 0;
        for (size_t i = 0; i < c.points.size(); ++i) {
            const Vec2& p = c.points[i];
            if (p.x() < 40 || p.x() > 160) continue;  // away from the round caps
            ++inside;
            QVERIFY2(std::abs(p.y() - 40.5) < 0.75, qPrintable(QString("%1 %2").arg(p.x()).arg(p.y())));
            QVERIFY2(c.radius[i] > 3.0 && c.radius[i] < 5.5, qPrintable(QString::number(c.radius[i])));
        }
        QVERIFY(inside > 150);
        QVERIFY(c.iterations < 200);
    }

    void clusterCentresAreSubPixel()
    {
        // Horizontal lines 3–6 px wide, a quarter pixel off the pixel lattice: the seed's contracted pixels
        // stop on a half-pixel lattice, 0.25 px off the true centre; refined across the line, within 0.05 px.
        for (const double width : {3.0, 4.0, 5.0, 6.0}) {
            const StrokeGraph g = graphFromStrokes({makeStroke({Vec2(20, 40.25), Vec2(180, 40.25)}, width)}, 200, 80, 1e-9);
            const cv::Mat gray = grayOf(g);
            auto meanOffset = [&](const PixelCluster& c) {
                double sum = 0;
                int n = 0;
                for (const Vec2& p : c.points)
                    if (p.x() > 40 && p.x() < 160) sum += std::abs(p.y() - 40.25), ++n;
                return n > 100 ? sum / n : 1e9;
            };
            ClusteringParams seed;
            seed.centreRefinement = 0;
            const double literal = meanOffset(clusterPixels(gray, seed)), refined = meanOffset(clusterPixels(gray));
            QVERIFY2(std::abs(literal - 0.25) < 0.02, qPrintable(QString::number(literal)));
            QVERIFY2(refined < 0.05, qPrintable(QString("%1 px wide: %2").arg(width).arg(refined)));
        }
    }

    void parallelLinesStaySeparate()
    {
        // Two lines 6 px wide, 20 px apart: two clusters, each on its own centerline.
        const StrokeGraph g = graphFromStrokes({makeStroke({Vec2(20, 30.5), Vec2(180, 30.5)}, 6), makeStroke({Vec2(20, 50.5), Vec2(180, 50.5)}, 6)},
                                               200, 80, 1e-9);
        const PixelCluster c = clusterPixels(grayOf(g));
        int near30 = 0, near50 = 0, between = 0;
        for (const Vec2& p : c.points) {
            if (p.x() < 40 || p.x() > 160) continue;
            if (std::abs(p.y() - 30.5) < 0.75) ++near30;
            else if (std::abs(p.y() - 50.5) < 0.75) ++near50;
            else ++between;
        }
        QVERIFY(near30 > 100 && near50 > 100);
        QCOMPARE(between, 0);
    }

    void topologyOfATee()
    {
        // A T: endpoints at the three tips, one junction where they meet, three segments.
        const StrokeGraph g = graphFromStrokes({makeStroke({Vec2(20, 30.5), Vec2(180, 30.5)}, 6), makeStroke({Vec2(100.5, 30.5), Vec2(100.5, 130)}, 6)},
                                               200, 160, 1e-9);
        const PixelCluster c = clusterPixels(grayOf(g));
        const Topology t = extractTopology(c);
        QCOMPARE(t.endpoints.size(), size_t(3));
        QCOMPARE(t.junctions.size(), size_t(1));
        QCOMPARE(t.segments.size(), size_t(3));
        const Vec2 j = c.points[t.junctions[0]];
        QVERIFY2((j - Vec2(100.5, 30.5)).norm() < 4, qPrintable(QString("%1 %2").arg(j.x()).arg(j.y())));
        for (int e : t.endpoints) {
            const Vec2 p = c.points[e];
            const double tip = std::min({(p - Vec2(20, 30.5)).norm(), (p - Vec2(180, 30.5)).norm(), (p - Vec2(100.5, 130)).norm()});
            QVERIFY2(tip < 4 + 2 * 3 + 1, qPrintable(QString("%1 %2").arg(p.x()).arg(p.y())));  // tips retract by ≤ 2r
        }
    }

    void topologyOfACornerAndARing()
    {
        const StrokeGraph corner = graphFromStrokes({makeStroke({Vec2(30, 30), Vec2(150, 30), Vec2(150, 120)}, 6)}, 200, 160, 1e-9);
        const Topology tc = extractTopology(clusterPixels(grayOf(corner)));
        QCOMPARE(tc.endpoints.size(), size_t(2));
        QCOMPARE(tc.junctions.size(), size_t(0));
        QCOMPARE(tc.segments.size(), size_t(1));
        // A ring: the global MST cuts it, the local MSTs at the leaves close it again — one loop.
        Stroke ring;
        for (int k = 0; k < 96; ++k) ring.points.emplace_back(100 + 50 * std::cos(2 * M_PI * k / 96), 80 + 50 * std::sin(2 * M_PI * k / 96));
        ring.closed = true;
        ring.fillAttributes(6);
        const Topology tr = extractTopology(clusterPixels(grayOf(graphFromStrokes({ring}, 200, 160, 1e-9))));
        QCOMPARE(tr.endpoints.size(), size_t(0));
        QCOMPARE(tr.junctions.size(), size_t(0));
        QCOMPARE(tr.segments.size(), size_t(1));
        QVERIFY(tr.segments[0].loop);
    }

    void baseCenterlinesOfATee()
    {
        // The base method on a T: three strokes meeting at one node, on the true centerlines (the seed's
        // Centerline Error: mean distance of dense samples to the ground truth), widths about 6 px.
        const StrokeGraph truth = graphFromStrokes({makeStroke({Vec2(20, 30.5), Vec2(180, 30.5)}, 6), makeStroke({Vec2(100.5, 30.5), Vec2(100.5, 130)}, 6)},
                                                   200, 160, 1e-9);
        const PixelCluster c = clusterPixels(grayOf(truth));
        const StrokeGraph g = baseCenterlines(c, extractTopology(c), 200, 160);
        QVERIFY(findProblems(g).empty());
        QCOMPARE(g.strokeCount(), 3);
        int junctions = 0;
        for (const Node& n : g.nodes()) junctions += n.valence() == 3;
        QCOMPARE(junctions, 1);
        const StrokeIndex gt(truth);
        double sum = 0, widths = 0;
        int samples = 0;
        for (const Stroke& s : g.strokes()) {
            for (const Vec2& p : resampleSpacing(s, 0.5).points) {
                sum += gt.nearest(p).distance;
                ++samples;
            }
            widths += s.meanWidth();
        }
        const double error = sum / samples;
        qInfo("centerline error %.3f px (%.1f%% of the 6 px thickness)", error, 100 * error / 6);
        QVERIFY2(error < 0.6, qPrintable(QString::number(error)));
        QVERIFY(widths / 3 > 4 && widths / 3 < 9);
    }

    void everySegmentOfTwoCyclesGetsACenterline()
    {
        // The building-bridge icon as 6 px line art (as `toonalgo demo` draws it): two cycles closed by
        // the towers and the hanger. Every topology segment must be reachable in the cluster graph, so
        // each becomes a stroke and every ground-truth line is covered. Regression: an asymmetric cluster
        // graph (edge only when the lower index's radius reached) left the three verticals unreachable.
        const StrokeGraph truth = bridgeAt6px();
        const PixelCluster c = clusterPixels(grayOf(truth));
        const Topology t = extractTopology(c);
        const StrokeGraph g = baseCenterlines(c, t, 240, 240);
        QCOMPARE(g.strokeCount(), static_cast<int>(t.segments.size()));
        const StrokeIndex out(g);
        int missed = 0, samples = 0;
        for (const Stroke& s : truth.strokes())
            for (const Vec2& p : resampleSpacing(s, 2.0).points) {
                missed += out.nearest(p).distance > 4.0;  // ends and junction corners stay within 4 px
                ++samples;
            }
        qInfo("%d of %d ground-truth samples farther than 4 px from the output", missed, samples);
        QVERIFY2(missed * 20 < samples, qPrintable(QString("%1 of %2 missed").arg(missed).arg(samples)));
    }

    void sharpCornersLeaveNoKnots()
    {
        // The macro icon's cup (Tabler, 512 px, 12 px line): a zigzag of 56° and 90° corners. The smoothing
        // of eq. 4.1/4.2 cut the corners and left the centerline crossing itself at the middle one, a
        // loop far shorter than π × the width (all ink, no hole): a false crossing for the SPE, 4 widths
        // each. None may remain.
        std::vector<Vec2> zigzag;
        for (const auto& [x, y] : std::vector<std::pair<double, double>>{{7, 9}, {7, 3}, {10, 5}, {12, 3}, {14, 5}, {17, 3}, {17, 9}})
            zigzag.emplace_back(x * 512 / 24, y * 512 / 24);
        const StrokeGraph truth = graphFromStrokes({makeStroke(zigzag, 12)}, 512, 512, 1e-9);
        const StrokeGraph g = vectorizeImage(grayOf(truth)).graph;
        QVERIFY(g.strokeCount() >= 1);
        int knots = 0;
        for (const Stroke& st : g.strokes())
            for (int i = 0; i + 1 < st.size(); ++i)
                for (int j = i + 2; j + 1 < st.size(); ++j) {
                    const Vec2 a = st.points[i], r = st.points[i + 1] - a, b = st.points[j], q = st.points[j + 1] - b;
                    const double den = r.x() * q.y() - r.y() * q.x();
                    if (std::abs(den) < 1e-12) continue;
                    const double t = ((b - a).x() * q.y() - (b - a).y() * q.x()) / den, u = ((b - a).x() * r.y() - (b - a).y() * r.x()) / den;
                    knots += t > 0 && t < 1 && u > 0 && u < 1;
                }
        QCOMPARE(knots, 0);
    }

    void cornersKeepTheirCenterline()
    {
        // Eq. 4.2's round window (σ = r) averages both arms at a corner and pulls the centerline inwards:
        // at 12 px lines most of the CE came from within 1.5 widths of corners (bench_vectorize widths,
        // fit half). A window a third as long along the line (CenterlineParams::smoothingAlong, not the
        // default: see manuals/vectorization.md) keeps the corner; so does the default σ = r/4 (brush ink).
        const double w = 12;
        const StrokeGraph truth = graphFromStrokes({makeStroke({Vec2(40, 200), Vec2(40, 40), Vec2(200, 40), Vec2(280, 150)}, w)}, 320, 240, 1e-9);
        const cv::Mat gray = grayOf(truth);
        const StrokeIndex gt(truth);
        auto nearCorners = [&](double along, double* mean, double sigma = 1.0) {
            VectorizeParams p;
            p.centerlines.smoothingSigma = sigma;  // the seed's σ = r (the default is r/4: see below)
            p.centerlines.smoothingAlong = along;
            const StrokeGraph g = vectorizeImage(gray, p).graph;
            double worst = 0, sum = 0;
            int n = 0;
            for (const Stroke& s : g.strokes())
                for (const Vec2& q : resampleSpacing(s, 0.5).points)
                    if ((q - Vec2(40, 40)).norm() < 1.5 * w || (q - Vec2(200, 40)).norm() < 1.5 * w) {
                        const double d = gt.nearest(q).distance;
                        worst = std::max(worst, d);
                        sum += d;
                        ++n;
                    }
            *mean = n ? sum / n : 1e9;
            return worst;
        };
        double meanSeed = 0, meanNow = 0;
        const double seed = nearCorners(1.0, &meanSeed), now = nearCorners(0.35, &meanNow);
        qInfo("12 px corners (90°, 54°): farthest from the true centerline %.2f px, mean %.3f px (the seed's round window %.2f, %.3f px)", now, meanNow, seed,
              meanSeed);
        QVERIFY2(now < 0.6 * seed, qPrintable(QString("%1 vs %2").arg(now).arg(seed)));
        QVERIFY2(meanNow < 0.4 * meanSeed, qPrintable(QString("%1 vs %2").arg(meanNow).arg(meanSeed)));
        // The default's smaller σ (r/4 away from junctions) keeps the corners too, with the round window.
        double meanDefault = 0;
        const double byDefault = nearCorners(1.0, &meanDefault, CenterlineParams{}.smoothingSigma);
        qInfo("the default σ = r/4: farthest %.2f px, mean %.3f px", byDefault, meanDefault);
        QVERIFY2(byDefault < 0.6 * seed, qPrintable(QString("%1 vs %2").arg(byDefault).arg(seed)));
        QVERIFY2(meanDefault < 0.4 * meanSeed, qPrintable(QString("%1 vs %2").arg(meanDefault).arg(meanSeed)));
    }

    void aStemTheClusterGraphBreaksKeepsItsCenterline()
    {
        // The macro icon at 512 px with 3 px lines: the stem's topology segment runs over a gap that
        // only the skeleton's restored loops bridge (its last points are not reachable on the cluster
        // graph), and the base centerlines dropped the whole stem. That leg now follows the skeleton.
        StrokeGraph truth = loadGraph(std::string(TOONALGO_TEST_DATA) + "/vectorize/macro.svg");
        transformGraph(truth, Eigen::Affine2d(Eigen::Scaling(512.0 / 24)), false);
        truth.canvasWidth = truth.canvasHeight = 512;
        for (int i = 0; i < truth.strokeCount(); ++i)
            for (double& w : truth.stroke(i).width) w = 3;
        const PixelCluster c = clusterPixels(grayOf(truth));
        const StrokeGraph g = baseCenterlines(c, extractTopology(c), 512, 512);
        const StrokeIndex out(g);
        int missed = 0;
        for (double y = 240; y <= 400; y += 4) missed += out.nearest(Vec2(256, y)).distance > 1.5;  // the stem, x = 12 units
        QCOMPARE(missed, 0);
    }

    void sleepingPixelsStopWhereThePlainLoopStops()
    {
        // The simulation tests a pixel only when an opposing pixel could stop it (gradient_clustering.cpp
        // bounds the steps from the along-line distance and the cells searched). The plain loop tests every
        // moving pixel every step. On the six sample icons (Tabler, MIT) drawn at 3, 6 and 11 px, thin, thick
        // and odd, with their junctions, loops and round caps, the contracted points must be the same to
        // the last bit: a bound that is not safe stops some pixel a step late.
        StrokeGraph page;
        page.canvasWidth = 720;
        page.canvasHeight = 480;
        const char* icons[] = {"bike", "building-bridge", "cat", "fish", "star", "tree"};
        const double widths[] = {3, 6, 11};
        for (int k = 0; k < 18; ++k) {
            StrokeGraph icon = loadGraph(std::string(TOONALGO_SAMPLES) + "/tabler/" + icons[k % 6] + ".svg");
            transformGraph(icon, Eigen::Affine2d(Eigen::Translation2d(120.0 * (k % 6), 160.0 * (k / 6)) * Eigen::Scaling(k / 6 == 2 ? 5.0 : 4.5)), false);
            for (Stroke s : icon.strokes()) {
                s.from = s.to = -1;
                for (double& w : s.width) w = widths[k / 6];
                page.addStrokeWithNodes(std::move(s));
            }
        }
        const cv::Mat gray = grayOf(page);
        ClusteringParams plain;
        plain.sleep = false;
        const PixelCluster fast = clusterPixels(gray), slow = clusterPixels(gray, plain);
        QVERIFY(fast.points.size() > 3000);
        QCOMPARE(fast.iterations, slow.iterations);
        QCOMPARE(fast.points.size(), slow.points.size());
        int differ = 0;
        for (size_t i = 0; i < fast.points.size(); ++i)
            differ += fast.points[i] != slow.points[i] || fast.radius[i] != slow.radius[i] || fast.weight[i] != slow.weight[i];
        QCOMPARE(differ, 0);
    }

    void clusteringPinnedOnARealPage()
    {
        // building-bridge (Tabler, MIT) as 6 px line art at 240 px: the output of the clustering as the
        // previous implementation gave it (counts exact, sums to the printed digits). A speed change must
        // leave them alone.
        const StrokeGraph truth = bridgeAt6px();
        const PixelCluster c = clusterPixels(grayOf(truth));
        double sx = 0, sy = 0, sr = 0;
        long sw = 0;
        for (size_t i = 0; i < c.points.size(); ++i) {
            sx += c.points[i].x();
            sy += c.points[i].y();
            sr += c.radius[i];
            sw += c.weight[i];
        }
        qInfo("moving %d, iterations %d, points %zu, weights %ld, sums x %.6f y %.6f r %.6f", c.movingAtStart, c.iterations, c.points.size(), sw, sx, sy, sr);
        QCOMPARE(c.movingAtStart, 3340);
        QCOMPARE(c.iterations, 55);
        QCOMPARE(static_cast<int>(c.points.size()), 1545);
        QCOMPARE(sw, 3286L);
        QCOMPARE(QString::number(sx, 'f', 6), QStringLiteral("185328.492120"));
        QCOMPARE(QString::number(sy, 'f', 6), QStringLiteral("177944.310611"));
        QCOMPARE(QString::number(sr, 'f', 6), QStringLiteral("5990.800000"));
    }

    void clusterGraphHasEveryPairWithinReach()
    {
        // The topology's cluster graph (radius queries on a grid of cells) against all pairs: i–j is an
        // edge exactly when d < max(1, r_i) or d < max(1, r_j), each pair once, on a real page.
        const PixelCluster c = clusterPixels(grayOf(bridgeAt6px()));
        const Topology t = extractTopology(c);
        std::vector<std::pair<int, int>> truth, got(t.clusterEdges);
        const int n = static_cast<int>(c.points.size());
        for (int i = 0; i < n; ++i)
            for (int j = i + 1; j < n; ++j) {
                const double d2 = (c.points[i] - c.points[j]).squaredNorm(), ri = std::max(1.0, c.radius[i]), rj = std::max(1.0, c.radius[j]);
                if (d2 < ri * ri || d2 < rj * rj) truth.emplace_back(i, j);
            }
        std::sort(got.begin(), got.end());
        QVERIFY(truth.size() > 3000);
        QCOMPARE(got.size(), truth.size());
        QVERIFY(got == truth);
    }

    void centerlinesTheSameOnEitherThreadCount()
    {
        // 4×4 bridges (960 px, 15 000 segment points: two threads split the segments from 8 000): one
        // thread and two give the same strokes, point for point.
        cv::Mat page;
        cv::repeat(grayOf(bridgeAt6px()), 4, 4, page);
        const PixelCluster c = clusterPixels(page);
        const Topology t = extractTopology(c);
        size_t points = 0;
        for (const TopologySegment& seg : t.segments) points += seg.points.size();
        QVERIFY(points > 8000);
        CenterlineParams one, two;
        one.threads = 1;
        two.threads = 2;
        const StrokeGraph a = baseCenterlines(c, t, page.cols, page.rows, one), b = baseCenterlines(c, t, page.cols, page.rows, two);
        QVERIFY(a.strokeCount() > 16 * 10);
        QCOMPARE(b.strokeCount(), a.strokeCount());
        for (int i = 0; i < a.strokeCount(); ++i) {
            QVERIFY(a.stroke(i).points == b.stroke(i).points);
            QVERIFY(a.stroke(i).width == b.stroke(i).width);
        }
    }

    void leavesMeetTheStemWhereTheyTouch()
    {
        // The macro icon at 512 px: two leaves leave the stem tangentially at its foot (256, 448), so the
        // ink is one line for ~40 px and splits into three. At 5 px the topology found junctions, a thin
        // cycle and a free stem end where the slits open (SPE 279 %); at 6 px the three lines side by side
        // became a filled area with five free ends around it (361 %). The only salient point near the foot
        // is now the foot itself, where the leaves, the stem and the bowl meet.
        for (double width : {5.0, 6.0}) {
            StrokeGraph truth = loadGraph(std::string(TOONALGO_TEST_DATA) + "/vectorize/macro.svg");
            transformGraph(truth, Eigen::Affine2d(Eigen::Scaling(512.0 / 24)), false);
            truth.canvasWidth = truth.canvasHeight = 512;
            for (int i = 0; i < truth.strokeCount(); ++i)
                for (double& w : truth.stroke(i).width) w = width;
            const VectorizeResult r = vectorizeImage(grayOf(truth));
            QVERIFY2(r.areas.empty(), qPrintable(QString("%1 px: %2 filled areas").arg(width).arg(r.areas.size())));
            int nearFoot = 0, foot = 0;
            for (const Node& n : r.graph.nodes()) {
                if (n.valence() == 2 || std::abs(n.pos.x() - 256) > 40) continue;
                if ((n.pos - Vec2(256, 448)).norm() < width) foot = std::max(foot, n.valence());
                else if (n.pos.y() > 360) ++nearFoot;
            }
            QVERIFY2(nearFoot == 0, qPrintable(QString("%1 px: %2 salient points above the foot").arg(width).arg(nearFoot)));
            QVERIFY2(foot >= 4, qPrintable(QString("%1 px: the foot has valence %2").arg(width).arg(foot)));
        }
    }

    void blankImageGivesNothing()
    {
        const cv::Mat white(50, 50, CV_8U, cv::Scalar(255));
        QVERIFY(clusterPixels(white).points.empty());
    }
};

QTEST_GUILESS_MAIN(TestVectorize)
#include "test_vectorize.moc"
