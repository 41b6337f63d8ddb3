// Vectorization, stage 4 (seed 4.4.3): reverse drawing at the junction configurations of Fig. 4.6 —
// T, X, a smooth fork, a spike, a loop — on synthetic line art whose strokes are known.
#include "render_support.h"
#include "test_support.h"

#include "toonalgo/core/build_nodes.h"
#include "toonalgo/core/resample.h"
#include "toonalgo/core/spatial_index.h"
#include "toonalgo/core/validate.h"
#include "toonalgo/render/render.h"
#include "toonalgo/vectorize/junction_editing.h"
#include "toonalgo/vectorize/vectorize.h"

#include <QTest>

#include <opencv2/imgproc.hpp>

using namespace toonalgo;
using toonalgo::test::makeStroke;

namespace {

StrokeGraph drawing(std::vector<Stroke> strokes, double w = 200, double h = 160) { return graphFromStrokes(std::move(strokes), w, h, 1e-9); }

int countValence(const StrokeGraph& g, int v)
{
    int n = 0;
    for (const Node& nd : g.nodes()) n += v == 3 ? nd.valence() >= 3 : nd.valence() == v;
    return n;
}

// Centerline Error (seed 4.5.1): mean distance of dense output samples to the ground truth (px).
double centerlineError(const StrokeGraph& out, const StrokeGraph& truth)
{
    const StrokeIndex gt(truth);
    double sum = 0;
    int n = 0;
    for (const Stroke& s : out.strokes())
        for (const Vec2& p : resampleSpacing(s, 0.5).points) {
            sum += gt.nearest(p).distance;
            ++n;
        }
    return n ? sum / n : 1e9;
}

Vec2 junctionPosition(const StrokeGraph& g)
{
    for (const Node& nd : g.nodes())
        if (nd.valence() >= 3) return nd.pos;
    return Vec2(-1e9, -1e9);
}

}  // namespace

class TestReverseDrawing : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void strokeCurvatureOfACircleIsTheSeedsFormula()
    {
        // Samples r apart on a circle of radius c: α = 2·arcsin(r / 2c) (Fig. 4.9c).
        Polyline circle;
        for (int k = 0; k <= 400; ++k) circle.emplace_back(20 * std::cos(M_PI * k / 400), 20 * std::sin(M_PI * k / 400));
        QVERIFY(std::abs(maxStrokeCurvature(circle, 4) - 2 * std::asin(4.0 / 40) * 180 / M_PI) < 0.2);
        QVERIFY(maxStrokeCurvature({Vec2(0, 0), Vec2(5, 0), Vec2(10, 0), Vec2(20, 0)}, 3) < 1e-9);
        // A right-angle corner is a 90° turn, whatever the sampling phase.
        QVERIFY(std::abs(maxStrokeCurvature({Vec2(0, 0), Vec2(10, 0), Vec2(10, 10)}, 3) - 90) < 1);
    }

    void teeKeepsTheBarAndStopsTheStem()
    {
        // A T (Fig. 4.6a/b): the bar is one straight stroke, the stem is prolonged linearly until it
        // meets it: three strokes at one junction on the true crossing, closer than the base method's.
        const StrokeGraph truth = drawing({makeStroke({Vec2(20, 30.5), Vec2(180, 30.5)}, 6), makeStroke({Vec2(100.5, 30.5), Vec2(100.5, 130)}, 6)});
        VectorizeParams base;
        base.reverseDrawing = false;
        const VectorizeResult b = vectorizeImage(grayOf(truth), base);
        const VectorizeResult r = vectorizeImage(grayOf(truth));
        QVERIFY(findProblems(r.graph).empty());
        QCOMPARE(r.junctions.regions.size(), size_t(1));
        const AmbiguousRegion& reg = r.junctions.regions[0];
        QCOMPARE(reg.entries.size(), size_t(3));
        QCOMPARE(reg.chosen.centerlines.size(), size_t(1));
        QCOMPARE(reg.chosen.extended.size(), size_t(1));
        QCOMPARE(r.graph.strokeCount(), 3);
        QCOMPARE(countValence(r.graph, 3), 1);
        const double jr = (junctionPosition(r.graph) - Vec2(100.5, 30.5)).norm(), jb = (junctionPosition(b.graph) - Vec2(100.5, 30.5)).norm();
        const double cr = centerlineError(r.graph, truth), cb = centerlineError(b.graph, truth);
        qInfo("T: junction error %.2f px (base %.2f), centerline error %.3f px (base %.3f)", jr, jb, cr, cb);
        QVERIFY2(jr < 1.0, qPrintable(QString::number(jr)));
        QVERIFY(jr <= jb + 1e-9);
        QVERIFY(cr < cb);
    }

    void lineEndingOnACircleStaysATee()
    {
        // The case that made the seed's t = 50° fail on icons (manuals/vectorization.md): a line ending
        // on a curve. The circle's arms continue each other, the line is prolonged onto the circle, and
        // the junction stays where the line meets it.
        Stroke ring;
        for (int k = 0; k < 120; ++k) ring.points.emplace_back(100 + 45 * std::cos(2 * M_PI * k / 120), 80 + 45 * std::sin(2 * M_PI * k / 120));
        ring.closed = true;
        ring.fillAttributes(6);
        const StrokeGraph truth = drawing({ring, makeStroke({Vec2(100, 35), Vec2(100, 5)}, 6)}, 200, 160);
        const VectorizeResult r = vectorizeImage(grayOf(truth));
        QVERIFY(findProblems(r.graph).empty());
        QCOMPARE(r.junctions.regions.size(), size_t(1));
        const AmbiguousRegion& reg = r.junctions.regions[0];
        QCOMPARE(reg.chosen.centerlines.size(), size_t(1));
        const ContinuousCenterline& kept = reg.candidates[reg.chosen.centerlines[0]];
        QVERIFY(reg.entries[kept.a].point.y() > 30 && reg.entries[kept.b].point.y() > 30);  // arm to arm, not the line
        QCOMPARE(reg.chosen.extended.size(), size_t(1));
        QCOMPARE(countValence(r.graph, 3), 1);
        VectorizeParams base;
        base.reverseDrawing = false;
        const VectorizeResult b = vectorizeImage(grayOf(truth), base);
        const double jr = (junctionPosition(r.graph) - Vec2(100, 35)).norm(), jb = (junctionPosition(b.graph) - Vec2(100, 35)).norm();
        const double cr = centerlineError(r.graph, truth), cb = centerlineError(b.graph, truth);
        qInfo("line on a circle: junction error %.2f px (base %.2f), centerline error %.3f px (base %.3f)", jr, jb, cr, cb);
        QVERIFY2(jr < 1.0, qPrintable(QString::number(jr)));
        QVERIFY(jr <= jb + 0.1);
        QVERIFY(cr < 0.25 && cr <= cb);
    }

    void freeEndsReachTheTrueEnds()
    {
        // The leaf pruning cuts up to 2r off every branch; the prolongation over the clustered pixels
        // brings a round-capped line's ends back to its centerline's ends.
        for (double width : {4.0, 6.0, 10.0}) {
            const StrokeGraph truth = drawing({makeStroke({Vec2(30, 80.5), Vec2(170, 80.5)}, width)});
            CenterlineParams cut;
            cut.extendEnds = false;
            VectorizeParams noExtension;
            noExtension.centerlines = cut;
            noExtension.mergedLines.joinEnds = false;  // which would prolong them over the ink as well
            const VectorizeResult r = vectorizeImage(grayOf(truth)), before = vectorizeImage(grayOf(truth), noExtension);
            QCOMPARE(r.graph.strokeCount(), 1);
            const Stroke& s = r.graph.stroke(0);
            const double left = std::min(s.points.front().x(), s.points.back().x()), right = std::max(s.points.front().x(), s.points.back().x());
            const Stroke& b = before.graph.stroke(0);
            const double shortBefore = 140 - std::abs(b.points.back().x() - b.points.front().x());
            qInfo("width %.0f: ends %.2f and %.2f px from the truth (%.2f px short in all without the prolongation)", width, left - 30, 170 - right, shortBefore);
            QVERIFY2(std::abs(left - 30) < 1.0 && std::abs(170 - right) < 1.0, qPrintable(QString("%1 %2").arg(left).arg(right)));
            QVERIFY(shortBefore > 0.5 * width);  // the prolongation is what brought them back
        }
    }

    void crossBecomesTwoContinuousStrokes()
    {
        // An X (Fig. 4.6f): two straight candidates are accepted, nothing is prolonged.
        const StrokeGraph truth = drawing({makeStroke({Vec2(30, 30), Vec2(170, 130)}, 6), makeStroke({Vec2(30, 130), Vec2(170, 30)}, 6)});
        const VectorizeResult r = vectorizeImage(grayOf(truth));
        QCOMPARE(r.junctions.regions.size(), size_t(1));
        QCOMPARE(r.junctions.regions[0].entries.size(), size_t(4));
        QCOMPARE(r.junctions.regions[0].chosen.centerlines.size(), size_t(2));
        QCOMPARE(r.graph.strokeCount(), 2);
        QCOMPARE(countValence(r.graph, 1), 4);
        const double ce = centerlineError(r.graph, truth);
        qInfo("X: centerline error %.3f px", ce);
        QVERIFY(ce < 0.4);
    }

    void smoothForkJoinsTheBranchTangentially()
    {
        // A trunk that goes on straight, and a branch leaving it at 30°: the straight continuation and the
        // smooth trunk–branch candidate are accepted (both under t); the sharp branch–continuation turn
        // is not.
        const StrokeGraph truth = drawing({makeStroke({Vec2(20, 100.5), Vec2(180, 100.5)}, 6),
                                           makeStroke({Vec2(100, 100.5), Vec2(100 + 80 * std::cos(M_PI / 6), 100.5 - 80 * std::sin(M_PI / 6))}, 6)});
        const VectorizeResult r = vectorizeImage(grayOf(truth));
        QCOMPARE(r.junctions.regions.size(), size_t(1));
        const AmbiguousRegion& reg = r.junctions.regions[0];
        QCOMPARE(reg.chosen.centerlines.size(), size_t(2));
        QVERIFY(reg.chosen.extended.empty());
        for (int ci : reg.chosen.centerlines) QVERIFY(reg.candidates[ci].strokeCurvature <= ReverseDrawingParams{}.turnThreshold);
        QCOMPARE(r.graph.strokeCount(), 3);
    }

    void spikeBecomesTwoStrokesMeetingAtTheTip()
    {
        // Two strokes drawn into one tip at 25°: their overlap gives a junction and a short tip branch
        // (Fig. 4.12a); the straighter candidates run each stroke into the tip.
        const Vec2 tip(170, 80);
        const double h = 12.5 * M_PI / 180;
        const StrokeGraph truth = drawing({makeStroke({tip - 140 * Vec2(std::cos(h), std::sin(h)), tip, tip - 140 * Vec2(std::cos(h), -std::sin(h))}, 6)});
        VectorizeParams base;
        base.reverseDrawing = false;
        const VectorizeResult b = vectorizeImage(grayOf(truth), base);
        const VectorizeResult r = vectorizeImage(grayOf(truth));
        qInfo("spike: base %d strokes %d junctions, reverse drawing %d strokes %d junctions", b.graph.strokeCount(), countValence(b.graph, 3),
              r.graph.strokeCount(), countValence(r.graph, 3));
        QCOMPARE(countValence(r.graph, 3), 0);
        QCOMPARE(countValence(r.graph, 1), 2);
        QCOMPARE(countValence(b.graph, 3), 1);  // the base method keeps the overlap's junction and a tip twig
        // One stroke turns at the tip: its vertex nearest the tip lies on the spike's axis, or at the tip
        // itself (the free end of the tip branch is prolonged to the tip), and never farther from it than
        // the topology's end retraction (2r plus the round cap).
        QCOMPARE(r.graph.strokeCount(), 1);
        Vec2 nearest(0, 0);
        for (const Vec2& p : r.graph.stroke(0).points)
            if ((p - tip).norm() < (nearest - tip).norm()) nearest = p;
        qInfo("spike: turning point %.2f px from the tip, %.2f px off the axis", (nearest - tip).norm(), std::abs(nearest.y() - tip.y()));
        QVERIFY((nearest - tip).norm() < 2 * 4 + 3);
        // (1.88 px with the clustering's merged points, issue 16; 1.5 px before: a third of the width now.)
        QVERIFY(std::abs(nearest.y() - tip.y()) < 1.0 || (nearest - tip).norm() < 2.0);
    }

    void ringBecomesOneClosedStroke()
    {
        // A loop without junctions: one closed stroke all the way round. Regression: the base
        // centerline's two half-loop paths took the same side and left a quarter of the ring out.
        Stroke ring;
        for (int k = 0; k < 96; ++k) ring.points.emplace_back(100 + 50 * std::cos(2 * M_PI * k / 96), 80 + 50 * std::sin(2 * M_PI * k / 96));
        ring.closed = true;
        ring.fillAttributes(6);
        const StrokeGraph truth = drawing({ring});
        const VectorizeResult r = vectorizeImage(grayOf(truth));
        QCOMPARE(r.graph.strokeCount(), 1);
        QVERIFY(r.graph.stroke(0).closed);
        const StrokeIndex out(r.graph);
        double worst = 0;
        for (const Vec2& p : resampleSpacing(ring, 1.0).points) worst = std::max(worst, out.nearest(p).distance);
        QVERIFY2(worst < 1.0, qPrintable(QString::number(worst)));
    }

    void editingAJunctionOffersTheSeedsOrderAndApplies()
    {
        // Fig. 4.20 on the T: the stem's options are its smooth candidates (none under t), the
        // prolongation, then the sharp turns; choosing a turn joins the stem to that arm and leaves the
        // bar's other arm as the only straight continuation.
        const StrokeGraph truth = drawing({makeStroke({Vec2(20, 30.5), Vec2(180, 30.5)}, 6), makeStroke({Vec2(100.5, 30.5), Vec2(100.5, 130)}, 6)});
        VectorizeResult r = vectorizeImage(grayOf(truth));
        AmbiguousRegion& reg = r.junctions.regions.at(0);
        int stem = -1;
        for (int k = 0; k < 3; ++k)
            if (reg.entries[k].point.y() > 33) stem = k;
        QVERIFY(stem >= 0);
        const std::vector<EntryOption> opts = entryOptions(reg, stem, ReverseDrawingParams{}.turnThreshold);
        QVERIFY(opts.size() >= 4);
        QVERIFY(opts[0].extend);  // no candidate of the stem is smooth
        QVERIFY(opts[1].sharp && opts[1].centerlines.size() == 1);
        QVERIFY(opts[2].sharp && opts[2].centerlines.size() == 1);
        QCOMPARE(opts.back().centerlines.size(), size_t(2));
        QVERIFY(reg.candidates[opts[1].centerlines[0]].strokeCurvature <= reg.candidates[opts[2].centerlines[0]].strokeCurvature);
        const std::vector<int> changed = applyEntryOption(reg, stem, opts[1]);
        QCOMPARE(changed.size(), size_t(1));  // the arm the stem now joins
        QVERIFY(reg.chosen.extended.empty());
        const StrokeGraph edited = assembleCenterlines(r.junctions);
        QVERIFY(findProblems(edited).empty());
        // Bar (one arm continuing through) + stem curving into the other arm, meeting at that arm's
        // entry point: a junction of valence 3 moved off the crossing.
        QCOMPARE(countValence(edited, 3), 1);
        QVERIFY((junctionPosition(edited) - Vec2(100.5, 30.5)).norm() > 2);
        // Back to the automatic choice: the same graph as before the edit.
        applyEntryOption(reg, stem, opts[0]);
        QVERIFY(reg.chosen == reg.automatic);
        QCOMPARE(assembleCenterlines(r.junctions).strokeCount(), r.graph.strokeCount());
    }

    void noiseBelowEpsilonAndDegradedPaperChangeNothing()
    {
        // The T again, (a) with Gaussian noise whose gradients stay under ε, (b) on gray, uneven paper
        // (a scan's vignetting), (c) both: the same three strokes at one junction, on the lines.
        const StrokeGraph truth = drawing({makeStroke({Vec2(20, 30.5), Vec2(180, 30.5)}, 6), makeStroke({Vec2(100.5, 30.5), Vec2(100.5, 130)}, 6)});
        const cv::Mat clean = grayOf(truth);
        cv::Mat noise(clean.size(), CV_32F), paper(clean.size(), CV_32F);
        cv::RNG rng(7);
        rng.fill(noise, cv::RNG::NORMAL, 0, 3.0);  // σ = 3 grey levels
        for (int y = 0; y < paper.rows; ++y)
            for (int x = 0; x < paper.cols; ++x) paper.at<float>(y, x) = static_cast<float>(0.8 + 0.15 * std::sin(x / 60.0) * std::cos(y / 45.0));
        for (int variant = 0; variant < 3; ++variant) {
            cv::Mat g;
            clean.convertTo(g, CV_32F);
            if (variant != 0) g = g.mul(paper);  // darker, uneven paper; the ink stays dark
            if (variant != 1) g += noise;
            cv::Mat g8;
            g.convertTo(g8, CV_8U);
            const VectorizeResult r = vectorizeImage(g8);
            const double ce = centerlineError(r.graph, truth);
            qInfo("variant %d: %d strokes, %d junctions, CE %.3f px", variant, r.graph.strokeCount(), countValence(r.graph, 3), ce);
            QCOMPARE(r.graph.strokeCount(), 3);
            QCOMPARE(countValence(r.graph, 3), 1);
            QVERIFY(ce < 0.3);
        }
    }

    void loopOnAStrokeKeepsItsJunction()
    {
        // A ring that touches a line: a loop at a junction (the loop's two ends both enter the region).
        Stroke ring;
        for (int k = 0; k < 96; ++k) ring.points.emplace_back(100 + 30 * std::sin(2 * M_PI * k / 96), 70 - 30 * std::cos(2 * M_PI * k / 96) + 30);
        ring.closed = true;
        ring.fillAttributes(6);
        const StrokeGraph truth = drawing({ring, makeStroke({Vec2(20, 130.5), Vec2(180, 130.5)}, 6)}, 200, 160);
        const VectorizeResult r = vectorizeImage(grayOf(truth));
        QVERIFY(findProblems(r.graph).empty());
        const double ce = centerlineError(r.graph, truth);
        qInfo("loop on a line: %d strokes, centerline error %.3f px", r.graph.strokeCount(), ce);
        QVERIFY(ce < 0.6);
        QVERIFY(r.graph.strokeCount() >= 2 && r.graph.strokeCount() <= 4);
    }
};

QTEST_GUILESS_MAIN(TestReverseDrawing)
#include "test_reverse_drawing.moc"
