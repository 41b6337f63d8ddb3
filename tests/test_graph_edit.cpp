// Topological edits: split, merge, reverse keep the graph consistent and lose nothing.
#include "test_support.h"

#include "toonalgo/core/arc_length.h"
#include "toonalgo/core/build_nodes.h"
#include "toonalgo/core/error.h"
#include "toonalgo/core/graph_edit.h"
#include "toonalgo/core/validate.h"

#include <QTest>

using namespace toonalgo;
using toonalgo::test::graphDifference;
using toonalgo::test::makeStroke;

namespace {

StrokeGraph tee()
{
    // A horizontal stroke with a vertical one hanging from its end (valence: 1, 2... no: 3 at (10,0)).
    Stroke a = makeStroke({Vec2(0, 0), Vec2(4, 0), Vec2(10, 0)});
    a.width = {1, 2, 3};
    a.time = {0, 40, 100};
    a.label = "arm";
    Stroke b = makeStroke({Vec2(10, 0), Vec2(10, 10)});
    b.time = {100, 200};
    Stroke c = makeStroke({Vec2(10, 0), Vec2(20, 0)});
    c.time = {300, 400};
    return graphFromStrokes({a, b, c}, 100, 100, 1e-6);
}

}  // namespace

class TestGraphEdit : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void splitCreatesANodeAndInterpolates()
    {
        StrokeGraph g = tee();
        const int n = splitStroke(g, 0, 7.0);  // inside the second segment
        QVERIFY(findProblems(g).empty());
        QCOMPARE(g.node(n).pos, Vec2(7, 0));
        QCOMPARE(g.node(n).valence(), 2);
        QCOMPARE(g.strokeCount(), 4);
        const Stroke& first = g.stroke(0);
        const Stroke& second = g.stroke(3);
        QCOMPARE(first.id, 0);  // the original keeps its id
        QCOMPARE(second.id, 3);
        QCOMPARE(first.points, (Polyline{Vec2(0, 0), Vec2(4, 0), Vec2(7, 0)}));
        QCOMPARE(second.points, (Polyline{Vec2(7, 0), Vec2(10, 0)}));
        QCOMPARE(first.width.back(), 2.5);
        QCOMPARE(first.time.back(), 70.0);
        QCOMPARE(second.label, std::string("arm"));
        // Splitting exactly at a vertex reuses it.
        StrokeGraph h = tee();
        splitStroke(h, 0, 4.0);
        QCOMPARE(h.stroke(0).size() + h.stroke(3).size(), 4);
        QVERIFY_THROWS_EXCEPTION(Error, splitStroke(h, 0, 0.0));
    }

    void mergeUndoesSplit()
    {
        StrokeGraph g = tee();
        const StrokeGraph original = g;
        const int n = splitStroke(g, 0, 7.0);
        const int merged = mergeAtNode(g, n);
        QCOMPARE(merged, 0);
        QVERIFY(findProblems(g).empty());
        QCOMPARE(g.strokeCount(), 3);
        QCOMPARE(g.nodeCount(), original.nodeCount());
        // Geometry back, plus the split vertex that now lies on the straight segment.
        QCOMPARE(g.stroke(0).points, (Polyline{Vec2(0, 0), Vec2(4, 0), Vec2(7, 0), Vec2(10, 0)}));
        QCOMPARE(g.stroke(0).time, (std::vector<double>{0, 40, 70, 100}));
    }

    void mergeOrientsStrokes()
    {
        // Two strokes pointing away from their shared node merge into one running through it.
        StrokeGraph g = graphFromStrokes({makeStroke({Vec2(5, 0), Vec2(0, 0)}), makeStroke({Vec2(5, 0), Vec2(10, 0)})}, 100, 100, 1e-6);
        const int shared = g.stroke(0).from;
        QVERIFY_THROWS_EXCEPTION(Error, mergeAtNode(g, g.stroke(0).to));  // valence 1
        const int m = mergeAtNode(g, shared);
        QCOMPARE(g.strokeCount(), 1);
        QCOMPARE(g.stroke(m).points, (Polyline{Vec2(0, 0), Vec2(5, 0), Vec2(10, 0)}));
        QCOMPARE(g.nodeCount(), 2);
        QVERIFY(findProblems(g).empty());
    }

    void mergeStrokeOntoItselfClosesALoop()
    {
        StrokeGraph g = graphFromStrokes({makeStroke({Vec2(0, 0), Vec2(10, 0), Vec2(10, 10), Vec2(0, 0)})}, 100, 100, 1e-6);
        QCOMPARE(g.nodeCount(), 1);
        mergeAtNode(g, 0);
        QVERIFY(g.stroke(0).closed);
        QCOMPARE(g.stroke(0).size(), 3);
        QVERIFY(findProblems(g).empty());
    }

    void reverseTwiceIsIdentity()
    {
        StrokeGraph g = tee();
        const StrokeGraph original = g;
        reverseStroke(g, 0);
        QCOMPARE(g.stroke(0).points.front(), Vec2(10, 0));
        QCOMPARE(g.stroke(0).width.front(), 3.0);
        QVERIFY(findProblems(g).empty());
        reverseStroke(g, 0);
        QCOMPARE(graphDifference(g, original), std::string());

        Stroke loop = makeStroke({Vec2(0, 0), Vec2(10, 0), Vec2(10, 10)});
        loop.closed = true;
        StrokeGraph h = graphFromStrokes({loop}, 100, 100, 1e-6);
        reverseStroke(h, 0);
        QCOMPARE(h.stroke(0).points, (Polyline{Vec2(0, 0), Vec2(10, 10), Vec2(10, 0)}));
        QVERIFY(findProblems(h).empty());
    }

    void splitLoopGivesTwoStrokes()
    {
        Stroke loop = makeStroke({Vec2(0, 0), Vec2(10, 0), Vec2(10, 10), Vec2(0, 10)});
        loop.closed = true;
        StrokeGraph g = graphFromStrokes({loop}, 100, 100, 1e-6);
        const int n = splitStroke(g, 0, 20.0);
        QCOMPARE(g.node(n).pos, Vec2(10, 10));
        QCOMPARE(g.strokeCount(), 2);
        QVERIFY(!g.stroke(0).closed);
        QCOMPARE(strokeLength(g.stroke(0)) + strokeLength(g.stroke(1)), 40.0);
        QCOMPARE(g.stroke(1).points.back(), Vec2(0, 0));
        QVERIFY(findProblems(g).empty());
    }
};

QTEST_GUILESS_MAIN(TestGraphEdit)
#include "test_graph_edit.moc"
