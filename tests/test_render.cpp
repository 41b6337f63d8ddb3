// The rasterizer: exact coverage where the math gives it, and agreement with rsvg-convert's rendering
// of our own SVG (intersection over union of ink ≥ 0.98).
#include "test_support.h"

#include "toonalgo/core/atomic_file.h"
#include "toonalgo/core/build_nodes.h"
#include "toonalgo/io/graph_file.h"
#include "toonalgo/io/svg_write.h"
#include "toonalgo/render/render.h"

#include <QTemporaryDir>
#include <QTest>

#include <opencv2/imgcodecs.hpp>

#include <cmath>

using namespace toonalgo;
using toonalgo::test::makeStroke;

namespace {

// Ink = alpha ≥ 0.5 on a transparent background.
cv::Mat inkMask(const cv::Mat& bgra8)
{
    std::vector<cv::Mat> ch;
    cv::split(bgra8, ch);
    return ch[3] >= 128;
}

double iou(const cv::Mat& a, const cv::Mat& b)
{
    const double inter = cv::countNonZero(a & b), uni = cv::countNonZero(a | b);
    return uni > 0 ? inter / uni : 1.0;
}

double compareWithRsvg(const StrokeGraph& g, double scale, bool outlines, const QString& dir)
{
    SvgWriteOptions o;
    o.outlines = outlines;
    const std::string svg = (dir + "/g.svg").toStdString(), png = (dir + "/rsvg.png").toStdString();
    writeFileAtomically(svg, writeSvg(g, o));
    RenderOptions ro;
    ro.scale = scale;
    ro.background = {1, 1, 1, 0};
    const cv::Mat ours = renderGraph(g, ro).toBgra8();
    const auto r = test::run(QStringLiteral(RSVG_CONVERT), {"-w", QString::number(ours.cols), "-h", QString::number(ours.rows),
                                                         QString::fromStdString(svg), "-o", QString::fromStdString(png)});
    if (r.exitCode != 0) qFatal("rsvg-convert failed: %s", qPrintable(r.err));
    const cv::Mat theirs = cv::imread(png, cv::IMREAD_UNCHANGED);
    if (theirs.size() != ours.size() || theirs.channels() != 4) qFatal("unexpected rsvg-convert output");
    return iou(inkMask(ours), inkMask(theirs));
}

}  // namespace

class TestRender : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void exactCoverageOfAStraightStroke()
    {
        // Width 4 centred on y = 10.5: rows 8.5 … 12.5 covered; pixel rows 9–11 fully, rows 8 and 12 half.
        StrokeGraph g = graphFromStrokes({makeStroke({Vec2(10, 10.5), Vec2(30, 10.5)}, 4)}, 40, 20, 1e-9);
        RenderOptions o;
        o.background = {1, 1, 1, 0};
        o.ink = {0, 0, 0, 1};
        const Raster r = renderGraph(g, o);
        const cv::Mat& px = r.premultiplied();
        QCOMPARE(px.at<cv::Vec4f>(7, 20)[3], 0.0f);
        QCOMPARE(px.at<cv::Vec4f>(8, 20)[3], 0.5f);
        QCOMPARE(px.at<cv::Vec4f>(9, 20)[3], 1.0f);
        QCOMPARE(px.at<cv::Vec4f>(11, 20)[3], 1.0f);
        QCOMPARE(px.at<cv::Vec4f>(12, 20)[3], 0.5f);
        QCOMPARE(px.at<cv::Vec4f>(13, 20)[3], 0.0f);
        // Round cap: the pixel centred 2 px beyond the end (31.5 from 30 is 1.5 < 2) is inked.
        QCOMPARE(px.at<cv::Vec4f>(10, 31)[3], 1.0f);
        QCOMPARE(px.at<cv::Vec4f>(10, 33)[3], 0.0f);
        // Scale 3: everything three times larger.
        o.scale = 3;
        const Raster big = renderGraph(g, o);
        QCOMPARE(big.width(), 120);
        QCOMPARE(big.premultiplied().at<cv::Vec4f>(25, 60)[3], 0.5f);  // edge at y = 3·8.5 = 25.5
    }

    void overlappingPartsOfOneStrokeDoNotDarken()
    {
        // A self-overlapping stroke at half opacity: the overlap is as light as the rest (union).
        StrokeGraph g = graphFromStrokes({makeStroke({Vec2(5, 10), Vec2(35, 10), Vec2(35, 11), Vec2(5, 11)}, 6)}, 40, 20, 1e-9);
        RenderOptions o;
        o.background = {1, 1, 1, 0};
        o.opacity = 0.5;
        const Raster r = renderGraph(g, o);
        QCOMPARE(r.premultiplied().at<cv::Vec4f>(10, 20)[3], 0.5f);
    }

    void matchesRsvgOnConstantWidthCenterlines()
    {
        QTemporaryDir dir;
        for (const char* name : {"/tabler/bike.svg", "/tabler/building-bridge.svg", "/tabler/cat.svg"}) {
            const StrokeGraph g = loadGraph(std::string(TOONALGO_SAMPLES) + name);
            const double score = compareWithRsvg(g, 10, false, dir.path());
            qInfo("%s: IoU %.4f", name, score);
            QVERIFY2(score >= 0.98, qPrintable(QString("%1: IoU %2").arg(name).arg(score)));
        }
        const StrokeGraph sketch = loadGraph(std::string(TOONALGO_SAMPLES) + "/strokestrip/phone.scap");
        const double score = compareWithRsvg(sketch, 3, false, dir.path());
        qInfo("phone.scap: IoU %.4f", score);
        QVERIFY2(score >= 0.98, qPrintable(QString("phone: IoU %1").arg(score)));
    }

    void matchesRsvgOnVariableWidthOutlines()
    {
        QTemporaryDir dir;
        StrokeGraph g = loadGraph(std::string(TOONALGO_SAMPLES) + "/tabler/fish.svg");
        for (int i = 0; i < g.strokeCount(); ++i) {
            Stroke& s = g.stroke(i);
            for (int k = 0; k < s.size(); ++k) s.width[k] = 0.6 + 1.8 * std::abs(std::sin(0.37 * k + i));
        }
        const double score = compareWithRsvg(g, 12, true, dir.path());
        qInfo("fish, variable width outlines: IoU %.4f", score);
        QVERIFY2(score >= 0.98, qPrintable(QString("IoU %1").arg(score)));
    }

    void overlaysOnionSkinAndContactSheet()
    {
        StrokeGraph a = graphFromStrokes({makeStroke({Vec2(10, 10), Vec2(30, 10)}, 4), makeStroke({Vec2(30, 10), Vec2(30, 30)}, 4),
                                          makeStroke({Vec2(30, 10), Vec2(50, 5)}, 4)}, 60, 40, 1e-9);
        RenderOptions o;
        o.showNodes = true;
        const cv::Mat img = renderGraph(a, o).toBgra8();
        // The junction at (30, 10) is red, the endpoint at (10, 10) green (BGRA).
        const cv::Vec4b junction = img.at<cv::Vec4b>(10, 30), endpoint = img.at<cv::Vec4b>(10, 10);
        QVERIFY(junction[2] > 200 && junction[1] < 60);
        QVERIFY(endpoint[1] > 140 && endpoint[2] < 60);

        StrokeGraph b = a;
        for (int i = 0; i < b.strokeCount(); ++i)
            for (Vec2& p : b.stroke(i).points) p.y() += 8;
        const cv::Mat onion = renderOnionSkin({a, b}, 1, RenderOptions{}).toBgra8();
        const cv::Vec4b earlier = onion.at<cv::Vec4b>(10, 20), current = onion.at<cv::Vec4b>(18, 20);
        QVERIFY(earlier[2] > earlier[1] + 40);  // red-tinted, half transparent over white
        QVERIFY(current[2] < 60);               // the current frame in ink

        const Raster sheet = contactSheet({renderGraph(a), renderGraph(b), renderGraph(a)}, {"a", "b", "a"}, 2);
        QCOMPARE(sheet.width(), 2 * (60 + 8) + 8);
        QCOMPARE(sheet.height(), 2 * (40 + 8 + 20) + 8);
    }
};

QTEST_GUILESS_MAIN(TestRender)
#include "test_render.moc"
