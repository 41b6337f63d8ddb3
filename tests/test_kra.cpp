// Krita documents without Krita (issue 8): reading a document Krita 5.1.5 saved (tests/data/krita,
// made by make_tee.py), adding layers, writing, and — where Krita is installed — Krita reopening ours.
#include "test_support.h"

#include "toonalgo/core/error.h"
#include "toonalgo/io/graph_file.h"
#include "toonalgo/krita/kra.h"
#include "toonalgo/vectorize/vectorize.h"

#include <QDir>
#include <QFile>
#include <QProcessEnvironment>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>

#include <opencv2/imgproc.hpp>

using namespace toonalgo;

namespace {

const std::string kTee = std::string(TOONALGO_TEST_DATA) + "/krita/tee.kra";

int darkPixels(const cv::Mat& bgra)
{
    int n = 0;
    for (int y = 0; y < bgra.rows; ++y)
        for (int x = 0; x < bgra.cols; ++x) {
            const cv::Vec4b p = bgra.at<cv::Vec4b>(y, x);
            n += p[3] == 255 && p[0] == 0 && p[1] == 0 && p[2] == 0;
        }
    return n;
}

}  // namespace

class TestKra : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void readsTheDocumentKritaSaved()
    {
        const KraDocument doc = KraDocument::read(kTee);
        QCOMPARE(doc.width(), 200);
        QCOMPARE(doc.height(), 160);
        QCOMPARE(doc.dpi(), 300.0);
        const std::vector<KraLayer> layers = doc.layers();
        QCOMPARE(layers.size(), size_t(3));
        QCOMPARE(layers[0].name, std::string("Sketch"));  // top of the stack first
        QCOMPARE(layers[0].nodeType, std::string("shapelayer"));
        QCOMPARE(layers[1].nodeType, std::string("paintlayer"));
        // make_tee.py paints a T: a bar 5 × 160 px and a stem 5 × 100 px sharing 3 × 5 px, black on white.
        const cv::Mat ink = doc.paintLayer("Ink");
        QCOMPARE(darkPixels(ink), 5 * 160 + 5 * 100 - 15);
        QCOMPARE(ink.at<cv::Vec4b>(60, 50), cv::Vec4b(255, 255, 255, 255));
        QCOMPARE(doc.vectorLayer("Sketch").strokeCount(), 0);  // Krita saved it empty
    }

    void readsSixteenBitLayersKritaSaved()
    {
        // make_tee.py with U16: the same T in a 16-bit RGBA document, plus a 10 × 10 grey square of 0x8080.
        const KraDocument doc = KraDocument::read(std::string(TOONALGO_TEST_DATA) + "/krita/tee16.kra");
        QCOMPARE(doc.layer("Ink").colorSpace, std::string("RGBA16"));
        const cv::Mat ink = doc.paintLayer("Ink");
        QCOMPARE(ink.type(), CV_8UC4);
        QCOMPARE(darkPixels(ink), 5 * 160 + 5 * 100 - 15);
        QCOMPARE(ink.at<cv::Vec4b>(60, 50), cv::Vec4b(255, 255, 255, 255));
        QCOMPARE(ink.at<cv::Vec4b>(105, 155), cv::Vec4b(128, 128, 128, 255));  // 0x8080 / 257 = 128
        QCOMPARE(doc.paintLayerFrames("Ink").size(), size_t(1));
        // Other colour spaces: a clear error naming the layer and the space.
        try {
            cv::Mat bad = decodeKraTiles("VERSION 2\nTILEWIDTH 64\nTILEHEIGHT 64\nPIXELSIZE 16\nDATA 0\n", 16, 4, 4, 0, 0);
            QFAIL("no error");
        } catch (const Error& e) {
            QVERIFY(std::string(e.what()).find("only 8- and 16-bit RGBA") != std::string::npos);
        }
        QVERIFY_THROWS_EXCEPTION(Error, decodeKraTiles("VERSION 2\nTILEWIDTH 64\nTILEHEIGHT 64\nPIXELSIZE 8\nDATA 0\n", 4, 4, 4, 0, 0));
    }

    void badInputGivesOneLineErrors()
    {
        QVERIFY_THROWS_EXCEPTION(Error, KraDocument::fromBytes("not a zip", "x.kra"));
        const KraDocument doc = KraDocument::read(kTee);
        try {
            doc.paintLayer("Nope");
            QFAIL("no error");
        } catch (const Error& e) {
            QVERIFY(std::string(e.what()).find("layers: Sketch (shapelayer), Ink (paintlayer)") != std::string::npos);
        }
        QVERIFY_THROWS_EXCEPTION(Error, doc.paintLayer("Sketch"));
        QVERIFY_THROWS_EXCEPTION(Error, lzfDecompress(std::string("\x05" "ab", 3), 6));
    }

    void addedLayersRoundTripAndKeepTheRest()
    {
        KraDocument doc = KraDocument::read(kTee);
        const std::map<std::string, std::string> before = doc.entries();
        const VectorizeResult v = vectorizeImage(lineArtOnWhite(doc.paintLayer("Ink")));
        QCOMPARE(v.graph.strokeCount(), 3);
        QCOMPARE(doc.addVectorLayer("Ink", v.graph, "Ink vectorized"), std::string("Ink 2"));  // names stay unique
        cv::Mat mask(doc.height(), doc.width(), CV_8UC4, cv::Scalar(0, 0, 0, 0));
        cv::rectangle(mask, cv::Rect(10, 100, 70, 40), cv::Scalar(0, 0, 255, 255), cv::FILLED);
        doc.addPaintLayer("Mask", mask, "Ink vectorized");
        const KraDocument back = KraDocument::fromBytes(doc.toBytes());
        // Krita's own entries are untouched, except maindoc.xml.
        for (const auto& [name, bytes] : before)
            if (name != "maindoc.xml") QVERIFY2(back.entries().at(name) == bytes, name.c_str());
        QCOMPARE(back.layer("Ink vectorized").nodeType, std::string("grouplayer"));
        QCOMPARE(back.layer("Ink vectorized/Ink 2").nodeType, std::string("shapelayer"));
        const StrokeGraph g = back.vectorLayer("Ink 2");
        QCOMPARE(g.strokeCount(), 3);
        for (int i = 0; i < 3; ++i)  // points survive the trip through points (pt) within 1e-3 px
            for (int k = 0; k < g.stroke(i).size(); k += 7)
                QVERIFY((g.stroke(i).points[k] - v.graph.stroke(i).points[k]).norm() < 2e-3);
        const cv::Mat m = back.paintLayer("Mask");
        QCOMPARE(cv::countNonZero(m.reshape(1) != mask.reshape(1)), 0);
        QCOMPARE(back.paintLayer("Ink").at<cv::Vec4b>(30, 50), cv::Vec4b(0, 0, 0, 255));
        QVERIFY(back.entries().count("mimetype"));
    }

    void readsTheAnimationKritaSaved()
    {
        // anim.kra: keys at 0 and 4 (frame files layer2 and layer2.f3, as Krita names them), a dash moving right by 40 px.
        const KraDocument doc = KraDocument::read(std::string(TOONALGO_TEST_DATA) + "/krita/anim.kra");
        const std::map<int, cv::Mat> frames = doc.paintLayerFrames("Paint Layer 1");
        QCOMPARE(frames.size(), size_t(2));
        QVERIFY(frames.count(0) && frames.count(4));
        for (const auto& [t, m] : frames) {
            const auto [cx, n] = toonalgo::test::inkCentroid(m);
            QVERIFY(n > 150);
            QVERIFY2(std::abs(cx - (t == 0 ? 80 : 120)) < 1.5, qPrintable(QString::number(cx)));
        }
    }

    void animatedLayersRoundTrip()
    {
        KraDocument doc = KraDocument::read(kTee);
        std::map<int, cv::Mat> frames;
        for (int t : {0, 3, 6}) {
            cv::Mat m(doc.height(), doc.width(), CV_8UC4, cv::Scalar(0, 0, 0, 0));
            cv::circle(m, cv::Point(40 + 20 * t, 80), 10, cv::Scalar(0, 0, 0, 255), cv::FILLED);
            frames[t] = m;
        }
        doc.addAnimatedPaintLayer("Anim", frames);
        const KraDocument back = KraDocument::fromBytes(doc.toBytes());
        const std::map<int, cv::Mat> read = back.paintLayerFrames("Anim");
        QCOMPARE(read.size(), size_t(3));
        for (const auto& [t, m] : frames) QCOMPARE(cv::countNonZero(read.at(t).reshape(1) != m.reshape(1)), 0);
        QCOMPARE(back.paintLayerFrames("Ink").size(), size_t(1));  // a still layer: one frame at 0
    }

    void kritaOpensWhatWeWrite()
    {
        // Real Krita: reopen a document we wrote and list its layers and shapes (kritarunner, headless).
        const QString runner = QStandardPaths::findExecutable("kritarunner");
        if (runner.isEmpty()) QSKIP("Krita is not installed (apt-get install krita python3-pyqt5); .ci/run installs it");
        QTemporaryDir dir;
        KraDocument doc = KraDocument::read(kTee);
        const VectorizeResult v = vectorizeImage(lineArtOnWhite(doc.paintLayer("Ink")));
        doc.addVectorLayer("Centerlines", v.graph);
        std::map<int, cv::Mat> frames;
        for (int t : {0, 4}) frames[t] = test::dashFrame(doc.width(), doc.height(), 20 + 10 * t, 60, 30, 8);
        doc.addAnimatedPaintLayer("Anim", frames);
        doc.write((dir.path() + "/ours.kra").toStdString());
        QFile script(dir.path() + "/toonalgo_inspect.py");
        QVERIFY(script.open(QIODevice::WriteOnly));
        script.write("import os, sys\nfrom krita import Krita\n"
                     "def main(args):\n"
                     "    status = 1\n"
                     "    try:\n"
                     "        doc = Krita.instance().openDocument(args[0])\n"
                     "        layers = {n.name(): n for n in doc.rootNode().childNodes()}\n"
                     "        shapes = layers['Centerlines'].shapes()\n"
                     "        anim = layers['Anim']\n"
                     "        keys = [t for t in range(0, 10) if anim.hasKeyframeAtTime(t)]\n"
                     "        px = bytes(anim.pixelDataAtTime(0, 0, doc.width(), doc.height(), 4))\n"
                     "        ink = sum(1 for i in range(3, len(px), 4) if px[i] == 255)\n"
                     "        open(args[1], 'w').write('%d %s %d %s %d\\n' % (len(shapes), layers['Centerlines'].type(), doc.width(), keys, ink))\n"
                     "        status = 0\n"
                     "    except Exception as e:\n"
                     "        open(args[1], 'w').write('error %r\\n' % e)\n"
                     "    os._exit(status)\n");
        script.close();
        QProcess p;
        QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
        for (const char* k : {"HOME", "XDG_CONFIG_HOME", "XDG_DATA_HOME", "XDG_CACHE_HOME", "TMPDIR", "XDG_RUNTIME_DIR"}) {
            QDir().mkpath(dir.path() + "/env/" + k);
            env.insert(k, dir.path() + "/env/" + k);
        }
        env.insert("QT_QPA_PLATFORM", "offscreen");
        env.insert("PYTHONPATH", dir.path());
        p.setProcessEnvironment(env);
        // Krita talks a lot: into a file, or a full pipe would block it.
        p.setStandardOutputFile(dir.path() + "/krita.log");
        p.setStandardErrorFile(dir.path() + "/krita.log", QIODevice::Append);
        p.start(runner, {"-s", "toonalgo_inspect", "-f", "main", dir.path() + "/ours.kra", dir.path() + "/result.txt"});
        QVERIFY(p.waitForFinished(180000));
        QFile result(dir.path() + "/result.txt");
        QFile log(dir.path() + "/krita.log");
        log.open(QIODevice::ReadOnly);
        QVERIFY2(result.open(QIODevice::ReadOnly), qPrintable(QString::fromUtf8(log.readAll().right(2000))));
        const QString line = QString::fromUtf8(result.readAll()).trimmed();
        QCOMPARE(p.exitCode(), 0);
        QCOMPARE(line, QString("3 vectorlayer 200 [0, 4] %1").arg(30 * 8));  // our keyframes, the t = 4 pixels
        // (Krita's own animated saves are read in readsTheAnimationKritaSaved: a headless saveAs of an
        // animated document can block in kritarunner.)
    }
};

QTEST_GUILESS_MAIN(TestKra)
#include "test_kra.moc"
