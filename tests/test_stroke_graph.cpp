// The stroke graph and its geometric operations (seed 3.4.1, 6.3.1).
#include "test_support.h"

#include "toonalgo/core/arc_length.h"
#include "toonalgo/core/bounds.h"
#include "toonalgo/core/build_nodes.h"
#include "toonalgo/core/components.h"
#include "toonalgo/core/error.h"
#include "toonalgo/core/resample.h"
#include "toonalgo/core/smooth.h"
#include "toonalgo/core/transform.h"
#include "toonalgo/core/validate.h"

#include <QTest>

#include <cmath>
#include <random>

using namespace toonalgo;
using toonalgo::test::makeStroke;

class TestStrokeGraph : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void counterClockwiseOrderOnScreen()
    {
        // Four strokes leave the centre: right, down (+y), left, up (−y). On screen, CCW from +x is
        // right, up, left, down.
        StrokeGraph g;
        g.canvasWidth = g.canvasHeight = 100;
        const int c = g.addNode(Vec2(50, 50));
        const Vec2 dirs[] = {Vec2(1, 0), Vec2(0, 1), Vec2(-1, 0), Vec2(0, -1)};
        for (const Vec2& d : dirs) {
            Stroke s = makeStroke({Vec2(50, 50), Vec2(50, 50) + 20 * d});
            s.from = c;
            s.to = g.addNode(s.points.back());
            g.addStroke(s);
        }
        const auto& ends = g.node(c).ends;
        QCOMPARE(ends.size(), size_t(4));
        QCOMPARE(ends[0].stroke, 0);  // right
        QCOMPARE(ends[1].stroke, 3);  // up on screen
        QCOMPARE(ends[2].stroke, 2);  // left
        QCOMPARE(ends[3].stroke, 1);  // down on screen
        QVERIFY(findProblems(g).empty());
    }

    void loopHasBothEndsAtItsNode()
    {
        StrokeGraph g;
        const int n = g.addNode(Vec2(0, 0));
        Stroke s = makeStroke({Vec2(0, 0), Vec2(10, 0), Vec2(10, 10), Vec2(0, 10)});
        s.closed = true;
        s.from = s.to = n;
        g.addStroke(s);
        QCOMPARE(g.node(n).valence(), 2);
        // The first end leaves towards +x (angle 0), the closing end towards +y (down, 270°).
        QCOMPARE(g.node(n).ends[0].last, false);
        QCOMPARE(g.node(n).ends[1].last, true);
        QCOMPARE(strokeLength(g.stroke(0)), 40.0);
    }

    void arcLengthAndSampling()
    {
        Stroke s = makeStroke({Vec2(0, 0), Vec2(3, 4), Vec2(3, 10)});
        s.width = {1, 3, 5};
        s.time = {0, 100, 200};
        const auto cum = cumulativeArcLength(s.points, false);
        QCOMPARE(cum, (std::vector<double>{0, 5, 11}));
        const StrokeSample m = sampleStroke(s, cum, 2.5);
        QCOMPARE(m.point, Vec2(1.5, 2));
        QCOMPARE(m.width, 2.0);
        QCOMPARE(m.time, 50.0);
        QCOMPARE(m.tangent, Vec2(0.6, 0.8));
        QCOMPARE(sampleStroke(s, cum, 8).point, Vec2(3, 7));
        QCOMPARE(sampleStroke(s, cum, 99).point, Vec2(3, 10));  // clamped
    }

    void uniformResampling()
    {
        Stroke s = makeStroke({Vec2(0, 0), Vec2(10, 0), Vec2(10, 10)});
        s.time = {0, 10, 20};
        const Stroke r = resampleCount(s, 5);
        QCOMPARE(r.size(), 5);
        const Vec2 expected[] = {Vec2(0, 0), Vec2(5, 0), Vec2(10, 0), Vec2(10, 5), Vec2(10, 10)};
        for (int i = 0; i < 5; ++i) QVERIFY((r.points[i] - expected[i]).norm() < 1e-12);
        QCOMPARE(r.time[1], 5.0);
        QCOMPARE(r.points.back(), s.points.back());  // exact end, no rounding drift
        const Stroke spaced = resampleSpacing(s, 2.0);
        QCOMPARE(spaced.size(), 11);
        const auto cum = cumulativeArcLength(spaced.points, false);
        for (size_t i = 1; i < cum.size(); ++i) QVERIFY(std::abs(cum[i] - cum[i - 1] - 2.0) < 1e-9);

        Stroke loop = makeStroke({Vec2(0, 0), Vec2(4, 0), Vec2(4, 4), Vec2(0, 4)});
        loop.closed = true;
        const Stroke rl = resampleCount(loop, 8);  // every 2 px around the 16 px square
        QCOMPARE(rl.size(), 8);
        QVERIFY((rl.points[7] - Vec2(0, 2)).norm() < 1e-12);
    }

    void adaptiveSubdivisionApproachesTheSpline()
    {
        // Octagon on a circle of radius 50: the Catmull–Rom through it is close to the circle.
        Stroke s;
        for (int k = 0; k < 8; ++k) s.points.emplace_back(50 * std::cos(k * M_PI / 4), 50 * std::sin(k * M_PI / 4));
        s.closed = true;
        s.fillAttributes(2.0);
        const Stroke fine = subdivideAdaptive(s, 0.05);
        QVERIFY(fine.size() > 8 * 8);
        for (int k = 0; k < 8; ++k)  // interpolating: the input vertices are still there
            QVERIFY(std::find(fine.points.begin(), fine.points.end(), s.points[k]) != fine.points.end());
        double worst = 0;
        for (const Vec2& p : fine.points) worst = std::max(worst, std::abs(p.norm() - 50));
        QVERIFY2(worst < 1.5, qPrintable(QString::number(worst)));  // octagon chords deviate by 3.8 px
        QCOMPARE(fine.width.size(), fine.points.size());
    }

    void taubinSmoothingKeepsEndsAndRemovesNoise()
    {
        std::mt19937 rng(7);
        std::normal_distribution<double> noise(0, 0.5);
        Stroke s;
        for (int i = 0; i <= 100; ++i) s.points.emplace_back(i, noise(rng));
        s.fillAttributes(1);
        const Stroke smooth = smoothTaubin(s, 20);
        QCOMPARE(smooth.points.front(), s.points.front());
        QCOMPARE(smooth.points.back(), s.points.back());
        auto roughness = [](const Stroke& t) {
            double r = 0;
            for (int i = 1; i + 1 < t.size(); ++i) r += (t.points[i - 1] + t.points[i + 1] - 2 * t.points[i]).norm();
            return r;
        };
        QVERIFY(roughness(smooth) < 0.2 * roughness(s));
        // Low-pass without shrinkage: the length stays within 2% of the straight 100 px.
        QVERIFY(std::abs(strokeLength(smooth) - 100) < 2 + 0.0 * strokeLength(s));
    }

    void boundsIncludeHalfWidths()
    {
        Stroke s = makeStroke({Vec2(10, 10), Vec2(20, 30)}, 4);
        const Box2 b = strokeBounds(s);
        QCOMPARE(b.min, Vec2(8, 8));
        QCOMPARE(b.max, Vec2(22, 32));
        QCOMPARE(strokeBounds(s, false).max, Vec2(20, 30));
    }

    void affineTransforms()
    {
        StrokeGraph g = graphFromStrokes({makeStroke({Vec2(0, 0), Vec2(10, 0)}, 2), makeStroke({Vec2(0, 0), Vec2(0, 10)}, 2)},
                                         100, 100, 1e-6);
        const int centre = 0;
        QCOMPARE(g.node(centre).ends[0].stroke, 0);  // right first, then down (270°)
        Eigen::Affine2d xf = Eigen::Translation2d(5, 5) * Eigen::Rotation2Dd(M_PI / 2) * Eigen::Scaling(3.0);
        transformGraph(g, xf);
        QVERIFY((g.stroke(0).points[1] - Vec2(5, 35)).norm() < 1e-12);
        QVERIFY(std::abs(g.stroke(0).width[0] - 6) < 1e-12);
        QVERIFY((g.node(centre).pos - Vec2(5, 5)).norm() < 1e-12);
        // A reflection reverses the cyclic order.
        StrokeGraph h = graphFromStrokes({makeStroke({Vec2(0, 0), Vec2(10, 0)}), makeStroke({Vec2(0, 0), Vec2(0, 10)}),
                                          makeStroke({Vec2(0, 0), Vec2(-10, -1)})}, 100, 100, 1e-6);
        const std::vector<StrokeEnd> before = h.node(0).ends;
        transformGraph(h, Eigen::Affine2d(Eigen::Scaling(1.0, -1.0)));
        QCOMPARE(h.node(0).ends[0].stroke, before[0].stroke);
        QCOMPARE(h.node(0).ends[1].stroke, before[2].stroke);
        QCOMPARE(h.node(0).ends[2].stroke, before[1].stroke);
    }

    void connectedComponentsViaBoostGraph()
    {
        StrokeGraph g = graphFromStrokes({makeStroke({Vec2(0, 0), Vec2(10, 0)}), makeStroke({Vec2(10, 0), Vec2(10, 10)}),
                                          makeStroke({Vec2(50, 50), Vec2(60, 50)}), makeStroke({Vec2(10, 10), Vec2(0, 0)})},
                                         100, 100, 1e-6);
        const Components c = connectedComponents(g);
        QCOMPARE(c.count, 2);
        QCOMPARE(c.ofStroke, (std::vector<int>{0, 0, 1, 0}));
    }

    void coincidentEndsShareNodes()
    {
        // Ends 1e-7 apart on a 100 px canvas (tolerance 1.4e-4 px) share; 1e-3 apart do not.
        StrokeGraph g = graphFromStrokes({makeStroke({Vec2(0, 0), Vec2(10, 0)}), makeStroke({Vec2(10 + 1e-7, 0), Vec2(20, 0)}),
                                          makeStroke({Vec2(20.001, 0), Vec2(30, 0)})},
                                         100, 100, 1e-6 * std::hypot(100, 100));
        QCOMPARE(g.nodeCount(), 5);
        QCOMPARE(g.stroke(0).to, g.stroke(1).from);
        QVERIFY(g.stroke(1).to != g.stroke(2).from);
        QVERIFY(findProblems(g, 1e-12).empty());  // ends snapped exactly onto their nodes
    }

    void validationNamesTheProblem()
    {
        StrokeGraph g = graphFromStrokes({makeStroke({Vec2(0, 0), Vec2(10, 0)})}, 100, 100, 1e-6);
        g.stroke(0).points[1].x() = std::nan("");
        const auto problems = findProblems(g);
        QVERIFY(!problems.empty());
        QVERIFY(QString::fromStdString(problems[0]).contains("stroke 0 has a non-finite point"));
        QVERIFY_THROWS_EXCEPTION(Error, validate(g));

        StrokeGraph h = graphFromStrokes({makeStroke({Vec2(0, 0), Vec2(10, 0)})}, 100, 100, 1e-6);
        h.stroke(0).width.pop_back();
        QVERIFY(QString::fromStdString(findProblems(h)[0]).contains("'width' has 1 values for 2 points"));
        h.stroke(0).width.push_back(-1);
        QVERIFY(QString::fromStdString(findProblems(h)[0]).contains("negative width"));
        h.stroke(0).width.back() = 1;
        h.node(1).pos = Vec2(11, 0);
        QVERIFY(QString::fromStdString(findProblems(h)[0]).contains("does not end at its node"));
    }

    void cleanupRemovesDegenerateStrokes()
    {
        StrokeGraph g = graphFromStrokes({makeStroke({Vec2(0, 0), Vec2(0, 0), Vec2(5, 0), Vec2(5, 0)}),
                                          makeStroke({Vec2(20, 20), Vec2(20, 20)})},
                                         100, 100, 1e-6);
        QVERIFY(!findProblems(g).empty());  // zero-length stroke
        const CleanupReport r = cleanup(g);
        QCOMPARE(r.removedStrokes, 1);
        QCOMPARE(r.removedVertices, 3);
        QCOMPARE(g.strokeCount(), 1);
        QCOMPARE(g.stroke(0).points, (Polyline{Vec2(0, 0), Vec2(5, 0)}));
        QCOMPARE(g.nodeCount(), 2);
        QVERIFY(findProblems(g).empty());
    }
};

QTEST_GUILESS_MAIN(TestStrokeGraph)
#include "test_stroke_graph.moc"
