// Temporal noise control (seed chapter 7): registration, Hausdorff pairing, the two phases, levels.
#include "test_support.h"

#include "toonalgo/core/arc_length.h"
#include "toonalgo/core/build_nodes.h"
#include "toonalgo/core/resample.h"
#include "toonalgo/core/transform.h"
#include "toonalgo/denoise/temporal_noise.h"
#include "toonalgo/io/graph_file.h"

#include <QTest>

#include <random>

using namespace toonalgo;
using toonalgo::test::graphDifference;
using toonalgo::test::makeStroke;

namespace {

StrokeGraph phone() { return loadGraph(std::string(TOONALGO_SAMPLES) + "/strokestrip/phone.scap"); }

// Mean end-point error of the field against a known motion, over the frame's vertices.
double endPointError(const MotionField& m, const StrokeGraph& g, const std::function<Vec2(const Vec2&)>& truth)
{
    double sum = 0;
    int n = 0;
    for (const Stroke& s : g.strokes())
        for (const Vec2& p : s.points) {
            sum += (p + m.at(p) - truth(p)).norm();
            ++n;
        }
    return sum / n;
}

// A re-sketched frame: each stroke of `clean` as two overlapping jittered pieces, fresh noise per call.
StrokeGraph sketch(const StrokeGraph& clean, std::mt19937& rng)
{
    std::normal_distribution<double> jitter(0, 1.2);
    std::vector<Stroke> out;
    for (const Stroke& s : clean.strokes()) {
        const Stroke r = resampleSpacing(s, 3.0);
        const int n = r.size(), cut = n / 2;
        for (auto [a, b] : {std::pair{0, std::min(n, cut + 3)}, std::pair{std::max(0, cut - 3), n}}) {
            Stroke piece;
            const Vec2 offset(jitter(rng), jitter(rng));
            for (int k = a; k < b; ++k) piece.points.push_back(r.points[k] + offset + 0.3 * Vec2(jitter(rng), jitter(rng)));
            if (piece.points.size() < 2) continue;
            piece.fillAttributes(2);
            out.push_back(piece);
        }
    }
    return graphFromStrokes(out, clean.canvasWidth, clean.canvasHeight, 1e-9);
}

}  // namespace

class TestDenoise : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void registrationRecoversKnownMotions()
    {
        const StrokeGraph f1 = phone();
        const Vec2 c(103, 141);
        struct Case { const char* name; std::function<Vec2(const Vec2&)> motion; double tolerance; };
        const std::vector<Case> cases = {
            {"translation", [](const Vec2& p) { return Vec2(p + Vec2(6, -4)); }, 0.75},
            {"rotation 6 deg", [&](const Vec2& p) { return Vec2(c + Eigen::Rotation2Dd(0.105) * (p - c)); }, 1.25},
            {"bend", [&](const Vec2& p) { return Vec2(c + Eigen::Rotation2Dd(0.12 * (p.y() - c.y()) / 141) * (p - c)); }, 1.25},
        };
        for (const Case& k : cases) {
            StrokeGraph f2 = f1;
            for (int i = 0; i < f2.strokeCount(); ++i)
                for (Vec2& p : f2.stroke(i).points) p = k.motion(p);
            const MotionField m = registerFrames(f1, f2);
            const double epe = endPointError(m, f1, k.motion);
            qInfo("%s: mean end-point error %.3f px", k.name, epe);
            QVERIFY2(epe < k.tolerance, qPrintable(QString("%1: %2 px").arg(k.name).arg(epe)));
        }
    }

    void pinsHold()
    {
        const StrokeGraph f1 = phone();
        // Frame 2 = frame 1: the drawing says "no motion", the pin says "move this point by (5, 0)".
        Pin pin;
        pin.from = f1.stroke(10).points[5];
        pin.to = pin.from + Vec2(5, 0);
        const MotionField free = registerFrames(f1, f1);
        const MotionField pinned = registerFrames(f1, f1, RegistrationParams{}, {pin});
        QVERIFY(free.at(pin.from).norm() < 0.5);
        QVERIFY2((pinned.at(pin.from) - Vec2(5, 0)).norm() < 1.0, qPrintable(QString::number(pinned.at(pin.from).x())));
    }

    void hausdorffPairingOnHandMadeFrames()
    {
        const Stroke a = makeStroke({Vec2(10, 10), Vec2(50, 12), Vec2(90, 10)});
        const Stroke b = makeStroke({Vec2(10, 60), Vec2(10, 100)});
        const Stroke c = makeStroke({Vec2(60, 60), Vec2(80, 80), Vec2(100, 60)});
        const StrokeGraph f1 = graphFromStrokes({a, b, c}, 120, 120, 1e-9);
        Stroke c2 = c, a2 = a, b2 = b;
        for (Vec2& p : c2.points) p += Vec2(1, 1);
        std::reverse(a2.points.begin(), a2.points.end());  // drawn the other way
        for (Vec2& p : b2.points) p += Vec2(-1, 0);
        const StrokeGraph f2 = graphFromStrokes({c2, a2, b2}, 120, 120, 1e-9);  // another order
        const auto pairs = pairStrokes(f1, f2);
        QCOMPARE(pairs.size(), size_t(3));
        for (const auto& p : pairs) {
            const int expected = p.first == 0 ? 1 : p.first == 1 ? 2 : 0;
            QCOMPARE(p.second, expected);
            QCOMPARE(p.reversed, p.first == 0);
        }
    }

    void levelsZeroAndOneAreExact()
    {
        std::mt19937 rng(3);
        StrokeGraph clean = loadGraph(std::string(TOONALGO_SAMPLES) + "/tabler/bike.svg");
        transformGraph(clean, Eigen::Affine2d(Eigen::Scaling(8.0)));
        clean.canvasWidth = clean.canvasHeight = 192;
        std::vector<StrokeGraph> frames;
        for (int f = 0; f < 5; ++f) {
            StrokeGraph moved = clean;
            transformGraph(moved, Eigen::Affine2d(Eigen::Translation2d(2.0 * f, 0)));
            frames.push_back(sketch(moved, rng));
        }
        NoiseParams np;
        np.window = 4;  // representatives: frames 0 and 4
        QCOMPARE(representativeFrames(5, np), (std::vector<int>{0, 4}));
        const std::vector<StrokeGraph> nf = noiseFree(frames, np);
        QCOMPARE(graphDifference(nf[0], frames[0]), std::string());
        QCOMPARE(graphDifference(nf[4], frames[4]), std::string());
        QVERIFY(!graphDifference(nf[2], frames[2]).empty());
        const auto zero = reduceNoise(frames, nf, std::vector<double>(5, 0.0));
        const auto one = reduceNoise(frames, nf, std::vector<double>(5, 1.0));
        for (int f = 0; f < 5; ++f) {
            QCOMPARE(graphDifference(zero[f], frames[f]), std::string());
            QCOMPARE(graphDifference(one[f], nf[f]), std::string());
        }
        const auto half = reduceNoise(frames, nf, std::vector<double>{0, 0.5, 0.5, 0.5, 0});
        QVERIFY(half[2].strokeCount() >= frames[2].strokeCount());  // every stroke of both frames takes part
    }

    void levelCurves()
    {
        QCOMPARE(levelCurve(5, {{0, 0.0}, {4, 1.0}}), (std::vector<double>{0, 0.25, 0.5, 0.75, 1}));
        QCOMPARE(levelCurve(4, {{1, 0.2}, {2, 0.8}}), (std::vector<double>{0.2, 0.2, 0.8, 0.8}));
        QCOMPARE(levelCurve(3, {}), (std::vector<double>{0, 0, 0}));
        QCOMPARE(levelCurve(2, {{0, 1.7}}), (std::vector<double>{1, 1}));  // clamped to [0, 1]
    }

    void neighbourhoodAverageBaseline()
    {
        const StrokeGraph f0 = graphFromStrokes({makeStroke({Vec2(0, 0), Vec2(10, 0)})}, 50, 50, 1e-9);
        const StrokeGraph f1 = graphFromStrokes({makeStroke({Vec2(0, 3), Vec2(10, 3)})}, 50, 50, 1e-9);
        const StrokeGraph f2 = graphFromStrokes({makeStroke({Vec2(0, 6), Vec2(10, 6)})}, 50, 50, 1e-9);
        const auto out = neighbourhoodAverage({f0, f1, f2});
        QCOMPARE(out[1].stroke(0).points[0], Vec2(0, 3));  // (3 + 0 + 6) / 3
        QCOMPARE(out[0].stroke(0).points[0], Vec2(0, 1.5));  // one neighbour: (0 + 3) / 2
    }
};

QTEST_GUILESS_MAIN(TestDenoise)
#include "test_denoise.moc"
