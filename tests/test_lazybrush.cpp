// LazyBrush area masks (seed 5.4): enclosed areas fill, small gaps are bridged, inner labels make holes.
#include "test_support.h"

#include "toonalgo/core/build_nodes.h"
#include "toonalgo/segment/lazybrush.h"

#include <QTest>

#include <cmath>

using namespace toonalgo;

namespace {

Stroke circle(const Vec2& c, double r, const std::string& label, double gapRadians = 0)
{
    Stroke s;
    const int n = 120;
    for (int k = 0; k < n; ++k) {
        const double a = gapRadians + (2 * M_PI - gapRadians) * k / (gapRadians > 0 ? n - 1 : n);
        s.points.emplace_back(c.x() + r * std::cos(a), c.y() + r * std::sin(a));
    }
    s.closed = gapRadians == 0;
    s.width.assign(s.points.size(), 3.0);
    s.label = label;
    return s;
}

}  // namespace

class TestLazyBrush : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void enclosedAreaWithHoles()
    {
        const StrokeGraph g = graphFromStrokes({circle(Vec2(100, 100), 60, "face"), circle(Vec2(80, 90), 8, "eye"),
                                                circle(Vec2(120, 90), 8, "eye")}, 200, 200, 1e-6);
        const cv::Mat face = lazyBrushMask(g, "face");
        QCOMPARE(face.at<uchar>(120, 100), uchar(255));  // inside the face
        QCOMPARE(face.at<uchar>(90, 80), uchar(0));      // a hole where an eye is
        QCOMPARE(face.at<uchar>(90, 120), uchar(0));
        QCOMPARE(face.at<uchar>(10, 10), uchar(0));      // outside
        QCOMPARE(face.at<uchar>(100, 165), uchar(0));
        // Area: the disc of radius ~61.5 minus two eyes of radius ~9.5, within 3%.
        const double expected = M_PI * (61.5 * 61.5 - 2 * 9.5 * 9.5);
        const double area = cv::countNonZero(face);
        QVERIFY2(std::abs(area - expected) / expected < 0.03, qPrintable(QString("%1 vs %2").arg(area).arg(expected)));
        const cv::Mat eyes = lazyBrushMask(g, "eye");
        QCOMPARE(eyes.at<uchar>(90, 80), uchar(255));
        QCOMPARE(eyes.at<uchar>(120, 100), uchar(0));
    }

    void smallGapIsBridged()
    {
        // A circle of radius 60 open by 0.03 rad (a 1.8 px gap between stroke ends, 3 px wide strokes
        // close it visually; LazyBrush must not leak through it).
        const StrokeGraph g = graphFromStrokes({circle(Vec2(100, 100), 60, "o", 0.1)}, 200, 200, 1e-6);
        const cv::Mat m = lazyBrushMask(g, "o");
        QCOMPARE(m.at<uchar>(100, 100), uchar(255));
        QCOMPARE(m.at<uchar>(5, 5), uchar(0));
    }

    void unknownLabelGivesAnEmptyMask()
    {
        const StrokeGraph g = graphFromStrokes({circle(Vec2(50, 50), 20, "a")}, 100, 100, 1e-6);
        QCOMPARE(cv::countNonZero(lazyBrushMask(g, "zzz")), 0);
        LazyBrushParams p;
        p.scale = 2;
        QCOMPARE(lazyBrushMask(g, "a", p).cols, 200);
    }
};

QTEST_GUILESS_MAIN(TestLazyBrush)
#include "test_lazybrush.moc"
