// The Krita plugin inside real Krita 5 (issue 8): install it into a private HOME with
// krita_plugin/install.sh, start Krita under Xvfb, let the plugin's self-test drive the docker (Smart
// Scribbles, then Vectorize) on a document, save; reopen the result and check the layers and shapes.
// Skipped when Krita, Xvfb or the Python module is missing; .ci/run installs them.
#include "test_support.h"

#include "toonalgo/krita/kra.h"

#include <QDir>
#include <QFile>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QCoreApplication>
#include <QTest>

#include <csignal>
#include <sys/types.h>


using namespace toonalgo;

class TestKritaPlugin : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void smartScribblesAndVectorizeThroughTheDocker()
    {
        const QString krita = QStandardPaths::findExecutable("krita"), xvfb = QStandardPaths::findExecutable("xvfb-run");
        if (krita.isEmpty() || xvfb.isEmpty()) QSKIP("needs krita and xvfb-run (apt-get install krita python3-pyqt5 xvfb xauth)");
        const QString module = QStringLiteral(TOONALGO_PYTHON_MODULE);
        if (module.isEmpty() || !QFile::exists(module)) QSKIP("the toonalgo Python module was not built (python3-dev, pybind11-dev)");
        QTemporaryDir dir;
        QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
        for (const char* k : {"HOME", "XDG_CONFIG_HOME", "XDG_DATA_HOME", "XDG_CACHE_HOME", "TMPDIR", "XDG_RUNTIME_DIR"}) {
            QDir().mkpath(dir.path() + "/env/" + k);
            env.insert(k, dir.path() + "/env/" + k);
        }
        // Install exactly as a user would.
        QProcess install;
        install.setProcessEnvironment(env);
        install.start("bash", {QStringLiteral(TOONALGO_SOURCE_DIR) + "/krita_plugin/install.sh", "--module", module});
        QVERIFY(install.waitForFinished(60000));
        QVERIFY2(install.exitCode() == 0, install.readAllStandardError().constData());
        const QString data = dir.path() + "/env/XDG_DATA_HOME/krita";
        QVERIFY(QFile::exists(data + "/pykrita/toonalgo_krita/__init__.py"));
        QVERIFY(QFile::exists(data + "/pykrita/toonalgo_krita.desktop"));
        QVERIFY(QFile::exists(data + "/actions/toonalgo_krita.action"));
        QFile rc(dir.path() + "/env/XDG_CONFIG_HOME/kritarc");
        QVERIFY(rc.open(QIODevice::ReadOnly));
        QVERIFY(rc.readAll().contains("[python]\nenable_toonalgo_krita=true"));
        rc.close();
        QFile display(dir.path() + "/env/XDG_CONFIG_HOME/kritadisplayrc");  // the OpenGL canvas crashes under Xvfb
        QVERIFY(display.open(QIODevice::WriteOnly));
        display.write("[General]\nOpenGLRenderer=none\n");
        display.close();

        // The document: Krita's own tee.kra plus a sketch of two groups of strokes and two scribbles.
        KraDocument doc = KraDocument::read(std::string(TOONALGO_TEST_DATA) + "/krita/tee.kra");
        const test::LabelledSketch scene = test::labelledSketch();
        doc.addVectorLayer("Pencil", scene.sketch);
        doc.addVectorLayer("Scribbles", scene.scribbles);
        std::map<int, cv::Mat> keys;  // a 5 px dash moving right by 40 px between keys 0 and 4
        for (int t : {0, 4}) keys[t] = test::dashFrame(doc.width(), doc.height(), 60 + 10 * t, 120, 40, 5);
        doc.addAnimatedPaintLayer("Anim", keys);
        doc.write((dir.path() + "/in.kra").toStdString());

        const QString shots = QStringLiteral(TOONALGO_BINARY_DIR) + "/krita-screenshots";
        QDir().mkpath(shots);
        QJsonObject job{{"document", dir.path() + "/in.kra"}, {"output", dir.path() + "/out.kra"}, {"sketch", "Pencil"}, {"scribbles", "Scribbles"},
                        {"ink", "Ink"}, {"animated", "Anim"}, {"docker_screenshot", shots + "/docker.png"}, {"window_screenshot", shots + "/window.png"},
                        {"result", dir.path() + "/result.json"}, {"trace", shots + "/trace.txt"}};
        QFile::remove(shots + "/trace.txt");
        QFile jf(dir.path() + "/job.json");
        QVERIFY(jf.open(QIODevice::WriteOnly));
        jf.write(QJsonDocument(job).toJson());
        jf.close();
        env.insert("TOONALGO_KRITA_SELFTEST", dir.path() + "/job.json");
        env.insert("TOONALGO_KRITA_TRACE", shots + "/trace.txt");
        env.insert("QT_QPA_PLATFORM", "xcb");
        // Krita and its Xvfb run in a session of their own, so a timeout kills all of them. xvfb-run -a
        // can race another X server starting at the same moment (a parallel test run): one retry on a
        // different display when Krita could not even connect.
        QProcess k;
        k.setProcessEnvironment(env);
        k.setStandardOutputFile(shots + "/krita.log");  // a full pipe would block Krita; kept for a look
        k.setStandardErrorFile(shots + "/krita.log", QIODevice::Append);
        for (int attempt = 0; attempt < 2; ++attempt) {
            const QString display = QString::number(200 + (QCoreApplication::applicationPid() * 7 + attempt * 13) % 700);
            k.start("setsid", {"-w", xvfb, "-n", display, "-s", "-screen 0 1600x1000x24", krita, "--nosplash"});
            QVERIFY(k.waitForStarted());
            if (!k.waitForFinished(180000)) {
                ::kill(-static_cast<pid_t>(k.processId()), SIGKILL);
                k.waitForFinished(5000);
                QFile trace(shots + "/trace.txt");
                trace.open(QIODevice::ReadOnly);
                QFAIL(qPrintable("Krita did not finish within 3 minutes; the plugin got to: " + QString::fromUtf8(trace.readAll()).simplified()));
            }
            if (QFile::exists(dir.path() + "/result.json")) break;
            // No result: Krita could not reach the X server (another one starting on the same display),
            // or crashed; one more try on another display tells a flake from a failure.
            QFile log(shots + "/krita.log");
            log.open(QIODevice::ReadOnly);
            const QList<QByteArray> lines = log.readAll().trimmed().split('\n');
            QFile failedTrace(shots + "/trace.txt");
            failedTrace.open(QIODevice::ReadOnly);
            qInfo("no result from Krita on :%s (%s) after: %s; trying once more", qPrintable(display), lines.isEmpty() ? "" : lines.last().constData(),
                  qPrintable(QString::fromUtf8(failedTrace.readAll()).simplified().right(300)));
            failedTrace.close();
            QFile::remove(shots + "/trace.txt");
        }
        QFile rf(dir.path() + "/result.json");
        QFile log(shots + "/krita.log");
        log.open(QIODevice::ReadOnly);
        QVERIFY2(rf.open(QIODevice::ReadOnly), qPrintable("no result from the plugin; Krita said: " + QString::fromUtf8(log.readAll().right(3000))));
        const QJsonObject result = QJsonDocument::fromJson(rf.readAll()).object();
        QFile trace(shots + "/trace.txt");
        trace.open(QIODevice::ReadOnly);
        QVERIFY2(result["ok"].toBool(), qPrintable(result["error"].toString() + result["status"].toString() + " | trace: " + QString::fromUtf8(trace.readAll()).simplified()));
        QCOMPARE(k.exitCode(), 0);

        // Krita saved it: our reader finds the plugin's layers with the right shapes.
        const KraDocument out = KraDocument::read((dir.path() + "/out.kra").toStdString());
        QCOMPARE(out.layer("Pencil labels").nodeType, std::string("grouplayer"));
        const StrokeGraph left = out.vectorLayer("Pencil labels/red"), right = out.vectorLayer("Pencil labels/blue");
        QCOMPARE(left.strokeCount(), 4);
        QCOMPARE(right.strokeCount(), 4);
        for (const Stroke& s : left.strokes()) QVERIFY(s.points.front().x() < 100);
        QCOMPARE(out.layer("Pencil labels/red area").nodeType, std::string("paintlayer"));
        QCOMPARE(out.vectorLayer("Pencil").strokeCount(), 8);  // the original is untouched
        QCOMPARE(out.vectorLayer("Ink centerlines").strokeCount(), 3);
        QCOMPARE(result["vectorized_strokes"].toInt(), 3);
        // The docker's Inbetween: a new animated layer (made by Krita) with the keys 0, 4 and the three
        // inbetweens between them; the dash moves evenly.
        QCOMPARE(result["inbetweens"].toInt(), 3);
        const std::map<int, cv::Mat> frames = out.paintLayerFrames("Anim inbetweens");
        QCOMPARE(frames.size(), size_t(5));
        for (const auto& [t, m] : frames) {
            const auto [cx, n] = toonalgo::test::inkCentroid(m);
            QVERIFY(n > 100);
            QVERIFY2(std::abs(cx - (80 + 10 * t)) < 2.5, qPrintable(QString("t %1: centroid %2").arg(t).arg(cx)));
        }
        // The docker's Denoise: a new layer over the same times; its last key still sits at the key's place.
        QCOMPARE(result["denoised"].toInt(), 2);
        const std::map<int, cv::Mat> calm = out.paintLayerFrames("Anim denoised");
        QVERIFY(calm.count(0) && calm.count(4));
        for (int t : {0, 4}) {
            const cv::Mat& m = calm.at(t);
            const auto [cx, n] = toonalgo::test::inkCentroid(m);
            QVERIFY(n > 100);
            QVERIFY2(std::abs(cx - (80 + 10 * t)) < 2.5, qPrintable(QString("denoised t %1: centroid %2").arg(t).arg(cx)));
        }
        QVERIFY(QFile::exists(shots + "/docker.png"));
    }
};

QTEST_GUILESS_MAIN(TestKritaPlugin)
#include "test_krita_plugin.moc"
