// The artist's tools of BetweenIT (seed 6.4): each edit changes exactly what it should.
#include "test_support.h"

#include "toonalgo/core/arc_length.h"
#include "toonalgo/core/build_nodes.h"
#include "toonalgo/core/error.h"
#include "toonalgo/core/transform.h"
#include "toonalgo/core/validate.h"
#include "toonalgo/inbetween/session.h"
#include "toonalgo/io/graph_file.h"

#include <QTest>

using namespace toonalgo;
using toonalgo::test::makeStroke;

namespace {

StrokeGraph arm(char which) { return loadGraph(std::string(TOONALGO_SAMPLES) + "/keys/arm_" + which + ".json"); }

Stroke bent(Vec2 from, Vec2 to, double bulge, int n = 12)
{
    Polyline p;
    const Vec2 d = to - from, nrm(-d.y() / d.norm(), d.x() / d.norm());
    for (int k = 0; k <= n; ++k) p.push_back(from + d * k / n + nrm * bulge * std::sin(M_PI * k / n));
    return makeStroke(p, 2);
}

}  // namespace

class TestInbetweenTools : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void correspondenceEditing()
    {
        InbetweenSession s(arm('a'), arm('b'));
        QCOMPARE(s.matching().pairs.size(), size_t(6));
        // A guide along key A's forearm (stroke 2) removes its match, and only that one.
        const Stroke fore = s.key(Key::A).stroke(s.key(Key::A).findStroke(2));
        QCOMPARE(s.unmatchAlong(Key::A, fore.points), 1);
        const Matching m = s.matching();
        QCOMPARE(m.pairs.size(), size_t(5));
        QCOMPARE(m.unmatchedA.size(), size_t(1));
        QCOMPARE(s.key(Key::A).stroke(m.unmatchedA[0]).id, 2);
        // A seed brings it back (another CTA round; earlier matches stay).
        QVERIFY(s.addSeed(2, 11));
        QCOMPARE(s.matching().pairs.size(), size_t(6));
        QVERIFY(!s.addSeed(2, 11));  // nothing new
    }

    void lassoSeed()
    {
        InbetweenSession s(arm('a'), arm('b'));
        for (const Stroke& st : s.key(Key::A).strokes()) s.unmatchAlong(Key::A, st.points);
        QCOMPARE(s.matching().pairs.size(), size_t(0));
        // A lasso around the shoulder: the most similar pair inside seeds CTA, which follows the graph.
        const Polyline lasso{Vec2(140, 140), Vec2(230, 140), Vec2(230, 230), Vec2(140, 230)};
        QVERIFY(s.addLassoSeed(lasso));
        QVERIFY(s.matching().pairs.size() >= 1);
        QVERIFY(!s.addLassoSeed({Vec2(0, 0), Vec2(5, 0), Vec2(5, 5)}));  // an empty region
    }

    void splitInsertsAMovingSalientPoint()
    {
        InbetweenSession s(arm('a'), arm('b'));
        const StrokeGraph& A = s.key(Key::A);
        const StrokeGraph& B = s.key(Key::B);
        const Stroke upperA = A.stroke(A.findStroke(0)), upperB = B.stroke(B.findStroke(12));
        const Vec2 pa = upperA.points[4], pb = upperB.points[4];
        QVERIFY(s.splitAlong({pa, pb}));
        QCOMPARE(s.key(Key::A).strokeCount(), 7);
        QCOMPARE(s.key(Key::B).strokeCount(), 7);
        QCOMPARE(s.matching().pairs.size(), size_t(7));
        // The new node runs from the split point in A to the split point in B.
        int salient = -1;
        for (int n = 0; n < s.key(Key::A).nodeCount(); ++n)
            if (s.key(Key::A).node(n).salient) salient = n;
        QVERIFY(salient >= 0);
        QVERIFY((s.model().nodeAt(salient, 0) - pa).norm() < 1e-9);
        QVERIFY((s.model().nodeAt(salient, 1) - pb).norm() < 1e-6);
        QVERIFY(findProblems(s.frame(0.5)).empty());
    }

    void mergeJoinsTwoStrokesForOneInTheOtherKey()
    {
        // Key A draws a curve as one stroke; key B as two strokes meeting at a valence-2 node.
        const Stroke whole = bent(Vec2(20, 100), Vec2(180, 100), 25, 24);
        Polyline left(whole.points.begin(), whole.points.begin() + 13), right(whole.points.begin() + 12, whole.points.end());
        StrokeGraph a = graphFromStrokes({whole}, 200, 200, 1e-6);
        StrokeGraph b = graphFromStrokes({makeStroke(left, 2), makeStroke(right, 2)}, 200, 200, 1e-6);
        transformGraph(b, Eigen::Affine2d(Eigen::Translation2d(4, 2)));
        // By default the session covers it itself: A's stroke is split where B's pieces meet (coverage.h).
        {
            const InbetweenSession covered(a, b);
            QVERIFY(covered.matching().unmatchedA.empty() && covered.matching().unmatchedB.empty());
            QCOMPARE(covered.key(Key::A).strokeCount(), 2);
            QCOMPARE(covered.matching().pairs.size(), size_t(2));
        }
        MatchParams manual;
        manual.coverSplits = false;
        InbetweenSession s(a, b, manual);
        // One stroke for two: at best one half gets matched (a poor partial match), the other is left.
        QVERIFY(!s.matching().unmatchedB.empty());
        QVERIFY(s.mergeAlong(Key::B, {left[6] + Vec2(4, 2), right[6] + Vec2(4, 2)}));
        QCOMPARE(s.key(Key::B).strokeCount(), 1);
        QCOMPARE(s.matching().pairs.size(), size_t(1));
        QVERIFY(s.matching().unmatchedA.empty() && s.matching().unmatchedB.empty());
        QVERIFY(s.matching().pairs[0].error < 1e-3);  // the merged stroke is the same curve, shifted
        QVERIFY(findProblems(s.key(Key::B)).empty());
    }

    void redrawnTrajectoryIsFollowed()
    {
        InbetweenSession s(arm('a'), arm('b'));
        const StrokeGraph& A = s.key(Key::A);
        const int wrist = [&] {
            for (int n = 0; n < A.nodeCount(); ++n)
                if ((A.node(n).pos - Vec2(430, 220)).norm() < 1e-6) return n;
            return -1;
        }();
        QVERIFY(wrist >= 0);
        const Vec2 start = A.node(wrist).pos, end = s.model().nodeAt(wrist, 1);
        // The artist draws the path elsewhere and at half the size: start (0, 0), a corner, and an end
        // at half the key displacement. Retro-fitting scales it by 2 onto the key positions.
        const Vec2 cornerDrawn = 0.25 * (end - start) + Vec2(20, -20);
        QVERIFY(s.redrawTrajectory({start, start + cornerDrawn, start + 0.5 * (end - start)}, 6.0));
        QVERIFY((s.model().nodeAt(wrist, 0) - start).norm() < 1e-9);
        QVERIFY((s.model().nodeAt(wrist, 1) - end).norm() < 1e-9);
        const Vec2 corner = start + 2 * cornerDrawn;  // the fitted path's corner
        const double l1 = (corner - start).norm(), l2 = (end - corner).norm();
        const double f = l1 / (l1 + l2);  // the arc-length fraction at the corner
        QVERIFY((s.model().nodeAt(wrist, f) - corner).norm() < 1e-9);
        QVERIFY(!s.redrawTrajectory({Vec2(599, 419), Vec2(598, 400)}));  // no node near the guide's start
        // The strokes follow their node.
        const StrokeGraph half = s.frame(f);
        bool touches = false;
        for (const Node& n : half.nodes()) touches = touches || (n.pos - corner).norm() < 1e-9;
        QVERIFY(touches);
    }

    void occludedLineAppearsAndCanBeToggled()
    {
        // Key A: a line that stops at x = 50 behind a wall at x = 60; key B: the whole line, shifted.
        StrokeGraph a = graphFromStrokes({makeStroke({Vec2(10, 50), Vec2(30, 50), Vec2(50, 50)}), makeStroke({Vec2(60, 10), Vec2(60, 90)})}, 200, 200, 1e-6);
        StrokeGraph b = graphFromStrokes({makeStroke({Vec2(12, 50), Vec2(62, 50), Vec2(112, 50)}), makeStroke({Vec2(62, 10), Vec2(62, 90)})}, 200, 200, 1e-6);
        InbetweenSession s(a, b);
        const int pieces = s.extendOccluded(Key::A, {Vec2(50, 50), Vec2(75, 50), Vec2(110, 50)});
        QCOMPARE(pieces, 2);  // behind the wall (hidden), past it (visible)
        const Stroke& ext = s.key(Key::A).stroke(s.key(Key::A).findStroke(0));
        QCOMPARE(ext.points.back(), Vec2(110, 50));
        QCOMPARE(ext.properties.at("occlusion_visible"), std::string("01"));
        QCOMPARE(s.matching().pairs.size(), size_t(2));
        auto covers = [](const StrokeGraph& f, double x) {
            for (const Stroke& st : f.strokes())
                for (const Vec2& p : st.points)
                    if (std::abs(p.y() - 50) < 1e-6 && std::abs(p.x() - x) < 1.5) return true;
            return false;
        };
        const StrokeGraph f = s.frame(0.25);
        QVERIFY(covers(f, 30));    // the visible original part
        QVERIFY(!covers(f, 55));   // hidden behind the wall
        QVERIFY(covers(f, 90));    // visible again past it
        s.setPieceVisible(Key::A, 0, 0, true);
        QVERIFY(covers(s.frame(0.25), 55));
    }

    void breakdownForASubset()
    {
        // Two separate strokes translated by (20, 0); a breakdown redraws only the first at t = 0.5, raised.
        StrokeGraph a = graphFromStrokes({bent(Vec2(20, 50), Vec2(80, 50), 10), bent(Vec2(20, 150), Vec2(80, 150), 10)}, 300, 300, 1e-6);
        StrokeGraph b = a;
        transformGraph(b, Eigen::Affine2d(Eigen::Translation2d(20, 0)));
        StrokeGraph bd = graphFromStrokes({bent(Vec2(30, 30), Vec2(90, 30), 10)}, 300, 300, 1e-6);
        InbetweenSession s(a, b);
        s.addBreakdown(bd, 0.5);
        const StrokeGraph f = s.frame(0.5);
        QCOMPARE(f.strokeCount(), 2);
        const Stroke& first = f.stroke(f.findStroke(0));
        QVERIFY((first.points.front() - Vec2(30, 30)).norm() < 1e-6);  // passes through the breakdown
        const Stroke& second = f.stroke(f.findStroke(1));
        QVERIFY((second.points.front() - Vec2(30, 150)).norm() < 1e-6);  // the rest: halfway, A → B
        QVERIFY(findProblems(f).empty());
    }

    void trajectoriesBecomeC1AcrossKeys()
    {
        // A → B: a rotation by 40° about (100, 100); B → C: a translation. The wrist's velocity jumps at B
        // unless the chain is blended.
        const StrokeGraph a = arm('a');
        StrokeGraph b = a, c;
        transformGraph(b, Eigen::Affine2d(Eigen::Translation2d(100, 100) * Eigen::Rotation2Dd(0.7) * Eigen::Translation2d(-100, -100)));
        c = b;
        transformGraph(c, Eigen::Affine2d(Eigen::Translation2d(60, 10)));
        InbetweenSession first(a, b), second(b, c);
        auto jump = [&] {
            double worst = 0;
            for (int u : first.model().movingNodes()) {
                const int p = first.model().partnerNode(u);
                worst = std::max(worst, (first.model().nodeVelocity(u, 1) - second.model().nodeVelocity(p, 0)).norm());
            }
            return worst;
        };
        QVERIFY(jump() > 10);
        std::vector<InbetweenSession*> chain{&first, &second};
        blendTrajectoriesAcrossKeys(chain);
        QVERIFY2(jump() < 1e-3, qPrintable(QString::number(jump())));
        // Key positions are kept.
        for (int u : first.model().movingNodes()) {
            QVERIFY((first.model().nodeAt(u, 0) - a.node(u).pos).norm() < 1e-9);
            QVERIFY((first.model().nodeAt(u, 1) - b.node(first.model().partnerNode(u)).pos).norm() < 1e-6);
        }
    }

    void timingChart()
    {
        InbetweenSession s(arm('a'), arm('b'));
        s.setTiming({0.1, 0.2, 0.4, 0.7});
        QCOMPARE(s.frames().size(), size_t(4));
        const std::vector<double> bad{0.5, 1.5};
        QVERIFY_THROWS_EXCEPTION(Error, s.setTiming(bad));
    }
};

QTEST_GUILESS_MAIN(TestInbetweenTools)
#include "test_inbetween_tools.moc"
