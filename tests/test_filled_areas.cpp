// Filled areas (issue 16, seed 3.4.2's lines–areas hybrid): ink much wider than the lines becomes a
// closed, filled boundary next to the centerlines, and travels through JSON and SVG.
#include "test_support.h"

#include "toonalgo/core/atomic_file.h"
#include "toonalgo/core/transform.h"
#include "toonalgo/core/validate.h"
#include "toonalgo/io/graph_file.h"
#include "toonalgo/io/json_graph.h"
#include "toonalgo/io/svg_read.h"
#include "toonalgo/io/svg_write.h"
#include "toonalgo/krita/kra.h"
#include "toonalgo/render/render.h"
#include "toonalgo/vectorize/vectorize.h"

#include <QCoreApplication>
#include <QDir>
#include <QTemporaryDir>
#include <QTest>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

using namespace toonalgo;

namespace {

constexpr int kShift = 4;  // sub-pixel bits of OpenCV's anti-aliased drawing
cv::Point fixedPoint(double x, double y) { return {static_cast<int>(std::lround((x - 0.5) * 16)), static_cast<int>(std::lround((y - 0.5) * 16))}; }

// Black ink, anti-aliased, on white: a filled ellipse (centre, semi-axes, degrees) and lines.
void ellipseInk(cv::Mat& page, double cx, double cy, double a, double b, double angle)
{
    cv::ellipse(page, fixedPoint(cx, cy), cv::Size(static_cast<int>(a * 16), static_cast<int>(b * 16)), angle, 0, 360, cv::Scalar(0), cv::FILLED, cv::LINE_AA, kShift);
}
void lineInk(cv::Mat& page, double x0, double y0, double x1, double y1, int width)
{
    cv::line(page, fixedPoint(x0, y0), fixedPoint(x1, y1), cv::Scalar(0), width, cv::LINE_AA, kShift);
}
double inkArea(const cv::Mat& page)  // px²: the darkness summed
{
    return cv::sum(255 - page)[0] / 255.0;
}
int areaStrokes(const StrokeGraph& g, const char* fill = nullptr)
{
    int n = 0;
    for (const Stroke& s : g.strokes())
        if (isAreaStroke(s) && (!fill || s.properties.at("fill") == fill)) ++n;
    return n;
}
double iou(const cv::Mat& a, const cv::Mat& b)
{
    const cv::Mat ia = a < 128, ib = b < 128;
    return cv::countNonZero(ia & ib) / std::max(1.0, static_cast<double>(cv::countNonZero(ia | ib)));
}
cv::Mat grayOf(const StrokeGraph& g)
{
    RenderOptions o;
    o.ink = {0, 0, 0, 1};
    o.colorMode = ColorMode::Fixed;
    cv::Mat gray;
    cv::cvtColor(renderGraph(g, o).toBgra8(), gray, cv::COLOR_BGRA2GRAY);
    return gray;
}

}  // namespace

class TestFilledAreas : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void blobBecomesAFilledArea()
    {
        // A blot 120 × 70 px, rotated 20°, alone: its ink area measured, then with a 4 px line leaving it.
        cv::Mat blob(220, 260, CV_8U, cv::Scalar(255));
        ellipseInk(blob, 140, 110, 60, 35, 20);
        const double ink = inkArea(blob);
        QVERIFY(std::abs(ink - M_PI * 60 * 35) < 0.05 * ink);  // about the ellipse (OpenCV's is a polygon)
        cv::Mat page = blob.clone();
        lineInk(page, 10, 200, 100, 120, 4);
        const VectorizeResult r = vectorizeImage(page);
        QVERIFY(findProblems(r.graph).empty());
        QCOMPARE(static_cast<int>(r.areas.size()), 1);
        const double err = std::abs(r.areas[0].area - ink) / ink;
        qInfo("area %.1f px² against the ink's %.1f px² (%.2f %%)", r.areas[0].area, ink, 100 * err);
        QVERIFY2(err < 0.05, qPrintable(QString::number(err)));
        QCOMPARE(areaStrokes(r.graph), 1);
        // The line is a centerline from its free end to the blob, and nothing collapsed inside the blob.
        int lines = 0;
        bool reachesEnd = false;
        for (const Stroke& s : r.graph.strokes()) {
            if (isAreaStroke(s)) continue;
            ++lines;
            for (const Vec2& p : s.points) {
                const Vec2 q = p - Vec2(140, 110);
                const double c = std::cos(20 * M_PI / 180), si = std::sin(20 * M_PI / 180);
                const double u = (c * q.x() + si * q.y()) / 55, v = (-si * q.x() + c * q.y()) / 30;  // the blob shrunk by 5 px
                QVERIFY2(u * u + v * v > 1, qPrintable(QString("a centerline point inside the blob at %1 %2").arg(p.x()).arg(p.y())));
                reachesEnd = reachesEnd || (p - Vec2(10, 200)).norm() < 3;
            }
        }
        QCOMPARE(lines, 1);
        QVERIFY(reachesEnd);
        // Drawn, the result covers the page's ink.
        const double overlap = iou(grayOf(r.graph), page);
        qInfo("IoU of the drawn result with the page %.3f", overlap);
        QVERIFY(overlap > 0.9);
    }

    void thickRingIsAnAreaWithAHole()
    {
        // A solid ring 44 px thick (radii 60 and 16), wider than any line: one boundary, one hole, the
        // ring's area within 5 %.
        cv::Mat page(160, 160, CV_8U, cv::Scalar(255));
        cv::circle(page, fixedPoint(80, 80), 60 * 16, cv::Scalar(0), cv::FILLED, cv::LINE_AA, kShift);
        cv::circle(page, fixedPoint(80, 80), 16 * 16, cv::Scalar(255), cv::FILLED, cv::LINE_AA, kShift);
        const double ink = inkArea(page);
        const VectorizeResult r = vectorizeImage(page);
        QCOMPARE(static_cast<int>(r.areas.size()), 1);
        QCOMPARE(static_cast<int>(r.areas[0].holes.size()), 1);
        QVERIFY2(std::abs(r.areas[0].area - ink) < 0.05 * ink, qPrintable(QString("%1 vs %2").arg(r.areas[0].area).arg(ink)));
        QCOMPARE(areaStrokes(r.graph, "none"), 1);
        QCOMPARE(r.graph.strokeCount(), 2);  // no centerline of a ring that is an area
        QVERIFY(iou(grayOf(r.graph), page) > 0.95);
    }

    void linesAloneHaveNoArea()
    {
        // Line art 4, 8 and 16 px wide, junctions included, has no area.
        for (double width : {4.0, 8.0, 16.0}) {
            StrokeGraph truth = loadGraph(std::string(TOONALGO_SAMPLES) + "/tabler/building-bridge.svg");
            transformGraph(truth, Eigen::Affine2d(Eigen::Scaling(16.0)), false);
            truth.canvasWidth = truth.canvasHeight = 384;
            for (int i = 0; i < truth.strokeCount(); ++i)
                for (double& w : truth.stroke(i).width) w = width;
            const VectorizeResult r = vectorizeImage(grayOf(truth));
            QVERIFY2(r.areas.empty(), qPrintable(QString("%1 areas at %2 px").arg(r.areas.size()).arg(width)));
            QVERIFY(r.graph.strokeCount() > 5);
        }
    }

    void thinCrossingsAreNoArea()
    {
        // The Tabler topology-full icon at 512 px with 2 and 3 px lines: its X of two diagonal lines is no
        // blot. At 3 px the page's ridge median gives a line radius of 1 px, so the core radius fell to the
        // minimum; at the old minimum of 3 px the crossing reached it and became a 6 × 6 px area (the X
        // erased, four free ends).
        for (double width : {2.0, 3.0}) {
            StrokeGraph truth = loadGraph(std::string(TOONALGO_TEST_DATA) + "/vectorize/topology-full.svg");
            transformGraph(truth, Eigen::Affine2d(Eigen::Scaling(512.0 / 24)), false);
            truth.canvasWidth = truth.canvasHeight = 512;
            for (int i = 0; i < truth.strokeCount(); ++i)
                for (double& w : truth.stroke(i).width) w = width;
            const cv::Mat gray = grayOf(truth);
            QVERIFY2(separateAreas(gray).areas.empty(), qPrintable(QString("areas at %1 px").arg(width)));
            if (width == 3.0) {
                AreaParams old;
                old.minRadius = 3.0;
                old.depthRatio = old.coreDepth = 0;
                QCOMPARE(static_cast<int>(separateAreas(gray, old).areas.size()), 1);  // the failure this guards
            }
        }
    }

    void areasTravelThroughJsonAndSvg()
    {
        cv::Mat page(160, 160, CV_8U, cv::Scalar(255));
        cv::circle(page, fixedPoint(80, 80), 60 * 16, cv::Scalar(0), cv::FILLED, cv::LINE_AA, kShift);
        cv::circle(page, fixedPoint(80, 80), 16 * 16, cv::Scalar(255), cv::FILLED, cv::LINE_AA, kShift);
        lineInk(page, 5, 6, 150, 6, 4);
        const StrokeGraph g = vectorizeImage(page).graph;
        QCOMPARE(areaStrokes(g), 2);
        // JSON: "fill" and "hole-of" are stroke fields; the write → read → write is byte-identical.
        const std::string json = writeJsonGraph(g);
        QVERIFY(json.find("\"fill\"") != std::string::npos && json.find("\"hole-of\"") != std::string::npos);
        const StrokeGraph back = readJsonGraph(json);
        QCOMPARE(writeJsonGraph(back), json);
        QCOMPARE(areaStrokes(back, "none"), 1);
        // SVG: one even-odd filled path (boundary and hole), the graph exactly back through the metadata.
        const std::string svg = writeSvg(g);
        QVERIFY(svg.find("fill-rule=\"evenodd\"") != std::string::npos);
        QCOMPARE(writeJsonGraph(readSvg(svg)), json);
        // Drawn by rsvg-convert (a viewer that knows nothing of the metadata), the SVG is the page.
        const QString dir = QDir::tempPath() + "/toonalgo_areas_" + QString::number(QCoreApplication::applicationPid());
        QDir().mkpath(dir);
        const std::string svgPath = (dir + "/areas.svg").toStdString(), pngPath = (dir + "/areas.png").toStdString();
        writeFileAtomically(svgPath, writeSvg(g, [] { SvgWriteOptions o; o.defaultColor = "#000000"; return o; }()));
        QCOMPARE(QProcess::execute(RSVG_CONVERT, {"-b", "white", "-o", QString::fromStdString(pngPath), QString::fromStdString(svgPath)}), 0);
        cv::Mat drawn = cv::imread(pngPath, cv::IMREAD_GRAYSCALE);
        QCOMPARE(drawn.size(), page.size());
        const double overlap = iou(drawn, page);
        qInfo("IoU of rsvg-convert's drawing with the page %.3f", overlap);
        QVERIFY(overlap > 0.9);
        QDir(dir).removeRecursively();
        // Krita: the vector layer's content.svg has the area as one filled shape with its hole.
        const std::string shapes = kritaShapesSvg(g, 160, 160, 72);
        QVERIFY(shapes.find("krita:type=\"toonalgo-area\"") != std::string::npos);
        QVERIFY(shapes.find("fill-rule=\"evenodd\"") != std::string::npos);
        const size_t area = shapes.find("toonalgo-area");
        QCOMPARE(std::count(shapes.begin() + static_cast<long>(area), shapes.begin() + static_cast<long>(shapes.find("/>", area)), 'Z'), 2L);
    }

    void commandLineWritesTheArea()
    {
        // toonalgo vectorize on a PNG of a blot and a line: an SVG with the filled path, and the count.
        QTemporaryDir dir;
        cv::Mat page(220, 260, CV_8U, cv::Scalar(255));
        ellipseInk(page, 140, 110, 60, 35, 20);
        lineInk(page, 10, 200, 100, 120, 4);
        const std::string png = (dir.path() + "/blot.png").toStdString();
        cv::imwrite(png, page);
        QProcess p;
        p.start(TOONALGO_CLI, {"vectorize", QString::fromStdString(png), "-o", dir.path() + "/blot.svg", "--stats", dir.path() + "/s.json"});
        QVERIFY(p.waitForFinished(120000));
        QCOMPARE(p.exitCode(), 0);
        const std::string svg = readFile((dir.path() + "/blot.svg").toStdString()), stats = readFile((dir.path() + "/s.json").toStdString());
        QVERIFY(svg.find("fill-rule=\"evenodd\"") != std::string::npos);
        QVERIFY2(stats.find("\"filled_areas\": 1") != std::string::npos, stats.c_str());
        QCOMPARE(areaStrokes(loadGraph((dir.path() + "/blot.svg").toStdString())), 1);
    }
};

QTEST_GUILESS_MAIN(TestFilledAreas)
#include "test_filled_areas.moc"
