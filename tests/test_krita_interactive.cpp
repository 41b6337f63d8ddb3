// The docker's interactive tools inside real Krita 5 under Xvfb (issue 20; issue 13's Krita side), driven
// by the plugin's self-test (selftest_interactive.py) on one document:
//   - a junction choice: Vectorize the Tabler building-bridge icon (samples/tabler, MIT), a guide drawn on
//     the junctions layer down the left tower and along the deck; the centerlines then turn that corner;
//   - Smart Scribbles on a 12-stroke sketch whose scribbles are a group of named layers, all in the same
//     colour: one label layer per name, every sketch stroke in one;
//   - live Smart Scribbles: three scribbles added one by one while Live is on, the labels following.
// Screenshots go to build/<preset>/krita-screenshots/ (the manual's come from there).
#include "krita_selftest_job.h"
#include "stroke_checks.h"
#include "test_support.h"

#include "toonalgo/core/transform.h"
#include "toonalgo/io/graph_file.h"
#include "toonalgo/krita/kra.h"
#include "toonalgo/render/render.h"
#include "toonalgo/segment/smart_scribbles.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QTemporaryDir>
#include <QTest>

#include <map>
#include <set>

using namespace toonalgo;

namespace {

// The bridge icon ×6 as 5 px black line art on transparent paper, its top-left corner at (28, 8).
cv::Mat bridgeLayer(int width, int height)
{
    StrokeGraph g = loadGraph(std::string(TOONALGO_SAMPLES) + "/tabler/building-bridge.svg");
    transformGraph(g, Eigen::Affine2d(Eigen::Translation2d(28, 8) * Eigen::Scaling(6.0)), false);
    g.canvasWidth = width;
    g.canvasHeight = height;
    for (int i = 0; i < g.strokeCount(); ++i)
        for (double& w : g.stroke(i).width) w = 5;
    RenderOptions o;
    o.background = {0, 0, 0, 0};
    o.ink = {0, 0, 0, 1};
    return renderGraph(g, o).toBgra8();
}

QJsonArray xy(const std::vector<Vec2>& pts)
{
    QJsonArray a;
    for (const Vec2& p : pts) a.append(QJsonArray{p.x(), p.y()});
    return a;
}

}  // namespace

class TestKritaInteractive : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void junctionChoiceNamedAndLiveScribbles()
    {
        QTemporaryDir dir;
        KraDocument doc = KraDocument::read(std::string(TOONALGO_TEST_DATA) + "/krita/tee.kra");
        doc.addPaintLayer("Bridge", bridgeLayer(doc.width(), doc.height()));
        // Twelve strokes in three parts: four verticals on the left, four horizontals in the middle, four
        // verticals on the right.
        StrokeGraph sketch;
        sketch.canvasWidth = doc.width();
        sketch.canvasHeight = doc.height();
        for (int k = 0; k < 4; ++k) {
            sketch.addStrokeWithNodes(test::makeStroke({Vec2(12 + 4 * k, 20), Vec2(14 + 4 * k, 140)}, 2));
            sketch.addStrokeWithNodes(test::makeStroke({Vec2(70, 130 + 5 * k), Vec2(130, 132 + 5 * k)}, 2));
            sketch.addStrokeWithNodes(test::makeStroke({Vec2(172 + 4 * k, 20), Vec2(170 + 4 * k, 140)}, 2));
        }
        doc.addVectorLayer("Drawing", sketch);  // tee.kra has an empty "Sketch" already
        // The named scribbles: one red scribble per part, each in a layer of the group "Parts".
        const std::vector<std::pair<std::string, std::vector<Vec2>>> parts = {
            {"Hat", {Vec2(19, 30), Vec2(21, 130)}}, {"Coat", {Vec2(75, 138), Vec2(125, 140)}}, {"Boots", {Vec2(179, 30), Vec2(177, 130)}}};
        for (const auto& [name, pts] : parts) {
            StrokeGraph s;
            s.canvasWidth = doc.width();
            s.canvasHeight = doc.height();
            Stroke st = test::makeStroke(pts, 3);
            st.color = "#ff0000";
            s.addStrokeWithNodes(st);
            doc.addVectorLayer(name, s, "Parts");
        }
        StrokeGraph empty;
        empty.canvasWidth = doc.width();
        empty.canvasHeight = doc.height();
        doc.addVectorLayer("Live", empty);
        // A dense sketch for the response time: 830 hatching strokes of 20 px in three blocks like the parts
        // above (segments are 5 px per 1200 px of artboard: 0.83 px here, so about 20,000 segments).
        StrokeGraph big;
        big.canvasWidth = doc.width();
        big.canvasHeight = doc.height();
        for (int n = 0; n < 830; ++n) {
            const int part = n % 3, k = n / 3;
            const double x = part == 0 ? 10 + (k % 10) * 2.0 : part == 1 ? 70 + (k % 40) * 1.5 : 170 + (k % 10) * 2.0;
            const double y = part == 1 ? 125 + (k / 40) * 1.7 : 20 + (k / 10) * 4.3;
            big.addStrokeWithNodes(part == 1 ? test::makeStroke({Vec2(x, y), Vec2(x + 20, y + 1)}, 1) : test::makeStroke({Vec2(x, y), Vec2(x + 1, y + 20)}, 1));
        }
        doc.addVectorLayer("Dense", big);
        doc.addVectorLayer("Dense scribbles", empty);
        doc.write((dir.path() + "/in.kra").toStdString());

        const QString shots = QStringLiteral(TOONALGO_BINARY_DIR) + "/krita-screenshots";
        QJsonArray live;
        const char* colours[] = {"#ff0000", "#0000ff", "#008000"};
        for (int i = 0; i < 3; ++i) live.append(QJsonObject{{"color", colours[i]}, {"points", xy(parts[i].second)}});
        const QJsonObject job{{"scenario", "interactive"},
                              {"document", dir.path() + "/in.kra"},
                              {"output", dir.path() + "/out.kra"},
                              {"ink", "Bridge"},
                              // down the left tower turning right along the deck, then along the deck from the left turning down
                              {"guides", QJsonArray{xy({Vec2(65, 68), Vec2(65, 97), Vec2(88, 99)}), xy({Vec2(42, 97), Vec2(63, 99), Vec2(64, 118)})}},
                              {"sketch", "Drawing"},
                              {"named_scribbles", "Parts"},
                              {"live_scribbles", "Live"},
                              {"scribbles", live},
                              {"big_sketch", "Dense"},
                              {"big_scribbles", "Dense scribbles"},
                              {"reload_junctions", true},
                              {"junctions_before_screenshot", shots + "/junctions-before.png"},
                              {"junctions_screenshot", shots + "/junctions-after.png"},
                              {"live_screenshot", shots + "/live-scribbles.png"}};
        const test::KritaRun run = test::runDockerSelftest(dir.path(), job, shots);
        if (!run.skip.isEmpty()) QSKIP(qPrintable(run.skip));
        QVERIFY2(run.failure.isEmpty(), qPrintable(run.failure));
        const QJsonObject& result = run.result;
        const KraDocument out = KraDocument::read((dir.path() + "/out.kra").toStdString());

        // Junction choice: the markers kept their names (so guides are told apart), the guide was applied
        // by the docker's poll and is gone from the layer, the centerlines turn at the crossing.
        QCOMPARE(result["markers_layer"].toString(), QString("Bridge junctions"));
        const QJsonArray names = result["marker_names"].toArray(), after = result["marker_names_after"].toArray();
        QVERIFY(names.size() >= 5);
        for (const QJsonValue& n : names) QVERIFY2(n.toString().startsWith("toonalgo-junction"), qPrintable(n.toString()));
        QCOMPARE(after.size(), names.size());
        QVERIFY(result["guide_applied"].toBool());
        const QJsonArray applied = result["guide_results"].toArray();
        QCOMPARE(applied.size(), 2);
        for (const QJsonValue& g : applied) {
            const QJsonArray choices = g.toObject()["choices"].toArray();
            QVERIFY2(choices.size() == 1, qPrintable(result["guide_status"].toString()));
            QVERIFY(choices[0].toObject()["sharp"].toBool());
        }
        const StrokeGraph centerlines = out.vectorLayer("Bridge centerlines");
        QVERIFY(!test::oneStrokeThrough(centerlines, {Vec2(64, 75), Vec2(64, 115)}, 2.0));  // the tower no longer runs through the deck …
        QVERIFY(test::oneStrokeThrough(centerlines, {Vec2(64, 75), Vec2(85, 98)}, 2.0));    // … two corners instead
        QVERIFY(test::oneStrokeThrough(centerlines, {Vec2(45, 98), Vec2(64, 115)}, 2.0));
        // Saved beside the document (and beside its new name on Save As), replayed after a reload: Vectorize on
        // the same line art turns at the crossing again, in the centerlines layer saved with the document.
        QVERIFY(result["junctions_file_saved"].toBool());
        QFile choices(result["junctions_file"].toString());
        QVERIFY(choices.open(QIODevice::ReadOnly));
        const QJsonObject choicesDoc = QJsonDocument::fromJson(choices.readAll()).object();
        QCOMPARE(choicesDoc["format"].toString(), QString("toonalgo-junctions"));
        QCOMPARE(choicesDoc["guides"].toArray().size(), 2);
        QVERIFY(QFile::exists(dir.path() + "/in.kra.Bridge.toonalgo-junctions.json"));
        QCOMPARE(result["reload_restored"].toInt(), 2);
        QCOMPARE(result["reload_centerlines"].toString(), result["centerlines_after"].toString());
        QCOMPARE(result["reload_layers"].toVariant().toStringList().count("Bridge centerlines"), 1);  // the saved layer, not a second one
        QCOMPARE(result["reload_layers"].toVariant().toStringList().count("Bridge junctions"), 1);
        QCOMPARE(result["reload_marker_names"].toArray().size(), names.size());
        QVERIFY(!result["edited_after"].toArray().isEmpty());
        QCOMPARE(result["reload_edited"].toArray(), result["edited_after"].toArray());  // the same junctions shown as chosen by a guide
        for (const QJsonValue& t : result["guide_ms"].toArray())
            qInfo("guide → updated centerlines: %.1f ms wall, %.1f ms CPU", t.toArray()[0].toDouble(), t.toArray()[1].toDouble());

        // Named scribbles: one label layer per scribble layer name (all scribbles are red), every stroke in one.
        QString layers;
        for (const KraLayer& l : out.layers()) layers += QString::fromStdString(l.path) + "; ";
        qInfo("layers: %s; named labels: %s", qPrintable(layers), QJsonDocument(result["named_labels"].toArray()).toJson(QJsonDocument::Compact).constData());
        QCOMPARE(result["named_unlabelled"].toInt(), 0);
        int labelled = 0;
        for (const char* name : {"Hat", "Coat", "Boots"}) {
            const StrokeGraph part = out.vectorLayer(std::string("Drawing labels/") + name);
            QCOMPARE(part.strokeCount(), 4);
            labelled += part.strokeCount();
        }
        QCOMPARE(labelled, 12);
        QCOMPARE(out.vectorLayer("Drawing labels/Coat").stroke(0).points.front().y() > 125, true);

        // Live scribbles: no labels before the first scribble, then one label with every stroke, then the
        // parts split as scribbles arrive; the saved group holds the last update.
        const QJsonArray updates = result["live_updates"].toArray();
        QCOMPARE(updates.size(), 4);
        QCOMPARE(updates[0].toArray().size(), 0);
        QCOMPARE(updates[1].toArray().size(), 1);
        QCOMPARE(updates[1].toArray()[0].toArray()[1].toInt(), 12);
        QCOMPARE(updates[2].toArray().size(), 2);
        QCOMPARE(updates[3].toArray().size(), 3);
        for (const QJsonValue& layer : updates[3].toArray()) QCOMPARE(layer.toArray()[1].toInt(), 4);
        for (const QJsonValue& name : result["live_active"].toArray()) QCOMPARE(name.toString(), QString("Live"));  // the artist's layer stays active
        const QString group = result["live_group"].toString();
        QCOMPARE(group, QString("Drawing labels 2"));
        int live3 = 0;
        for (const KraLayer& l : out.layers())
            if (l.path.rfind(group.toStdString() + "/", 0) == 0) live3 += out.vectorLayer(l.path).strokeCount();
        QCOMPARE(live3, 12);
        for (const QJsonValue& layer : updates[3].toArray()) QCOMPARE(layer.toArray()[2].toInt(), 1);  // one width: one shape per label layer
        auto stages = [](const QJsonValue& v) {
            const QJsonObject t = v.toObject();
            return QString::asprintf("%.1f ms wall, %.1f ms CPU, %.1f ms of it Krita's GUI thread (solve %.1f ms CPU; read by %.1f ms, solved with the layers' SVG by %.1f ms wall, "
                                     "%.1f ms CPU; Krita's layers %.1f ms wall, %.1f ms CPU: %d layers changed, %d shapes removed in %.1f ms, %d added in %.1f ms)",
                                     t["wall"].toDouble(), t["cpu"].toDouble(), t["thread_cpu"].toDouble(), t["solve_cpu"].toDouble(), t["read"].toDouble(), t["solved"].toDouble(),
                                     t["solved_cpu"].toDouble(), t["wall"].toDouble() - t["solved"].toDouble(), t["cpu"].toDouble() - t["solved_cpu"].toDouble(),
                                     t["layers_changed"].toInt(), t["shapes_removed"].toInt(), t["removing"].toDouble(), t["shapes_added"].toInt(),
                                     t["adding"].toDouble());
        };
        for (const QJsonValue& t : result["live_ms"].toArray()) qInfo("scribble → updated labels: %s", qPrintable(stages(t)));
        // The dense sketch: every update labels all 830 strokes, each label layer one shape of subpaths.
        qInfo("dense sketch: %d segments", result["big_segments"].toInt());
        QVERIFY(result["big_segments"].toInt() > 15000);
        const QJsonArray bigUpdates = result["big_updates"].toArray();
        QCOMPARE(bigUpdates.size(), 3);
        for (int u = 0; u < 3; ++u) {
            int n = 0;
            for (const QJsonValue& layer : bigUpdates[u].toArray()) {
                n += layer.toArray()[1].toInt();
                QCOMPARE(layer.toArray()[2].toInt(), 1);
            }
            QCOMPARE(bigUpdates[u].toArray().size(), u + 1);
            QCOMPARE(n, 830);
        }
        // The saved label layers hold exactly the strokes the core gives each label for the same three
        // scribbles (solved afresh here): live re-solving and drawing strokes as subpaths lose nothing.
        SmartScribbles reference(big);
        for (int i = 0; i < 3; ++i) reference.addScribble(test::makeStroke(parts[i].second, 3), colours[i]);
        const Labeling truth = reference.solve();
        std::map<int, std::set<int>> truthParts;
        for (int i = 0; i < big.strokeCount(); ++i) truthParts[truth.strokeLabel[i]].insert(i);
        std::set<std::set<int>> expected, saved;
        for (const auto& [label, members] : truthParts)
            if (label != 0) expected.insert(members);  // 0: the background (none here: every stroke is labelled)
        for (const KraLayer& l : out.layers()) {
            if (l.path.rfind("Dense labels/", 0) != 0) continue;
            std::set<int> members;
            const StrokeGraph layer = out.vectorLayer(l.path);
            for (const Stroke& st : layer.strokes()) {
                int found = -1;
                for (int i = 0; i < big.strokeCount() && found < 0; ++i)
                    if ((big.stroke(i).points.front() - st.points.front()).norm() < 0.05 && (big.stroke(i).points.back() - st.points.back()).norm() < 0.05) found = i;
                QVERIFY2(found >= 0, qPrintable(QString::fromStdString(l.path)));
                members.insert(found);
            }
            saved.insert(members);
        }
        for (const QJsonValue& layer : result["big_after_stop"].toArray()) QCOMPARE(layer.toArray()[2].toInt(), 1);  // the old shapes removed
        QCOMPARE(result["big_after_stop"].toArray().size(), 3);
        for (const QJsonValue& c : result["big_cleanups"].toArray())
            qInfo("dense: %d replaced shapes removed on an idle poll in %.1f ms wall", c.toArray()[0].toInt(), c.toArray()[1].toDouble());
        QCOMPARE(saved.size(), size_t(3));
        QVERIFY(saved == expected);
        for (const QJsonValue& t : result["big_ms"].toArray()) qInfo("dense: scribble → updated labels: %s", qPrintable(stages(t)));
        qInfo("dense: a full refreshProjection (no longer part of an update): %.1f ms wall", result["big_refresh_ms"].toDouble());
        for (const QJsonValue& t : result["big_idle_poll_ms"].toArray()) qInfo("dense: a poll with nothing changed: %.1f ms wall", t.toDouble());
        for (const char* png : {"/junctions-before.png", "/junctions-after.png", "/live-scribbles.png"}) QVERIFY(QFile::exists(shots + png));
    }
};

QTEST_GUILESS_MAIN(TestKritaInteractive)
#include "test_krita_interactive.moc"
