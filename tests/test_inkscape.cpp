// Inkscape, the SVG editor studios use, opens what we write: it renders our outlines as we do, and a
// drawing saved again by Inkscape reads back to the same stroke graph.
#include "test_support.h"

#include "toonalgo/core/atomic_file.h"
#include "toonalgo/io/graph_file.h"
#include "toonalgo/io/json_graph.h"
#include "toonalgo/io/svg_write.h"
#include "toonalgo/render/render.h"

#include <QTemporaryDir>
#include <QTest>

#include <opencv2/imgcodecs.hpp>

using namespace toonalgo;

namespace {

cv::Mat ink(const cv::Mat& bgra)
{
    std::vector<cv::Mat> ch;
    cv::split(bgra, ch);
    return ch[3] >= 128;
}

test::ProcessResult inkscape(const QStringList& args)
{
    // Headless: no display, no user preferences from the machine.
    qputenv("QT_QPA_PLATFORM", "offscreen");
    return test::run(QStringLiteral(INKSCAPE), args);
}

}  // namespace

class TestInkscape : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void rendersOurOutlinesAsWeDo()
    {
        QTemporaryDir dir;
        StrokeGraph g = loadGraph(std::string(TOONALGO_SAMPLES) + "/tabler/tree.svg");
        for (int i = 0; i < g.strokeCount(); ++i)  // variable widths, which only the outlines can carry
            for (int k = 0; k < g.stroke(i).size(); ++k) g.stroke(i).width[k] = 1.0 + 0.08 * (k % 11);
        SvgWriteOptions o;
        o.outlines = true;
        const QString svg = dir.path() + "/tree.svg", png = dir.path() + "/tree.png";
        writeFileAtomically(svg.toStdString(), writeSvg(g, o));
        const auto r = inkscape({svg, "--export-type=png", "--export-filename=" + png, "-w", "240", "-h", "240"});
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        const cv::Mat theirs = cv::imread(png.toStdString(), cv::IMREAD_UNCHANGED);
        RenderOptions ro;
        ro.scale = 10;
        ro.background = {1, 1, 1, 0};
        const cv::Mat ours = renderGraph(g, ro).toBgra8();
        QCOMPARE(theirs.cols, ours.cols);
        QCOMPARE(theirs.channels(), 4);
        const cv::Mat a = ink(ours), b = ink(theirs);
        const double iou = double(cv::countNonZero(a & b)) / cv::countNonZero(a | b);
        qInfo("Inkscape vs ToonAlgo, tree outlines: IoU %.4f", iou);
        QVERIFY2(iou >= 0.98, qPrintable(QString("IoU %1").arg(iou)));
    }

    void resavedByInkscapeReadsBackTheSameGraph()
    {
        QTemporaryDir dir;
        const StrokeGraph g = loadGraph(std::string(TOONALGO_SAMPLES) + "/strokestrip/phone.scap");
        const QString svg = dir.path() + "/phone.svg", resaved = dir.path() + "/resaved.svg";
        writeFileAtomically(svg.toStdString(), writeSvg(g));
        const auto r = inkscape({svg, "--export-plain-svg", "--export-filename=" + resaved});
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        const StrokeGraph back = loadGraph(resaved.toStdString());
        QCOMPARE(test::graphDifference(g, back), std::string());
    }
};

QTEST_GUILESS_MAIN(TestInkscape)
#include "test_inkscape.moc"
