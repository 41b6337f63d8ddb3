// JSON → SVG → JSON is exact, centerlines and outlines alike.
#include "test_support.h"

#include "toonalgo/core/validate.h"
#include "toonalgo/io/graph_file.h"
#include "toonalgo/io/json_graph.h"
#include "toonalgo/io/svg_read.h"
#include "toonalgo/io/svg_write.h"

#include <QTest>

using namespace toonalgo;
using toonalgo::test::graphDifference;

class TestSvgRoundTrip : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void roundTrip_data()
    {
        QTest::addColumn<QString>("file");
        for (const char* f : {"/strokestrip/phone.scap", "/strokestrip/islands.scap", "/tabler/bike.svg", "/tabler/building-bridge.svg", "/tabler/cat.svg"})
            QTest::newRow(f) << QString::fromUtf8(TOONALGO_SAMPLES) + QString::fromUtf8(f);
    }
    void roundTrip()
    {
        QFETCH(QString, file);
        // Through JSON first, so the graph is exactly what the contract holds.
        StrokeGraph g = readJsonGraph(writeJsonGraph(loadGraph(file.toStdString())));
        // Labels, layers, salient points and per-vertex data all have to survive.
        for (int i = 0; i < g.strokeCount(); ++i) {
            Stroke& s = g.stroke(i);
            if (i % 3 == 0) s.layer = i % 2 ? "ink" : "sketch & <draft>";
            if (i % 4 == 1) s.label = "label " + std::to_string(i % 3);
            for (size_t k = 0; k < s.width.size(); ++k) s.width[k] = 0.5 + 0.1 * static_cast<double>(k % 7) + 1.0 / 3.0;
            if (i % 5 == 0) s.color = "#a0b0c0";
            if (i % 6 == 2) s.properties["locality"] = "local";
        }
        if (g.nodeCount() > 0) g.node(0).salient = true;
        for (bool outlines : {false, true}) {
            SvgWriteOptions o;
            o.outlines = outlines;
            const std::string svg = writeSvg(g, o);
            const StrokeGraph back = readSvg(svg);
            QCOMPARE(graphDifference(g, back), std::string());
            QCOMPARE(writeJsonGraph(back), writeJsonGraph(g));
        }
    }

    void plainSvgWithoutMetadataKeepsGeometry()
    {
        const StrokeGraph g = loadGraph(std::string(TOONALGO_SAMPLES) + "/tabler/building-bridge.svg");
        SvgWriteOptions o;
        o.metadata = false;
        const StrokeGraph back = readSvg(writeSvg(g, o));
        QCOMPARE(back.strokeCount(), g.strokeCount());
        QCOMPARE(back.nodeCount(), g.nodeCount());
        for (int i = 0; i < g.strokeCount(); ++i) QCOMPARE(back.stroke(i).points, g.stroke(i).points);
        QVERIFY(findProblems(back).empty());
    }

    void pathsAddedByAnotherToolJoinTheGraph()
    {
        const StrokeGraph g = loadGraph(std::string(TOONALGO_SAMPLES) + "/tabler/star.svg");
        std::string svg = writeSvg(g);
        const Vec2 start = g.stroke(0).points.front();
        const std::string extra = "<path d=\"M" + std::to_string(start.x()) + " " + std::to_string(start.y()) +
                                  " L0 0\" stroke=\"#000000\" stroke-width=\"3\"/></svg>";
        svg.replace(svg.rfind("</svg>"), 6, extra);
        const StrokeGraph back = readSvg(svg);
        QCOMPARE(back.strokeCount(), g.strokeCount() + 1);
        QCOMPARE(back.stroke(back.strokeCount() - 1).from, back.stroke(0).from);  // snapped onto the existing node
        QCOMPARE(back.stroke(back.strokeCount() - 1).id, g.nextStrokeId());
        QVERIFY(findProblems(back).empty());
    }
};

QTEST_GUILESS_MAIN(TestSvgRoundTrip)
#include "test_svg_roundtrip.moc"
