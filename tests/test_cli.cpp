// The toonalgo command: bad input gives one "error:" line and a non-zero exit, never a crash or a
// partial file; inputs are never overwritten; --stats and --help work; the README's commands exist.
#include "test_support.h"

#include "toonalgo/core/build_nodes.h"
#include "toonalgo/core/transform.h"
#include "toonalgo/denoise/resketch.h"
#include "toonalgo/core/atomic_file.h"
#include "toonalgo/io/graph_file.h"
#include "toonalgo/krita/kra.h"
#include "toonalgo/opentoonz/pli.h"
#include "toonalgo/opentoonz/pli_fills.h"
#include "toonalgo/opentoonz/pli_regions.h"
#include "toonalgo/opentoonz/tpl.h"
#include "toonalgo/core/color.h"
#include "toonalgo/opentoonz/tnz.h"

#include <opencv2/imgcodecs.hpp>

#include <QDir>
#include <QFile>
#include <QMap>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QTest>

#include <set>

using toonalgo::StrokeGraph;
using toonalgo::test::run;

namespace {

const QString cli = QStringLiteral(TOONALGO_CLI);
const QString data = QStringLiteral(TOONALGO_TEST_DATA);
const QString samples = QStringLiteral(TOONALGO_SAMPLES);

}  // namespace

class TestCli : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void badInputGivesOneErrorLine_data()
    {
        QTest::addColumn<QString>("file");
        QTest::addColumn<QString>("expected");
        QTest::newRow("truncated json") << "bad/truncated.json" << "malformed JSON";
        QTest::newRow("wrong version") << "bad/wrong_version.json" << "unsupported version 2";
        QTest::newRow("NaN") << "bad/nan.json" << "malformed JSON";
        QTest::newRow("bad point") << "bad/bad_point.json" << "strokes[0].points[1][1]: expected a number";
        QTest::newRow("broken path") << "bad/broken_path.svg" << "broken path data at character";
        QTest::newRow("truncated svg") << "bad/truncated.svg" << "malformed SVG";
        QTest::newRow("empty json") << "bad/empty.json" << "the file is empty";
        QTest::newRow("empty svg") << "bad/empty.svg" << "the file is empty";
        QTest::newRow("unclosed scap") << "bad/unclosed.scap" << "not closed";
        QTest::newRow("missing file") << "bad/does-not-exist.json" << "cannot read";
    }
    void badInputGivesOneErrorLine()
    {
        QFETCH(QString, file);
        QFETCH(QString, expected);
        QTemporaryDir dir;
        for (const QStringList& args : {QStringList{"convert", data + "/" + file, "-o", dir.path() + "/out.json"},
                                        QStringList{"render", data + "/" + file, "-o", dir.path() + "/out.png"},
                                        QStringList{"info", data + "/" + file}}) {
            const auto r = run(cli, args);
            QCOMPARE(r.exitCode, 1);
            QVERIFY2(r.err.startsWith("error: ") && r.err.count('\n') == 1, qPrintable(r.err));
            QVERIFY2(r.err.contains(expected), qPrintable(r.err));
            QVERIFY(QDir(dir.path()).entryList(QDir::Files).isEmpty());  // no partial output, no temp file
        }
    }

    void usageErrorsExitTwo()
    {
        QCOMPARE(run(cli, {"frobnicate"}).exitCode, 2);
        QCOMPARE(run(cli, {"render", samples + "/tabler/star.svg"}).exitCode, 2);  // no -o
        const auto r = run(cli, {"render", samples + "/tabler/star.svg", "-o", "/tmp/x.png", "--scale", "abc"});
        QCOMPARE(r.exitCode, 2);
        QVERIFY(r.err.contains("--scale expects a number"));
        QCOMPARE(run(cli, {"convert", samples + "/tabler/star.svg", "-o", "/tmp/x.pdf"}).exitCode, 1);
    }

    void everySubcommandHasHelp()
    {
        for (const char* c : {"render", "convert", "info", "demo", "segment", "inbetween", "denoise", "register", "vectorize"}) {
            const auto r = run(cli, {c, "--help"});
            QCOMPARE(r.exitCode, 0);
            QVERIFY(r.out.startsWith(QString("usage: toonalgo ") + c));
        }
    }

    void neverOverwritesTheInput()
    {
        QTemporaryDir dir;
        const QString in = dir.path() + "/drawing.json";
        QVERIFY(run(cli, {"convert", samples + "/tabler/cat.svg", "-o", in}).exitCode == 0);
        QFile f(in);
        QVERIFY(f.open(QIODevice::ReadOnly));
        const QByteArray before = f.readAll();
        f.close();
        const auto r = run(cli, {"convert", in, "-o", dir.path() + "/./drawing.json"});
        QCOMPARE(r.exitCode, 1);
        QVERIFY(r.err.contains("refusing to overwrite the input"));
        QVERIFY(f.open(QIODevice::ReadOnly));
        QCOMPARE(f.readAll(), before);
    }

    void statsAndRoundTripThroughTheCommand()
    {
        QTemporaryDir dir;
        const QString svg = dir.path() + "/phone.svg", json = dir.path() + "/phone.json", back = dir.path() + "/back.json";
        QCOMPARE(run(cli, {"convert", samples + "/strokestrip/phone.scap", "-o", json}).exitCode, 0);
        QCOMPARE(run(cli, {"convert", json, "-o", svg, "--stats", dir.path() + "/stats.json"}).exitCode, 0);
        QCOMPARE(run(cli, {"convert", svg, "-o", back}).exitCode, 0);
        QFile a(json), b(back), s(dir.path() + "/stats.json");
        QVERIFY(a.open(QIODevice::ReadOnly) && b.open(QIODevice::ReadOnly) && s.open(QIODevice::ReadOnly));
        QCOMPARE(b.readAll(), a.readAll());  // JSON → SVG → JSON byte for byte
        const QJsonObject stats = QJsonDocument::fromJson(s.readAll()).object();
        QCOMPARE(stats["command"].toString(), QString("convert"));
        QCOMPARE(stats["counts"].toObject()["input_strokes"].toInt(), 119);
        QVERIFY(stats["stages_ms"].toObject().contains("read"));
        QVERIFY(stats["stages_ms"].toObject().contains("write"));

        const auto info = run(cli, {"info", json, "--json"});
        QCOMPARE(info.exitCode, 0);
        QCOMPARE(QJsonDocument::fromJson(info.out.toUtf8()).object()["strokes"].toInt(), 119);
        QCOMPARE(run(cli, {"render", json, "-o", dir.path() + "/p.png", "--scale", "2", "--nodes"}).exitCode, 0);
        QCOMPARE(run(cli, {"render", json, svg, "-o", dir.path() + "/onion.png", "--onion", "1"}).exitCode, 0);
        QVERIFY(QFile::exists(dir.path() + "/onion.png"));
    }

    void segmentCommand()
    {
        QTemporaryDir dir;
        const QString out = dir.path() + "/labelled.json";
        const auto r = run(cli, {"segment", samples + "/strokestrip/phone.scap", "--scribbles", samples + "/scribbles/phone.scribbles.json",
                                 "-o", out, "--masks", dir.path() + "/masks", "--preview", dir.path() + "/p.png", "--stats", dir.path() + "/s.json",
                                 "--param", "lambda=4", "--layers"});
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        QFile f(out);
        QVERIFY(f.open(QIODevice::ReadOnly));
        const QJsonObject doc = QJsonDocument::fromJson(f.readAll()).object();
        QMap<QString, int> counts;
        for (const auto& v : doc["strokes"].toArray()) {
            const QJsonObject s = v.toObject();
            counts[s["label"].toString()]++;
            if (s.contains("label")) QCOMPARE(s["layer"].toString(), s["label"].toString());  // --layers
        }
        QVERIFY(counts["phone"] >= 20 && counts["hand"] >= 20);
        QVERIFY(QFile::exists(dir.path() + "/masks/mask-phone.png") && QFile::exists(dir.path() + "/masks/opaquing.png"));
        QVERIFY(QFile::exists(dir.path() + "/p.png"));
        QFile stats(dir.path() + "/s.json");
        QVERIFY(stats.open(QIODevice::ReadOnly));
        const QJsonObject st = QJsonDocument::fromJson(stats.readAll()).object();
        QCOMPARE(st["counts"].toObject()["labels"].toInt(), 2);
        for (const char* stage : {"precompute", "scribbles", "solve", "masks", "write"}) QVERIFY(st["stages_ms"].toObject().contains(stage));

        // On-the-fly labelling: a labelled drawing is the scribble set for the next drawing; restyling.
        const QString next = dir.path() + "/next.json";
        const auto otf = run(cli, {"segment", samples + "/strokestrip/phone.scap", "--scribbles", out, "-o", next, "--style", "hand=#00ff00:2"});
        QVERIFY2(otf.exitCode == 0, qPrintable(otf.err));
        QFile nf(next);
        QVERIFY(nf.open(QIODevice::ReadOnly));
        const QJsonArray nextStrokes = QJsonDocument::fromJson(nf.readAll()).object()["strokes"].toArray();
        const QJsonArray firstStrokes = doc["strokes"].toArray();
        int same = 0;
        for (int k = 0; k < nextStrokes.size(); ++k) {
            const QJsonObject s = nextStrokes[k].toObject();
            same += s["label"].toString() == firstStrokes[k].toObject()["label"].toString();
            if (s["label"].toString() == "hand") QCOMPARE(s["color"].toString(), QString("#00ff00"));
        }
        QVERIFY2(same >= nextStrokes.size() * 9 / 10, qPrintable(QString("%1 of %2").arg(same).arg(nextStrokes.size())));

        // SVG scribbles: colour or data-label is the label; --split keeps the graph valid. The local "hand"
        // scribble lies 5–10 px off the strokes of this 283 px drawing (beyond σ_local = 2.4 px here): proximity
        // counts from the scribble's own offset, so it still claims its part with the default energy.
        const QString svgOut = dir.path() + "/labelled.svg";
        const auto s2 = run(cli, {"segment", samples + "/strokestrip/phone.scap", "--scribbles", data + "/svg/phone_scribbles.svg", "-o", svgOut, "--split"});
        QVERIFY2(s2.exitCode == 0, qPrintable(s2.err));
        const auto info = run(cli, {"info", svgOut, "--json"});
        const QJsonObject i = QJsonDocument::fromJson(info.out.toUtf8()).object();
        QVERIFY(i["labels"].toArray().contains(QJsonValue("#2b7bd6")) && i["labels"].toArray().contains(QJsonValue("hand")));
        QVERIFY(i["problems"].toArray().isEmpty());

        // Mistakes: usage errors exit 2, bad files 1, each with one line.
        QCOMPARE(run(cli, {"segment", samples + "/strokestrip/phone.scap", "-o", out}).exitCode, 2);
        const auto bad = run(cli, {"segment", samples + "/strokestrip/phone.scap", "--scribbles", data + "/svg/edge_cases.svg", "-o", out, "--param", "nonsense=1"});
        QCOMPARE(bad.exitCode, 1);
        QVERIFY(bad.err.contains("unknown segmentation parameter 'nonsense'") && bad.err.count('\n') == 1);
        QCOMPARE(run(cli, {"segment", samples + "/strokestrip/phone.scap", "--scribbles", data + "/bad/nan.json", "-o", out}).exitCode, 1);
        QCOMPARE(run(cli, {"segment", samples + "/strokestrip/phone.scap", "--scribbles", data + "/svg/phone_scribbles.svg", "-o", out, "--locality", "far"}).exitCode, 2);
    }

    void inbetweenCommand()
    {
        QTemporaryDir dir;
        const QString out = dir.path() + "/ib";
        const auto r = run(cli, {"inbetween", samples + "/keys/arm_a.json", samples + "/keys/arm_b.json", "-o", out, "--timing", "0.25,0.5,0.75",
                                 "--ease", "inout", "--onion", dir.path() + "/onion.png", "--trajectories", dir.path() + "/traj.png"});
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        for (const char* f : {"/inbetween_0001.json", "/inbetween_0002.json", "/inbetween_0003.json", "/report.json"}) QVERIFY(QFile::exists(out + f));
        QVERIFY(!QFile::exists(out + "/inbetween_0004.json"));
        QVERIFY(QFile::exists(dir.path() + "/onion.png") && QFile::exists(dir.path() + "/traj.png"));
        QFile rep(out + "/report.json");
        QVERIFY(rep.open(QIODevice::ReadOnly));
        const QJsonObject report = QJsonDocument::fromJson(rep.readAll()).object();
        const QJsonObject first = report["intervals"].toArray()[0].toObject();
        QCOMPARE(first["matched_pairs"].toArray().size(), 6);  // shuffled and reversed, still all matched
        QCOMPARE(first["matched_share"].toDouble(), 1.0);
        QCOMPARE(report["t"].toArray()[0].toDouble(), 0.15625);  // inout ease of 0.25
        const auto info = run(cli, {"info", out + "/inbetween_0002.json", "--json"});
        QCOMPARE(QJsonDocument::fromJson(info.out.toUtf8()).object()["strokes"].toInt(), 6);
        QCOMPARE(run(cli, {"inbetween", samples + "/keys/arm_a.json", "-o", out}).exitCode, 2);  // one key
        QCOMPARE(run(cli, {"inbetween", samples + "/keys/arm_a.json", samples + "/keys/arm_b.json", "-o", out, "--timing", "0.5,1.5"}).exitCode, 2);
        QCOMPARE(run(cli, {"inbetween", samples + "/keys/arm_a.json", data + "/bad/nan.json", "-o", out}).exitCode, 1);
    }

    void inbetweenGuides()
    {
        // Guide strokes by mode (a toonalgo-graph, drawing order): unmatch, seed, split, trajectory,
        // occlusion, and a trajectory guide far from every node.
        QTemporaryDir dir;
        const QString out = dir.path() + "/g";
        const auto r = run(cli, {"inbetween", samples + "/keys/arm_a.json", samples + "/keys/arm_b.json", "-o", out, "--guides", data + "/edits/arm_guides.json"});
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        QFile rep(out + "/report.json");
        QVERIFY(rep.open(QIODevice::ReadOnly));
        const QJsonObject first = QJsonDocument::fromJson(rep.readAll()).object()["intervals"].toArray()[0].toObject();
        const QJsonArray guides = first["guides"].toArray();
        QCOMPARE(guides.size(), 6);
        const char* ops[] = {"unmatch", "seed", "split", "trajectory", "occlusion", "trajectory"};
        for (int i = 0; i < 6; ++i) {
            const QJsonObject g = guides[i].toObject();
            QCOMPARE(g["guide"].toInt(), i);
            QCOMPARE(g["op"].toString(), QString(ops[i]));
            QCOMPARE(g["applied"].toBool(), i < 5);
            QVERIFY(!g["detail"].toString().isEmpty());
            QCOMPARE(g.contains("edit"), i < 5);
        }
        QCOMPARE(guides[0].toObject()["key"].toString(), QString("a"));
        QCOMPARE(guides[1].toObject()["a"].toInt(), 2);
        QCOMPARE(guides[1].toObject()["b"].toInt(), 11);
        QCOMPARE(guides[4].toObject()["pieces"].toInt(), 2);
        QVERIFY(guides[5].toObject()["detail"].toString().contains("no moving node"));
        QCOMPARE(first["matched_pairs"].toArray().size(), 7);  // six, unmatched and seeded back, plus the split

        // One format: the guides' "edit" entries as an edits file give the very same inbetweens.
        QJsonArray edits;
        for (const QJsonValue& g : guides)
            if (g.toObject().contains("edit")) edits.append(g.toObject()["edit"]);
        QFile ef(dir.path() + "/edits.json");
        QVERIFY(ef.open(QIODevice::WriteOnly));
        ef.write(QJsonDocument(QJsonObject{{"edits", edits}}).toJson());
        ef.close();
        const QString again = dir.path() + "/e";
        const auto e = run(cli, {"inbetween", samples + "/keys/arm_a.json", samples + "/keys/arm_b.json", "-o", again, "--edits", dir.path() + "/edits.json"});
        QVERIFY2(e.exitCode == 0, qPrintable(e.err));
        for (const char* f : {"inbetween_0001.json", "inbetween_0002.json", "inbetween_0003.json"}) {
            QFile x(out + "/" + f), y(again + "/" + f);
            QVERIFY(x.open(QIODevice::ReadOnly) && y.open(QIODevice::ReadOnly));
            QVERIFY2(x.readAll() == y.readAll(), f);
        }
        // Guides and edits combine: the edits first, then the guides (here the same seed again: nothing new).
        const auto both = run(cli, {"inbetween", samples + "/keys/arm_a.json", samples + "/keys/arm_b.json", "-o", dir.path() + "/b", "--edits",
                                    data + "/edits/arm_edits.json", "--guides", data + "/edits/arm_guides.json"});
        QVERIFY2(both.exitCode == 0, qPrintable(both.err));

        // A guide without a mode, or with an unknown one: a one-line error naming the stroke.
        QFile bad(dir.path() + "/bad.json");
        QVERIFY(bad.open(QIODevice::WriteOnly));
        bad.write(R"({"format": "toonalgo-graph", "version": 1, "canvas": {"width": 600, "height": 420}, "strokes": [{"points": [[0, 0], [5, 5]], "mode": "lasso"}]})");
        bad.close();
        const auto b = run(cli, {"inbetween", samples + "/keys/arm_a.json", samples + "/keys/arm_b.json", "-o", dir.path() + "/x", "--guides", dir.path() + "/bad.json"});
        QCOMPARE(b.exitCode, 1);
        QVERIFY2(b.err.contains("guides: stroke 0 (id 0): unknown guide mode 'lasso'") && b.err.count('\n') == 1, qPrintable(b.err));
    }

    void inbetweenEditsAndSmoothKeys()
    {
        QTemporaryDir dir;
        const QString out = dir.path() + "/ib";
        const auto r = run(cli, {"inbetween", samples + "/keys/arm_a.json", samples + "/keys/arm_b.json", "-o", out, "--edits",
                                 data + "/edits/arm_edits.json"});
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        QFile rep(out + "/report.json");
        QVERIFY(rep.open(QIODevice::ReadOnly));
        const QJsonObject first = QJsonDocument::fromJson(rep.readAll()).object()["intervals"].toArray()[0].toObject();
        const QJsonArray results = first["edits"].toArray();
        QCOMPARE(results.size(), 5);
        QVERIFY(results[0].toObject()["applied"].toBool());   // unmatch
        QVERIFY(results[1].toObject()["applied"].toBool());   // seed
        QVERIFY(results[2].toObject()["applied"].toBool());   // split
        QVERIFY(results[3].toObject()["applied"].toBool());   // trajectory
        QVERIFY(!results[4].toObject()["applied"].toBool());  // an empty lasso does nothing
        QCOMPARE(first["matched_pairs"].toArray().size(), 7);  // six, plus the split
        const auto bad = run(cli, {"inbetween", samples + "/keys/arm_a.json", samples + "/keys/arm_b.json", "-o", out, "--edits", data + "/edits/bad_op.json"});
        QCOMPARE(bad.exitCode, 1);
        QVERIFY(bad.err.contains("edits[0]: unknown op 'teleport'") && bad.err.count('\n') == 1);

        // Three keys, C1 through the middle one.
        const QString three = dir.path() + "/three";
        const auto r3 = run(cli, {"inbetween", samples + "/keys/arm_a.json", samples + "/keys/arm_b.json", samples + "/keys/arm_a.json", "-o", three,
                                  "--frames", "2", "--smooth-keys"});
        QVERIFY2(r3.exitCode == 0, qPrintable(r3.err));
        QVERIFY(QFile::exists(three + "/inbetween_0004.json") && !QFile::exists(three + "/inbetween_0005.json"));
    }

    void denoiseAndRegisterCommands()
    {
        QTemporaryDir dir;
        // Five re-sketched frames of a moving icon.
        QStringList frames;
        {
            StrokeGraph clean = toonalgo::loadGraph((samples + "/tabler/star.svg").toStdString());
            toonalgo::transformGraph(clean, Eigen::Affine2d(Eigen::Scaling(8.0)));
            clean.canvasWidth = clean.canvasHeight = 240;
            for (int f = 0; f < 5; ++f) {
                StrokeGraph moved = clean;
                toonalgo::transformGraph(moved, Eigen::Affine2d(Eigen::Translation2d(3.0 * f, 1.0 * f)));
                toonalgo::ResketchParams rp;
                rp.seed = 7 + f;
                const QString name = dir.path() + QString("/f%1.json").arg(f);
                toonalgo::saveGraph(name.toStdString(), toonalgo::resketch(moved, rp));
                frames << name;
            }
        }
        const QString out = dir.path() + "/out";
        QFile curve(dir.path() + "/levels.json");
        QVERIFY(curve.open(QIODevice::WriteOnly));
        curve.write("{\"levels\": [[0, 0], [4, 1]]}");
        curve.close();
        const auto r = run(cli, QStringList{"denoise"} + frames + QStringList{"-o", out, "--window", "4", "--levels", dir.path() + "/levels.json",
                                                                              "--contact-sheet", dir.path() + "/sheet.png", "--stats", dir.path() + "/s.json",
                                                                              "--animation", dir.path() + "/anim.gif"});
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        for (int f = 0; f < 5; ++f) QVERIFY(QFile::exists(out + QString("/f%1.json").arg(f)));
        QVERIFY(QFile::exists(dir.path() + "/sheet.png"));
        QFile gif(dir.path() + "/anim.gif");
        QVERIFY(gif.open(QIODevice::ReadOnly));
        const QByteArray gifBytes = gif.readAll();
        QVERIFY(gifBytes.startsWith("GIF89a") && gifBytes.count("\x21\xf9\x04") == 5);  // five frames
        // Level 0 at frame 0: the input, byte for byte.
        QFile in0(frames[0]), out0(out + "/f0.json");
        QVERIFY(in0.open(QIODevice::ReadOnly) && out0.open(QIODevice::ReadOnly));
        QCOMPARE(out0.readAll(), in0.readAll());
        QCOMPARE(run(cli, QStringList{"denoise"} + frames + QStringList{"-o", out, "--baseline"}).exitCode, 0);
        QCOMPARE(run(cli, QStringList{"denoise"} + frames + QStringList{"-o", out, "--window", "0"}).exitCode, 2);
        QCOMPARE(run(cli, QStringList{"denoise", frames[0], data + "/bad/nan.json", "-o", out}).exitCode, 1);

        // Registration of frame 0 onto itself moved by exactly (3, 1) (re-sketched frames would add the
        // sketch's own noise to the truth).
        const QString shifted = dir.path() + "/shifted.json";
        {
            StrokeGraph g = toonalgo::loadGraph(frames[0].toStdString());
            toonalgo::transformGraph(g, Eigen::Affine2d(Eigen::Translation2d(3, 1)));
            toonalgo::saveGraph(shifted.toStdString(), g);
        }
        const auto reg = run(cli, {"register", frames[0], shifted, "-o", dir.path() + "/motion.json", "--preview", dir.path() + "/motion.png"});
        QVERIFY2(reg.exitCode == 0, qPrintable(reg.err));
        QFile mj(dir.path() + "/motion.json");
        QVERIFY(mj.open(QIODevice::ReadOnly));
        const QJsonObject motion = QJsonDocument::fromJson(mj.readAll()).object();
        QCOMPARE(motion["format"].toString(), QString("toonalgo-motion"));
        const int cols = motion["cols"].toInt(), rows = motion["rows"].toInt();
        QCOMPARE(motion["displacement"].toArray().size(), cols * rows);
        // The icon moved by (3, 1): the field, read bilinearly from the file at frame 0's vertices, says so.
        const QJsonArray disp = motion["displacement"].toArray();
        const double ox = motion["origin"].toArray()[0].toDouble(), oy = motion["origin"].toArray()[1].toDouble();
        const double spacing = motion["spacing"].toDouble();
        auto at = [&](const toonalgo::Vec2& p) {
            const double gx = std::clamp((p.x() - ox) / spacing, 0.0, cols - 1.001), gy = std::clamp((p.y() - oy) / spacing, 0.0, rows - 1.001);
            const int i = static_cast<int>(gx), j = static_cast<int>(gy);
            const double fx = gx - i, fy = gy - j;
            auto d = [&](int a, int b, int c) { return disp[b * cols + a].toArray()[c].toDouble(); };
            return toonalgo::Vec2((1 - fx) * (1 - fy) * d(i, j, 0) + fx * (1 - fy) * d(i + 1, j, 0) + (1 - fx) * fy * d(i, j + 1, 0) + fx * fy * d(i + 1, j + 1, 0),
                                  (1 - fx) * (1 - fy) * d(i, j, 1) + fx * (1 - fy) * d(i + 1, j, 1) + (1 - fx) * fy * d(i, j + 1, 1) + fx * fy * d(i + 1, j + 1, 1));
        };
        toonalgo::Vec2 mean(0, 0);
        int n = 0;
        const StrokeGraph first = toonalgo::loadGraph(frames[0].toStdString());
        for (const auto& st : first.strokes())
            for (const auto& p : st.points) {
                mean += at(p);
                ++n;
            }
        mean /= n;
        QVERIFY2((mean - toonalgo::Vec2(3, 1)).norm() < 0.75, qPrintable(QString("%1 %2").arg(mean.x()).arg(mean.y())));
    }

    void inbetweenAnOpenToonzLevel()
    {
        QTemporaryDir dir;
        const QString level = data + "/opentoonz/library/custom_styles/ant.pli", out = dir.path() + "/ant_ib.pli";
        const auto r = run(cli, {"inbetween", level, "--keys", "1,4", "-o", out});
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        const toonalgo::PliLevel in = toonalgo::readPli(toonalgo::readFile(level.toStdString()));
        const toonalgo::PliLevel ib = toonalgo::readPli(toonalgo::readFile(out.toStdString()));
        QCOMPARE(ib.frames.size(), in.frames.size());  // frames 2 and 3 were the inbetween slots
        QCOMPARE(ib.frames[1].number, 2);
        // The keys come back (within the format's quantisation); the inbetweens lie between them.
        const auto& k1 = in.frames[0].drawing.stroke(0).points.front();
        QVERIFY((ib.frames[0].drawing.stroke(0).points.front() - k1).norm() < 1e-3);
        QVERIFY(toonalgo::test::graphDifference(ib.frames[1].drawing, in.frames[1].drawing) != "");
        QVERIFY(ib.frames[1].drawing.strokeCount() >= 10);
        // The keys and the frames after them keep their fill regions (this 5.5 level is transcoded);
        // the new inbetweens take the nearer key's: frame 2 key 1's, frame 3 key 4's, branch for branch
        // with w moved onto their strokes. `info` reports them.
        QVERIFY(!in.frames[0].fills.empty());
        QVERIFY(ib.frames[0].fills == in.frames[0].fills && ib.frames[3].fills == in.frames[3].fills && ib.frames[6].fills == in.frames[6].fills);
        QCOMPARE(ib.frames[1].fills.size(), in.frames[0].fills.size());
        QCOMPARE(ib.frames[2].fills.size(), in.frames[3].fills.size());
        for (size_t i = 0; i < in.frames[0].fills.size(); ++i) {
            QCOMPARE(ib.frames[1].fills[i].style, in.frames[0].fills[i].style);
            QCOMPARE(std::labs(ib.frames[1].fills[i].intersection), std::labs(in.frames[0].fills[i].intersection));
        }
        // Its filled areas are the key's (the ant hardly changes size), a tiny unfilled sliver aside.
        auto filled = [](const toonalgo::PliFrame& f) {
            std::vector<double> a;
            for (const auto& r : toonalgo::fillRegions(f))
                if (r.style != 0) a.push_back(r.area);
            return a;
        };
        const std::vector<double> keyAreas = filled(in.frames[0]), ibAreas = filled(ib.frames[1]);
        QCOMPARE(ibAreas.size(), keyAreas.size());
        for (size_t i = 0; i < keyAreas.size(); ++i)
            QVERIFY2(std::abs(ibAreas[i] - keyAreas[i]) <= 0.05 * keyAreas[i] + 3, qPrintable(QString("%1 vs %2").arg(ibAreas[i]).arg(keyAreas[i])));
        const auto info = run(cli, {"info", out, "--json"});
        QCOMPARE(info.exitCode, 0);
        const QJsonObject lv = QJsonDocument::fromJson(info.out.toUtf8()).object()["level"].toObject();
        QCOMPARE(lv["version"].toString(), QString("71.0"));
        QCOMPARE(lv["frames"].toArray().size(), 7);
        QCOMPARE(lv["frames"].toArray()[0].toObject()["fill_branches"].toInt(), static_cast<int>(in.frames[0].fills.size()));
        QCOMPARE(lv["frames"].toArray()[1].toObject()["fill_branches"].toInt(), static_cast<int>(in.frames[0].fills.size()));
        QCOMPARE(lv["frames"].toArray()[1].toObject()["filled_regions"].toInt(), static_cast<int>(ibAreas.size()));
        const auto infoIn = run(cli, {"info", level, "--json"});
        QCOMPARE(QJsonDocument::fromJson(infoIn.out.toUtf8()).object()["level"].toObject()["unchanged_frames_on_write"].toString(), QString("transcoded, fills kept"));
        QCOMPARE(run(cli, {"inbetween", level, "--keys", "1,40", "-o", out}).exitCode, 1);       // no frame 40
        // A real two-frame level (pare.pli, frames 1 and 2): no free numbers between the keys, so the
        // three inbetweens become frames 1a, 1b, 1c — a valid level OpenToonz can expose.
        const QString pare = data + "/opentoonz/library/custom_styles/pare.pli", pareOut = dir.path() + "/pare_ib.pli";
        QCOMPARE(run(cli, {"inbetween", pare, "--keys", "1,2", "--frames", "3", "-o", pareOut}).exitCode, 0);
        const toonalgo::PliLevel p = toonalgo::readPli(toonalgo::readFile(pareOut.toStdString()));
        QCOMPARE(p.frames.size(), size_t(5));
        QCOMPARE(p.frames[1].number, 1);
        QCOMPARE(p.frames[1].suffix, std::string("a"));
        QCOMPARE(p.frames[3].suffix, std::string("c"));
        QCOMPARE(p.frames[4].number, 2);
        QVERIFY(p.frames[2].drawing.strokeCount() >= 1);
        // A lettered frame by its id, for every command that takes one frame.
        QCOMPARE(run(cli, {"convert", pareOut, "--frame", "1b", "-o", dir.path() + "/pare1b.json"}).exitCode, 0);
        QCOMPARE(toonalgo::test::graphDifference(toonalgo::loadGraph((dir.path() + "/pare1b.json").toStdString()), p.frames[2].drawing), std::string());
        QCOMPARE(run(cli, {"info", pareOut, "--frame", "1c"}).exitCode, 0);
        QCOMPARE(run(cli, {"render", pareOut, "--frame", "1a", "-o", dir.path() + "/pare1a.png"}).exitCode, 0);
        QCOMPARE(run(cli, {"convert", pareOut, "--frame", "1d", "-o", dir.path() + "/none.json"}).exitCode, 1);  // no such frame
        QCOMPARE(run(cli, {"convert", pareOut, "--frame", "b1", "-o", dir.path() + "/none.json"}).exitCode, 2);  // not a frame id
        // Lettered inbetweens of a filled level (leaf.pli 1 → 2) take the fills of their nearer key —
        // 1a (t = ¼) frame 1's, 1b (½, a tie: the later key) and 1c frame 2's.
        const QString leaf = data + "/opentoonz/library/custom_styles/leaf.pli", leafOut = dir.path() + "/leaf_ib.pli";
        const auto lr = run(cli, {"inbetween", leaf, "--keys", "1,2", "--frames", "3", "-o", leafOut, "--stats", dir.path() + "/leaf.json"});
        QVERIFY2(lr.exitCode == 0, qPrintable(lr.err));
        const toonalgo::PliLevel lf = toonalgo::readPli(toonalgo::readFile(leafOut.toStdString()));
        QCOMPARE(lf.frames.size(), size_t(8));
        QCOMPARE(lf.frames[1].fills.size(), lf.frames[0].fills.size());
        QCOMPARE(lf.frames[2].fills.size(), lf.frames[4].fills.size());
        QCOMPARE(lf.frames[3].fills.size(), lf.frames[4].fills.size());
        const QJsonObject leafStats = QJsonDocument::fromJson(toonalgo::readFile((dir.path() + "/leaf.json").toStdString()).c_str()).object()["counts"].toObject();
        QCOMPARE(leafStats["inbetweens_filled"].toDouble(), 3.0);
        QCOMPARE(leafStats["key_pairs_matched_in_order"].toDouble(), 1.0);
        // Matched automatically instead of stroke for stroke: the position-aware matching keeps the veins'
        // ends on the outline, so every inbetween carries its fills without moving an end (the repair of
        // ends that stop short is tested in test_pli_fills).
        const auto la = run(cli, {"inbetween", leaf, "--keys", "1,2", "--frames", "3", "--match", "auto", "-o", dir.path() + "/leaf_auto.pli",
                                  "--stats", dir.path() + "/leaf_auto.json"});
        QVERIFY2(la.exitCode == 0, qPrintable(la.err));
        const QJsonObject autoStats = QJsonDocument::fromJson(toonalgo::readFile((dir.path() + "/leaf_auto.json").toStdString()).c_str()).object()["counts"].toObject();
        QCOMPARE(autoStats["inbetweens_filled"].toDouble(), 3.0);
        QCOMPARE(autoStats["key_pairs_matched_in_order"].toDouble(), 0.0);
        QCOMPARE(autoStats["inbetweens_unfilled"].toDouble(), 0.0);
        QCOMPARE(run(cli, {"inbetween", leaf, "--keys", "1,2", "--match", "nearest", "-o", dir.path() + "/x.pli"}).exitCode, 2);
        // New strokes are fitted with quadratics (0.25 px): a fraction of the control points that one
        // quadratic per segment (--fit-tolerance 0) takes.
        const QString exact = dir.path() + "/ant_exact.pli";
        QCOMPARE(run(cli, {"inbetween", level, "--keys", "1,4", "--fit-tolerance", "0", "-o", exact}).exitCode, 0);
        const toonalgo::PliLevel ex = toonalgo::readPli(toonalgo::readFile(exact.toStdString()));
        QCOMPARE(ex.frames[1].quadratics.size(), ib.frames[1].quadratics.size());
        int fitted = 0, perSegment = 0;
        for (size_t i = 0; i < ex.frames[1].quadratics.size(); ++i) {
            fitted += ib.frames[1].quadratics[i];
            perSegment += ex.frames[1].quadratics[i];
        }
        QVERIFY2(3 * fitted < perSegment, qPrintable(QString("%1 vs %2").arg(fitted).arg(perSegment)));
        QCOMPARE(run(cli, {"inbetween", level, "--keys", "1,4", "--fit-tolerance", "-1", "-o", exact + "2"}).exitCode, 2);
        QCOMPARE(run(cli, {"inbetween", level, "-o", out}).exitCode, 2);                        // --keys needed
        QCOMPARE(run(cli, {"inbetween", level, "--keys", "1,4", "-o", level}).exitCode, 1);     // never over the input
    }

    void levelFramesAsSvgShowTheirFills()
    {
        // An OpenToonz frame exported as SVG carries its fill regions under the strokes: rsvg-convert
        // draws it as `render` draws the level (fills and lines), not just the outlines; reading the
        // SVG back gives the frame's strokes alone, as the JSON export does.
        QTemporaryDir dir;
        const QString level = data + "/opentoonz/library/custom_styles/ant.pli";
        const QString svg = dir.path() + "/f1.svg", json = dir.path() + "/f1.json", ours = dir.path() + "/ours.png", theirs = dir.path() + "/rsvg.png";
        QCOMPARE(run(cli, {"convert", level, "--frame", "1", "-o", svg}).exitCode, 0);
        QCOMPARE(run(cli, {"convert", level, "--frame", "1", "-o", json}).exitCode, 0);
        QCOMPARE(toonalgo::test::graphDifference(toonalgo::loadGraph(svg.toStdString()), toonalgo::loadGraph(json.toStdString())), std::string());
        QCOMPARE(run(cli, {"render", level, "--frame", "1", "--transparent", "-o", ours}).exitCode, 0);
        QCOMPARE(run(QStringLiteral(RSVG_CONVERT), {"-w", "1920", "-h", "1080", svg, "-o", theirs}).exitCode, 0);
        const QString lines = dir.path() + "/lines.png";
        QCOMPARE(run(cli, {"render", json, "--transparent", "-o", lines}).exitCode, 0);
        auto ink = [](const QString& path) {
            const cv::Mat m = cv::imread(path.toStdString(), cv::IMREAD_UNCHANGED);
            cv::Mat mask(m.rows, m.cols, CV_8U);
            for (int y = 0; y < m.rows; ++y)
                for (int x = 0; x < m.cols; ++x) mask.at<uchar>(y, x) = m.at<cv::Vec4b>(y, x)[3] > 128 ? 1 : 0;
            return mask;
        };
        const cv::Mat a = ink(ours), b = ink(theirs), l = ink(lines);
        QCOMPARE(a.size(), b.size());
        const double both = cv::countNonZero(a & b), either = cv::countNonZero(a | b);
        QVERIFY2(both / either > 0.95, qPrintable(QString::number(both / either)));
        QVERIFY2(cv::countNonZero(b) > 2 * cv::countNonZero(l), qPrintable(QString("%1 vs %2").arg(cv::countNonZero(b)).arg(cv::countNonZero(l))));
        // Every frame of a folder export too.
        QCOMPARE(run(cli, {"convert", level, "--format", "svg", "-o", dir.path() + "/frames/"}).exitCode, 0);
        QVERIFY(toonalgo::readFile((dir.path() + "/frames/ant_0004.svg").toStdString()).find("id=\"fills\"") != std::string::npos);
    }

    void levelsAsFoldersAndDenoised()
    {
        QTemporaryDir dir;
        const QString level = data + "/opentoonz/library/custom_styles/ant.pli";
        // LEVEL.pli → one drawing per frame, and the folder back into a level.
        QCOMPARE(run(cli, {"convert", level, "-o", dir.path() + "/frames/"}).exitCode, 0);
        QCOMPARE(QDir(dir.path() + "/frames").entryList({"*.json"}).size(), 7);
        QCOMPARE(run(cli, {"convert", dir.path() + "/frames", "-o", dir.path() + "/back.pli"}).exitCode, 0);
        const toonalgo::PliLevel back = toonalgo::readPli(toonalgo::readFile((dir.path() + "/back.pli").toStdString()));
        QCOMPARE(back.frames.size(), size_t(7));
        QCOMPARE(back.frames[6].number, 7);
        // denoise LEVEL.pli: frames at level 0 stay as they were (ant.pli is a 5.5 level, so they are
        // re-encoded: equal within the format's quantisation), the others change.
        QFile curve(dir.path() + "/levels.json");
        QVERIFY(curve.open(QIODevice::WriteOnly));
        curve.write("{\"levels\": [0, 0, 1, 1, 1, 0, 0]}");
        curve.close();
        const auto r = run(cli, {"denoise", level, "-o", dir.path() + "/calm.pli", "--window", "3", "--levels", dir.path() + "/levels.json"});
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        const toonalgo::PliLevel in = toonalgo::readPli(toonalgo::readFile(level.toStdString()));
        const toonalgo::PliLevel calm = toonalgo::readPli(toonalgo::readFile((dir.path() + "/calm.pli").toStdString()));
        QCOMPARE(calm.frames.size(), size_t(7));
        QCOMPARE(calm.frames[0].drawing.strokeCount(), in.frames[0].drawing.strokeCount());
        double worst = 0;
        for (int i = 0; i < in.frames[0].drawing.strokeCount(); ++i)
            for (int k = 0; k < in.frames[0].drawing.stroke(i).size(); ++k)
                worst = std::max(worst, (calm.frames[0].drawing.stroke(i).points[k] - in.frames[0].drawing.stroke(i).points[k]).norm());
        QVERIFY2(worst < 2e-4, qPrintable(QString::number(worst)));
        QVERIFY(toonalgo::test::graphDifference(calm.frames[3].drawing, in.frames[3].drawing) != "");
        // A truncated level: one line naming the offset and the tag.
        QFile trunc(dir.path() + "/trunc.pli");
        QVERIFY(trunc.open(QIODevice::WriteOnly));
        QFile whole(level);
        QVERIFY(whole.open(QIODevice::ReadOnly));
        trunc.write(whole.readAll().left(3000));
        trunc.close();
        const auto t = run(cli, {"info", dir.path() + "/trunc.pli"});
        QCOMPARE(t.exitCode, 1);
        QVERIFY2(t.err.contains("pli: byte") && t.err.contains(" tag at byte ") && t.err.count('\n') == 1, qPrintable(t.err));
    }

    void convertWritesLevelsAndDocuments()
    {
        QTemporaryDir dir;
        const QString d = dir.path();
        // An old level re-saved as 71.0: everything kept, the old middle thickness read as OpenToonz reads it.
        const QString pare = data + "/opentoonz/library/custom_styles/pare.pli";
        const auto r = run(cli, {"convert", pare, "-o", d + "/pare71.pli"});
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        const toonalgo::PliLevel in = toonalgo::readPli(toonalgo::readFile(pare.toStdString()));
        const toonalgo::PliLevel re = toonalgo::readPli(toonalgo::readFile((d + "/pare71.pli").toStdString()));
        QCOMPARE(re.versionMajor, 71);
        QCOMPARE(re.frames.size(), in.frames.size());
        QCOMPARE(re.styles.size(), in.styles.size());
        double maxT = 0;
        for (const auto& cp : in.frames[0].controlPoints[0]) maxT = std::max(maxT, cp.thickness);
        QVERIFY(std::abs(in.frames[0].controlPoints[0][1].thickness - 30 * 40 / 255.0) < 1e-12);
        QVERIFY(std::abs(re.frames[0].controlPoints[0][1].thickness - 30 * 40 / 255.0) <= maxT / 255);

        // A drawing: two coloured strokes and a closed shape with a fill → a one-frame level, styles for
        // the colours, a fill region, and the palette as a .tpl.
        std::vector<toonalgo::Stroke> strokes = {toonalgo::test::makeStroke({toonalgo::Vec2(10, 10), toonalgo::Vec2(90, 10)}, 4),
                                                 toonalgo::test::makeStroke({toonalgo::Vec2(10, 30), toonalgo::Vec2(90, 40)}, 2),
                                                 toonalgo::test::makeStroke({toonalgo::Vec2(20, 60), toonalgo::Vec2(60, 60), toonalgo::Vec2(60, 90), toonalgo::Vec2(20, 90)}, 2)};
        strokes[0].color = "#ff0000";
        strokes[1].color = "#0000ff";
        strokes[2].closed = true;
        strokes[2].properties["fill"] = "#00ff00";
        toonalgo::saveGraph((d + "/drawing.json").toStdString(), toonalgo::graphFromStrokes(strokes, 100, 100, 1e-6));
        const auto c = run(cli, {"convert", d + "/drawing.json", "-o", d + "/level.pli", "--palette", d + "/level.tpl"});
        QVERIFY2(c.exitCode == 0, qPrintable(c.err));
        const toonalgo::PliLevel lv = toonalgo::readPli(toonalgo::readFile((d + "/level.pli").toStdString()));
        QCOMPARE(lv.frames.size(), size_t(1));
        QCOMPARE(lv.frames[0].number, 1);
        const StrokeGraph& g = lv.frames[0].drawing;
        QCOMPARE(g.strokeCount(), 3);
        QCOMPARE(g.stroke(0).color, std::string("#ff0000"));
        QCOMPARE(g.stroke(1).color, std::string("#0000ff"));
        QVERIFY(std::abs(g.stroke(0).width[0] - 4) < 0.05);  // width → thickness, at 1/255 of the stroke's largest
        QVERIFY(std::abs(g.stroke(0).points[0].x() - (960 - 50 + 10)) < 1e-3);  // centred on the camera
        QCOMPARE(lv.frames[0].fills.size(), size_t(2));  // one loop alone: one intersection, two branches
        const std::vector<toonalgo::PliRegion> regions = toonalgo::fillRegions(lv.frames[0]);
        QCOMPARE(regions.size(), size_t(1));
        const toonalgo::PliStyle* green = nullptr;
        for (const toonalgo::PliStyle& st : lv.styles)
            if (st.id == static_cast<int>(regions[0].style)) green = &st;
        QVERIFY(green && toonalgo::formatColor(green->color) == "#00ff00");
        QVERIFY(std::abs(regions[0].area - 1200) < 30);
        const toonalgo::TplPalette tpl = toonalgo::readTpl(toonalgo::readFile((d + "/level.tpl").toStdString()));
        QCOMPARE(tpl.styles.size(), lv.styles.size() + 1);  // style 0 first
        QCOMPARE(toonalgo::formatColor(tpl.styles[static_cast<size_t>(regions[0].style)].color()), std::string("#00ff00"));

        // --into: the drawing as frame 5 of that level; --in-place changes the level itself.
        QVERIFY(run(cli, {"convert", samples + "/tabler/star.svg", "--into", d + "/level.pli", "--frame", "5", "-o", d + "/level2.pli"}).exitCode == 0);
        const toonalgo::PliLevel lv2 = toonalgo::readPli(toonalgo::readFile((d + "/level2.pli").toStdString()));
        QCOMPARE(lv2.frames.size(), size_t(2));
        QCOMPARE(lv2.frames[1].number, 5);
        QCOMPARE(toonalgo::test::graphDifference(lv2.frames[0].drawing, lv.frames[0].drawing), std::string());
        QVERIFY(lv2.frames[0].fills == lv.frames[0].fills);
        const std::string levelBefore = toonalgo::readFile((d + "/level.pli").toStdString());
        QCOMPARE(run(cli, {"convert", samples + "/tabler/star.svg", "--into", d + "/level.pli", "--in-place"}).exitCode, 0);
        QCOMPARE(toonalgo::readPli(toonalgo::readFile((d + "/level.pli").toStdString())).frames.back().number, 2);  // the next free one
        QVERIFY(toonalgo::readFile((d + "/level.pli.bak").toStdString()) == levelBefore);
        QCOMPARE(run(cli, {"convert", d + "/drawing.json", "--in-place"}).exitCode, 2);  // nothing to change in place
        QCOMPARE(run(cli, {"convert", pare, "-o", d + "/x.pli", "--into", d + "/level.pli"}).exitCode, 2);

        // A folder of frames: ids from the file names.
        QDir().mkpath(d + "/walk");
        QFile::copy(samples + "/tabler/cat.svg", d + "/walk/walk_0003.svg");
        QFile::copy(samples + "/tabler/fish.svg", d + "/walk/walk_0007.svg");
        QFile::copy(samples + "/tabler/tree.svg", d + "/walk/walk_0007a.svg");
        QVERIFY(run(cli, {"convert", d + "/walk", "-o", d + "/walk.pli"}).exitCode == 0);
        const toonalgo::PliLevel walk = toonalgo::readPli(toonalgo::readFile((d + "/walk.pli").toStdString()));
        QCOMPARE(walk.frames.size(), size_t(3));
        QVERIFY(walk.frames[0].number == 3 && walk.frames[1].number == 7 && walk.frames[2].number == 7 && walk.frames[2].suffix == "a");

        // A Krita document from the drawing: one vector layer with its strokes.
        QVERIFY(run(cli, {"convert", d + "/drawing.json", "-o", d + "/drawing.kra"}).exitCode == 0);
        const toonalgo::KraDocument kra = toonalgo::KraDocument::read((d + "/drawing.kra").toStdString());
        QCOMPARE(kra.width(), 100);
        QCOMPARE(kra.layers().size(), size_t(1));
        QCOMPARE(kra.layers()[0].nodeType, std::string("shapelayer"));
        QCOMPARE(kra.vectorLayer("drawing").strokeCount(), 3);
    }

    void oldLevelKeysStayExactThroughInbetween()
    {
        // pare.pli (5.5): keys 1 and 2 inbetweened with lettered frames; both keys come back as they
        // were — every control point in place, every thickness within the format's 1/255 step (before
        // the fix, every middle thickness came back 0: beaded strokes).
        QTemporaryDir dir;
        const QString pare = data + "/opentoonz/library/custom_styles/pare.pli";
        const auto r = run(cli, {"inbetween", pare, "--keys", "1,2", "--frames", "3", "-o", dir.path() + "/out.pli"});
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        const toonalgo::PliLevel in = toonalgo::readPli(toonalgo::readFile(pare.toStdString()));
        const toonalgo::PliLevel out = toonalgo::readPli(toonalgo::readFile((dir.path() + "/out.pli").toStdString()));
        QCOMPARE(out.frames.size(), in.frames.size() + 3);
        for (int key : {1, 2}) {
            const toonalgo::PliFrame *a = nullptr, *b = nullptr;
            for (const auto& f : in.frames)
                if (f.number == key && f.suffix.empty()) a = &f;
            for (const auto& f : out.frames)
                if (f.number == key && f.suffix.empty()) b = &f;
            QVERIFY(a && b);
            QCOMPARE(b->controlPoints.size(), a->controlPoints.size());
            for (size_t i = 0; i < a->controlPoints.size(); ++i) {
                double maxT = 0;
                for (const auto& cp : a->controlPoints[i]) maxT = std::max(maxT, cp.thickness);
                QVERIFY(maxT > 5);  // not pinched: 71 × 40/255 ≈ 11 units at the widest
                QCOMPARE(b->controlPoints[i].size(), a->controlPoints[i].size());
                for (size_t k = 0; k < a->controlPoints[i].size(); ++k) {
                    const auto &p = a->controlPoints[i][k], &q = b->controlPoints[i][k];
                    QVERIFY(std::hypot(p.x - q.x, p.y - q.y) < 1e-9);
                    QVERIFY2(std::abs(p.thickness - q.thickness) <= maxT / 255 + 1e-9, qPrintable(QString("key %1 stroke %2 cp %3: %4 → %5").arg(key).arg(i).arg(k).arg(p.thickness).arg(q.thickness)));
                }
            }
        }
    }

    // A scanned blot with a hole and a line leaving it, vectorized straight into a level: the area is a
    // fill region in the ink's colour with the hole left out (OpenToonz's sub-region), and the level's
    // picture has the scan's ink: within 4 % of its dark pixels, the hole's centre paper.
    void vectorizedAreasAreFilledInLevels()
    {
        QTemporaryDir dir;
        const QString d = dir.path();
        QFile svg(d + "/ring.svg");
        QVERIFY(svg.open(QIODevice::WriteOnly));
        svg.write("<svg xmlns='http://www.w3.org/2000/svg' width='300' height='200'><rect width='300' height='200' fill='white'/>"
                  "<circle cx='100' cy='100' r='38' fill='none' stroke='black' stroke-width='44'/>"
                  "<path d='M170 100 L280 60' stroke='black' stroke-width='4' fill='none'/></svg>");
        svg.close();
        QCOMPARE(run(cli, {"render", d + "/ring.svg", "-o", d + "/ring.png"}).exitCode, 0);
        const auto v = run(cli, {"vectorize", d + "/ring.png", "-o", d + "/ring.pli"});
        QVERIFY2(v.exitCode == 0, qPrintable(v.err));
        const toonalgo::PliLevel lv = toonalgo::readPli(toonalgo::readFile((d + "/ring.pli").toStdString()));
        QCOMPARE(lv.frames.size(), size_t(1));
        const std::vector<toonalgo::PliRegion> regions = toonalgo::fillRegions(lv.frames[0]);
        // The ring and its hole, written as an unfilled loop so that OpenToonz nests it (it finds regions
        // in the fill data only).
        QCOMPARE(regions.size(), size_t(2));
        QVERIFY(regions[0].style != 0 && regions[1].style == 0);
        QCOMPARE(regions[0].holes.size(), size_t(1));
        QCOMPARE(regions[0].holes[0], regions[1].polygon);
        const double ring = M_PI * (60.0 * 60.0 - 16.0 * 16.0);
        QVERIFY2(std::abs(regions[0].area - M_PI * 60 * 60) < 0.04 * ring, qPrintable(QString::number(regions[0].area)));
        QCOMPARE(run(cli, {"render", d + "/ring.pli", "-o", d + "/level.png"}).exitCode, 0);
        const cv::Mat scan = cv::imread((d + "/ring.png").toStdString(), cv::IMREAD_GRAYSCALE);
        const cv::Mat level = cv::imread((d + "/level.png").toStdString(), cv::IMREAD_GRAYSCALE);
        QVERIFY(!scan.empty() && !level.empty());
        const int scanInk = cv::countNonZero(scan < 128), levelInk = cv::countNonZero(level < 128);
        QVERIFY2(std::abs(levelInk - scanInk) < 0.04 * scanInk, qPrintable(QString("%1 vs %2 dark pixels").arg(levelInk).arg(scanInk)));
        // The drawing is centred on the camera, one pixel for one: the hole's centre.
        const int cx = level.cols / 2 - 150 + 100, cy = level.rows / 2 - 100 + 100;
        QVERIFY2(level.at<uchar>(cy, cx) > 200 && level.at<uchar>(cy, cx - 38) < 60, "the hole is filled, or the ring is not");
        // The level's frames as SVG: one filled path with its hole, even-odd.
        QCOMPARE(run(cli, {"convert", d + "/ring.pli", "-o", d + "/ring_out.svg"}).exitCode, 0);
        QVERIFY(toonalgo::readFile((d + "/ring_out.svg").toStdString()).find("fill-rule=\"evenodd\"") != std::string::npos);
    }

    void denoisedLevelsKeepTheirFills()
    {
        // bubb2.pli: a light-blue bubble with a highlight. Denoised, the frames that had fill regions still
        // have regions of their styles (carried from the nearest source frame that gives about the
        // frame's own filled area, or computed for closed shapes from the areas they lie in).
        QTemporaryDir dir;
        const QString bubb2 = data + "/opentoonz/library/custom_styles/bubb2.pli";
        const auto r = run(cli, {"denoise", bubb2, "-o", dir.path() + "/calm.pli", "--window", "3"});
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        // Every frame's own regions are carried: none falls back to fills computed for closed shapes.
        QVERIFY2(!r.err.contains("could not be carried"), qPrintable(r.err));
        const toonalgo::PliLevel in = toonalgo::readPli(toonalgo::readFile(bubb2.toStdString()));
        const toonalgo::PliLevel calm = toonalgo::readPli(toonalgo::readFile((dir.path() + "/calm.pli").toStdString()));
        QCOMPARE(calm.frames.size(), in.frames.size());
        int filled = 0, kept = 0;
        double worst = 0;  // the largest relative change of a frame's filled area
        for (size_t f = 0; f < in.frames.size(); ++f) {
            std::set<unsigned> before, after;
            double areaBefore = 0, areaAfter = 0;
            for (const auto& reg : toonalgo::fillRegions(in.frames[f]))
                if (reg.style) before.insert(reg.style), areaBefore += reg.area;
            for (const auto& reg : toonalgo::fillRegions(calm.frames[f]))
                if (reg.style) after.insert(reg.style), areaAfter += reg.area;
            if (before.empty()) continue;
            ++filled;
            kept += std::includes(after.begin(), after.end(), before.begin(), before.end());
            worst = std::max(worst, std::abs(areaAfter - areaBefore) / areaBefore);
        }
        qInfo("bubb2.pli denoised: %d of %d filled frames keep every fill style, filled area within %.1f %%", kept, filled, 100 * worst);
        // Frames 5 and 6 (which once came out of the denoiser without the bubble's outline) are filled
        // too since the denoiser keeps it; the bubble's area moves with its smoothed outline only.
        QCOMPARE(filled, 10);
        QCOMPARE(kept, filled);
        QVERIFY2(worst < 0.1, qPrintable(QString::number(worst)));
    }

    void inbetweenAnOpenToonzScene()
    {
        // The scene OpenToonz saved (ant drawing 1 held for frames 1–3, drawing 4 for 4–6) and its level.
        QTemporaryDir dir;
        const QString scenes = data + "/opentoonz/scenes";
        QFile::copy(scenes + "/ant_holds.tnz", dir.path() + "/scene.tnz");
        QFile::copy(scenes + "/ant.pli", dir.path() + "/ant.pli");
        const QString out = dir.path() + "/out/scene_ib.tnz";
        const auto r = run(cli, {"inbetween", dir.path() + "/scene.tnz", "--column", "1", "-o", out});
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        const std::string written = toonalgo::readFile(out.toStdString());
        const toonalgo::TnzScene scene = toonalgo::readTnz(written);
        const auto rows = scene.exposure(1);
        QCOMPARE(rows.size(), size_t(6));
        // Frame 1 was held for three frames before frame 4: its two held frames became inbetweens 8 and 9.
        QVERIFY(rows[0] == (toonalgo::TnzExposure{1, 1}) && rows[1] == (toonalgo::TnzExposure{1, 8}) && rows[2] == (toonalgo::TnzExposure{1, 9}));
        QVERIFY(rows[3] == (toonalgo::TnzExposure{1, 4}) && rows[5] == (toonalgo::TnzExposure{1, 4}));  // the last key holds
        QCOMPARE(scene.levels[0].path, std::string("$scenefolder/ant_inbetweened.pli"));
        // Laid out as OpenToonz lays it out: the new cells as its TOStream writes them, the rest unchanged.
        QVERIFY(written.find("          <cell>\n            0 1 <level id='1'/>0001 0 \n          </cell>\n"
                             "          <cell>\n            1 2 <level id='1'/>0008 1 \n          </cell>\n") != std::string::npos);
        QVERIFY(written.find("\"OpenToonz 1.8\"") != std::string::npos && written.find("<?xml") == std::string::npos);
        const toonalgo::PliLevel level = toonalgo::readPli(toonalgo::readFile((dir.path() + "/out/ant_inbetweened.pli").toStdString()));
        QCOMPARE(level.frames.size(), size_t(9));
        QCOMPARE(level.frames.back().number, 9);
        // The inbetweens carry the fill regions of their nearer key (frames 1 and 4 of the level).
        QCOMPARE(level.frames[7].fills.size(), level.frames[0].fills.size());
        QCOMPARE(level.frames[8].fills.size(), level.frames[3].fills.size());
        QCOMPARE(run(cli, {"inbetween", dir.path() + "/scene.tnz", "--column", "3", "-o", out}).exitCode, 1);  // no such column
        // --in-place: the scene is replaced, the previous one kept as a backup.
        QFile original(dir.path() + "/scene.tnz");
        QVERIFY(original.open(QIODevice::ReadOnly));
        const QByteArray before = original.readAll();
        original.close();
        QCOMPARE(run(cli, {"inbetween", dir.path() + "/scene.tnz", "--in-place"}).exitCode, 0);
        QFile backup(dir.path() + "/scene.tnz.bak");
        QVERIFY(backup.open(QIODevice::ReadOnly));
        QCOMPARE(backup.readAll(), before);
        QCOMPARE(toonalgo::readTnz(toonalgo::readFile((dir.path() + "/scene.tnz").toStdString())).exposure(1)[1].frame, 8);

        // Two columns (ant 1 ×4, 7 ×4; hook 1 ×2, 5 ×3, 10 ×1): column 2's holds become hook's new
        // frames 11 (towards 5) and 12, 13 (towards 10); column 1 and everything else stay as they were.
        QFile::copy(scenes + "/two_columns.tnz", dir.path() + "/two.tnz");
        QFile::copy(scenes + "/hook.pli", dir.path() + "/hook.pli");
        const QString out2 = dir.path() + "/out/two_ib.tnz";
        const auto r2 = run(cli, {"inbetween", dir.path() + "/two.tnz", "--column", "2", "-o", out2});
        QVERIFY2(r2.exitCode == 0, qPrintable(r2.err));
        const toonalgo::TnzScene two = toonalgo::readTnz(toonalgo::readFile(out2.toStdString()));
        const toonalgo::TnzScene before2 = toonalgo::readTnz(toonalgo::readFile((dir.path() + "/two.tnz").toStdString()));
        QCOMPARE(two.exposure(1), before2.exposure(1));
        const std::vector<toonalgo::TnzExposure> hook = two.exposure(2);
        const std::vector<toonalgo::TnzExposure> expect = {{2, 1}, {2, 11}, {2, 5}, {2, 12}, {2, 13}, {2, 10}};
        QCOMPARE(hook, expect);
        QCOMPARE(two.frameCount, 8);
        QCOMPARE(two.level(2)->path, std::string("$scenefolder/hook_inbetweened.pli"));
        QCOMPARE(two.level(1)->path, std::string("$scenefolder/ant.pli"));
        const toonalgo::PliLevel hookLevel = toonalgo::readPli(toonalgo::readFile((dir.path() + "/out/hook_inbetweened.pli").toStdString()));
        QCOMPARE(hookLevel.frames.back().number, 13);
    }

    void inbetweenKeepsLetteredDrawings()
    {
        // OpenToonz writes a lettered drawing ("0004a") as one cell per row and gives a run's letter to
        // its first row only (TXshLevelColumn::saveData/loadData). The level gets a drawing 4a (a copy
        // of drawing 7) beside drawing 4; the scene holds 1 for three rows, then 4a for three.
        QTemporaryDir dir;
        const QString scenes = data + "/opentoonz/scenes";
        toonalgo::PliLevel ant = toonalgo::readPli(toonalgo::readFile((scenes + "/ant.pli").toStdString()));
        toonalgo::PliFrame lettered;
        for (const toonalgo::PliFrame& f : ant.frames)
            if (f.number == 7 && f.suffix.empty()) lettered = f;
        QVERIFY(lettered.number == 7);
        lettered.number = 4;
        lettered.suffix = "a";
        ant.frames.insert(ant.frames.begin() + 4, lettered);
        toonalgo::writeFileAtomically((dir.path() + "/ant.pli").toStdString(), toonalgo::writePli(ant));
        const std::string holds = toonalgo::readFile((scenes + "/ant_holds.tnz").toStdString());
        const std::string oneCell = "          <cell>\n            3 3 <level id='1'/>0004 0 \n          </cell>\n";
        const size_t at = holds.find(oneCell);
        QVERIFY(at != std::string::npos);
        std::string threeCells;
        for (int row = 3; row < 6; ++row)
            threeCells += "          <cell>\n            " + std::to_string(row) + " 1 <level id='1'/>0004a 0 \n          </cell>\n";
        std::string letteredScene = holds, sevenScene = holds;
        letteredScene.replace(at, oneCell.size(), threeCells);
        sevenScene.replace(at, oneCell.size(), "          <cell>\n            3 3 <level id='1'/>0007 0 \n          </cell>\n");
        toonalgo::writeFileAtomically((dir.path() + "/lettered.tnz").toStdString(), letteredScene);
        toonalgo::writeFileAtomically((dir.path() + "/seven.tnz").toStdString(), sevenScene);
        const std::vector<toonalgo::TnzExposure> in = toonalgo::readTnz(letteredScene).exposure(1);
        QCOMPARE(in[3], (toonalgo::TnzExposure{1, 4, "a"}));
        QCOMPARE(in[5], (toonalgo::TnzExposure{1, 4, "a"}));

        const QString out = dir.path() + "/out/lettered_ib.tnz", outSeven = dir.path() + "/seven_out/seven_ib.tnz";
        const auto r = run(cli, {"inbetween", dir.path() + "/lettered.tnz", "--column", "1", "-o", out});
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        QCOMPARE(run(cli, {"inbetween", dir.path() + "/seven.tnz", "--column", "1", "-o", outSeven}).exitCode, 0);
        const std::string written = toonalgo::readFile(out.toStdString());
        const std::vector<toonalgo::TnzExposure> rows = toonalgo::readTnz(written).exposure(1);
        const int next = 8;  // the level's frames are 1–7 and 4a: the inbetweens are 8 and 9
        const std::vector<toonalgo::TnzExposure> expect = {{1, 1}, {1, next}, {1, next + 1}, {1, 4, "a"}, {1, 4, "a"}, {1, 4, "a"}};
        QCOMPARE(rows, expect);
        QVERIFY(written.find(threeCells) != std::string::npos);  // the letter kept, one cell per row as OpenToonz writes it
        // The inbetweens go towards drawing 4a, not 4: the same points as towards drawing 7 itself.
        const toonalgo::PliLevel a = toonalgo::readPli(toonalgo::readFile((dir.path() + "/out/ant_inbetweened.pli").toStdString()));
        const toonalgo::PliLevel b = toonalgo::readPli(toonalgo::readFile((dir.path() + "/seven_out/ant_inbetweened.pli").toStdString()));
        auto frame = [](const toonalgo::PliLevel& l, int number) -> const toonalgo::PliFrame* {
            for (const toonalgo::PliFrame& f : l.frames)
                if (f.number == number && f.suffix.empty()) return &f;
            return nullptr;
        };
        for (int n : {next, next + 1}) {
            const toonalgo::PliFrame *fa = frame(a, n), *fb = frame(b, n);
            QVERIFY(fa && fb);
            QCOMPARE(fa->drawing.strokeCount(), fb->drawing.strokeCount());
            for (int s = 0; s < fa->drawing.strokeCount(); ++s) {
                const toonalgo::Polyline& pa = fa->drawing.stroke(s).points;
                const toonalgo::Polyline& pb = fb->drawing.stroke(s).points;
                QCOMPARE(pa.size(), pb.size());
                for (size_t k = 0; k < pa.size(); ++k) QVERIFY(pa[k] == pb[k]);
            }
        }
        // A letter OpenToonz never accepts is refused with one line.
        std::string bad = letteredScene;
        bad.replace(bad.find("0004a"), 5, "0004.x");
        toonalgo::writeFileAtomically((dir.path() + "/bad.tnz").toStdString(), bad);
        const auto rb = run(cli, {"inbetween", dir.path() + "/bad.tnz", "--column", "1", "-o", dir.path() + "/bad_out.tnz"});
        QCOMPARE(rb.exitCode, 1);
        QVERIFY2(rb.err.contains("invalid letter"), qPrintable(rb.err));
    }

    void vectorizeCommand()
    {
        QTemporaryDir dir;
        // A T drawn at 6 px, rendered to PNG, vectorized back: three strokes meeting at one junction.
        {
            const StrokeGraph t = toonalgo::graphFromStrokes({toonalgo::test::makeStroke({toonalgo::Vec2(20, 30.5), toonalgo::Vec2(180, 30.5)}, 6),
                                                              toonalgo::test::makeStroke({toonalgo::Vec2(100.5, 30.5), toonalgo::Vec2(100.5, 130)}, 6)},
                                                             200, 160, 1e-9);
            toonalgo::saveGraph((dir.path() + "/t.json").toStdString(), t);
        }
        QCOMPARE(run(cli, {"render", dir.path() + "/t.json", "-o", dir.path() + "/t.png"}).exitCode, 0);
        const auto r = run(cli, {"vectorize", dir.path() + "/t.png", "-o", dir.path() + "/v.json", "--preview", dir.path() + "/p.png", "--stats", dir.path() + "/s.json"});
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        const StrokeGraph v = toonalgo::loadGraph((dir.path() + "/v.json").toStdString());
        QCOMPARE(v.strokeCount(), 3);
        QVERIFY(QFile::exists(dir.path() + "/p.png"));
        // Into an OpenToonz level, and as frame 2 of it.
        QCOMPARE(run(cli, {"vectorize", dir.path() + "/t.png", "-o", dir.path() + "/v.pli"}).exitCode, 0);
        QCOMPARE(run(cli, {"vectorize", dir.path() + "/t.png", "-o", dir.path() + "/v.pli", "--frame", "2"}).exitCode, 0);
        QCOMPARE(toonalgo::readPli(toonalgo::readFile((dir.path() + "/v.pli").toStdString())).frames.size(), size_t(2));
        QCOMPARE(run(cli, {"vectorize", data + "/bad/empty.json", "-o", dir.path() + "/x.json"}).exitCode, 1);
        // The junction listing, and an edit that joins the stem to the arm of its first sharp option.
        QCOMPARE(run(cli, {"vectorize", dir.path() + "/t.png", "-o", dir.path() + "/v2.json", "--junctions", dir.path() + "/j.json"}).exitCode, 0);
        QFile list(dir.path() + "/j.json");
        QVERIFY(list.open(QIODevice::ReadOnly));
        const QJsonObject junctions = QJsonDocument::fromJson(list.readAll()).object();
        QCOMPARE(junctions["format"].toString(), QString("toonalgo-junctions"));
        const QJsonArray entries = junctions["junctions"].toArray()[0].toObject()["entries"].toArray();
        QCOMPARE(entries.size(), 3);
        int stem = -1;
        for (int k = 0; k < 3; ++k)
            if (entries[k].toObject()["prolonged"].toBool()) stem = k;
        QVERIFY(stem >= 0);
        QFile edits(dir.path() + "/edits.json");
        QVERIFY(edits.open(QIODevice::WriteOnly));
        edits.write(QString("{\"edits\": [{\"junction\": 0, \"entry\": %1, \"option\": 1}]}").arg(stem).toUtf8());
        edits.close();
        const auto e = run(cli, {"vectorize", dir.path() + "/t.png", "-o", dir.path() + "/v3.json", "--edits", dir.path() + "/edits.json"});
        QVERIFY2(e.exitCode == 0, qPrintable(e.err));
        QCOMPARE(toonalgo::loadGraph((dir.path() + "/v3.json").toStdString()).strokeCount(), 3);  // bar + stem-into-arm + arm
        QVERIFY(toonalgo::loadGraph((dir.path() + "/v3.json").toStdString()).stroke(0).points != v.stroke(0).points ||
                toonalgo::loadGraph((dir.path() + "/v3.json").toStdString()).stroke(1).points != v.stroke(1).points);
        QVERIFY(edits.open(QIODevice::WriteOnly | QIODevice::Truncate));
        edits.write("{\"edits\": [{\"junction\": 0, \"entry\": 0, \"option\": 99}]}");
        edits.close();
        const auto bad = run(cli, {"vectorize", dir.path() + "/t.png", "-o", dir.path() + "/v4.json", "--edits", dir.path() + "/edits.json"});
        QCOMPARE(bad.exitCode, 1);
        QVERIFY(bad.err.contains("has options 0.."));
        QCOMPARE(run(cli, {"vectorize", dir.path() + "/t.png", "-o", dir.path() + "/v5.json", "--supersample", "3"}).exitCode, 1);
        QCOMPARE(run(cli, {"vectorize", dir.path() + "/t.png", "-o", dir.path() + "/v5.json", "--base", "--supersample", "2"}).exitCode, 0);
    }

    void kritaDocumentWorkflows()
    {
        // vectorize: the Ink paint layer of a Krita-saved document becomes a new vector layer; segment: a
        // sketch layer and a scribble layer give one vector layer per label (plus area masks) in a group.
        QTemporaryDir dir;

        const QString tee = data + "/krita/tee.kra";
        const auto v = run(cli, {"vectorize", tee, "--layer", "Ink", "-o", dir.path() + "/v.kra"});
        QVERIFY2(v.exitCode == 0, qPrintable(v.err));
        const toonalgo::KraDocument vd = toonalgo::KraDocument::read((dir.path() + "/v.kra").toStdString());
        QCOMPARE(vd.vectorLayer("Ink centerlines").strokeCount(), 3);
        QCOMPARE(vd.layers().size(), size_t(4));
        // The same T in a 16-bit document Krita saved: the same three centerlines.
        const auto v16 = run(cli, {"vectorize", data + "/krita/tee16.kra", "--layer", "Ink", "-o", dir.path() + "/v16.kra"});
        QVERIFY2(v16.exitCode == 0, qPrintable(v16.err));
        QCOMPARE(toonalgo::KraDocument::read((dir.path() + "/v16.kra").toStdString()).vectorLayer("Ink centerlines").strokeCount(), 3);
        QCOMPARE(run(cli, {"vectorize", tee, "--layer", "Ink", "-o", tee}).exitCode, 1);  // never onto its input
        // … unless asked: --in-place adds the layer to the document and keeps the old one as .kra.bak.
        QVERIFY(QFile::copy(tee, dir.path() + "/mine.kra"));
        QFile::setPermissions(dir.path() + "/mine.kra", QFile::ReadOwner | QFile::WriteOwner);
        QCOMPARE(run(cli, {"vectorize", dir.path() + "/mine.kra", "--layer", "Ink", "--in-place"}).exitCode, 0);
        QCOMPARE(toonalgo::KraDocument::read((dir.path() + "/mine.kra").toStdString()).vectorLayer("Ink centerlines").strokeCount(), 3);
        QCOMPARE(toonalgo::KraDocument::read((dir.path() + "/mine.kra.bak").toStdString()).layers().size(), size_t(3));
        {
            toonalgo::KraDocument doc = toonalgo::KraDocument::read(tee.toStdString());
            const toonalgo::test::LabelledSketch scene = toonalgo::test::labelledSketch();
            doc.addVectorLayer("Pencil", scene.sketch);
            doc.addVectorLayer("Scribbles", scene.scribbles);
            doc.write((dir.path() + "/in.kra").toStdString());
        }
        const auto s = run(cli, {"segment", dir.path() + "/in.kra", "--layer", "Pencil", "--scribbles-layer", "Scribbles", "--masks", "x", "-o", dir.path() + "/s.kra"});
        QVERIFY2(s.exitCode == 0, qPrintable(s.err));
        const toonalgo::KraDocument sd = toonalgo::KraDocument::read((dir.path() + "/s.kra").toStdString());
        QCOMPARE(sd.layer("Pencil labels").nodeType, std::string("grouplayer"));
        const toonalgo::StrokeGraph left = sd.vectorLayer("Pencil labels/red"), right = sd.vectorLayer("Pencil labels/blue");
        QCOMPARE(left.strokeCount(), 4);
        QCOMPARE(right.strokeCount(), 4);
        for (const toonalgo::Stroke& st : left.strokes()) QVERIFY(st.points[0].x() < 100);
        QCOMPARE(sd.vectorLayer("Pencil").strokeCount(), 8);  // the original is kept
        QCOMPARE(sd.layer("Pencil labels/red area").nodeType, std::string("paintlayer"));
        const auto bad = run(cli, {"segment", dir.path() + "/in.kra", "--layer", "Pencil", "-o", dir.path() + "/t.kra"});
        QCOMPARE(bad.exitCode, 2);
        QVERIFY(bad.err.contains("--scribbles-layer"));
    }

    void kritaAnimationWorkflows()
    {
        // anim.kra (saved by Krita): keys at 0 and 4, a dash moving from x 60–100 to 100–140.
        QTemporaryDir dir;
        const QString anim = data + "/krita/anim.kra";
        const auto r = run(cli, {"inbetween", anim, "--layer", "Paint Layer 1", "-o", dir.path() + "/ib.kra"});
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        const toonalgo::KraDocument ib = toonalgo::KraDocument::read((dir.path() + "/ib.kra").toStdString());
        const std::map<int, cv::Mat> frames = ib.paintLayerFrames("Paint Layer 1 inbetweens");
        QCOMPARE(frames.size(), size_t(5));
        for (const auto& [t, m] : frames) {
            const auto [cx, n] = toonalgo::test::inkCentroid(m);
            QVERIFY(n > 100);
            QVERIFY2(std::abs(cx - (80 + 10 * t)) < 2.0, qPrintable(QString("t %1: centroid %2").arg(t).arg(cx)));  // the dash moves evenly
        }
        QCOMPARE(ib.paintLayerFrames("Paint Layer 1").size(), size_t(2));  // the source layer is kept
        // Denoise at level 0 keeps every frame exactly; the result is a new animated layer.
        const auto d = run(cli, {"denoise", anim, "--layer", "Paint Layer 1", "--level", "0", "-o", dir.path() + "/dn.kra"});
        QVERIFY2(d.exitCode == 0, qPrintable(d.err));
        const toonalgo::KraDocument dn = toonalgo::KraDocument::read((dir.path() + "/dn.kra").toStdString());
        const std::map<int, cv::Mat> in = dn.paintLayerFrames("Paint Layer 1"), calm = dn.paintLayerFrames("Paint Layer 1 denoised");
        QCOMPARE(calm.size(), size_t(2));
        for (const auto& [t, m] : in) QCOMPARE(cv::countNonZero(calm.at(t).reshape(1) != m.reshape(1)), 0);
        QCOMPARE(run(cli, {"inbetween", anim, "--layer", "Paint Layer 1", "--keys", "0,3", "-o", dir.path() + "/x.kra"}).exitCode, 1);  // no key at 3
        QCOMPARE(run(cli, {"inbetween", anim, "-o", dir.path() + "/x.kra"}).exitCode, 2);  // --layer missing
    }

    void demoWritesItsReport()
    {
        QTemporaryDir dir;
        const auto r = run(cli, {"demo", "-o", dir.path() + "/demo"});
        QCOMPARE(r.exitCode, 0);
        QVERIFY(r.out.contains("index.html"));
        QFile html(dir.path() + "/demo/index.html");
        QVERIFY(html.open(QIODevice::ReadOnly));
        const QString page = QString::fromUtf8(html.readAll());
        // Every picture the page shows exists.
        QRegularExpression img("src=\"([^\"]+)\"");
        int images = 0;
        for (auto it = img.globalMatch(page); it.hasNext(); ++images) QVERIFY(QFile::exists(dir.path() + "/demo/" + it.next().captured(1)));
        QVERIFY(images >= 10);
        // The finger edit: the edited hand differs from the drawing only around the index finger, whose
        // grain (dark pixels) survives the edit.
        QVERIFY(page.contains("finger edit"));
        const cv::Mat before = cv::imread((dir.path() + "/demo/hand.png").toStdString(), cv::IMREAD_GRAYSCALE);
        const cv::Mat after = cv::imread((dir.path() + "/demo/hand.edited.png").toStdString(), cv::IMREAD_GRAYSCALE);
        QVERIFY(!before.empty() && before.size() == after.size());
        const cv::Rect otherFingers(0, 0, 140, 260);
        QVERIFY(cv::norm(before(otherFingers), after(otherFingers), cv::NORM_INF) < 40);
        QVERIFY(cv::norm(before, after, cv::NORM_INF) > 100);
        const int darkBefore = cv::countNonZero(before < 100), darkAfter = cv::countNonZero(after < 100);
        QVERIFY2(std::abs(darkAfter - darkBefore) < 0.1 * darkBefore, qPrintable(QString("%1 → %2 dark pixels").arg(darkBefore).arg(darkAfter)));
    }

    void readmeOpensWithTheTwoCommands()
    {
        QFile readme(QStringLiteral(TOONALGO_SOURCE_DIR) + "/README.md");
        QVERIFY(readme.open(QIODevice::ReadOnly));
        const QString text = QString::fromUtf8(readme.readAll());
        QRegularExpression block("```(?:sh|bash)?\\n(.*?)```", QRegularExpression::DotMatchesEverythingOption);
        const auto m = block.match(text);
        QVERIFY(m.hasMatch());
        const QStringList cmds = m.captured(1).trimmed().split('\n');
        QCOMPARE(cmds.size(), 2);
        QVERIFY(cmds[0].contains("scripts/demo.sh") && cmds[1].contains("scripts/test.sh"));
        QVERIFY(QFileInfo(QStringLiteral(TOONALGO_SOURCE_DIR) + "/scripts/demo.sh").isFile());
        QFile ci(QStringLiteral(TOONALGO_SOURCE_DIR) + "/.ci/run");
        QVERIFY(ci.open(QIODevice::ReadOnly));
        QVERIFY(QString::fromUtf8(ci.readAll()).contains("scripts/test.sh"));
    }
};

QTEST_GUILESS_MAIN(TestCli)
#include "test_cli.moc"
