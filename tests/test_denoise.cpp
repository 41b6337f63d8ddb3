// Temporal noise control (seed chapter 7): registration, Hausdorff pairing, the two phases, levels.
#include "test_support.h"

#include "toonalgo/core/arc_length.h"
#include "toonalgo/core/build_nodes.h"
#include "toonalgo/core/resample.h"
#include "toonalgo/core/spatial_index.h"
#include "toonalgo/core/transform.h"
#include "toonalgo/denoise/inbetween_pull.h"
#include "toonalgo/denoise/resketch.h"
#include "toonalgo/denoise/temporal_noise.h"
#include "toonalgo/io/graph_file.h"

#include <QTest>

#include <complex>
#include <random>
#include <set>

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

// The bike icon (8×) sliding right by `step` px per frame, every frame re-sketched.
std::vector<StrokeGraph> slidingBike(int count, double step, unsigned seed)
{
    std::mt19937 rng(seed);
    StrokeGraph clean = loadGraph(std::string(TOONALGO_SAMPLES) + "/tabler/bike.svg");
    transformGraph(clean, Eigen::Affine2d(Eigen::Scaling(8.0)));
    clean.canvasWidth = clean.canvasHeight = 192;
    std::vector<StrokeGraph> frames;
    for (int f = 0; f < count; ++f) {
        StrokeGraph moved = clean;
        transformGraph(moved, Eigen::Affine2d(Eigen::Translation2d(step * f, 0)));
        frames.push_back(sketch(moved, rng));
    }
    return frames;
}

// A tabler icon's strokes (file `path`) 10× at `offset`, width 2.5, paths that end where they start made
// closed outlines (within `tolerance` px, plus `perLength` of the stroke's length).
std::vector<Stroke> iconStrokes(const std::string& path, const Vec2& offset, double tolerance, double perLength = 0)
{
    const StrokeGraph drawing = loadGraph(path);
    std::vector<Stroke> strokes;
    for (Stroke st : drawing.strokes()) {
        if (st.size() > 3 && (st.points.front() - st.points.back()).norm() < tolerance + perLength * strokeLength(st)) {
            st.points.pop_back();
            st.width.pop_back();
            st.time.clear();
            st.pressure.clear();
            st.closed = true;
        }
        for (Vec2& p : st.points) p = offset + 10.0 * p;
        for (double& w : st.width) w = 2.5;
        strokes.push_back(st);
    }
    return strokes;
}

// Flicker: mean chamfer distance between frame i moved by the true motion and frame i + 1 (px).
double flicker(const std::vector<StrokeGraph>& frames, const std::function<Vec2(const Vec2&, int, int)>& motion)
{
    double sum = 0;
    for (size_t i = 0; i + 1 < frames.size(); ++i) {
        StrokeGraph moved = frames[i];
        for (int s = 0; s < moved.strokeCount(); ++s)
            for (Vec2& p : moved.stroke(s).points) p = motion(p, static_cast<int>(i), static_cast<int>(i + 1));
        sum += chamferDistance(moved, frames[i + 1]);
    }
    return sum / (frames.size() - 1);
}

double fidelity(const std::vector<StrokeGraph>& frames, const std::vector<StrokeGraph>& clean)
{
    double sum = 0;
    for (size_t i = 0; i < frames.size(); ++i) sum += chamferDistance(frames[i], clean[i]);
    return sum / frames.size();
}

Stroke circle(const Vec2& c, double r, int n = 64)
{
    std::vector<Vec2> pts;
    for (int k = 0; k < n; ++k) pts.push_back(c + r * Vec2(std::cos(2 * M_PI * k / n), std::sin(2 * M_PI * k / n)));
    Stroke s = makeStroke(pts, 2.5);
    s.closed = true;
    return s;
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
        const std::vector<StrokeGraph> frames = slidingBike(5, 2.0, 3);
        NoiseParams np;
        np.window = 4;  // representatives: frames 0 and 4
        QCOMPARE(representativeFrames(5, np), (std::vector<int>{0, 4}));
        // The seed's noise-free sequence keeps its representative frames as they are; by default they are
        // denoised by their window (window_mean.h): the same strokes and vertex counts, moved.
        NoiseParams seed = np;
        seed.meanRepresentatives = false;
        const std::vector<StrokeGraph> asDrawn = noiseFree(frames, seed);
        QCOMPARE(graphDifference(asDrawn[0], frames[0]), std::string());
        QCOMPARE(graphDifference(asDrawn[4], frames[4]), std::string());
        const std::vector<StrokeGraph> nf = noiseFree(frames, np);
        for (int r : {0, 4}) {
            QVERIFY(!graphDifference(nf[r], frames[r]).empty());
            QCOMPARE(nf[r].strokeCount(), frames[r].strokeCount());
            for (int i = 0; i < nf[r].strokeCount(); ++i) QCOMPARE(nf[r].stroke(i).size(), frames[r].stroke(i).size());
        }
        QVERIFY(!graphDifference(nf[2], frames[2]).empty());
        const auto zero = reduceNoise(frames, nf, std::vector<double>(5, 0.0));
        LevelParams unguarded;
        unguarded.guard = false;
        const auto one = reduceNoise(frames, nf, std::vector<double>(5, 1.0), unguarded);
        for (int f = 0; f < 5; ++f) {
            QCOMPARE(graphDifference(zero[f], frames[f]), std::string());
            QCOMPARE(graphDifference(one[f], nf[f]), std::string());
        }
        // Halfway, a frame has the strokes of one of its two sources (pairs and held strokes), never both.
        const auto half = reduceNoise(frames, nf, std::vector<double>{0, 0.5, 0.5, 0.5, 0}, unguarded);
        QVERIFY(half[2].strokeCount() <= std::max(frames[2].strokeCount(), nf[2].strokeCount()));
        QVERIFY(half[2].strokeCount() >= std::min(frames[2].strokeCount(), nf[2].strokeCount()));
    }

    void spiralBlendTakesASimilarityAlongItsSpiral()
    {
        // b = S(a) for S = rotation 0.4 rad, scale 1.2 about (30, 10), then a shift: the blend at t is
        // S_t(a), the spiral (rotation 0.4 t, scale 1.2^t about S's fixed point), exactly.
        const Polyline a = {Vec2(0, 0), Vec2(10, 0), Vec2(20, 5), Vec2(25, 15)};
        const std::complex<double> alpha = std::polar(1.2, 0.4), beta(7, -3);
        Polyline b;
        for (const Vec2& p : a) {
            const std::complex<double> z = alpha * std::complex<double>(p.x(), p.y()) + beta;
            b.push_back(Vec2(z.real(), z.imag()));
        }
        const std::complex<double> fixed = beta / (1.0 - alpha);
        for (double t : {0.0, 0.3, 0.5, 1.0}) {
            const Polyline m = spiralBlend(a, b, t);
            for (size_t k = 0; k < a.size(); ++k) {
                const std::complex<double> z = fixed + std::polar(std::pow(1.2, t), 0.4 * t) * (std::complex<double>(a[k].x(), a[k].y()) - fixed);
                QVERIFY2((m[k] - Vec2(z.real(), z.imag())).norm() < 1e-9, qPrintable(QString("t %1 vertex %2").arg(t).arg(k)));
            }
        }
        QCOMPARE(spiralBlend(a, b, 0.0), a);
        QCOMPARE(spiralBlend(a, b, 1.0), b);
    }

    void bulgeFollowsTheRegisteredPath()
    {
        // A stroke that moves (60, 0) px, then (0, 60) px, over two frame steps (constant fields): the
        // spiral between its ends runs straight, through (30, 30) at t = 0.5; the registered path passes
        // (60, 0) there. The bulge t(1 − t)·D fit on that frame is D = (120, −120), so the frame at
        // t = 0.5 lies on the path, and t = 0, 1 stay the ends exactly.
        auto constant = [](const Vec2& d) {
            MotionField m;
            m.spacing = 1000;
            m.cols = m.rows = 2;
            m.displacement.assign(4, d);
            m.active.assign(4, 1);
            return m;
        };
        const std::vector<MotionField> steps = {constant(Vec2(60, 0)), constant(Vec2(0, 60))};
        StrokeTracks tracks;
        StrokeTrack tr;
        tr.start = {Vec2(100, 100), Vec2(105, 102), Vec2(110, 100)};
        for (const Vec2& p : tr.start) tr.end.push_back(p + Vec2(60, 60));
        tr.widthStart = tr.widthEnd = {2, 2, 2};
        tracks.tracks.push_back(tr);
        const std::vector<Vec2> bulges = pathBulges(tracks, steps.data(), 2, {0.5});
        QCOMPARE(bulges.size(), size_t(1));
        QVERIFY2((bulges[0] - Vec2(120, -120)).norm() < 1e-9, qPrintable(QString("D = (%1, %2)").arg(bulges[0].x()).arg(bulges[0].y())));
        const StrokeGraph mid = trackFrame(tracks, 0.5, 400, 400, &bulges);
        QCOMPARE(mid.strokeCount(), 1);
        for (size_t k = 0; k < tr.start.size(); ++k) QVERIFY((mid.stroke(0).points[k] - (tr.start[k] + Vec2(60, 0))).norm() < 1e-9);
        const StrokeGraph straight = trackFrame(tracks, 0.5, 400, 400);
        QVERIFY((straight.stroke(0).points[0] - Vec2(130, 130)).norm() < 1e-9);  // the spiral (here a line)
        QCOMPARE(trackFrame(tracks, 0.0, 400, 400, &bulges).stroke(0).points, tr.start);
        QCOMPARE(trackFrame(tracks, 1.0, 400, 400, &bulges).stroke(0).points, tr.end);
    }

    void windowMeanIsTheMeanOfTheWindow()
    {
        // A horizontal line at y = 51 and its window's lines at y = 49, 50 and 52 (each moved onto it):
        // every vertex goes to the mean, y = 50.5, exactly (all four within ±3σ of each other). A vertical
        // line crossing it and a parallel line 12 px away do not count; the moves smoothed along the stroke
        // are the same everywhere, so the ends move as the middle does.
        auto line = [](double y) { return makeStroke({Vec2(20, y), Vec2(40, y), Vec2(60, y), Vec2(80, y)}); };
        const StrokeGraph frame = graphFromStrokes({line(51), line(63)}, 100, 100, 1e-9);
        std::vector<StrokeGraph> around;
        for (double y : {49.0, 50.0, 52.0})
            around.push_back(graphFromStrokes({line(y), makeStroke({Vec2(42, 30), Vec2(42, 70)})}, 100, 100, 1e-9));
        const StrokeGraph out = windowMean(frame, around, 1.0);
        QCOMPARE(out.strokeCount(), 2);
        for (const Vec2& p : out.stroke(0).points) QVERIFY2(std::abs(p.y() - 50.5) < 1e-9, qPrintable(QString::number(p.y(), 'g', 12)));
        for (int i = 0; i < 4; ++i) QCOMPARE(out.stroke(0).points[i].x(), frame.stroke(0).points[i].x());
        // The line at 63 has no ink within 3σ but its own: it stays.
        QCOMPARE(out.stroke(1).points, frame.stroke(1).points);
        // A line farther than 3σ from the others' mode is not pulled onto them (mean shift from its own place).
        const StrokeGraph alone = windowMean(graphFromStrokes({line(56)}, 100, 100, 1e-9), around, 1.0);
        QCOMPARE(alone.stroke(0).points, line(56).points);
        // deformFrameBack undoes deformFrame (a smooth field: a small rotation about the canvas centre).
        MotionField m = registerFrames(frame, frame);
        for (int j = 0; j < m.rows; ++j)
            for (int i = 0; i < m.cols; ++i) {
                const Vec2 q = m.controlPoint(i, j) - Vec2(50, 50);
                m.displacement[j * m.cols + i] = Eigen::Rotation2Dd(0.05) * q - q + Vec2(2, -1);
            }
        const StrokeGraph back = deformFrameBack(m, deformFrame(m, frame));
        for (int i = 0; i < frame.strokeCount(); ++i)
            for (int k = 0; k < frame.stroke(i).size(); ++k) QVERIFY((back.stroke(i).points[k] - frame.stroke(i).points[k]).norm() < 1e-6);
    }

    void motionSmoothingIsBlindAlongTheInk()
    {
        // A 200 px square outline and a field that is a rigid motion (0.02 rad about the square's centre
        // and (5, 3) px) plus a 3 px error *along* the moved square's edges: +x on the horizontal edges, +y
        // on the vertical ones (the aperture problem: a registration cannot see motion along a straight line).
        // Unsmoothed the error leaves the ink on its lines; fit as one similarity per neighbourhood, the
        // horizontal edges' error becomes part of the vertical edges' translation, across their line. The
        // fit across the ink (smoothMotionAcrossInk) keeps the ink on its lines; on the rigid field alone
        // both fits are the rigid motion exactly.
        const Vec2 centre(200, 200);
        auto rigid = [&](const Vec2& p) { return Vec2(centre + Eigen::Rotation2Dd(0.02) * (p - centre) + Vec2(5, 3)); };
        std::vector<Vec2> corners = {Vec2(100, 100), Vec2(300, 100), Vec2(300, 300), Vec2(100, 300)};
        Stroke square;
        for (int e = 0; e < 4; ++e)
            for (int k = 0; k < 40; ++k) square.points.push_back(corners[e] + (k / 40.0) * (corners[(e + 1) % 4] - corners[e]));
        square.closed = true;
        square.fillAttributes(2);
        const StrokeGraph ink = graphFromStrokes({square}, 400, 400, 1e-9);
        MotionField m = registerFrames(ink, ink);
        std::fill(m.active.begin(), m.active.end(), 1);
        MotionField exact = m;
        for (int j = 0; j < m.rows; ++j)
            for (int i = 0; i < m.cols; ++i) {
                const Vec2 p = m.controlPoint(i, j), d = p - centre;
                // Along the nearest edge, only near the outline and not at its corners (where a registration sees
                // the motion both ways).
                const bool horizontal = std::abs(d.y()) > std::abs(d.x());
                const Vec2 along = Eigen::Rotation2Dd(0.02) * (horizontal ? Vec2(1, 0) : Vec2(0, 1));
                const double nearOutline =
                    std::abs(std::max(std::abs(d.x()), std::abs(d.y())) - 100) < 24 && std::min(std::abs(d.x()), std::abs(d.y())) < 70 ? 1 : 0;
                exact.displacement[j * m.cols + i] = rigid(p) - p;
                m.displacement[j * m.cols + i] = rigid(p) - p + 3.0 * nearOutline * along;
            }
        Stroke moved = square;
        for (Vec2& p : moved.points) p = rigid(p);
        const StrokeIndex truth(graphFromStrokes({moved}, 400, 400, 1e-9));
        // Mean distance of the deformed square's vertices (away from the corners) to the truly moved square.
        auto across = [&](const MotionField& field) {
            double sum = 0;
            int n = 0;
            for (int k = 0; k < square.size(); ++k)
                if (k % 40 >= 6 && k % 40 <= 34) sum += truth.nearest(square.points[k] + field.at(square.points[k])).distance, ++n;
            return sum / n;
        };
        const double raw = across(m), plain = across(smoothMotion(m, 96)), fit = across(smoothMotionAcrossInk(m, 96, ink)),
                     fine = across(smoothMotionAcrossInk(m, 96, ink, 0.01));
        qInfo("across the ink: unsmoothed %.3f px, similarity fit %.3f px, fit across the ink %.3f px (along share 0.01: %.3f px)", raw, plain, fit,
              fine);
        // Measured: 0, 0.226, 0.073 px (0.037 with the along share at 0.01: what leaks is that share).
        QVERIFY2(raw < 1e-6 && plain > 0.2, qPrintable(QString("%1 %2").arg(raw).arg(plain)));
        QVERIFY2(fit < 0.4 * plain && fine < fit, qPrintable(QString("%1 %2").arg(fit).arg(fine)));
        for (const MotionField& f : {smoothMotion(exact, 96), smoothMotionAcrossInk(exact, 96, ink)})
            for (size_t k = 0; k < f.displacement.size(); ++k) QVERIFY((f.displacement[k] - exact.displacement[k]).norm() < 1e-6);
    }

    void pullIsAveragedOverTimeExactly()
    {
        // Representative frames 0 and 4, inbetweens 1–3 showing one track, a horizontal line at y = 0,
        // whose own corrections (the pulled frames) are 3, 0 and 6 px down; frame 2 shows a second track
        // too (only there). σ = 1 frame: each inbetween's move is the Gaussian mean of the track's
        // corrections in its interval, the representative frames counting as 0 (inbetween_pull.h).
        auto line = [](double y, double x0) {
            Stroke s;
            s.points = {Vec2(x0, y), Vec2(x0 + 10, y), Vec2(x0 + 20, y)};
            s.width = {2, 2, 2};
            return s;
        };
        auto frameOf = [&](std::vector<Stroke> strokes) { return graphFromStrokes(std::move(strokes), 100, 100, 1e-9); };
        const double d[] = {0, 3, 0, 6, 0};
        std::vector<StrokeGraph> frames, pulled;
        for (int c = 0; c < 5; ++c) {
            std::vector<Stroke> f = {line(0, 0)}, q = {line(d[c], 0)};
            if (c == 2) f.push_back(line(50, 40)), q.push_back(line(54, 40));
            frames.push_back(frameOf(f));
            pulled.push_back(frameOf(q));
        }
        const std::vector<std::vector<int>> trackOf = {{}, {0}, {0, 1}, {0}, {}};
        const std::vector<int> interval = {-1, 0, 0, 0, -1};
        const auto out = pullOverTime(frames, pulled, trackOf, interval, 1.0, 1.0);
        const double a = std::exp(-0.5), b = std::exp(-2.0), c = std::exp(-4.5);
        const double expected[] = {0, (3 + 6 * b) / (1 + 2 * a + b + c), (3 * a + 6 * a) / (1 + 2 * a + 2 * b), (6 + 3 * b) / (1 + 2 * a + b + c), 0};
        for (int k = 0; k < 5; ++k)
            for (const Vec2& p : out[k].stroke(0).points) QVERIFY2(std::abs(p.y() - expected[k]) < 1e-9, qPrintable(QString::number(p.y())));
        // The second track is in frame 2 only: its own correction (4 px) and the representative frames'
        // zeros 2 frames away, the frames between that lack it skipped.
        for (const Vec2& p : out[2].stroke(1).points) QVERIFY2(std::abs(p.y() - (50 + 4 / (1 + 2 * b))) < 1e-9, qPrintable(QString::number(p.y())));
        // Half the pull: half the averaged move; x never moves.
        const auto half = pullOverTime(frames, pulled, trackOf, interval, 0.5, 1.0);
        QVERIFY(std::abs(half[3].stroke(0).points[1].y() - 0.5 * expected[3]) < 1e-9);
        QCOMPARE(half[3].stroke(0).points[1].x(), 10.0);
    }

    void closedShapeDrawnInPassesThatChangeCount()
    {
        // A ring and a rounded box outline (closed strokes), turning and sliding over 15 frames, every
        // frame re-drawn roughly: 2–3 passes, 1–3 pieces each, loops started anywhere.
        const Vec2 centre(120, 110);
        const std::vector<Stroke> lines = {circle(Vec2(90, 110), 40), circle(Vec2(160, 110), 25, 48),
                                           makeStroke({Vec2(50, 170), Vec2(190, 170)}, 2.5)};
        auto motion = [&](const Vec2& p, double tau) { return Vec2(centre + Eigen::Rotation2Dd(0.35 * tau) * (p - centre) + Vec2(30 * tau, 10 * tau)); };
        const int n = 15;
        std::vector<StrokeGraph> frames, clean;
        std::set<int> counts;
        for (int f = 0; f < n; ++f) {
            std::vector<Stroke> moved = lines;
            for (Stroke& s : moved)
                for (Vec2& p : s.points) p = motion(p, f / (n - 1.0));
            clean.push_back(graphFromStrokes(moved, 260, 220, 1e-9));
            frames.push_back(resketch(clean.back(), roughResketch(100 + f)));
            counts.insert(frames.back().strokeCount());
            for (const Stroke& s : frames.back().strokes()) QVERIFY(!s.closed);  // loops are drawn as passes
        }
        QVERIFY2(counts.size() >= 3, "the construction: stroke counts change from frame to frame");
        NoiseParams np;
        np.window = 7;  // representatives 0, 7, 14
        LevelParams lp;
        const std::vector<StrokeGraph> nf = noiseFree(frames, np, {}, &lp.jitter);
        for (int k = 1; k < n - 1; ++k) {
            if (k == 7) continue;
            const int a = k < 7 ? 0 : 7, b = k < 7 ? 7 : 14;
            // Coherent counts: the strokes of one representative or the other, never both (no duplicates).
            QVERIFY2(nf[k].strokeCount() <= std::max(frames[a].strokeCount(), frames[b].strokeCount()) &&
                         nf[k].strokeCount() >= std::min(frames[a].strokeCount(), frames[b].strokeCount()),
                     qPrintable(QString("frame %1: %2 strokes, representatives %3 and %4").arg(k).arg(nf[k].strokeCount())
                                    .arg(frames[a].strokeCount()).arg(frames[b].strokeCount())));
        }
        LevelReport report;
        const auto out = reduceNoise(frames, nf, std::vector<double>(n, 1.0), lp, &report);
        auto trueMotion = [&](const Vec2& q, int i, int j) {
            const double ti = i / (n - 1.0), tj = j / (n - 1.0);
            const Vec2 p = centre + Eigen::Rotation2Dd(-0.35 * ti) * (q - centre - Vec2(30 * ti, 10 * ti));
            return motion(p, tj);
        };
        const double inF = flicker(frames, trueMotion), outF = flicker(out, trueMotion);
        const double inFid = fidelity(frames, clean), outFid = fidelity(out, clean);
        qInfo("flicker %.3f -> %.3f px, fidelity %.3f -> %.3f px, band %.2f px, %zu frames guarded", inF, outF, inFid, outFid, report.band,
              report.guarded.size());
        QVERIFY2(outF <= 0.5 * inF, qPrintable(QString("flicker %1 -> %2").arg(inF).arg(outF)));
        QVERIFY2(outFid <= 1.2 * inFid, qPrintable(QString("fidelity %1 -> %2").arg(inFid).arg(outFid)));
        // The jitter is 1.2 px: the band the guard keeps is about 3× that, and every frame is inside it.
        QVERIFY2(report.band > 2.0 && report.band < 6.0, qPrintable(QString::number(report.band)));
        for (int k = 0; k < n; ++k) QVERIFY(report.inkDistance[k] <= report.band);
        // And within 3× the true jitter (the band is taken at the estimate's low end).
        for (int k = 0; k < n; ++k) QVERIFY2(report.inkDistance[k] <= 3 * 1.2, qPrintable(QString("frame %1: %2 px").arg(k).arg(report.inkDistance[k])));
    }

    void jitterIsReadFromConsecutivePairs()
    {
        // The same drawing re-sketched (σ = 1.2 px) under a gentle and a large motion: the sketch jitter
        // noiseFree reads comes from the 14 consecutive registered pairs, and is within 6 % of the true
        // σ under both (1.22 and 1.23 px). Read from the two representative pairs, 7 frames apart, as
        // before, it came out 1.09 and 1.04 px here (and 2–22 % larger under the benchmark's large motion
        // than under its turn): a band too narrow here and too wide there.
        const Vec2 centre(150, 130);
        const std::vector<Stroke> lines = {circle(Vec2(110, 130), 40), circle(Vec2(190, 130), 25, 48),
                                           makeStroke({Vec2(70, 190), Vec2(230, 190)}, 2.5), makeStroke({Vec2(90, 70), Vec2(210, 80)}, 2.5)};
        std::vector<double> jitter;
        for (const auto& [angle, shift] : {std::pair<double, Vec2>(0.2, Vec2(20, 8)), std::pair<double, Vec2>(1.0, Vec2(120, 40))}) {
            const int n = 15;
            std::vector<StrokeGraph> frames;
            for (int f = 0; f < n; ++f) {
                const double tau = f / (n - 1.0);
                std::vector<Stroke> moved = lines;
                for (Stroke& s : moved)
                    for (Vec2& p : s.points) p = centre + Eigen::Rotation2Dd(angle * tau) * (p - centre) + tau * shift;
                frames.push_back(resketch(graphFromStrokes(moved, 420, 360, 1e-9), roughResketch(300 + f)));
            }
            double j = 0;
            noiseFree(frames, NoiseParams{}, {}, &j);
            jitter.push_back(j);
        }
        qInfo("jitter read: %.3f px (gentle), %.3f px (large); true 1.2 px", jitter[0], jitter[1]);
        for (double j : jitter) QVERIFY2(std::abs(j / 1.2 - 1) < 0.06, qPrintable(QString::number(j)));
        QVERIFY2(std::abs(jitter[1] / jitter[0] - 1) < 0.05, qPrintable(QString("%1 vs %2").arg(jitter[0]).arg(jitter[1])));
    }

    void strokesThatAppearAndDisappearAreHeldNotDoubled()
    {
        // Three lines in every frame; frames 0–2 have a short extra tick, frames 4–6 another one
        // elsewhere. Exact copies sliding by 2 px per frame.
        const std::vector<Stroke> lines = {makeStroke({Vec2(20, 20), Vec2(120, 25)}), makeStroke({Vec2(20, 60), Vec2(120, 70)}),
                                           makeStroke({Vec2(30, 100), Vec2(60, 140), Vec2(110, 110)})};
        const Stroke tickA = makeStroke({Vec2(140, 30), Vec2(150, 45)}), tickB = makeStroke({Vec2(140, 120), Vec2(155, 135)});
        std::vector<StrokeGraph> frames;
        for (int f = 0; f < 7; ++f) {
            std::vector<Stroke> s = lines;
            if (f <= 2) s.push_back(tickA);
            if (f >= 4) s.push_back(tickB);
            for (Stroke& st : s)
                for (Vec2& p : st.points) p += Vec2(2.0 * f, 0);
            frames.push_back(graphFromStrokes(s, 200, 170, 1e-9));
        }
        const InbetweenPair pair = prepareInbetween(frames[0], frames[6]);
        QCOMPARE(pair.tracks.paired, 3);
        QCOMPARE(pair.tracks.heldFirst, 1);
        QCOMPARE(pair.tracks.heldSecond, 1);
        NoiseParams np;
        np.window = 6;
        const std::vector<StrokeGraph> nf = noiseFree(frames, np);
        for (int k = 1; k <= 5; ++k) {
            QCOMPARE(nf[k].strokeCount(), 4);  // three pairs and one tick: the one of the nearer representative
            // Frames 1–2 show tick A (the upper one), 4–5 tick B; frame 3 (no tick drawn) one of them.
            // (A held stroke follows the registration, which has no ink to follow there: only its side
            // of the drawing is checked.)
            int upper = 0, lower = 0;
            for (const Stroke& s : nf[k].strokes())
                if (s.size() == 2 && s.points.front().x() > 125) (s.points.front().y() < 80 ? upper : lower)++;
            QCOMPARE(upper + lower, 1);
            if (k < 3) QCOMPARE(upper, 1);
            if (k > 3) QCOMPARE(lower, 1);
            // No stroke drawn on top of another.
            for (int i = 0; i < nf[k].strokeCount(); ++i)
                for (int j = i + 1; j < nf[k].strokeCount(); ++j) {
                    const StrokeGraph si = graphFromStrokes({nf[k].stroke(i)}, 200, 170, 1e-9), sj = graphFromStrokes({nf[k].stroke(j)}, 200, 170, 1e-9);
                    QVERIFY(chamferDistance(si, sj) > 3);
                }
        }
    }

    void guardFiresOnABadFrame()
    {
        const std::vector<StrokeGraph> frames = slidingBike(7, 1.5, 5);
        NoiseParams np;
        np.window = 3;
        std::vector<StrokeGraph> nf = noiseFree(frames, np);
        // A noise-free frame gone wild (the spaghetti of issue 15): frame 4's strokes 20 px off.
        transformGraph(nf[4], Eigen::Affine2d(Eigen::Translation2d(20, -12)));
        LevelParams unguarded;
        unguarded.guard = false;
        LevelReport before, after;
        reduceNoise(frames, nf, std::vector<double>(7, 1.0), unguarded, &before);
        const auto out = reduceNoise(frames, nf, std::vector<double>(7, 1.0), LevelParams{}, &after);
        QVERIFY2(before.inkDistance[4] > after.band, qPrintable(QString("%1 vs %2").arg(before.inkDistance[4]).arg(after.band)));
        QVERIFY(std::find(after.guarded.begin(), after.guarded.end(), 4) != after.guarded.end());
        QVERIFY(after.levelUsed[4] < 1);
        for (int k = 0; k < 7; ++k) {
            QVERIFY2(farthestFromInk(out[k], frames[k]) <= after.band, qPrintable(QString("frame %1").arg(k)));
            QCOMPARE(after.inkDistance[k], farthestFromInk(out[k], frames[k]));
        }
        // Frames the guard did not touch are the noise-free frames exactly.
        for (int k : {1, 2, 5})
            if (std::find(after.guarded.begin(), after.guarded.end(), k) == after.guarded.end()) QCOMPARE(graphDifference(out[k], nf[k]), std::string());
    }

    void staggeredCrossingIsExact()
    {
        // crossingT: 0 before a vertex's part of the level range, 1 after it, linear inside; the share
        // of a frame's vertices past their crossing at level L is L (the τ are spread evenly).
        QCOMPARE(crossingT(0.0, 0.3, 0.2), 0.0);
        QCOMPARE(crossingT(1.0, 0.99, 0.2), 1.0);
        QCOMPARE(crossingT(0.5, 0.5, 0.2), 0.5);                   // τ(1 − δ) = 0.4: halfway at 0.5
        QVERIFY(std::abs(crossingT(0.45, 0.5, 0.2) - 0.25) < 1e-12);
        QCOMPARE(crossingT(0.39, 0.5, 0.2), 0.0);
        QCOMPARE(crossingT(0.61, 0.5, 0.2), 1.0);
        QCOMPARE(crossingT(0.37, 0.9, 1.0), 0.37);                 // crossing 1: the uniform blend
        // 400 points of equal weight: the share with τ < L is L; the field is smooth, so neighbours
        // 3 px apart are near in the order.
        std::vector<Vec2> pts;
        for (int k = 0; k < 400; ++k) pts.push_back(Vec2(3.0 * (k % 20), 5.0 * (k / 20)));
        const std::vector<double> tau = staggerOrder(pts, std::vector<double>(400, 1.0), 96);
        for (double L : {0.1, 0.25, 0.5, 0.75})
            QCOMPARE(static_cast<int>(std::count_if(tau.begin(), tau.end(), [&](double t) { return t < L; })), static_cast<int>(std::lround(400 * L)));
        double jump = 0;
        for (int k = 0; k + 1 < 400; ++k)
            if (k % 20 != 19) jump = std::max(jump, std::abs(tau[k] - tau[k + 1]));
        QVERIFY2(jump < 0.2, qPrintable(QString::number(jump)));
        // Weights (a stroke's vertex count): each point sits at the middle of its share of the total, so
        // consecutive places differ by the mean of their two shares, exactly.
        const std::vector<double> weights = {3, 1, 1, 1};
        const std::vector<double> w = staggerOrder({Vec2(0, 0), Vec2(40, 0), Vec2(0, 40), Vec2(40, 40)}, weights, 96);
        std::vector<int> byPlace = {0, 1, 2, 3};
        std::sort(byPlace.begin(), byPlace.end(), [&](int a, int b) { return w[a] < w[b]; });
        QVERIFY(std::abs(w[byPlace[0]] - weights[byPlace[0]] / 12) < 1e-12);
        for (int k = 0; k + 1 < 4; ++k)
            QVERIFY(std::abs(w[byPlace[k + 1]] - w[byPlace[k]] - (weights[byPlace[k]] + weights[byPlace[k + 1]]) / 12) < 1e-12);
        // A frame at level L: each pair at its start before its crossing, at its end after it, exactly;
        // a held stroke (no partner) goes with L and switches at 0.5.
        StrokeTracks tracks;
        for (int i = 0; i < 8; ++i) {
            StrokeTrack tr;
            tr.first = tr.second = i;
            for (int k = 0; k < 10; ++k) {
                tr.start.push_back(Vec2(10 + 4.0 * k, 20 + 30.0 * i));
                tr.end.push_back(Vec2(10 + 4.0 * k, 22 + 30.0 * i + (k % 2)));
            }
            tr.widthStart = tr.widthEnd = std::vector<double>(10, 2.0);
            tracks.tracks.push_back(tr);
        }
        StrokeTrack held = tracks.tracks[0];
        held.second = -1;
        held.shownTo = 0.5;
        for (Vec2& p : held.start) p.x() += 100;
        held.end = held.start;
        tracks.tracks.push_back(held);
        LevelBlendParams bp;
        bp.mode = LevelBlend::staggered;
        for (double L : {0.3, 0.5, 0.7}) {
            const StrokeGraph g = levelFrame(tracks, L, bp, 300, 300);
            QCOMPARE(g.strokeCount(), L < 0.5 ? 9 : 8);
            int crossed = 0, waiting = 0;
            for (int i = 0; i < 8; ++i) {
                // Which of the frame's strokes is track i: the one at its row.
                for (const Stroke& st : g.strokes()) {
                    if (st.points.front().x() > 50 || std::abs(st.points.front().y() - (20 + 30.0 * i)) > 5) continue;
                    if (st.points == tracks.tracks[i].start) ++waiting;
                    else if (st.points == tracks.tracks[i].end) ++crossed;
                }
            }
            QVERIFY2(crossed + waiting >= 7, qPrintable(QString("L %1: %2 crossed, %3 waiting").arg(L).arg(crossed).arg(waiting)));
            QVERIFY2(std::abs(crossed - 8 * L) <= 1.5, qPrintable(QString("L %1: %2 crossed").arg(L).arg(crossed)));
        }
        QCOMPARE(levelFrame(tracks, 0.0, bp, 300, 300).strokeCount(), 9);
        QCOMPARE(levelFrame(tracks, 1.0, bp, 300, 300).strokeCount(), 8);
    }

    void levelsNeverWorseThanTheirEndsOnARealDrawing()
    {
        // The tabler bike (two wheels: closed outlines) turning and sliding over 15 frames, every frame
        // re-sketched roughly; flicker and fidelity at L = 0, .25, .5, .75, 1, both blends (level_blend.h).
        // Flicker falls monotonically from the input's to the noise-free sequence's, and no level's
        // fidelity is worse than the worse end's.
        const std::vector<Stroke> strokes = iconStrokes(std::string(TOONALGO_SAMPLES) + "/tabler/bike.svg", Vec2(40, 40), 1e-3);
        const Vec2 centre(160, 160);
        auto motion = [&](const Vec2& p, double tau) { return Vec2(centre + Eigen::Rotation2Dd(0.3 * tau) * (p - centre) + Vec2(40 * tau, 15 * tau)); };
        const int n = 15;
        std::vector<StrokeGraph> frames, clean;
        for (int f = 0; f < n; ++f) {
            std::vector<Stroke> moved = strokes;
            for (Stroke& st : moved)
                for (Vec2& p : st.points) p = motion(p, f / (n - 1.0));
            clean.push_back(graphFromStrokes(moved, 420, 420, 1e-9));
            frames.push_back(resketch(clean.back(), roughResketch(700 + f)));
        }
        auto trueMotion = [&](const Vec2& q, int i, int j) {
            const double ti = i / (n - 1.0), tj = j / (n - 1.0);
            return motion(centre + Eigen::Rotation2Dd(-0.3 * ti) * (q - centre - Vec2(40 * ti, 15 * ti)), tj);
        };
        LevelParams lp;
        const std::vector<StrokeGraph> nf = noiseFree(frames, NoiseParams{}, {}, &lp.jitter);
        auto curve = [&](LevelBlend mode, std::vector<double>& flick, std::vector<double>& fid) {
            lp.blend.mode = mode;
            for (double L : {0.0, 0.25, 0.5, 0.75, 1.0}) {
                const auto out = reduceNoise(frames, nf, std::vector<double>(n, L), lp);
                flick.push_back(flicker(out, trueMotion));
                fid.push_back(fidelity(out, clean));
            }
        };
        auto monotonic = [](const std::vector<double>& v) {
            const double sign = v.back() >= v.front() ? 1 : -1;
            for (size_t k = 1; k < v.size(); ++k)
                if (sign * (v[k] - v[k - 1]) < 0) return false;
            return true;
        };
        std::vector<double> flick, fid, uFlick, uFid;
        curve(LevelBlend::staggered, flick, fid);
        curve(LevelBlend::uniform, uFlick, uFid);
        auto text = [](const std::vector<double>& v) {
            QString s;
            for (double x : v) s += QString::number(x, 'f', 3) + " ";
            return s;
        };
        qInfo("staggered: flicker %s fidelity %s", qPrintable(text(flick)), qPrintable(text(fid)));
        qInfo("uniform:   flicker %s fidelity %s", qPrintable(text(uFlick)), qPrintable(text(uFid)));
        for (const auto* curveF : {&flick, &uFlick}) QVERIFY2(monotonic(*curveF), qPrintable(text(*curveF)));
        QVERIFY2(flick.back() <= 0.5 * flick.front(), qPrintable(text(flick)));
        for (const auto* curveF : {&fid, &uFid})
            for (double f : *curveF) QVERIFY2(f <= std::max(curveF->front(), curveF->back()), qPrintable(text(*curveF)));
        // Fidelity falls monotonically too under the default blend (within 1 % of the input's): the
        // noise-free frames interpolate representative frames denoised by their window, so L = 1 is nearer
        // the clean drawing than any blend of it with the input. (With the representative frames as
        // drawn, the seed's, it was best halfway: 0.714, 0.655, 0.620, 0.630, 0.668 px.)
        // Strictly since the fifth session: the inbetweens pulled fully onto their windows, the corrections
        // averaged over time (inbetween_pull.h), L = 1 is the best level (0.714, 0.590, 0.409, 0.336, 0.312
        // px), and both its fidelity and its flicker beat the fourth session's default (each frame its own
        // correction, half the pull).
        QVERIFY2(monotonic(uFid), qPrintable(text(uFid)));
        QVERIFY2(uFid.back() < uFid[3], qPrintable(text(uFid)));
        NoiseParams fourth;
        fourth.inbetweenPull = 0.5;
        fourth.pullSmoothing = 0;
        fourth.pullMotionScale = 96;
        fourth.windowMean.acrossInk = false;
        LevelParams lp4;
        const auto one4 = reduceNoise(frames, noiseFree(frames, fourth, {}, &lp4.jitter), std::vector<double>(n, 1.0), lp4);
        const double fid4 = fidelity(one4, clean), flick4 = flicker(one4, trueMotion);
        qInfo("L = 1: fidelity %.3f (fourth session %.3f), flicker %.3f (%.3f)", uFid.back(), fid4, uFlick.back(), flick4);
        QVERIFY2(uFid.back() < fid4 && uFlick.back() < flick4, qPrintable(text(uFid)));
        // The ends are the same frames under both blends: the input and the noise-free sequence.
        QCOMPARE(fid.front(), uFid.front());
        QCOMPARE(fid.back(), uFid.back());
        QCOMPARE(flick.back(), uFlick.back());
    }

    void levelsMonotonicOnAnOutlineWithLettersUnderALargeMotion()
    {
        // The development drawing of the sixth session's diagnosis (manuals/denoising.md): tabler's
        // brand-adobe-illustrator (a rounded square of long straight sides, the letters "Ai" inside) 10×,
        // under the benchmark's large motion (1.2 rad about (180, 180) and (160, 60) px over 30 frames,
        // eased), its first 22 frames re-sketched roughly. Fidelity at L = .75 and 1 with the default and
        // with the fifth session's smoothing (every window's motion smoothed as one similarity per 96 px,
        // the inbetweens' too).
        const std::vector<Stroke> strokes = iconStrokes(std::string(TOONALGO_TEST_DATA) + "/denoise/brand-adobe-illustrator.svg", Vec2(60, 60), 1e-3, 1e-3);
        const Vec2 centre(180, 180);
        auto motion = [&](const Vec2& p, double tau) {
            const double s = tau * tau * (3 - 2 * tau);
            return Vec2(centre + Eigen::Rotation2Dd(1.2 * s) * (p - centre) + s * Vec2(160, 60));
        };
        const int n = 22;
        std::vector<StrokeGraph> frames, clean;
        for (int f = 0; f < n; ++f) {
            std::vector<Stroke> moved = strokes;
            for (Stroke& st : moved)
                for (Vec2& p : st.points) p = motion(p, f / 29.0);
            clean.push_back(graphFromStrokes(moved, 512, 512, 1e-9));
            frames.push_back(resketch(clean.back(), roughResketch(7001 + f)));
        }
        auto curve = [&](const NoiseParams& np) {
            LevelParams lp;
            const std::vector<StrokeGraph> nf = noiseFree(frames, np, {}, &lp.jitter);
            std::vector<double> fid;
            for (double L : {0.0, 0.5, 0.75, 1.0}) fid.push_back(fidelity(reduceNoise(frames, nf, std::vector<double>(n, L), lp), clean));
            return fid;
        };
        NoiseParams fifth;
        fifth.pullMotionScale = 96;
        fifth.windowMean.acrossInk = false;
        const std::vector<double> ours = curve(NoiseParams{}), before = curve(fifth);
        qInfo("fidelity at L = 0, .5, .75, 1: default %.3f %.3f %.3f %.3f, fifth session %.3f %.3f %.3f %.3f", ours[0], ours[1], ours[2], ours[3],
              before[0], before[1], before[2], before[3]);
        // Measured: default 0.743, 0.457, 0.421, 0.441 px; fifth session 0.743, 0.482, 0.482, 0.545. Cut at
        // 22 frames (its last interval ends in the fastest part of the motion) even the default still rises
        // from .75 to 1, by a third of what it did: L = 1 is 0.10 px nearer the clean drawing.
        QCOMPARE(ours[0], before[0]);
        QVERIFY2(ours[3] < before[3] - 0.08, qPrintable(QString("%1 %2").arg(ours[3]).arg(before[3])));
        QVERIFY2(ours[3] - ours[2] < 0.5 * (before[3] - before[2]), qPrintable(QString("%1 %2").arg(ours[3] - ours[2]).arg(before[3] - before[2])));
        for (double f : ours) QVERIFY(f <= std::max(ours.front(), ours.back()));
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
