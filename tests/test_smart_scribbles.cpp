// Smart Scribbles (seed chapter 5): known answers, locality, time, determinism, incremental solving.
#include "test_support.h"

#include "toonalgo/core/build_nodes.h"
#include "toonalgo/core/validate.h"
#include "toonalgo/io/graph_file.h"
#include "toonalgo/core/color.h"
#include "toonalgo/segment/binary_cut.h"
#include "toonalgo/segment/multilabel_cut.h"
#include "toonalgo/segment/smart_scribbles.h"
#include "toonalgo/segment/stroke_groups.h"

#include "segment_families.h"

#include <QTest>

#include <cmath>

#include <map>
#include <random>

using namespace toonalgo;

namespace {

// A vertical stroke at x from y0 to y1, drawn during [t0, t0 + 400] ms.
Stroke vertical(double x, double y0, double y1, double t0)
{
    Stroke s;
    for (int k = 0; k <= 40; ++k) {
        s.points.emplace_back(x, y0 + (y1 - y0) * k / 40.0);
        s.time.push_back(t0 + 10.0 * k);
    }
    s.width.assign(s.points.size(), 2.0);
    return s;
}

Stroke scribble(double x, double y0, double y1, const std::string& label)
{
    Stroke s = vertical(x, y0, y1, 0);
    s.time.clear();
    s.label = label;
    return s;
}

StrokeGraph drawing(std::vector<Stroke> strokes) { return graphFromStrokes(std::move(strokes), 1200, 1200, 1e-6); }

std::vector<std::string> strokeLabels(const Labeling& l)
{
    std::vector<std::string> out;
    for (int s : l.strokeLabel) out.push_back(l.labels[s]);
    return out;
}

// Share of a generated case's stroke length labelled right by Smart Scribbles with `p` (its scribbles
// added in their order), and by the nearest-scribble baseline.
double caseAccuracy(const bench::LabelledCase& c, const ScribbleParams& p = ScribbleParams::calibrated())
{
    SmartScribbles solver(c.drawing, p);
    for (const auto& [sc, label] : c.scribbles) solver.addScribble(sc, label);
    return bench::lengthAccuracy(c.drawing, strokeLabels(solver.solve()), c.truth);
}

double nearestAccuracy(const bench::LabelledCase& c) { return bench::lengthAccuracy(c.drawing, bench::nearestScribbleLabels(c.drawing, c.scribbles), c.truth); }

// Strokes drawn one after another with their start/end times (ms), for the grouping tests.
struct TimedStrokes {
    std::vector<Stroke> strokes;
    std::vector<StrokeTiming> timing;
    double t = 0;
    void add(std::vector<Vec2> points, double duration, double pause)
    {
        Stroke st;
        st.points = std::move(points);
        st.fillAttributes(2);
        strokes.push_back(std::move(st));
        timing.push_back({t, t + duration});
        t += duration + pause;
    }
};

}  // namespace

class TestSmartScribbles : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void twoLabelsKnownAnswer()
    {
        // Two bundles of three strokes far apart, one scribble each.
        std::vector<Stroke> s;
        for (int k = 0; k < 3; ++k) s.push_back(vertical(200 + 20 * k, 300, 900, 500.0 * k));
        for (int k = 0; k < 3; ++k) s.push_back(vertical(900 + 20 * k, 300, 900, 5000 + 500.0 * k));
        SmartScribbles solver(drawing(s));
        solver.addScribble(scribble(215, 500, 700, "red"), "red");
        solver.addScribble(scribble(925, 500, 700, "blue"), "blue");
        const auto labels = strokeLabels(solver.solve());
        QCOMPARE(labels, (std::vector<std::string>{"red", "red", "red", "blue", "blue", "blue"}));
    }

    void fiveLabelsKnownAnswer()
    {
        std::vector<Stroke> s;
        std::vector<std::string> expected;
        const char* names[] = {"a", "b", "c", "d", "e"};
        for (int g = 0; g < 5; ++g)
            for (int k = 0; k < 2; ++k) {
                s.push_back(vertical(100 + 230 * g + 15 * k, 200, 1000, 4000.0 * g + 400 * k));
                expected.push_back(names[g]);
            }
        SmartScribbles solver(drawing(s));
        for (int g = 0; g < 5; ++g) solver.addScribble(scribble(107 + 230 * g, 500, 700, names[g]), names[g]);
        QCOMPARE(strokeLabels(solver.solve()), expected);
    }

    void localityLocalVersusGlobal()
    {
        // Ten parallel strokes 20 px apart, drawn 3 s apart (so time does not tie them together); one
        // scribble over the first two. Global (σ = 90 px) takes the region, local (σ = 10 px) only the
        // strokes under the scribble (Fig. 5.3).
        std::vector<Stroke> s;
        for (int k = 0; k < 10; ++k) s.push_back(vertical(100 + 20 * k, 300, 700, 3000.0 * k));
        SmartScribbles solver(drawing(s));
        solver.addScribble(scribble(110, 400, 600, "x"), "x", Locality::Global);
        const auto global = strokeLabels(solver.solve());
        int globalCount = 0;
        for (const auto& l : global) globalCount += l == "x";
        QVERIFY2(globalCount >= 8, qPrintable(QString::number(globalCount)));
        solver.clearScribbles();
        solver.addScribble(scribble(110, 400, 600, "x"), "x", Locality::Local);
        const auto local = strokeLabels(solver.solve());
        QCOMPARE(local[0], std::string("x"));
        QCOMPARE(local[1], std::string("x"));
        for (int k = 3; k < 10; ++k) QCOMPARE(local[k], std::string());
    }

    void speedLocality()
    {
        // Eq. 5.7 with the seed's σ_prox data range [10, 90] px.
        SmartScribbles solver(drawing({vertical(100, 300, 700, 0)}), ScribbleParams::seed());
        Stroke fast = scribble(100, 300, 700, "x"), slow = fast;
        fast.time.clear();
        slow.time.clear();
        for (int k = 0; k < fast.size(); ++k) {
            fast.time.push_back(50 + 3.0 * k);   // 400 px in 120 ms after α: W = 30·400/120 = 100 → 90
            slow.time.push_back(50 + 100.0 * k);  // 400 px in 4000 ms: W = 3 → 10
        }
        QCOMPARE(solver.localitySigma(fast, Locality::Speed), 90.0);
        QCOMPARE(solver.localitySigma(slow, Locality::Speed), 10.0);
        Stroke medium = fast;
        for (int k = 0; k < medium.size(); ++k) medium.time[k] = 50 + 15.0 * k;  // 600 ms: W = 30·400/550
        QVERIFY(std::abs(solver.localitySigma(medium, Locality::Speed) - 30.0 * 400 / 550) < 1e-9);
    }

    void timeSeparatesInterleavedStrokes()
    {
        // The waiter's legs: two interleaved sets of parallel strokes (A at x = 100, 120, 140, B at
        // 110, 130, 150) drawn half a minute apart. Proximity alone cannot separate them; time does.
        std::vector<Stroke> s;
        std::vector<std::string> truth;
        for (int k = 0; k < 6; ++k) {
            const bool a = k % 2 == 0;
            s.push_back(vertical(100 + 10 * k, 300, 800, (a ? 0.0 : 30000.0) + 500.0 * k));
            truth.push_back(a ? "A" : "B");
        }
        auto solve = [&](bool useTime) {
            ScribbleParams p;
            p.useTime = useTime;
            SmartScribbles solver(drawing(s), p);
            solver.addScribble(scribble(100, 450, 650, "A"), "A");
            solver.addScribble(scribble(150, 450, 650, "B"), "B");
            return strokeLabels(solver.solve());
        };
        QCOMPARE(solve(true), truth);
        const auto without = solve(false);
        int wrong = 0;
        for (size_t k = 0; k < truth.size(); ++k) wrong += without[k] != truth[k];
        QVERIFY2(wrong >= 2, "without time the interleaved strokes should be mixed up");
    }

    void noScribblesOrOneLabelIsValid()
    {
        // Without scribbles everything is background. One global scribble: the calibrated energy labels every
        // stroke (nobody asked for locality); the seed's background B keeps the far stroke; so does
        // keep-unlabelled (alwaysBackground) and a local scribble.
        std::vector<Stroke> s{vertical(100, 100, 500, 0), vertical(800, 100, 500, 9000)};
        SmartScribbles solver(drawing(s));
        const Labeling none = solver.solve();
        QCOMPARE(strokeLabels(none), (std::vector<std::string>{"", ""}));
        solver.addScribble(scribble(100, 200, 400, "only"), "only");
        QCOMPARE(strokeLabels(solver.solve()), (std::vector<std::string>{"only", "only"}));
        QVERIFY(!solver.solve().backgroundActive);
        solver.clearScribbles();
        solver.addScribble(scribble(100, 200, 400, "only"), "only", Locality::Local);
        QCOMPARE(strokeLabels(solver.solve()), (std::vector<std::string>{"only", ""}));
        SmartScribbles seed(drawing(s), ScribbleParams::seed());
        seed.addScribble(scribble(100, 200, 400, "only"), "only");
        QCOMPARE(strokeLabels(seed.solve()), (std::vector<std::string>{"only", ""}));
        ScribbleParams keep = ScribbleParams::calibrated();
        keep.alwaysBackground = true;
        SmartScribbles kept(drawing(s), keep);
        kept.addScribble(scribble(100, 200, 400, "only"), "only");
        QCOMPARE(strokeLabels(kept.solve()), (std::vector<std::string>{"only", ""}));
    }

    void seedPresetIsTheLiteralEnergy()
    {
        // A drawing small enough that every pair is a neighbour (min_weight 0): the seed preset's reported
        // E(φ) is eq. 5.1–5.6 with Table 5.1 recomputed here from the segments, and with one label plus the
        // background its single binary cut is the exact minimum (checked by enumerating all 2^n labellings).
        std::vector<Stroke> s{vertical(100, 300, 330, 0), vertical(112, 300, 330, 600), vertical(140, 300, 335, 4000)};
        ScribbleParams p = ScribbleParams::seed();
        p.minWeight = 0;
        SmartScribbles solver(drawing(s), p);
        const std::vector<Segment>& seg = solver.segments();
        const int n = static_cast<int>(seg.size());
        QVERIFY2(n >= 12 && n <= 20, qPrintable(QString::number(n)));
        QCOMPARE(solver.neighbourPairs(), static_cast<size_t>(n * (n - 1) / 2));
        Stroke sc = scribble(103, 305, 325, "x");
        solver.addScribble(sc, "x", Locality::Local);
        const Labeling l = solver.solve();

        auto delta = [](double g, double sigma) { return std::exp(-g * g / (sigma * sigma)); };  // eq. 5.3
        SegmentOptions so;
        so.length = 5;
        so.curvatureWindow = 2;
        so.radiusCap = 1200;
        const std::vector<Segment> rs = makeStrokeSegments(sc, 0, so);
        std::vector<double> affinity(n, 0.0);
        for (int i = 0; i < n; ++i)
            for (const Segment& r : rs)  // eq. 5.5 with 5.6 (σ_prox = 10 px, local)
                affinity[i] = std::max(affinity[i], delta((seg[i].p - r.p).norm(), 10) / 10 * delta(1 - std::abs(seg[i].d.dot(r.d)), 0.1) *
                                                        delta((seg[i].curvature - r.curvature).norm(), 0.25));
        auto V = [&](int i, int j) {  // eq. 5.2
            const double ra = std::max(seg[i].radius, 1e-9), rb = std::max(seg[j].radius, 1e-9);
            return delta((seg[i].p - seg[j].p).norm(), 100) * delta(1 - std::abs(seg[i].d.dot(seg[j].d)), 0.5) *
                   delta(1 - std::min(ra, rb) / std::max(ra, rb), 0.1) * delta(seg[i].time - seg[j].time, 1000);
        };
        auto energy = [&](const std::vector<int>& phi) {  // eq. 5.1, label 1 = "x", 0 = background (A = B = 1e-4)
            double e = 0;
            for (int i = 0; i < n; ++i) {
                e += 4.0 * (1 - (phi[i] ? affinity[i] : 1e-4));
                for (int j = i + 1; j < n; ++j) e += phi[i] != phi[j] ? V(i, j) : 0;
            }
            return e;
        };
        QVERIFY(std::abs(energy(l.segmentLabel) - l.energy) < 1e-9);
        double best = 1e300;
        for (int mask = 0; mask < (1 << n); ++mask) {
            std::vector<int> phi(n);
            for (int i = 0; i < n; ++i) phi[i] = (mask >> i) & 1;
            best = std::min(best, energy(phi));
        }
        QVERIFY2(std::abs(best - l.energy) < 1e-9, qPrintable(QString("%1 vs %2").arg(best).arg(l.energy)));
        QVERIFY(l.backgroundActive);
        // The local scribble over the first stroke: it is labelled, the stroke 40 px away is not.
        const auto labels = strokeLabels(l);
        QCOMPARE(labels.front(), std::string("x"));
        QCOMPARE(labels.back(), std::string());
    }

    void waitersLegsOnlyTimeSeparates()
    {
        // Generated waiter's legs: two long legs 2 px apart, drawn seconds apart, each scribbled only at its own
        // far end. With time the calibrated energy separates them; without time it cannot, and neither can
        // the nearest scribble.
        double with = 0, without = 0, nearest = 0;
        const int cases = 4;
        for (unsigned seed = 0; seed < cases; ++seed) {
            const bench::LabelledCase c = bench::makeCase(bench::Family::WaitersLegs, 1024, 100 + seed);
            for (bool useTime : {true, false}) {
                ScribbleParams p = ScribbleParams::calibrated();
                p.useTime = useTime;
                (useTime ? with : without) += caseAccuracy(c, p) / cases;
            }
            nearest += nearestAccuracy(c) / cases;
        }
        qInfo("waiter's legs: with time %.3f, without %.3f, nearest scribble %.3f", with, without, nearest);
        QVERIFY(with >= 0.95);
        QVERIFY(without <= with - 0.15);
        QVERIFY(nearest <= with - 0.15);
    }

    void clutterKnownAnswer()
    {
        // Two overlapping circles, each drawn in two passes before the other, one scribble each along the
        // part of its circle outside the other: every stroke has one right label.
        std::vector<Stroke> s;
        std::vector<std::string> truth;
        double t = 0;
        for (int c = 0; c < 2; ++c)
            for (int pass = 0; pass < 2; ++pass) {
                Stroke st;
                for (int k = 0; k <= 180; ++k) {
                    const double a = 2 * M_PI * k / 180 + pass;
                    st.points.emplace_back(500 + 160 * c + (200 + 1.5 * pass) * std::cos(a), 600 + (200 + 1.5 * pass) * std::sin(a));
                    st.time.push_back(t += 7);
                }
                st.width.assign(st.points.size(), 2.0);
                s.push_back(st);
                truth.push_back(c ? "right" : "left");
                t += 300;
            }
        SmartScribbles solver(drawing(s));
        for (int c = 0; c < 2; ++c) {
            Stroke sc;
            for (int k = 0; k <= 30; ++k) {
                const double a = (c ? 0.0 : M_PI) + (k - 15) * 0.04;
                sc.points.emplace_back(500 + 160 * c + 195 * std::cos(a), 600 + 195 * std::sin(a));
            }
            sc.width.assign(sc.points.size(), 3.0);
            solver.addScribble(sc, c ? "right" : "left");
        }
        QCOMPARE(strokeLabels(solver.solve()), truth);
    }

    void hatchingCrossedByAnotherPartsScribble()
    {
        // The clutter failure (manual): a part's hatching has no scribble of its own, and the next part's
        // outline and scribble run along its lines. "left": an outline in two passes, then 12 vertical
        // hatching lines inside it; "right": an outline whose left flank (x ≈ 500, vertical) runs through
        // the hatching, drawn right after it. Each part is scribbled along 60° of its outline, right's over
        // that flank. The hatching lies inside left's outline and is centred in it: it is left's.
        std::vector<Stroke> s;
        std::vector<std::string> truth;
        double t = 0;
        auto circle = [&](double cx, double r, const std::string& label) {
            for (int pass = 0; pass < 2; ++pass) {
                Stroke st;
                for (int k = 0; k <= 180; ++k) {
                    const double a = 2 * M_PI * k / 180 + 0.5 * pass;
                    st.points.emplace_back(cx + (r + 1.5 * pass) * std::cos(a), 600 + (r + 1.5 * pass) * std::sin(a));
                    st.time.push_back(t += 6);
                }
                st.width.assign(st.points.size(), 2.0);
                s.push_back(st);
                truth.push_back(label);
                t += 300;
            }
        };
        circle(430, 200, "left");
        for (int k = 0; k < 12; ++k) {
            const double x = 364 + 12 * k, half = std::sqrt(std::max(0.0, 130.0 * 130.0 - (x - 430) * (x - 430)));
            Stroke st;
            for (int m = 0; m <= 30; ++m) {
                st.points.emplace_back(x, 600 - half + 2 * half * m / 30.0);
                st.time.push_back(t += 5);
            }
            st.width.assign(st.points.size(), 2.0);
            s.push_back(st);
            truth.push_back("left");
            t += 250;
        }
        circle(700, 200, "right");
        const StrokeGraph g = drawing(s);
        std::vector<std::pair<Stroke, std::string>> scribbles;
        for (const auto& [cx, a0, label] : {std::tuple{430.0, M_PI, "left"}, std::tuple{700.0, M_PI, "right"}}) {
            Stroke sc;
            for (int k = 0; k <= 40; ++k) {
                const double a = a0 + (k - 20) * (M_PI / 3) / 40;
                sc.points.emplace_back(cx + 199 * std::cos(a), 600 + 199 * std::sin(a));
            }
            sc.width.assign(sc.points.size(), 3.0);
            sc.label = label;
            scribbles.emplace_back(sc, label);
        }
        auto solve = [&](const ScribbleParams& p) {
            SmartScribbles solver(g, p);
            for (const auto& [sc, label] : scribbles) solver.addScribble(sc, label);
            return strokeLabels(solver.solve());
        };
        QCOMPARE(solve(ScribbleParams::calibrated()), truth);
        // Nearest scribble gives the hatching's right half to "right".
        const std::vector<std::string> nearest = bench::nearestScribbleLabels(g, scribbles);
        QVERIFY(nearest != truth);
    }

    void generatedClutterEveryStrokeLabelled()
    {
        // Generated clutter (3–5 overlapping objects with hatching, each drawn before the next), one global
        // scribble per part: every stroke gets a part's label (no background without locality), and the
        // containment ties put the mean 0.05 above the nearest scribble. Without them (the third session's
        // default) these drawings scored 0.488 against the baseline's 0.510.
        double ours = 0, nearest = 0, without = 0;
        ScribbleParams noContainment = ScribbleParams::calibrated();
        noContainment.containWeight = 0;
        const int cases = 3;
        for (unsigned seed = 0; seed < cases; ++seed) {
            const bench::LabelledCase c = bench::makeCase(bench::Family::Clutter, 1024, 200 + seed);
            SmartScribbles solver(c.drawing);
            for (const auto& [sc, label] : c.scribbles) solver.addScribble(sc, label);
            const Labeling l = solver.solve();
            QVERIFY(!l.backgroundActive);
            QVERIFY(std::find(l.strokeLabel.begin(), l.strokeLabel.end(), 0) == l.strokeLabel.end());
            ours += bench::lengthAccuracy(c.drawing, strokeLabels(l), c.truth) / cases;
            nearest += nearestAccuracy(c) / cases;
            without += caseAccuracy(c, noContainment) / cases;
        }
        qInfo("clutter: ours %.3f, without containment %.3f, nearest scribble %.3f", ours, without, nearest);
        QVERIFY2(ours >= nearest + 0.05, qPrintable(QString("%1 vs %2").arg(ours).arg(nearest)));
        QVERIFY(without < nearest + 0.05);
        QVERIFY(ours >= 0.93);  // fifth session: ties to every pass of the outline and scribble_focus (before: 0.831)
    }

    void hatchingStaysWithItsPartNotTheNextOneDrawn()
    {
        // Generated "simple" drawing (dev seed 0 at 2048 px): a box's hatching, drawn last of its part, was
        // tied by drawing order to the next part's outline 400 px away (the order tie's σ is the smoothness's,
        // 683 px here) and went with it (0.791, nearest scribble 1.000). The hatching lies inside its box:
        // the containment tie keeps it there (and the short order tie of the third session did too).
        const bench::LabelledCase c = bench::makeCase(bench::Family::Simple, 2048, 0);
        auto accuracy = [&](const ScribbleParams& p) { return caseAccuracy(c, p); };
        ScribbleParams noContainment = ScribbleParams::calibrated(), shortTie = noContainment;
        noContainment.containWeight = 0;
        shortTie.containWeight = 0;
        shortTie.sigmaOrderTie = 250;
        const double ours = accuracy(ScribbleParams::calibrated()), before = accuracy(noContainment);
        qInfo("simple 2048 px seed 0: ours %.3f, without containment %.3f", ours, before);
        QVERIFY(ours >= 0.99);
        QVERIFY(accuracy(shortTie) >= 0.99);
        QVERIFY(before <= 0.9);
    }

    void twoMomentsBlocksOfDifferentOutlinesStayApart()
    {
        // Generated two-moments drawings (dev seeds at 2048 px; one part's details drawn after everything else):
        // with the smoothness between inner strokes of different outlines weakened (contain_apart), two parts'
        // hatching blocks side by side no longer go to one label; above the baseline and above containment alone.
        double ours = 0, tiesOnly = 0, nearest = 0;
        ScribbleParams noApart = ScribbleParams::calibrated();
        noApart.containApart = 1;
        const int cases = 3;
        for (unsigned seed = 0; seed < cases; ++seed) {
            const bench::LabelledCase c = bench::makeCase(bench::Family::TwoMoments, 2048, 2 * seed);
            auto accuracy = [&](const ScribbleParams& p) { return caseAccuracy(c, p); };
            ours += accuracy(ScribbleParams::calibrated()) / cases;
            tiesOnly += accuracy(noApart) / cases;
            nearest += nearestAccuracy(c) / cases;
        }
        qInfo("two-moments 2048 px: ours %.3f, containment ties alone %.3f, nearest scribble %.3f", ours, tiesOnly, nearest);
        QVERIFY(ours >= nearest + 0.1);
        QVERIFY(ours > tiesOnly);
    }

    void containmentNamesTheOutlineDrawnLastOverAPlace()
    {
        // Two overlapping outlines, each a closed pass broken into two strokes, each followed by hatching inside
        // it; A's hatching (x 330–390) lies inside A only, B's (x 470–530) inside both A and B. Then, after a
        // 10 s pause, a detail inside both, nearer A's centre: a part finished at another moment (seed 5.5).
        TimedStrokes drawn;
        std::vector<Stroke>& s = drawn.strokes;
        std::vector<StrokeTiming>& timing = drawn.timing;
        double& t = drawn.t;
        auto add = [&](std::vector<Vec2> pts, double duration) { drawn.add(std::move(pts), duration, 300); };
        auto outline = [&](double cx) {  // one pass: two halves, the second starting where the first ended
            for (int half = 0; half < 2; ++half) {
                std::vector<Vec2> pts;
                for (int k = 0; k <= 90; ++k) {
                    const double a = M_PI * (half + k / 90.0);
                    pts.emplace_back(cx + 200 * std::cos(a), 600 + 200 * std::sin(a));
                }
                add(pts, 400);
                t -= 250;  // a short pause between the halves
            }
        };
        auto hatching = [&](double x0) {
            for (int k = 0; k < 4; ++k) add({{x0 + 20 * k, 520}, {x0 + 20 * k, 600}, {x0 + 20 * k, 680}}, 200);
        };
        outline(400);  // strokes 0, 1
        hatching(330);  // 2–5
        outline(600);  // 6, 7
        hatching(470);  // 8–11
        t += 10000;
        add({{440, 560}, {460, 600}, {440, 640}}, 200);  // 12
        const StrokeGraph g = drawing(s);
        GroupOptions opt;
        const StrokeGroups groups = groupStrokes(g, timing, opt);
        auto containerStrokes = [&](int stroke) {
            const int c = groups.containerOf[groups.chainOf[stroke]];
            return c < 0 ? std::vector<int>{} : groups.chains[c].strokes;
        };
        QCOMPARE(groups.chainOf[0], groups.chainOf[1]);
        QVERIFY(groups.chains[groups.chainOf[0]].closed);
        QVERIFY(std::abs(groups.chains[groups.chainOf[0]].area - M_PI * 200 * 200) < 0.01 * M_PI * 200 * 200);
        QVERIFY(!groups.chains[groups.chainOf[2]].closed);
        for (int k = 2; k <= 5; ++k) QCOMPARE(containerStrokes(k), (std::vector<int>{0, 1}));
        for (int k = 8; k <= 11; ++k) QCOMPARE(containerStrokes(k), (std::vector<int>{6, 7}));  // inside A too
        QCOMPARE(groups.containerOf[groups.chainOf[0]], -1);
        QCOMPARE(groups.containerOf[groups.chainOf[6]], -1);  // an outline is no one's inner chain
        QCOMPARE(groups.chains[groups.chainOf[12]].session, 1);
        QCOMPARE(containerStrokes(12), (std::vector<int>{0, 1}));  // the most recent (B) would be wrong
    }

    void passesOfOneOutlineAreOneOutline()
    {
        // An outline drawn in two passes (the first broken in two halves, the second one stroke 3 px off), hatching
        // inside it, then another outline of the same size 150 px to the right: the two passes are one outline's,
        // the shifted outline is another even though it overlaps the first and has the same area.
        TimedStrokes drawn;
        std::vector<Stroke>& s = drawn.strokes;
        std::vector<StrokeTiming>& timing = drawn.timing;
        auto add = [&](std::vector<Vec2> pts, double duration, double pause) { drawn.add(std::move(pts), duration, pause); };
        auto circle = [&](double cx, double r, double a0, double a1) {
            std::vector<Vec2> pts;
            for (int k = 0; k <= 90; ++k) {
                const double a = a0 + (a1 - a0) * k / 90.0;
                pts.emplace_back(cx + r * std::cos(a), 600 + r * std::sin(a));
            }
            return pts;
        };
        add(circle(400, 200, 0, M_PI), 400, 50);          // 0, 1: first pass in two halves
        add(circle(400, 200, M_PI, 2 * M_PI), 400, 500);
        add(circle(400, 203, 0.3, 2 * M_PI + 0.5), 600, 500);  // 2: second pass, overshooting
        for (int k = 0; k < 4; ++k) add({{340.0 + 30 * k, 520}, {340.0 + 30 * k, 680}}, 200, 300);  // 3–6
        add(circle(550, 200, 0, 2 * M_PI + 0.3), 600, 500);  // 7: another outline
        const StrokeGroups groups = groupStrokes(drawing(s), timing, GroupOptions{});
        const int a = groups.chainOf[0], b = groups.chainOf[2], other = groups.chainOf[7];
        QVERIFY(groups.chains[a].closed && groups.chains[b].closed && groups.chains[other].closed);
        QVERIFY(groups.passesOf[a] >= 0);
        QCOMPARE(groups.passesOf[b], groups.passesOf[a]);
        QCOMPARE(groups.passes[groups.passesOf[a]], (std::vector<int>{a, b}));
        QVERIFY(groups.passesOf[other] >= 0 && groups.passesOf[other] != groups.passesOf[a]);
        QCOMPARE(groups.passesOf[groups.chainOf[3]], -1);  // hatching is no outline
        QCOMPARE(groups.containerOf[groups.chainOf[3]], b);   // inside the last pass drawn
    }

    void lateDetailsGoBackToTheOutlineLeftEmpty()
    {
        // Outline A (x 200–600) drawn alone, then outline B (x 400–800) with its hatching; after a 10 s pause a detail
        // inside both, nearer B's centre: a part finished at another moment (seed 5.5). A was left empty, waiting for
        // its details — the detail is A's (the nearest centroid alone, prefer_empty off, names B).
        TimedStrokes drawn;
        std::vector<Stroke>& s = drawn.strokes;
        std::vector<StrokeTiming>& timing = drawn.timing;
        double& t = drawn.t;
        auto add = [&](std::vector<Vec2> pts, double duration) { drawn.add(std::move(pts), duration, 300); };
        auto outline = [&](double cx) {
            std::vector<Vec2> pts;
            for (int k = 0; k <= 180; ++k) pts.emplace_back(cx + 200 * std::cos(2.1 * M_PI * k / 180), 600 + 200 * std::sin(2.1 * M_PI * k / 180));
            add(pts, 800);
        };
        outline(400);  // 0: A
        outline(600);  // 1: B
        for (int k = 0; k < 4; ++k) add({{560.0 + 20 * k, 520}, {560.0 + 20 * k, 680}}, 200);  // 2–5: B's hatching
        t += 10000;
        add({{520, 580}, {540, 600}, {520, 620}}, 200);  // 6: nearer B's centre, inside both
        const StrokeGraph g = drawing(s);
        GroupOptions opt;
        const StrokeGroups groups = groupStrokes(g, timing, opt);
        QCOMPARE(groups.containerOf[groups.chainOf[2]], groups.chainOf[1]);
        QCOMPARE(groups.containerOf[groups.chainOf[6]], groups.chainOf[0]);
        opt.preferEmpty = false;
        QCOMPARE(groupStrokes(g, timing, opt).containerOf[groups.chainOf[6]], groups.chainOf[1]);
    }

    void blockFollowsEveryPassOfItsOutline()
    {
        // Generated clutter, dev seed 8 at 512 px: with the containment tie at three points of the outline's longest
        // stroke (the fourth session), a block crossed along its lines by another part's scribble took that stroke's
        // middle with it, and the rest of the outline kept its label (0.465; nearest scribble 0.244). Tied to three
        // points of every stroke of every pass of its outline, the block has to take the whole outline or stay.
        const bench::LabelledCase c = bench::makeCase(bench::Family::Clutter, 512, 8);
        const double ours = caseAccuracy(c, ScribbleParams::calibrated()), nearest = nearestAccuracy(c);
        qInfo("clutter 512 px seed 8: ours %.3f, nearest scribble %.3f", ours, nearest);
        QVERIFY(ours >= 0.75);
        QVERIFY(ours >= nearest + 0.3);
    }

    void aScribbleSpeaksForThePartItWasDrawnOver()
    {
        // Generated clutter, dev seed 4 at 512 px: one part's scribble runs along the lines of another part's hatching
        // block; summed over the block its affinity outweighed the block's own part's scribble on its outline, and the
        // whole part (outline and block, tied together) went to the scribble passing over it (0.775 without
        // scribble_focus). Scaled by scribble_focus where it crosses another part's inner strokes, it no longer does.
        const bench::LabelledCase c = bench::makeCase(bench::Family::Clutter, 512, 4);
        ScribbleParams unfocused = ScribbleParams::calibrated();
        unfocused.scribbleFocus = 1;
        const double ours = caseAccuracy(c, ScribbleParams::calibrated()), without = caseAccuracy(c, unfocused);
        qInfo("clutter 512 px seed 4: ours %.3f, without scribble_focus %.3f, nearest scribble %.3f", ours, without, nearestAccuracy(c));
        QVERIFY(ours >= 0.99);
        QVERIFY(without <= 0.85);
    }

    void severalScribblesPerLabelBeatTheBaseline()
    {
        // Generated "several" drawings (2–3 scribbles per label on clutter; odd, held-out seeds): mean and worst
        // drawing above the nearest scribble, with the default and with α-expansion.
        double ours = 0, nearest = 0, before = 0, worst = 1, worstNearest = 1;
        const int cases = 3;
        for (unsigned seed = 0; seed < cases; ++seed) {
            const bench::LabelledCase c = bench::makeCase(bench::Family::Several, 1024, 2 * seed + 1);
            auto accuracy = [&](const ScribbleParams& p) { return caseAccuracy(c, p); };
            ScribbleParams old = ScribbleParams::calibrated();
            old.expansionCycles = 4;
            const double a = accuracy(ScribbleParams::calibrated()), n = nearestAccuracy(c);
            ours += a / cases;
            before += accuracy(old) / cases;
            nearest += n / cases;
            worst = std::min(worst, a);
            worstNearest = std::min(worstNearest, n);
        }
        qInfo("several: ours %.3f (worst %.3f), alpha-expansion %.3f, nearest scribble %.3f (worst %.3f)", ours, worst, before, nearest, worstNearest);
        QVERIFY(ours >= nearest + 0.1);
        QVERIFY(before >= nearest + 0.1);
        QVERIFY(worst >= worstNearest);
    }

    void roughScribblesOnLargeDrawings()
    {
        // Simple and partial drawings at 2048 px (the bench's test-half drawings that failed): the scribbles are as rough in
        // px as the drawing is large, so their segment directions are noisy; taken over ±2 segments they
        // still match the outline (the old per-segment direction: 0.94 on simple, 0.89–0.95 on partial).
        for (bench::Family f : {bench::Family::Simple, bench::Family::Partial}) {
            double ours = 0, nearest = 0, worst = 1;
            const unsigned seeds[] = {3, 5, 11};
            const int cases = 3;
            for (unsigned seed : seeds) {
                const bench::LabelledCase c = bench::makeCase(f, 2048, seed);
                const double a = caseAccuracy(c);
                ours += a / cases;
                worst = std::min(worst, a);
                nearest += nearestAccuracy(c) / cases;
            }
            qInfo("%s at 2048 px: ours %.3f (worst %.3f), nearest scribble %.3f", bench::familyName(f).c_str(), ours, worst, nearest);
            QVERIFY(ours >= 0.98);
            QVERIFY(ours >= nearest - 0.005);
        }
    }

    void localScribbleClaimsOnlyItsNeighbourhood()
    {
        // Fig. 5.3 with the calibrated energy: two global scribbles label two bundles; a local scribble on one
        // stroke in the middle of a third, unscribbled bundle claims that stroke and its overdrawn twin only.
        std::vector<Stroke> s;
        for (int k = 0; k < 4; ++k) s.push_back(vertical(100 + 15 * k, 300, 700, 500.0 * k));
        for (int k = 0; k < 4; ++k) s.push_back(vertical(1000 + 15 * k, 300, 700, 9000 + 500.0 * k));
        for (int k = 0; k < 6; ++k) s.push_back(vertical(500 + 25 * k, 300, 700, 20000 + 3000.0 * k));
        s.push_back(vertical(576, 300, 700, 40000));  // overdraws the stroke at x = 575
        SmartScribbles solver(drawing(s));
        solver.addScribble(scribble(120, 400, 600, "a"), "a");
        solver.addScribble(scribble(1020, 400, 600, "b"), "b");
        solver.addScribble(scribble(575, 400, 600, "c"), "c", Locality::Local);
        const auto labels = strokeLabels(solver.solve());
        for (int k = 0; k < 4; ++k) QCOMPARE(labels[k], std::string("a"));
        for (int k = 4; k < 8; ++k) QCOMPARE(labels[k], std::string("b"));
        QCOMPARE(labels[11], std::string("c"));
        QCOMPARE(labels[14], std::string("c"));
        for (int k : {8, 9, 13}) QVERIFY2(labels[k] != "c", qPrintable(QString::number(k)));
    }

    void colourLabelsGetCommonNames()
    {
        QCOMPARE(readableLabel("#e6194b"), std::string("red"));
        QCOMPARE(readableLabel("#3cb44b"), std::string("green"));
        QCOMPARE(readableLabel("#4363d8"), std::string("blue"));
        QCOMPARE(readableLabel("#ffe119"), std::string("yellow"));
        QCOMPARE(readableLabel("#000000"), std::string("black"));
        QCOMPARE(readableLabel("legs"), std::string("legs"));
        QCOMPARE(readableLabels({"#ff0000", "#e6194b", "red", "#0000ff"}), (std::vector<std::string>{"red 2", "red 3", "red", "blue"}));
    }

    void cutGraphIsTheExactMinimumOnItsActiveNodes()
    {
        // The reused max-flow structure: for random weights and random active subsets, the cut equals the
        // minimum over all 2^k labellings of the active nodes (inactive ones and their edges left out), and
        // the same graph cut again with other weights gives the same answer as a graph built fresh for them.
        std::mt19937 rng(5);
        std::uniform_real_distribution<double> u(0, 1);
        const int n = 11;
        std::vector<CutEdge> edges;
        for (int a = 0; a < n; ++a)
            for (int b = a + 1; b < n; ++b)
                if (u(rng) < 0.4) edges.push_back({a, b, u(rng)});
        const CutGraph graph(n, edges);
        for (int round = 0; round < 6; ++round) {
            std::vector<double> source(n), sink(n);
            std::vector<char> active(n);
            for (int i = 0; i < n; ++i) {
                source[i] = u(rng) < 0.3 ? 0.0 : u(rng);
                sink[i] = u(rng);
                active[i] = round == 0 || u(rng) < 0.7;
            }
            auto energy = [&](unsigned mask) {  // bit i: node i on the source side
                double e = 0;
                for (int i = 0; i < n; ++i)
                    if (active[i]) e += (mask >> i & 1) ? sink[i] : source[i];
                for (const CutEdge& x : edges)
                    if (active[x.a] && active[x.b] && ((mask >> x.a & 1) != (mask >> x.b & 1))) e += x.weight;
                return e;
            };
            double best = 1e300;
            for (unsigned mask = 0; mask < (1u << n); ++mask) {
                bool ok = true;
                for (int i = 0; i < n; ++i) ok = ok && (active[i] || !(mask >> i & 1));
                if (ok) best = std::min(best, energy(mask));
            }
            double value = 0;
            const std::vector<bool> side = graph.cut(source, sink, active, &value);
            unsigned mask = 0;
            for (int i = 0; i < n; ++i) {
                if (!active[i]) QVERIFY(!side[i]);
                if (side[i]) mask |= 1u << i;
            }
            QVERIFY2(std::abs(energy(mask) - best) < 1e-9, qPrintable(QString("%1 vs %2").arg(energy(mask)).arg(best)));
            QVERIFY(std::abs(value - best) < 1e-9);
            if (round == 0) QCOMPARE(side, minCut(source, sink, edges));
        }
    }

    void alphaExpansionIsExactOnTwoLabelsAndLocallyOptimalOnThree()
    {
        // Random Potts problems (duplicate edges included, as the drawing-order ties make them): with two labels
        // α-expansion is the exact minimum over all 2^n labellings; with three, no expansion move (any subset
        // of nodes switching to one label, checked exhaustively) lowers its energy, and it is never worse than
        // the successive cuts it replaces.
        std::mt19937 rng(9);
        std::uniform_real_distribution<double> u(0, 1);
        const int n = 9;
        for (int round = 0; round < 8; ++round) {
            std::vector<CutEdge> edges;
            for (int a = 0; a < n; ++a)
                for (int b = a + 1; b < n; ++b)
                    if (u(rng) < 0.45) edges.push_back({a, b, 0.6 * u(rng)});
            edges.push_back(edges.front());
            const CutGraph graph(n, edges);
            const int L = round < 3 ? 2 : 3;
            Affinities A(L, std::vector<double>(n));
            for (auto& row : A)
                for (double& a : row) a = u(rng) < 0.5 ? 0.0 : u(rng);
            std::vector<int> labels;
            for (int l = 0; l < L; ++l) labels.push_back(l);
            const double lambda = 1.0;
            const std::vector<int> got = alphaExpansion(graph, edges, A, lambda, labels, std::vector<int>(n, 0), 10);
            const double e = pottsEnergy(edges, A, lambda, got);
            QVERIFY(e <= pottsEnergy(edges, A, lambda, successiveCuts(graph, A, lambda, labels)) + 1e-9);
            if (L == 2) {
                double best = 1e300;
                for (unsigned mask = 0; mask < (1u << n); ++mask) {
                    std::vector<int> x(n);
                    for (int i = 0; i < n; ++i) x[i] = mask >> i & 1;
                    best = std::min(best, pottsEnergy(edges, A, lambda, x));
                }
                QVERIFY2(std::abs(e - best) < 1e-9, qPrintable(QString("%1 vs %2").arg(e).arg(best)));
            } else {
                for (int alpha = 0; alpha < L; ++alpha)
                    for (unsigned mask = 0; mask < (1u << n); ++mask) {
                        std::vector<int> x = got;
                        for (int i = 0; i < n; ++i)
                            if (mask >> i & 1) x[i] = alpha;
                        QVERIFY(pottsEnergy(edges, A, lambda, x) >= e - 1e-9);
                    }
            }
        }
    }

    void localScribbleBesideTheStrokesOfASmallDrawing()
    {
        // A 280 px drawing (σ_local = 10 px at 1200 px is 2.3 px here): two bundles drawn far apart in time, a
        // global scribble on one and a local scribble 7 px beside the other. Proximity counts from the
        // scribble's own offset, so the local one claims its bundle; a stroke 40 px further stays out.
        std::vector<Stroke> s;
        auto line = [](double x, double t0) {
            Stroke st;
            for (int k = 0; k <= 40; ++k) {
                st.points.emplace_back(x, 40 + 200.0 * k / 40);
                st.time.push_back(t0 + 10.0 * k);
            }
            st.width.assign(st.points.size(), 1.0);
            return st;
        };
        for (int k = 0; k < 3; ++k) s.push_back(line(40 + 2 * k, 1000.0 * k));
        for (int k = 0; k < 3; ++k) s.push_back(line(150 + 2 * k, 20000 + 1000.0 * k));
        s.push_back(line(194, 60000));
        SmartScribbles solver(graphFromStrokes(std::move(s), 280, 280, 1e-6));
        Stroke a = line(41, 0), h = line(145, 0);
        a.time.clear();
        h.time.clear();
        solver.addScribble(a, "a");
        solver.addScribble(h, "hand", Locality::Local);
        const auto labels = strokeLabels(solver.solve());
        for (int k = 0; k < 3; ++k) QCOMPARE(labels[k], std::string("a"));
        for (int k = 3; k < 6; ++k) QCOMPARE(labels[k], std::string("hand"));
        QVERIFY(labels[6] != "hand");
    }

    void incrementalEqualsFreshAndIsDeterministic()
    {
        const StrokeGraph g = loadGraph(std::string(TOONALGO_SAMPLES) + "/strokestrip/phone.scap");
        const Stroke a = g.stroke(3), b = g.stroke(40), c = g.stroke(90);
        SmartScribbles incremental(g);
        incremental.addScribble(a, "a");
        incremental.addScribble(b, "b");
        const int h = incremental.addScribble(c, "c");
        const Labeling first = incremental.solve();
        QCOMPARE(incremental.solve().segmentLabel, first.segmentLabel);  // deterministic
        incremental.removeScribble(h);
        SmartScribbles fresh(g);
        fresh.addScribble(a, "a");
        fresh.addScribble(b, "b");
        QCOMPARE(incremental.solve().segmentLabel, fresh.solve().segmentLabel);
        QVERIFY(first.energy > 0);
    }

    void scribbledClustersOfARealSketch()
    {
        // phone.scap's ground-truth clusters: scribble along (a jittered copy of) one stroke of each of
        // three clusters; the strokes of those clusters should mostly take their scribble's label.
        const StrokeGraph g = loadGraph(std::string(TOONALGO_SAMPLES) + "/strokestrip/phone.scap");
        std::map<std::string, std::vector<int>> clusters;
        for (int i = 0; i < g.strokeCount(); ++i) clusters[g.stroke(i).label].push_back(i);
        std::vector<std::string> targets;
        for (const auto& [label, members] : clusters)
            if (members.size() >= 6) targets.push_back(label);
        QVERIFY(targets.size() >= 3);
        targets.resize(3);
        std::mt19937 rng(5);
        std::normal_distribution<double> jitter(0, 1.5);
        SmartScribbles solver(g);
        for (const std::string& t : targets) {
            Stroke sc = g.stroke(clusters[t][0]);
            for (Vec2& p : sc.points) p += Vec2(jitter(rng), jitter(rng));
            sc.time.clear();
            solver.addScribble(sc, "gt" + t);
        }
        const Labeling l = solver.solve();
        // One scribble per cluster leaves the far parts of long clusters to the background label (the
        // locality control of eq. 5.6); what does get a user label should mostly be the right one.
        int correct = 0, labelled = 0, total = 0;
        for (const std::string& t : targets)
            for (int i : clusters[t]) {
                const std::string& got = l.labels[l.strokeLabel[i]];
                correct += got == "gt" + t;
                labelled += !got.empty();
                ++total;
            }
        const double precision = double(correct) / labelled, recall = double(correct) / total;
        qInfo("scribbled clusters: precision %.2f (%d of %d labelled), recall %.2f (of %d)", precision, correct, labelled, recall, total);
        QVERIFY(precision >= 0.75);
        QVERIFY(recall >= 0.5);
    }

    void applyLabelsMajorityAndSplit()
    {
        // One long horizontal stroke: red scribble over its left part, blue over its right part.
        Stroke line;
        for (int k = 0; k <= 100; ++k) line.points.emplace_back(100 + 10 * k, 600);
        line.fillAttributes(2);
        StrokeGraph g = drawing({line});
        // With the seed's λ a single stroke is stiff (σ_prox smooth = 100 px ties its segments together);
        // a strong data term makes the label change inside the stroke, which is what --split is for.
        ScribbleParams p;
        p.lambda = 400;
        SmartScribbles solver(g, p);
        Stroke red, blue;
        for (int k = 0; k <= 20; ++k) {
            red.points.emplace_back(150 + 10 * k, 600);
            blue.points.emplace_back(850 + 10 * k, 600);
        }
        red.fillAttributes(2);
        blue.fillAttributes(2);
        solver.addScribble(red, "red", Locality::Local);
        solver.addScribble(blue, "blue", Locality::Local);
        const Labeling l = solver.solve();
        StrokeGraph split = g;
        applyLabels(split, solver, l, true);
        QVERIFY(split.strokeCount() >= 2);
        QVERIFY(findProblems(split).empty());
        QCOMPARE(split.stroke(0).label, std::string("red"));
        bool sawBlue = false;
        for (const Stroke& s : split.strokes()) sawBlue = sawBlue || s.label == "blue";
        QVERIFY(sawBlue);
        StrokeGraph majority = g;
        applyLabels(majority, solver, l, false);
        QCOMPARE(majority.strokeCount(), 1);
    }
};

QTEST_GUILESS_MAIN(TestSmartScribbles)
#include "test_smart_scribbles.moc"
