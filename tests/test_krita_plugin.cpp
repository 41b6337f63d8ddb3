// The Krita plugin inside real Krita 5 (issue 8): install it into a private HOME with
// krita_plugin/install.sh, start Krita under Xvfb, let the plugin's self-test drive the docker (Smart
// Scribbles, then Vectorize) on a document, save; reopen the result and check the layers and shapes.
// Skipped when Krita, Xvfb or the Python module is missing; .ci/run installs them.
#include "krita_selftest_job.h"
#include "test_support.h"

#include "toonalgo/krita/kra.h"

#include <QTemporaryDir>
#include <QTest>

using namespace toonalgo;

class TestKritaPlugin : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void smartScribblesAndVectorizeThroughTheDocker()
    {
        QTemporaryDir dir;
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
        const QJsonObject job{{"document", dir.path() + "/in.kra"}, {"output", dir.path() + "/out.kra"}, {"sketch", "Pencil"}, {"scribbles", "Scribbles"},
                              {"ink", "Ink"}, {"animated", "Anim"}, {"docker_screenshot", shots + "/docker.png"}, {"window_screenshot", shots + "/window.png"}};
        const test::KritaRun run = test::runDockerSelftest(dir.path(), job, shots);
        if (!run.skip.isEmpty()) QSKIP(qPrintable(run.skip));
        QVERIFY2(run.failure.isEmpty(), qPrintable(run.failure));
        const QJsonObject& result = run.result;
        // Installed exactly as a user would: the plugin, its .desktop and .action files, enabled in kritarc.
        const QString data = dir.path() + "/env/XDG_DATA_HOME/krita";
        QVERIFY(QFile::exists(data + "/pykrita/toonalgo_krita/__init__.py"));
        QVERIFY(QFile::exists(data + "/pykrita/toonalgo_krita.desktop"));
        QVERIFY(QFile::exists(data + "/actions/toonalgo_krita.action"));
        QFile rc(dir.path() + "/env/XDG_CONFIG_HOME/kritarc");
        QVERIFY(rc.open(QIODevice::ReadOnly));
        QVERIFY(rc.readAll().contains("[python]\nenable_toonalgo_krita=true"));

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
