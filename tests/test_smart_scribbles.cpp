// Smart Scribbles (seed chapter 5): known answers, locality, time, determinism, incremental solving.
#include "test_support.h"

#include "toonalgo/core/build_nodes.h"
#include "toonalgo/core/validate.h"
#include "toonalgo/io/graph_file.h"
#include "toonalgo/segment/smart_scribbles.h"

#include <QTest>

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
        SmartScribbles solver(drawing({vertical(100, 300, 700, 0)}));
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
        std::vector<Stroke> s{vertical(100, 100, 500, 0), vertical(800, 100, 500, 9000)};
        SmartScribbles solver(drawing(s));
        const Labeling none = solver.solve();
        QCOMPARE(strokeLabels(none), (std::vector<std::string>{"", ""}));
        solver.addScribble(scribble(100, 200, 400, "only"), "only");
        QCOMPARE(strokeLabels(solver.solve()), (std::vector<std::string>{"only", ""}));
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
