// BetweenIT core (seed 6.3): matching, spiral motion, composite interpolation.
#include "test_support.h"

#include "toonalgo/core/build_nodes.h"
#include "toonalgo/core/graph_edit.h"
#include "toonalgo/core/transform.h"
#include "toonalgo/core/validate.h"
#include "toonalgo/inbetween/composite_interpolation.h"
#include "toonalgo/io/graph_file.h"

#include <QTest>

#include <cmath>
#include <complex>
#include <random>

using namespace toonalgo;
using toonalgo::test::makeStroke;

namespace {

// Key B = similarity(key A) with the strokes shuffled and every other one reversed.
StrokeGraph transformedKey(const StrokeGraph& a, const Eigen::Affine2d& xf, unsigned seed)
{
    StrokeGraph moved = a;
    transformGraph(moved, xf);
    std::vector<Stroke> strokes(moved.strokes().begin(), moved.strokes().end());
    std::mt19937 rng(seed);
    std::shuffle(strokes.begin(), strokes.end(), rng);
    for (size_t i = 0; i < strokes.size(); ++i) {
        strokes[i].id = static_cast<int>(100 + i);
        if (i % 2 && !strokes[i].closed) {
            std::reverse(strokes[i].points.begin(), strokes[i].points.end());
            std::reverse(strokes[i].width.begin(), strokes[i].width.end());
        }
    }
    return graphFromStrokes(strokes, a.canvasWidth, a.canvasHeight, 1e-6 * a.canvasDiagonal(), true);
}

// The similarity p ↦ c + z p as a logarithmic spiral at parameter t.
Vec2 spiralOf(std::complex<double> z, std::complex<double> c, const Vec2& p, double t)
{
    const std::complex<double> F = c / (1.0 - z);
    const std::complex<double> q = F + std::polar(std::pow(std::abs(z), t), std::arg(z) * t) * (std::complex<double>(p.x(), p.y()) - F);
    return {q.real(), q.imag()};
}

double maxVertexError(const StrokeGraph& f0, const StrokeGraph& ft, std::complex<double> z, std::complex<double> c, double t)
{
    double worst = 0;
    for (int i = 0; i < f0.strokeCount(); ++i) {
        const Stroke& s0 = f0.stroke(i);
        const Stroke& st = ft.stroke(ft.findStroke(s0.id));
        for (int k = 0; k < s0.size(); ++k) worst = std::max(worst, (st.points[k] - spiralOf(z, c, s0.points[k], t)).norm());
    }
    return worst;
}

}  // namespace

class TestInbetween : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void similarityIsReproducedExactly_data()
    {
        QTest::addColumn<QString>("file");
        for (const char* f : {"/tabler/cat.svg", "/tabler/building-bridge.svg", "/tabler/bike.svg", "/tabler/tree.svg"})
            QTest::newRow(f) << QString::fromUtf8(TOONALGO_SAMPLES) + QString::fromUtf8(f);
    }
    void similarityIsReproducedExactly()
    {
        QFETCH(QString, file);
        const StrokeGraph a = loadGraph(file.toStdString());
        // Rotation 12° and scale 1.08 about (13, 11), then a shift: z = 1.08·e^{i·12°}.
        const double angle = 12 * M_PI / 180, scale = 1.08;
        Eigen::Affine2d xf = Eigen::Translation2d(13 + 0.4, 11 - 0.3) * Eigen::Rotation2Dd(angle) * Eigen::Scaling(scale) * Eigen::Translation2d(-13, -11);
        const StrokeGraph b = transformedKey(a, xf, 3);
        const Matching m = matchStrokes(a, b);
        QCOMPARE(static_cast<int>(m.pairs.size()), a.strokeCount());  // every stroke, despite order and direction
        QVERIFY(m.unmatchedA.empty() && m.unmatchedB.empty());
        const InbetweenModel model(a, b, m);
        const std::complex<double> z = std::polar(scale, angle);
        const std::complex<double> c(xf.translation().x(), xf.translation().y());
        const StrokeGraph f0 = model.frame(0);
        for (double t : {0.25, 0.5, 0.75, 1.0}) {
            const double err = maxVertexError(f0, model.frame(t), z, c, t);
            QVERIFY2(err <= 1e-6 * a.canvasDiagonal(), qPrintable(QString("t = %1: %2").arg(t).arg(err)));
        }
    }

    void pureTranslationMovesOnStraightLines()
    {
        const StrokeGraph a = loadGraph(std::string(TOONALGO_SAMPLES) + "/tabler/star.svg");
        StrokeGraph b = a;
        transformGraph(b, Eigen::Affine2d(Eigen::Translation2d(3, -2)));
        const InbetweenModel model(a, b, matchStrokes(a, b));
        for (int n : model.movingNodes())
            QVERIFY((model.nodeAt(n, 0.5) - (a.node(n).pos + Vec2(1.5, -1))).norm() < 1e-12);
    }

    void pureRotationMovesOnCircularArcs()
    {
        // An L of two bent arms (20 and 50 px; bent, so that neither matches its own reverse) rotated by
        // 90° about (50, 50): its nodes travel on circles about the centre, so at t = 0.5 they are 45°
        // round, not on the chord.
        StrokeGraph a = graphFromStrokes({makeStroke({Vec2(80, 50), Vec2(83, 55), Vec2(80, 70)}), makeStroke({Vec2(80, 70), Vec2(95, 75), Vec2(130, 70)})},
                                         200, 200, 1e-6);
        StrokeGraph b = a;
        const Eigen::Affine2d rot = Eigen::Translation2d(50, 50) * Eigen::Rotation2Dd(M_PI / 2) * Eigen::Translation2d(-50, -50);
        transformGraph(b, rot);
        const InbetweenModel model(a, b, matchStrokes(a, b, MatchParams{1.0, 32, 1.0, 1.0}));
        for (int n : model.movingNodes()) {
            const Vec2 p0 = a.node(n).pos - Vec2(50, 50);
            for (double t : {0.25, 0.5, 0.75}) {
                const Vec2 pt = model.nodeAt(n, t) - Vec2(50, 50);
                QVERIFY(std::abs(pt.norm() - p0.norm()) < 1e-9);  // on the circle
                const double turned = std::atan2(p0.x() * pt.y() - p0.y() * pt.x(), p0.dot(pt));
                QVERIFY(std::abs(turned - t * M_PI / 2) < 1e-9);
            }
        }
    }

    void uniformScalingGrowsGeometrically()
    {
        StrokeGraph a = graphFromStrokes({makeStroke({Vec2(60, 50), Vec2(70, 55), Vec2(80, 50)})}, 200, 200, 1e-6);
        StrokeGraph b = a;
        transformGraph(b, Eigen::Affine2d(Eigen::Translation2d(50, 50) * Eigen::Scaling(4.0) * Eigen::Translation2d(-50, -50)));
        const InbetweenModel model(a, b, matchStrokes(a, b, MatchParams{1.0, 32, 1.0, 1.0}));
        // Log spiral without rotation: distance to the centre grows as 4^t (twice at t = 0.5).
        for (int n : model.movingNodes()) {
            const Vec2 d0 = a.node(n).pos - Vec2(50, 50);
            QVERIFY((model.nodeAt(n, 0.5) - Vec2(50, 50) - 2.0 * d0).norm() < 1e-9);
        }
        QVERIFY(std::abs(model.frame(0.5).stroke(0).width[0] - 2 * 2.5) < 1e-12);  // widths: linear, 2 → 8
    }

    void sharedNodesStaySharedAndSmoothJunctionsStayTangent()
    {
        // A smooth S curve split at its middle into two strokes; key B bends it differently (non-rigid).
        auto curve = [](double bend) {
            Polyline left, right;
            for (int k = 0; k <= 20; ++k) {
                const double x = 20 + 3 * k;
                left.emplace_back(x, 100 + bend * std::sin((x - 20) / 60 * M_PI));
            }
            for (int k = 0; k <= 20; ++k) {
                const double x = 80 + 3 * k;
                right.emplace_back(x, 100 - bend * std::sin((x - 80) / 60 * M_PI));
            }
            Stroke spur = makeStroke({Vec2(80, 100), Vec2(80 - bend * 0.1, 130)});
            return graphFromStrokes({makeStroke(left), makeStroke(right), spur}, 200, 200, 1e-6);
        };
        const StrokeGraph a = curve(20), b = curve(35);
        const Matching m = matchStrokes(a, b);
        QCOMPARE(static_cast<int>(m.pairs.size()), 3);
        const InbetweenModel model(a, b, m);
        for (double t : {0.3, 0.5, 0.8}) {
            const StrokeGraph f = model.frame(t);
            QVERIFY(findProblems(f).empty());
            // The junction keeps valence 3: all three strokes still meet in one node.
            int junctions = 0;
            for (const Node& n : f.nodes()) junctions += n.valence() == 3;
            QCOMPARE(junctions, 1);
            const Stroke& l = f.stroke(f.findStroke(0));
            const Stroke& r = f.stroke(f.findStroke(1));
            const Vec2 tl = (l.points[l.size() - 1] - l.points[l.size() - 2]).normalized();
            const Vec2 tr = (r.points[1] - r.points[0]).normalized();
            QVERIFY2(tl.dot(tr) > 1 - 1e-9, qPrintable(QString("t = %1: %2").arg(t).arg(tl.dot(tr))));
        }
    }

    void unmatchedStrokesAreHeldFromTheNearerKey()
    {
        const StrokeGraph a = graphFromStrokes({makeStroke({Vec2(10, 10), Vec2(50, 10)})}, 100, 100, 1e-6);
        const StrokeGraph b = graphFromStrokes({makeStroke({Vec2(12, 10), Vec2(52, 10)}), makeStroke({Vec2(10, 80), Vec2(90, 40), Vec2(30, 60)})}, 100, 100, 1e-6);
        const Matching m = matchStrokes(a, b);
        QCOMPARE(m.pairs.size(), size_t(1));
        QCOMPARE(m.unmatchedB, (std::vector<int>{1}));
        const InbetweenModel model(a, b, m);
        QCOMPARE(model.frame(0.3).strokeCount(), 1);
        QCOMPARE(model.frame(0.7).strokeCount(), 2);
    }

    void timing()
    {
        QCOMPARE(uniformTiming(3), (std::vector<double>{0.25, 0.5, 0.75}));
        QCOMPARE(applyEase(0.5, Ease::In), 0.25);
        QCOMPARE(applyEase(0.5, Ease::Out), 0.75);
        QCOMPARE(applyEase(0.5, Ease::InOut), 0.5);
        QCOMPARE(applyEase(0.25, Ease::InOut), 0.15625);
        QCOMPARE(applyEase(1.0, Ease::In), 1.0);
    }
};

QTEST_GUILESS_MAIN(TestInbetween)
#include "test_inbetween.moc"
