// Guide strokes by mode (seed 6.4, issue 20): the guide's geometry picks the operation, and the
// inbetweens change as that operation says. Keys: the bundled arm (samples/keys), and a line behind a wall.
#include "test_support.h"

#include "toonalgo/core/arc_length.h"
#include "toonalgo/core/build_nodes.h"
#include "toonalgo/core/error.h"
#include "toonalgo/inbetween/guide_strokes.h"
#include "toonalgo/io/graph_file.h"

#include <QTest>

using namespace toonalgo;
using toonalgo::test::makeStroke;

namespace {

StrokeGraph arm(char which) { return loadGraph(std::string(TOONALGO_SAMPLES) + "/keys/arm_" + which + ".json"); }

bool matched(const InbetweenSession& s, int idA, int idB)
{
    for (const StrokeMatch& p : s.matching().pairs)
        if (s.key(Key::A).stroke(p.a).id == idA && s.key(Key::B).stroke(p.b).id == idB) return true;
    return false;
}

Vec2 pointOf(const InbetweenSession& s, Key k, int id, int vertex) { return s.key(k).stroke(s.key(k).findStroke(id)).points[vertex]; }

double distanceTo(const Polyline& line, const Vec2& p)
{
    double best = 1e300;
    for (size_t i = 0; i + 1 < line.size(); ++i) {
        const Vec2 a = line[i], ab = line[i + 1] - a;
        const double t = std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
        best = std::min(best, (p - (a + t * ab)).norm());
    }
    return best;
}

}  // namespace

class TestGuideStrokes : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void correspondenceGuideAlongStrokesUnmatchesThem()
    {
        InbetweenSession s(arm('a'), arm('b'));
        QCOMPARE(s.matching().pairs.size(), size_t(6));
        QVERIFY(matched(s, 2, 11));
        // Along key A's forearm (stroke 2), drawn a little off the line as a hand would.
        Polyline guide;
        for (const Vec2& p : s.key(Key::A).stroke(s.key(Key::A).findStroke(2)).points) guide.push_back(p + Vec2(1.5, -1.0));
        const GuideResult r = applyGuide(s, GuideMode::Correspondence, guide);
        QCOMPARE(r.op, std::string("unmatch"));
        QVERIFY2(r.applied, r.detail.c_str());
        QCOMPARE(r.key, Key::A);
        QCOMPARE(r.count, 1);
        QCOMPARE(s.matching().pairs.size(), size_t(5));
        QVERIFY(!matched(s, 2, 11));
        // The same guide again: nothing left to unmatch, and it says so.
        const GuideResult again = applyGuide(s, GuideMode::Correspondence, guide);
        QVERIFY(!again.applied);
        QVERIFY(again.detail.find("unmatched already") != std::string::npos);
    }

    void correspondenceGuideFromAToBSeedsACtaRound()
    {
        InbetweenSession s(arm('a'), arm('b'));
        for (const Stroke& st : s.key(Key::A).strokes()) s.unmatchAlong(Key::A, st.points);
        QCOMPARE(s.matching().pairs.size(), size_t(0));
        // From the middle of A's forearm to the middle of B's forearm, drawn B → A (either way round).
        const GuideResult r = applyGuide(s, GuideMode::Correspondence, {pointOf(s, Key::B, 11, 6) + Vec2(2, 1), Vec2(380, 200), pointOf(s, Key::A, 2, 6)});
        QCOMPARE(r.op, std::string("seed"));
        QVERIFY2(r.applied, r.detail.c_str());
        QCOMPARE(r.strokeA, 2);
        QCOMPARE(r.strokeB, 11);
        QVERIFY(matched(s, 2, 11));
        QVERIFY(r.count >= 1);  // CTA goes on from the seed through the graph
        QCOMPARE(static_cast<int>(s.matching().pairs.size()), r.count);
        // A seed on a pair matched already changes nothing.
        const GuideResult twice = applyGuide(s, GuideMode::Correspondence, {pointOf(s, Key::A, 2, 6), Vec2(380, 200), pointOf(s, Key::B, 11, 6)});
        QCOMPARE(twice.op, std::string("seed"));
        QVERIFY(!twice.applied);
        // Empty canvas: nothing fits, and the session is as it was.
        const size_t pairs = s.matching().pairs.size();
        const GuideResult none = applyGuide(s, GuideMode::Correspondence, {Vec2(20, 400), Vec2(60, 410)});
        QVERIFY(!none.applied);
        QVERIFY(none.op.empty());
        QCOMPARE(s.matching().pairs.size(), pairs);
    }

    void salientGuideAcrossAPairSplitsAndAGuideJoiningTwoStrokesMerges()
    {
        InbetweenSession s(arm('a'), arm('b'));
        const Vec2 pa = pointOf(s, Key::A, 0, 6), pb = pointOf(s, Key::B, 12, 6);
        const GuideResult split = applyGuide(s, GuideMode::Salient, {pa + Vec2(0, 2), 0.5 * (pa + pb), pb + Vec2(-1, 1)});
        QCOMPARE(split.op, std::string("split"));
        QVERIFY2(split.applied, split.detail.c_str());
        QCOMPARE(split.strokeA, 0);
        QCOMPARE(split.strokeB, 12);
        QCOMPARE(s.key(Key::A).strokeCount(), 7);
        QCOMPARE(s.key(Key::B).strokeCount(), 7);
        QCOMPARE(s.matching().pairs.size(), size_t(7));
        // The new salient point moves from the split point in A to the one in B.
        int salient = -1;
        for (int n = 0; n < s.key(Key::A).nodeCount(); ++n)
            if (s.key(Key::A).node(n).salient) salient = n;
        QVERIFY(salient >= 0);
        QVERIFY((s.model().nodeAt(salient, 0) - pa).norm() < 2.5);
        QVERIFY((s.model().nodeAt(salient, 1) - pb).norm() < 2.5);
        // A guide from the first half of key A's upper arm to its second half joins them again.
        const StrokeGraph& A = s.key(Key::A);
        const Stroke& half1 = A.stroke(A.findStroke(0));
        const int otherId = A.stroke(A.strokeCount() - 1).id;
        const Stroke& half2 = A.stroke(A.findStroke(otherId));
        const GuideResult merge = applyGuide(s, GuideMode::Salient, {half1.points[half1.size() - 3], half2.points[2]});
        QCOMPARE(merge.op, std::string("merge"));
        QVERIFY2(merge.applied, merge.detail.c_str());
        QCOMPARE(merge.key, Key::A);
        QCOMPARE(s.key(Key::A).strokeCount(), 6);
        QVERIFY(s.key(Key::A).findStroke(merge.strokeA) >= 0);
        // And key B's two halves: the arm is as it was, six strokes a key, all matched.
        const StrokeGraph& Bk = s.key(Key::B);
        const Stroke& b1 = Bk.stroke(Bk.findStroke(12));
        const Stroke& b2 = Bk.stroke(Bk.strokeCount() - 1);
        const GuideResult mergeB = applyGuide(s, GuideMode::Salient, {b1.points[b1.size() - 3], b2.points[2]});
        QCOMPARE(mergeB.op, std::string("merge"));
        QVERIFY2(mergeB.applied, mergeB.detail.c_str());
        QCOMPARE(mergeB.key, Key::B);
        QCOMPARE(s.key(Key::B).strokeCount(), 6);
        QCOMPARE(s.matching().pairs.size(), size_t(6));
    }

    void trajectoryGuideIsFollowedAtMidTime()
    {
        InbetweenSession s(arm('a'), arm('b'));
        const StrokeGraph& A = s.key(Key::A);
        int wrist = -1;
        for (int n = 0; n < A.nodeCount(); ++n)
            if ((A.node(n).pos - Vec2(430, 220)).norm() < 1e-6) wrist = n;
        QVERIFY(wrist >= 0);
        const Vec2 start = A.node(wrist).pos, end = s.model().nodeAt(wrist, 1);
        // A path bulging 40 px to one side of the straight line, drawn from 3 px off the node.
        const Vec2 d = end - start, side = Vec2(-d.y(), d.x()).normalized();
        Polyline guide;
        for (int k = 0; k <= 24; ++k) {
            const double u = k / 24.0;
            guide.push_back(start + u * d + 40 * 4 * u * (1 - u) * side);
        }
        guide.front() += Vec2(2, 2);
        const double before = distanceTo(guide, s.model().nodeAt(wrist, 0.5));
        QVERIFY2(before > 10, qPrintable(QString::number(before)));  // the spiral goes elsewhere
        const GuideResult r = applyGuide(s, GuideMode::Trajectory, guide);
        QCOMPARE(r.op, std::string("trajectory"));
        QVERIFY2(r.applied, r.detail.c_str());
        QCOMPARE(r.node, A.node(wrist).id);
        QVERIFY((s.model().nodeAt(wrist, 0) - start).norm() < 1e-9);  // ends fixed
        QVERIFY((s.model().nodeAt(wrist, 1) - end).norm() < 1e-6);
        // At mid-time the wrist, and a stroke end of the frame, sit on the guide (within a few px).
        const Vec2 mid = s.model().nodeAt(wrist, 0.5);
        QVERIFY2(distanceTo(guide, mid) < 3, qPrintable(QString::number(distanceTo(guide, mid))));
        const StrokeGraph frame = s.frame(0.5);
        double nearest = 1e300;
        for (const Node& n : frame.nodes()) nearest = std::min(nearest, distanceTo(guide, n.pos));
        QVERIFY(nearest < 3);
        // Far from every node: refused, nothing changes.
        QVERIFY(!applyGuide(s, GuideMode::Trajectory, {Vec2(590, 410), Vec2(560, 380)}).applied);
        QVERIFY2(distanceTo(guide, s.model().nodeAt(wrist, 0.5)) < 3, "an unapplied guide changed the trajectory");
    }

    void occlusionGuideExtendsTheStrokeOfTheNearerKey()
    {
        // Key A: a line that stops at x = 50 behind a wall at x = 60; key B: the whole line, shifted.
        const StrokeGraph a = graphFromStrokes({makeStroke({Vec2(10, 50), Vec2(30, 50), Vec2(50, 50)}), makeStroke({Vec2(60, 10), Vec2(60, 90)})}, 200, 200, 1e-6);
        const StrokeGraph b = graphFromStrokes({makeStroke({Vec2(12, 50), Vec2(62, 50), Vec2(112, 50)}), makeStroke({Vec2(62, 10), Vec2(62, 90)})}, 200, 200, 1e-6);
        auto covers = [](const StrokeGraph& f, double x) {
            for (const Stroke& st : f.strokes())
                for (size_t i = 0; i + 1 < st.points.size(); ++i) {
                    const Vec2 p = st.points[i], q = st.points[i + 1];
                    if (std::abs(p.y() - 50) < 1.5 && std::abs(q.y() - 50) < 1.5 && std::min(p.x(), q.x()) <= x && x <= std::max(p.x(), q.x())) return true;
                }
            return false;
        };
        InbetweenSession s(a, b);
        QVERIFY(!covers(s.frame(0.25), 90));  // the part past the wall is missing before the guide
        const GuideResult r = applyGuide(s, GuideMode::Occlusion, {Vec2(51, 51), Vec2(75, 50), Vec2(110, 50)});
        QCOMPARE(r.op, std::string("occlusion"));
        QVERIFY2(r.applied, r.detail.c_str());
        QCOMPARE(r.key, Key::A);
        QCOMPARE(r.strokeA, 0);
        QCOMPARE(r.count, 2);  // behind the wall (hidden), past it (visible)
        const StrokeGraph f = s.frame(0.25);
        QVERIFY(covers(f, 30));   // the original part
        QVERIFY(!covers(f, 56));  // hidden behind the wall
        QVERIFY(covers(f, 90));   // the occluded piece past the wall is visible
        // No stroke end near the start: refused.
        const GuideResult none = applyGuide(s, GuideMode::Occlusion, {Vec2(150, 150), Vec2(180, 180)});
        QVERIFY(!none.applied);
        QVERIFY(none.detail.find("no stroke end") != std::string::npos);
    }

    void modesByName()
    {
        for (GuideMode m : {GuideMode::Correspondence, GuideMode::Salient, GuideMode::Trajectory, GuideMode::Occlusion})
            QCOMPARE(guideModeFromName(guideModeName(m)), m);
        QVERIFY_THROWS_EXCEPTION(Error, guideModeFromName("breakdown"));
        InbetweenSession s(arm('a'), arm('b'));
        QVERIFY_THROWS_EXCEPTION(Error, applyGuide(s, GuideMode::Salient, {Vec2(1, 1)}));
    }
};

QTEST_GUILESS_MAIN(TestGuideStrokes)
#include "test_guide_strokes.moc"
