// Inbetween editing inside real Krita 5 (issue 20): the plugin's self-test (selftest_editing.py) starts
// "Edit inbetweens" on two vector keys, draws a guide of each mode on the guides layer, applies it
// through the plugin's action, and writes the frames Krita's inbetween layer then holds. Here: each
// mode changed those frames as it says (unmatch holds a stroke at key A, a seed brings its motion back,
// a split moves the frame, a trajectory passes by its guide, an occluded line shows past the wall and
// hides behind it, a timing chart and a breakdown move the frames), the edits file beside the document
// is an edits file for the command line, and a reload restores the frames. Skipped without Krita/Xvfb.
#include "krita_run.h"
#include "test_support.h"

#include "toonalgo/core/build_nodes.h"
#include "toonalgo/core/transform.h"
#include "toonalgo/io/graph_file.h"
#include "toonalgo/io/json_graph.h"
#include "toonalgo/krita/kra.h"

#include <QJsonArray>
#include <QTest>

#include <opencv2/imgcodecs.hpp>

using namespace toonalgo;
using toonalgo::test::makeStroke;

namespace {

QJsonArray pts(const Polyline& line)
{
    QJsonArray out;
    for (const Vec2& p : line) out.append(QJsonArray{p.x(), p.y()});
    return out;
}

const Stroke& strokeById(const StrokeGraph& g, int id) { return g.stroke(g.findStroke(id)); }

// Ink within `r` px of p in a frame Krita wrote (BGRA PNG, transparent paper).
bool inkNear(const cv::Mat& m, Vec2 p, int r)
{
    for (int y = std::max(0, int(p.y()) - r); y <= std::min(m.rows - 1, int(p.y()) + r); ++y)
        for (int x = std::max(0, int(p.x()) - r); x <= std::min(m.cols - 1, int(p.x()) + r); ++x)
            if (m.at<cv::Vec4b>(y, x)[3] > 128) return true;
    return false;
}

int differingPixels(const cv::Mat& a, const cv::Mat& b)
{
    cv::Mat d;
    cv::absdiff(a, b, d);
    cv::Mat gray;
    cv::extractChannel(d, gray, 3);
    return cv::countNonZero(gray > 64);
}

Vec2 halfway(const Polyline& line)
{
    double total = 0;
    for (size_t i = 1; i < line.size(); ++i) total += (line[i] - line[i - 1]).norm();
    double s = total / 2;
    for (size_t i = 1; i < line.size(); ++i) {
        const double l = (line[i] - line[i - 1]).norm();
        if (s <= l) return line[i - 1] + (s / l) * (line[i] - line[i - 1]);
        s -= l;
    }
    return line.back();
}

}  // namespace

class TestKritaInbetweenEditing : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void guideStrokesOfEachModeUpdateTheInbetweenLayer()
    {
        QTemporaryDir dir;
        dir.setAutoRemove(!qEnvironmentVariableIsSet("TOONALGO_KEEP_KRITA_JOB"));  // keep the job to re-run Krita by hand
        QProcessEnvironment env;
        const test::KritaRun setup = test::installKritaPlugin(dir.path(), QStringLiteral(TOONALGO_PYTHON_MODULE), QStringLiteral(TOONALGO_SOURCE_DIR), env);
        if (!setup.skip.isEmpty()) QSKIP(qPrintable(setup.skip));
        QVERIFY2(setup.failure.isEmpty(), qPrintable(setup.failure));

        // The document: the bundled arm keys (at twice their size), a line behind a wall (key A stops at the wall, key B goes on),
        // and a crowd of 48 small arms (288 strokes a key) for the response time.
        // The arm is drawn twice its size, so that Krita's fitted page shows it large in the screenshots.
        const StrokeGraph A0 = loadGraph(std::string(TOONALGO_SAMPLES) + "/keys/arm_a.json"), B0 = loadGraph(std::string(TOONALGO_SAMPLES) + "/keys/arm_b.json");
        auto twice = [](StrokeGraph g) {
            transformGraph(g, Eigen::Affine2d(Eigen::Scaling(2.0)));
            return g;
        };
        const StrokeGraph A = twice(A0), B = twice(B0);
        const StrokeGraph wallA = graphFromStrokes({makeStroke({Vec2(40, 300), Vec2(120, 300), Vec2(200, 300)}, 3), makeStroke({Vec2(240, 220), Vec2(240, 400)}, 3)}, 1200, 840, 1e-6);
        const StrokeGraph wallB = graphFromStrokes({makeStroke({Vec2(48, 300), Vec2(248, 300), Vec2(448, 300)}, 3), makeStroke({Vec2(248, 220), Vec2(248, 400)}, 3)}, 1200, 840, 1e-6);
        auto crowd = [](const StrokeGraph& key) {
            std::vector<Stroke> strokes;
            for (int row = 0; row < 6; ++row)
                for (int col = 0; col < 8; ++col) {
                    StrokeGraph copy = key;
                    transformGraph(copy, Eigen::Affine2d(Eigen::Translation2d(20 + 145 * col, 20 + 135 * row) * Eigen::Scaling(0.3) * Eigen::Translation2d(-160, -100)));
                    for (const Stroke& s : copy.strokes()) strokes.push_back(s);
                }
            return graphFromStrokes(strokes, 1200, 840, 1e-6);
        };
        KraDocument doc = KraDocument::blank(1200, 840, 72.0, "editing");
        doc.addVectorLayer("Arm A", A);
        doc.addVectorLayer("Arm B", B);
        doc.addVectorLayer("Wall A", wallA);
        doc.addVectorLayer("Wall B", wallB);
        doc.addVectorLayer("Crowd A", crowd(A0));
        doc.addVectorLayer("Crowd B", crowd(B0));
        const QString input = dir.path() + "/editing.kra";
        doc.write(input.toStdString());

        // The guides, in the keys' px.
        Polyline along;
        for (const Vec2& p : strokeById(A, 2).points) along.push_back(p + Vec2(1.5, -1.0));
        const Polyline seed{strokeById(B, 11).points[6], Vec2(760, 400), strokeById(A, 2).points[6]};
        const Polyline split{strokeById(A, 0).points[6], strokeById(B, 12).points[6]};
        Polyline trajectory;  // from the wrist to its place in key B, bulging out by 120 px
        for (int k = 0; k <= 16; ++k) {
            const double u = k / 16.0;
            const Vec2 a(860, 440), b(683.352, 220.598), side = Vec2(-(b - a).y(), (b - a).x()).normalized();
            trajectory.push_back(a + u * (b - a) - 120 * 4 * u * (1 - u) * side);
        }
        Polyline shoulder;  // the breakdown: key A's short shoulder stroke redrawn 80 px higher at frame 4
        for (const Vec2& p : strokeById(A, 5).points) shoulder.push_back(p - Vec2(0, 80));
        const Polyline occluded{Vec2(200, 300), Vec2(300, 300), Vec2(440, 300)};
        const Polyline crowdAlong = [&] {
            Polyline l;
            for (const Vec2& p : strokeById(A0, 2).points) l.push_back(Vec2(20 + 145 * 3, 20 + 135 * 2) + 0.3 * (p - Vec2(160, 100)));
            return l;
        }();
        const Polyline crowdTrajectory{Vec2(20 + 145 * 5, 20 + 135 * 4) + 0.3 * (Vec2(430, 220) - Vec2(160, 100)), Vec2(20 + 145 * 5, 20 + 135 * 4) + Vec2(110, 0),
                                       Vec2(20 + 145 * 5, 20 + 135 * 4) + 0.3 * (Vec2(341.676, 110.299) - Vec2(160, 100))};
        auto step = [](const char* mode, const std::vector<Polyline>& lines, const char* shot = "") {
            QJsonArray guides;  // not QJsonArray{pts(…)}: one array in braces is a copy, not an element
            for (const Polyline& l : lines) guides.append(pts(l));
            QJsonObject s{{"mode", mode}, {"guides", guides}};
            if (*shot) s["screenshot"] = shot;
            return s;
        };
        QJsonObject timing{{"mode", "timing"}, {"ease", "inout"}};
        QJsonObject breakdown = step("breakdown", {shoulder}, "krita-edit-breakdown.png");
        breakdown["time"] = 4;
        const QJsonArray armSteps{step("correspondence", {along}, "krita-edit-unmatch.png"), step("correspondence", {seed}, "krita-edit-seed.png"),
                                  step("salient", {split}, "krita-edit-split.png"), step("trajectory", {trajectory}, "krita-edit-trajectory.png"),
                                  timing, breakdown};
        const QString shots = QStringLiteral(TOONALGO_BINARY_DIR) + "/krita-screenshots";
        QDir().mkpath(shots);
        QJsonObject job{{"document", input}, {"shots", shots}, {"result", dir.path() + "/result.json"}, {"trace", shots + "/editing-trace.txt"}};
        job["scenes"] = QJsonArray{
            QJsonObject{{"name", "arm"}, {"key_a", "Arm A"}, {"key_b", "Arm B"}, {"frames", 7}, {"show", 4}, {"frames_out", QJsonArray{2, 3, 4}}, {"steps", armSteps}},
            QJsonObject{{"name", "wall"}, {"key_a", "Wall A"}, {"key_b", "Wall B"}, {"frames", 7}, {"show", 2}, {"frames_out", QJsonArray{2}},
                        {"steps", QJsonArray{step("occlusion", {occluded}, "krita-edit-occlusion.png")}}},
            QJsonObject{{"name", "crowd"}, {"key_a", "Crowd A"}, {"key_b", "Crowd B"}, {"frames", 24}, {"show", 12}, {"frames_out", QJsonArray{12}},
                        {"steps", QJsonArray{step("correspondence", {crowdAlong}), step("trajectory", {crowdTrajectory}),
                                             step("correspondence", {crowdAlong})}},
                        {"undo", true}}};
        QFile::remove(shots + "/editing-trace.txt");
        QFile jf(dir.path() + "/job.json");
        QVERIFY(jf.open(QIODevice::WriteOnly));
        jf.write(QJsonDocument(job).toJson());
        jf.close();
        env.insert("TOONALGO_KRITA_EDIT_SELFTEST", dir.path() + "/job.json");
        const test::KritaRun run = test::runKrita(env, dir.path() + "/result.json", shots + "/editing-krita.log", shots + "/editing-trace.txt", 360000);
        QVERIFY2(run.failure.isEmpty(), qPrintable(run.failure));
        const QJsonObject& r = run.result;
        QVERIFY(r["action_found"].toBool());  // applied through the plugin's action (its shortcut)

        auto frame = [&](const QString& name) {
            const cv::Mat m = cv::imread((shots + "/" + name).toStdString(), cv::IMREAD_UNCHANGED);
            if (m.empty() || m.channels() != 4) qWarning("no frame %s", qPrintable(name));
            return m;
        };
        auto result = [&](const char* scene, int n) { return r[scene].toArray()[n].toObject()["results"].toArray()[0].toObject(); };
        const cv::Mat start = frame("arm_start_f3.png");
        QVERIFY(!start.empty());
        const Vec2 foreA = strokeById(A, 2).points[6];
        QVERIFY(!inkNear(start, foreA, 2));  // the forearm has moved away from key A by frame 3

        // Correspondence, along key A's forearm: unmatched, it holds where key A drew it (before mid-time).
        QCOMPARE(result("arm", 0)["op"].toString(), QString("unmatch"));
        QVERIFY(result("arm", 0)["applied"].toBool());
        const cv::Mat unmatched = frame("arm_0_correspondence_f3.png");
        QVERIFY(inkNear(unmatched, foreA, 2));
        // Correspondence, from B's forearm to A's: a seed; the forearm moves again, as at the start.
        QCOMPARE(result("arm", 1)["op"].toString(), QString("seed"));
        QVERIFY(result("arm", 1)["applied"].toBool());
        const cv::Mat seeded = frame("arm_1_correspondence_f3.png");
        QVERIFY(!inkNear(seeded, foreA, 2));
        QVERIFY2(differingPixels(seeded, start) < 50, qPrintable(QString::number(differingPixels(seeded, start))));
        // Salient, across the upper arm and its partner: both split, the frame moves.
        QCOMPARE(result("arm", 2)["op"].toString(), QString("split"));
        QVERIFY(result("arm", 2)["applied"].toBool());
        const cv::Mat splitFrame = frame("arm_2_salient_f4.png");
        QVERIFY(differingPixels(splitFrame, frame("arm_1_correspondence_f4.png")) > 20);
        // Trajectory: at mid-time the wrist passes by the middle of its guide, not before.
        QCOMPARE(result("arm", 3)["op"].toString(), QString("trajectory"));
        QVERIFY(result("arm", 3)["applied"].toBool());
        const Vec2 mid = halfway(trajectory);
        QVERIFY(!inkNear(splitFrame, mid, 4));
        QVERIFY(inkNear(frame("arm_3_trajectory_f4.png"), mid, 4));
        // Timing, ease in-out: frame 2 moves (t 0.25 → 0.156), frame 4 stays (t 0.5 is its own easing).
        QVERIFY(result("arm", 4)["applied"].toBool());
        QVERIFY(differingPixels(frame("arm_4_timing_f2.png"), frame("arm_3_trajectory_f2.png")) > 20);
        QCOMPARE(differingPixels(frame("arm_4_timing_f4.png"), frame("arm_3_trajectory_f4.png")), 0);
        // Breakdown at frame 4: the shoulder stroke passes through the one drawn there.
        QVERIFY(result("arm", 5)["applied"].toBool());
        const cv::Mat broken = frame("arm_5_breakdown_f4.png");
        QVERIFY(!inkNear(frame("arm_4_timing_f4.png"), shoulder[4], 2));
        QVERIFY(inkNear(broken, shoulder[4], 2));

        // Occluded line: the extension is hidden behind the wall and visible past it (frame 2, t = 0.25).
        QCOMPARE(result("wall", 0)["op"].toString(), QString("occlusion"));
        QCOMPARE(result("wall", 0)["pieces"].toInt(), 2);
        const cv::Mat wallStart = frame("wall_start_f2.png"), wallAfter = frame("wall_0_occlusion_f2.png");
        QVERIFY(inkNear(wallStart, Vec2(222, 300), 1) && !inkNear(wallStart, Vec2(380, 300), 2));
        QVERIFY(!inkNear(wallAfter, Vec2(222, 300), 1));
        QVERIFY(inkNear(wallAfter, Vec2(380, 300), 2));
        QVERIFY(inkNear(wallAfter, Vec2(100, 300), 2));

        // The crowd (288 strokes a key, 24 inbetweens): guide → updated frames, as measured in Krita.
        const QJsonArray crowdSteps = r["crowd"].toArray();
        QCOMPARE(crowdSteps[0].toObject()["results"].toArray()[0].toObject()["op"].toString(), QString("unmatch"));
        QVERIFY(crowdSteps[1].toObject()["results"].toArray()[0].toObject()["applied"].toBool());
        for (const QJsonValue& s : crowdSteps)
            qInfo("crowd %s: frame on screen after %.0f ms wall; all 24 frames after %.0f ms wall, %.0f ms CPU", qPrintable(s.toObject()["mode"].toString()),
                  1000 * s.toObject()["visible"].toDouble(), 1000 * s.toObject()["wall"].toDouble(), 1000 * s.toObject()["cpu"].toDouble());
        // Undo (the plugin's action, one step per apply): the trajectory goes, the unmatch stays, frame 12 is as
        // it was after the unmatch, pixel for pixel; the guide comes back as a guide not yet applied. The third
        // guide did nothing, so it was no step.
        const QJsonObject undo = r["undo_crowd"].toObject();
        QCOMPARE(undo["steps_left"].toInt(), 1);
        QCOMPARE(undo["edits_left"].toInt(), 1);
        QVERIFY(undo["guide_names"].toVariant().toStringList().contains("guide"));
        QCOMPARE(differingPixels(frame("crowd_undo_f12.png"), frame("crowd_0_correspondence_f12.png")), 0);
        QVERIFY(differingPixels(frame("crowd_1_trajectory_f12.png"), frame("crowd_0_correspondence_f12.png")) > 20);
        qInfo("crowd undo: %.0f ms wall (24 frames)", 1000 * undo["wall"].toDouble());
        for (const QJsonValue& s : r["arm"].toArray())
            qInfo("arm %s: %.0f ms wall, %.0f ms CPU (7 frames)", qPrintable(s.toObject()["mode"].toString()), 1000 * s.toObject()["wall"].toDouble(),
                  1000 * s.toObject()["cpu"].toDouble());

        // Saved beside the document, in the command line's edits format: the CLI applies every edit.
        const QString edits = input + ".Arm A.toonalgo-edits.json";
        QCOMPARE(r["edits_file_arm"].toString(), edits);
        QFile ef(edits);
        QVERIFY(ef.open(QIODevice::ReadOnly));
        const QJsonObject saved = QJsonDocument::fromJson(ef.readAll()).object();
        QCOMPARE(saved["format"].toString(), QString("toonalgo-edits"));
        QStringList keyFiles;  // the keys as Krita's layers gave them, with the ids the edits name
        for (const QString& t : {QString("0"), QString("8")}) {
            QFile kf(dir.path() + "/key" + t + ".json");
            QVERIFY(kf.open(QIODevice::WriteOnly));
            kf.write(QJsonDocument(saved["key_graphs"].toObject()[t].toObject()).toJson());
            keyFiles << kf.fileName();
        }
        const auto cli = test::run(QStringLiteral(TOONALGO_CLI), {"inbetween", keyFiles[0], keyFiles[1], "-o", dir.path() + "/cli", "--frames", "7", "--edits", edits});
        QVERIFY2(cli.exitCode == 0, qPrintable(cli.err));
        QFile rep(dir.path() + "/cli/report.json");
        QVERIFY(rep.open(QIODevice::ReadOnly));
        const QJsonArray applied = QJsonDocument::fromJson(rep.readAll()).object()["intervals"].toArray()[0].toObject()["edits"].toArray();
        QCOMPARE(applied.size(), 6);
        for (const QJsonValue& e : applied) QVERIFY2(e.toObject()["applied"].toBool(), qPrintable(e.toObject()["op"].toString()));

        // Reloaded: editing the arm again replays the six edits, and frame 4 is as it was.
        QVERIFY(r["saved"].toBool());
        QCOMPARE(r["restored_reloaded"].toInt(), 6);
        QCOMPARE(differingPixels(frame("reloaded_start_f4.png"), broken), 0);
    }
};

QTEST_GUILESS_MAIN(TestKritaInbetweenEditing)
#include "test_krita_inbetween_editing.moc"
