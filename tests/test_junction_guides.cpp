// Junction choices by guide stroke (seed Fig. 4.20 with 6.4's guide strokes) on a real drawing: the
// Tabler building-bridge icon (samples/tabler, MIT) drawn as 6 px line art at 240 px, vectorized, then
// re-configured by guides through its crossings — in the core and through `toonalgo vectorize --guides`.
#include "stroke_checks.h"
#include "test_support.h"

#include "toonalgo/core/resample.h"
#include "toonalgo/core/transform.h"
#include "toonalgo/core/validate.h"
#include "toonalgo/io/graph_file.h"
#include "toonalgo/io/json_graph.h"
#include "toonalgo/render/render.h"
#include "toonalgo/vectorize/junction_guides.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QTest>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <fstream>

using namespace toonalgo;

namespace {

cv::Mat bridgeArt()
{
    StrokeGraph truth = loadGraph(std::string(TOONALGO_SAMPLES) + "/tabler/building-bridge.svg");
    transformGraph(truth, Eigen::Affine2d(Eigen::Scaling(10.0)), false);
    truth.canvasWidth = truth.canvasHeight = 240;
    for (int i = 0; i < truth.strokeCount(); ++i)
        for (double& w : truth.stroke(i).width) w = 6;
    RenderOptions o;
    o.ink = {0, 0, 0, 1};
    cv::Mat gray;
    cv::cvtColor(renderGraph(truth, o).toBgra8(), gray, cv::COLOR_BGRA2GRAY);
    return gray;
}

int regionNear(const ReverseDrawing& d, const Vec2& p)
{
    for (int j = 0; j < static_cast<int>(d.regions.size()); ++j)
        if ((d.regions[j].centre - p).norm() < 8) return j;
    return -1;
}

// The entry of `region` whose line leaves the junction towards `direction`.
int entryToward(const AmbiguousRegion& r, const Vec2& direction)
{
    int best = -1;
    double bestDot = 0.7;
    for (int k = 0; k < static_cast<int>(r.entries.size()); ++k) {
        const double dot = -r.entries[k].inward.dot(direction.normalized());
        if (dot > bestDot) {
            best = k;
            bestDot = dot;
        }
    }
    return best;
}

}  // namespace

class TestJunctionGuides : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void guideTurningAtACrossingJoinsThoseLines()
    {
        // The left tower crosses the deck at (60, 150): Algorithm 1 continues tower and deck straight
        // through. A guide coming down the tower and turning right along the deck makes the tower's
        // upper part continue into the deck's right part (a sharp turn the automatic choice rejects).
        VectorizeResult r = vectorizeImage(bridgeArt());
        const int j = regionNear(r.junctions, Vec2(60, 150));
        QVERIFY(j >= 0);
        const AmbiguousRegion& reg = r.junctions.regions[j];
        const int up = entryToward(reg, Vec2(0, -1)), right = entryToward(reg, Vec2(1, 0)), down = entryToward(reg, Vec2(0, 1)),
                  left = entryToward(reg, Vec2(-1, 0));
        QVERIFY(up >= 0 && right >= 0 && down >= 0 && left >= 0);
        QVERIFY(test::oneStrokeThrough(r.graph, {Vec2(60, 125), Vec2(60, 175)}, 1.5));  // the tower goes straight through
        QVERIFY(!test::oneStrokeThrough(r.graph, {Vec2(60, 125), Vec2(85, 150)}, 1.5));
        const int before = r.graph.strokeCount();

        const JunctionGuideResult g = applyJunctionGuide(r, {Vec2(61, 110), Vec2(62, 149), Vec2(95, 152)});
        QVERIFY2(g.choices.size() == 1, g.reason.c_str());
        const JunctionGuideChoice& c = g.choices[0];
        QCOMPARE(c.junction, j);
        QCOMPARE(c.from, up);
        QCOMPARE(c.to, right);
        QVERIFY(c.sharp);  // a right angle: above the turn threshold
        QCOMPARE(c.candidate, [&] {
            for (int i = 0; i < static_cast<int>(reg.candidates.size()); ++i)
                if (std::min(up, right) == reg.candidates[i].a && std::max(up, right) == reg.candidates[i].b) return i;
            return -1;
        }());
        // The lower tower and the left deck lost their partners; the turn between them is sharp too, so
        // Algorithm 1 prolongs both (Fig. 4.20g's follow-up, done automatically).
        std::vector<int> others{down, left, right};  // `right` changed partner, the other two lost theirs
        std::sort(others.begin(), others.end());
        QCOMPARE(c.changed, others);
        QCOMPARE(reg.chosen.centerlines, std::vector<int>{c.candidate});
        QCOMPARE(reg.chosen.extended, (std::vector<int>{std::min(down, left), std::max(down, left)}));
        QVERIFY(findProblems(r.graph).empty());
        QVERIFY(!test::oneStrokeThrough(r.graph, {Vec2(60, 125), Vec2(60, 175)}, 1.5));  // the tower no longer runs through
        QVERIFY(r.graph.strokeCount() != before);
        // Every other junction kept its automatic choice.
        for (int k = 0; k < static_cast<int>(r.junctions.regions.size()); ++k)
            if (k != j) QVERIFY(r.junctions.regions[k].chosen == r.junctions.regions[k].automatic);

        // A second guide along the deck from the left turning down the tower pairs the other two: the
        // crossing becomes two corners touching, each one stroke (Fig. 4.20b's kind of alternative).
        const JunctionGuideResult second = applyJunctionGuide(r, {Vec2(25, 149), Vec2(59, 151), Vec2(61, 190)});
        QCOMPARE(second.choices.size(), size_t(1));
        QCOMPARE(second.choices[0].from, left);
        QCOMPARE(second.choices[0].to, down);
        QVERIFY(r.junctions.regions[j].chosen.extended.empty());
        QCOMPARE(r.junctions.regions[j].chosen.centerlines.size(), size_t(2));
        QVERIFY(findProblems(r.graph).empty());
        QVERIFY(test::oneStrokeThrough(r.graph, {Vec2(60, 125), Vec2(85, 150)}, 1.5));
        QVERIFY(test::oneStrokeThrough(r.graph, {Vec2(35, 150), Vec2(60, 175)}, 1.5));

        // A third guide straight down the tower restores the straight pairs: tower through, and the
        // deck's two halves re-joined by Algorithm 1 — the automatic configuration and graph again.
        const JunctionGuideResult back = applyJunctionGuide(r, {Vec2(59, 100), Vec2(60, 200)});
        QCOMPARE(back.choices.size(), size_t(1));
        QCOMPARE(back.choices[0].from, up);
        QCOMPARE(back.choices[0].to, down);
        QVERIFY(!back.choices[0].sharp);
        QVERIFY(r.junctions.regions[j].chosen == r.junctions.regions[j].automatic);
        QCOMPARE(r.graph.strokeCount(), before);
    }

    void oneGuideThroughTwoJunctionsChoosesAtBoth()
    {
        // Along the deck from left to right through both towers: two choices, in the guide's order.
        VectorizeResult r = vectorizeImage(bridgeArt());
        const int a = regionNear(r.junctions, Vec2(60, 150)), b = regionNear(r.junctions, Vec2(180, 150));
        QVERIFY(a >= 0 && b >= 0);
        const JunctionGuideResult g = applyJunctionGuide(r, {Vec2(30, 151), Vec2(210, 149)});
        QVERIFY(g.choices.size() >= 2);
        QCOMPARE(g.choices.front().junction, a);
        QCOMPARE(g.choices.back().junction, b);
        for (const JunctionGuideChoice& c : g.choices) QVERIFY(!c.sharp);  // straight along the deck
        QCOMPARE(g.choices.front().from, entryToward(r.junctions.regions[a], Vec2(-1, 0)));
        QCOMPARE(g.choices.front().to, entryToward(r.junctions.regions[a], Vec2(1, 0)));
    }

    void guideStoppingInAJunctionEndsTheLineThere()
    {
        // Down the tower into the deck crossing, stopping there: the tower's upper part ends at the
        // crossing (prolonged), the lower part is left alone by the guide.
        VectorizeResult r = vectorizeImage(bridgeArt());
        const int j = regionNear(r.junctions, Vec2(60, 150));
        const AmbiguousRegion& reg = r.junctions.regions[j];
        const int up = entryToward(reg, Vec2(0, -1));
        const JunctionGuideResult g = applyJunctionGuide(r, {Vec2(60, 110), Vec2(60, 150)});
        QCOMPARE(g.choices.size(), size_t(1));
        QCOMPARE(g.choices[0].from, up);
        QCOMPARE(g.choices[0].to, -1);
        QVERIFY(std::count(reg.chosen.extended.begin(), reg.chosen.extended.end(), up) == 1);
        QVERIFY(findProblems(r.graph).empty());
        QVERIFY(!test::oneStrokeThrough(r.graph, {Vec2(60, 125), Vec2(60, 175)}, 1.5));
    }

    void guideAwayFromJunctionsChangesNothing()
    {
        VectorizeResult r = vectorizeImage(bridgeArt());
        const std::string before = writeJsonGraph(r.graph);
        for (const Polyline& guide : {Polyline{Vec2(100, 200), Vec2(140, 220)}, Polyline{Vec2(60, 150)}}) {
            const JunctionGuideResult g = applyJunctionGuide(r, guide);
            QVERIFY(g.choices.empty());
            QVERIFY(!g.reason.empty());
        }
        // Ending just short of a junction (6 px from the hanger's T, outside its region) does nothing there.
        const int hanger = regionNear(r.junctions, Vec2(120, 150));
        QVERIFY(hanger >= 0);
        const JunctionGuideResult shortOf = applyJunctionGuide(r, {Vec2(90, 149), Vec2(120 - r.junctions.regions[hanger].radius - 2, 150)});
        QVERIFY(shortOf.choices.empty());
        // Into a junction along one line and back out the same way: no pairing.
        const JunctionGuideResult g = applyJunctionGuide(r, {Vec2(60, 110), Vec2(60, 150), Vec2(61, 110)});
        QVERIFY(g.choices.empty());
        QVERIFY2(g.reason.find("came in on") != std::string::npos, g.reason.c_str());
        QCOMPARE(writeJsonGraph(r.graph), before);
    }

    void commandLineGuidesFile()
    {
        // `toonalgo vectorize IMAGE --guides GUIDES.json --junctions LIST.json`: the guide's choice in the
        // listing, and the output graph turns the corner.
        QTemporaryDir dir;
        const QString png = dir.path() + "/bridge.png", guides = dir.path() + "/guides.json";
        QVERIFY(cv::imwrite(png.toStdString(), bridgeArt()));
        StrokeGraph gd;
        gd.canvasWidth = gd.canvasHeight = 240;
        gd.addStrokeWithNodes(test::makeStroke({Vec2(61, 110), Vec2(62, 149), Vec2(95, 152)}));
        gd.addStrokeWithNodes(test::makeStroke({Vec2(25, 149), Vec2(59, 151), Vec2(61, 190)}));
        std::ofstream(guides.toStdString()) << writeJsonGraph(gd);
        const auto res = test::run(TOONALGO_CLI, {"vectorize", png, "-o", dir.path() + "/out.json", "--guides", guides, "--junctions", dir.path() + "/list.json"});
        QVERIFY2(res.exitCode == 0, qPrintable(res.err));
        QFile lf(dir.path() + "/list.json");
        QVERIFY(lf.open(QIODevice::ReadOnly));
        const QJsonObject list = QJsonDocument::fromJson(lf.readAll()).object();
        const QJsonArray applied = list["guides"].toArray();
        QCOMPARE(applied.size(), 2);
        for (int g = 0; g < 2; ++g) {
            const QJsonArray choices = applied[g].toObject()["choices"].toArray();
            QCOMPARE(choices.size(), 1);
            QVERIFY(choices[0].toObject()["sharp"].toBool());
        }
        const QJsonArray choices = applied[0].toObject()["choices"].toArray();
        const int j = choices[0].toObject()["junction"].toInt();
        QVERIFY(list["junctions"].toArray()[j].toObject()["edited"].toBool());
        const StrokeGraph out = loadGraph((dir.path() + "/out.json").toStdString());
        QVERIFY(!test::oneStrokeThrough(out, {Vec2(60, 125), Vec2(60, 175)}, 1.5));  // without the guides the tower runs straight through
        QVERIFY(test::oneStrokeThrough(out, {Vec2(60, 125), Vec2(85, 150)}, 1.5));
        QVERIFY(test::oneStrokeThrough(out, {Vec2(35, 150), Vec2(60, 175)}, 1.5));

        // A guide file that cannot be read: one line, non-zero exit, no output.
        std::ofstream(guides.toStdString()) << "{";
        const auto bad = test::run(TOONALGO_CLI, {"vectorize", png, "-o", dir.path() + "/out2.json", "--guides", guides});
        QVERIFY(bad.exitCode != 0);
        QVERIFY(bad.err.trimmed().count('\n') == 0);
        QVERIFY(!QFile::exists(dir.path() + "/out2.json"));
    }
};

QTEST_GUILESS_MAIN(TestJunctionGuides)
#include "test_junction_guides.moc"
