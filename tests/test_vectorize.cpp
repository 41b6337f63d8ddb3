// Vectorization, stage 1 (seed 4.4.1): gradient clustering contracts the ink onto its centerlines.
#include "test_support.h"

#include "toonalgo/core/build_nodes.h"
#include "toonalgo/render/render.h"
#include "toonalgo/vectorize/gradient_clustering.h"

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

    void blankImageGivesNothing()
    {
        const cv::Mat white(50, 50, CV_8U, cv::Scalar(255));
        QVERIFY(clusterPixels(white).points.empty());
    }
};

QTEST_GUILESS_MAIN(TestVectorize)
#include "test_vectorize.moc"
