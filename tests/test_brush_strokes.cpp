// Vectorization of thick and brush ink (issue 16): curved thick lines keep their ridge, tapered ends
// reach their tips.
#include "render_support.h"
#include "test_support.h"

#include "toonalgo/core/resample.h"
#include "toonalgo/core/spatial_index.h"
#include "toonalgo/render/render.h"
#include "toonalgo/vectorize/vectorize.h"

#include <QTest>

#include <opencv2/imgproc.hpp>

#include <cmath>

using namespace toonalgo;

namespace {

constexpr double kPi = 3.14159265358979323846;

StrokeGraph drawing(const Stroke& s)
{
    StrokeGraph g;
    g.canvasWidth = g.canvasHeight = 200;
    g.addStrokeWithNodes(s);
    return g;
}

// Mean distance (px) of the output's centerlines, every ½ px, to the true ones (the CE's numerator);
// with `bodyOnly`, of the samples whose nearest true point is not an end of the true stroke.
double meanDistance(const StrokeGraph& out, const StrokeGraph& truth, bool bodyOnly = false)
{
    const StrokeIndex gt(truth);
    double sum = 0;
    int n = 0;
    for (const Stroke& s : out.strokes())
        for (const Vec2& p : resampleSpacing(s, 0.5).points) {
            const NearestHit h = gt.nearest(p);
            const Stroke& t = truth.stroke(h.stroke);
            if (bodyOnly && std::min((h.point - t.points.front()).norm(), (h.point - t.points.back()).norm()) < 1e-6) continue;
            sum += h.distance, ++n;
        }
    return n ? sum / n : 1e9;
}

// A half circle of radius 40 px about (100, 120), width w, round caps.
Stroke halfCircle(double w)
{
    Stroke arc;
    for (int k = 0; k <= 120; ++k) arc.points.emplace_back(100 + 40 * std::cos(kPi * k / 120), 120 - 40 * std::sin(kPi * k / 120));
    arc.width.assign(arc.points.size(), w);
    return arc;
}

// A hairpin: two straight arms `gap` px apart (centre to centre) joined by a half circle, width w.
Stroke hairpin(double gap, double w)
{
    Stroke s;
    const double r = 0.5 * gap;
    for (double x = 40; x < 130; x += 1) s.points.emplace_back(x, 100 - r);
    for (int k = 0; k <= 60; ++k) s.points.emplace_back(130 + r * std::sin(kPi * k / 60), 100 - r * std::cos(kPi * k / 60));
    for (double x = 129; x >= 40; x -= 1) s.points.emplace_back(x, 100 + r);
    s.width.assign(s.points.size(), w);
    return s;
}

}  // namespace

class TestBrushStrokes : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void thickCurvesKeepTheirRidge()
    {
        // Eq. 4.1/4.2 with the seed's σ = r_i averages the cluster pixels over 3r along the line: on a
        // curve of radius R that mean sits ≈ σ²/2R inside the ridge, and where another part of the ink is
        // nearer than 3r (the two arms of a hairpin) it pulls the line across the paper towards it.
        // Cluster centres already lie on the ridge to a fraction of a pixel, so σ = r/4 (the default)
        // only takes out their noise.
        for (const Stroke& s : {halfCircle(14), hairpin(20, 12)}) {
            const StrokeGraph truth = drawing(s);
            const cv::Mat gray = grayOf(truth);
            VectorizeParams literal;
            literal.centerlines.smoothingSigma = 1;
            const double ours = meanDistance(vectorizeImage(gray).graph, truth, true), seed = meanDistance(vectorizeImage(gray, literal).graph, truth, true);
            qInfo("mean distance to the true centerline (its ends aside): %.3f px (σ = r: %.3f px)", ours, seed);
            QVERIFY2(ours < 0.15, qPrintable(QString::number(ours)));
            QVERIFY2(seed > 0.5, qPrintable(QString::number(seed)));
        }
    }

    void curvedEndsRunOnAlongTheirRidge()
    {
        // The leaf pruning cuts 2r off each end; the run back over the ink went straight along the end's
        // tangent, and on a curve of radius R that leaves the ridge by ≈ L²/2R: on this half circle
        // (R = 40 px, 14 px wide) the ends came out 4.6 px outside the true ends. Both runs (over the
        // clustered pixels, then over the ink) now follow the ridge.
        const StrokeGraph truth = drawing(halfCircle(14));
        const cv::Mat gray = grayOf(truth);
        VectorizeParams straight;
        straight.centerlines.followClusters = false;
        straight.mergedLines.followRidge = false;
        const StrokeGraph ours = vectorizeImage(gray).graph, before = vectorizeImage(gray, straight).graph;
        QCOMPARE(ours.strokeCount(), 1);
        const Stroke& s = ours.stroke(0);
        double endMiss = 0, endMissBefore = 0;
        for (const Vec2& end : {Vec2(60, 120), Vec2(140, 120)}) {
            endMiss = std::max(endMiss, std::min((s.points.front() - end).norm(), (s.points.back() - end).norm()));
            const Stroke& b = before.stroke(0);
            endMissBefore = std::max(endMissBefore, std::min((b.points.front() - end).norm(), (b.points.back() - end).norm()));
        }
        const double mean = meanDistance(ours, truth), meanBefore = meanDistance(before, truth);
        qInfo("ends %.2f px from the true ends (straight runs: %.2f px); mean distance %.3f px (%.3f px)", endMiss, endMissBefore, mean, meanBefore);
        QVERIFY2(endMiss < 1.0, qPrintable(QString::number(endMiss)));
        QVERIFY2(mean < 0.1, qPrintable(QString::number(mean)));
        QVERIFY2(endMissBefore > 3.0 && meanBefore > 0.3, qPrintable(QString("%1 %2").arg(endMissBefore).arg(meanBefore)));
    }
};

QTEST_GUILESS_MAIN(TestBrushStrokes)
#include "test_brush_strokes.moc"
