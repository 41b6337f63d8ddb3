// Real Krita 5 under Xvfb for the plugin tests: the plugin installed into a private HOME with
// krita_plugin/install.sh (exactly as a user would), Krita started with the plugin's self-test armed
// (TOONALGO_KRITA_SELFTEST=job.json, krita_plugin/pykrita/toonalgo_krita/selftest.py), its result read.
// Needs TOONALGO_PYTHON_MODULE, TOONALGO_SOURCE_DIR and TOONALGO_BINARY_DIR (tests/CMakeLists.txt).
#pragma once

#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>

#include <csignal>
#include <sys/types.h>

namespace toonalgo::test {

// Empty when Krita, Xvfb or the Python module is missing (the caller skips), else the reason to skip.
inline QString kritaMissing()
{
    if (QStandardPaths::findExecutable("krita").isEmpty() || QStandardPaths::findExecutable("xvfb-run").isEmpty())
        return "needs krita and xvfb-run (apt-get install krita python3-pyqt5 xvfb xauth)";
    const QString module = QStringLiteral(TOONALGO_PYTHON_MODULE);
    if (module.isEmpty() || !QFile::exists(module)) return "the toonalgo Python module was not built (python3-dev, pybind11-dev)";
    return "";
}

// Installs the plugin into `dir`/env, writes `job` (plus "result" and "trace") to `dir`/job.json, runs Krita
// on it and stores the self-test's result in *result. QtTest failures on the way (check
// QTest::currentTestFailed()). Krita's log and trace go to `shots` (krita.log, trace.txt).
inline void runKritaSelftest(const QTemporaryDir& dir, QJsonObject job, const QString& shots, QJsonObject* result)
{
    const QString krita = QStandardPaths::findExecutable("krita"), xvfb = QStandardPaths::findExecutable("xvfb-run");
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    for (const char* k : {"HOME", "XDG_CONFIG_HOME", "XDG_DATA_HOME", "XDG_CACHE_HOME", "TMPDIR", "XDG_RUNTIME_DIR"}) {
        QDir().mkpath(dir.path() + "/env/" + k);
        env.insert(k, dir.path() + "/env/" + k);
    }
    QProcess install;
    install.setProcessEnvironment(env);
    install.start("bash", {QStringLiteral(TOONALGO_SOURCE_DIR) + "/krita_plugin/install.sh", "--module", QStringLiteral(TOONALGO_PYTHON_MODULE)});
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

    QDir().mkpath(shots);
    const QString resultPath = dir.path() + "/result.json", tracePath = shots + "/trace.txt";
    job["result"] = resultPath;
    job["trace"] = tracePath;
    QFile::remove(tracePath);
    QFile jf(dir.path() + "/job.json");
    QVERIFY(jf.open(QIODevice::WriteOnly));
    jf.write(QJsonDocument(job).toJson());
    jf.close();
    env.insert("TOONALGO_KRITA_SELFTEST", dir.path() + "/job.json");
    env.insert("TOONALGO_KRITA_TRACE", tracePath);
    env.insert("QT_QPA_PLATFORM", "xcb");
    // Krita and its Xvfb run in a session of their own, so a timeout kills all of them. xvfb-run -a
    // can race another X server starting at the same moment (a parallel test run): one retry on a
    // different display when Krita could not even connect.
    QProcess k;
    k.setProcessEnvironment(env);
    k.setStandardOutputFile(shots + "/krita.log");  // a full pipe would block Krita; kept for a look
    k.setStandardErrorFile(shots + "/krita.log", QIODevice::Append);
    for (int attempt = 0; attempt < 2; ++attempt) {
        const QString number = QString::number(200 + (QCoreApplication::applicationPid() * 7 + attempt * 13) % 700);
        k.start("setsid", {"-w", xvfb, "-n", number, "-s", "-screen 0 1600x1000x24", krita, "--nosplash"});
        QVERIFY(k.waitForStarted());
        if (!k.waitForFinished(180000)) {
            ::kill(-static_cast<pid_t>(k.processId()), SIGKILL);
            k.waitForFinished(5000);
            QFile trace(tracePath);
            trace.open(QIODevice::ReadOnly);
            QFAIL(qPrintable("Krita did not finish within 3 minutes; the plugin got to: " + QString::fromUtf8(trace.readAll()).simplified()));
        }
        if (QFile::exists(resultPath)) break;
        // No result: Krita could not reach the X server (another one starting on the same display),
        // or crashed; one more try on another display tells a flake from a failure.
        QFile log(shots + "/krita.log");
        log.open(QIODevice::ReadOnly);
        const QList<QByteArray> lines = log.readAll().trimmed().split('\n');
        QFile failedTrace(tracePath);
        failedTrace.open(QIODevice::ReadOnly);
        qInfo("no result from Krita on :%s (%s) after: %s; trying once more", qPrintable(number), lines.isEmpty() ? "" : lines.last().constData(),
              qPrintable(QString::fromUtf8(failedTrace.readAll()).simplified().right(300)));
        failedTrace.close();
        QFile::remove(tracePath);
    }
    QFile rf(resultPath);
    QFile log(shots + "/krita.log");
    log.open(QIODevice::ReadOnly);
    QVERIFY2(rf.open(QIODevice::ReadOnly), qPrintable("no result from the plugin; Krita said: " + QString::fromUtf8(log.readAll().right(3000))));
    *result = QJsonDocument::fromJson(rf.readAll()).object();
    QFile trace(tracePath);
    trace.open(QIODevice::ReadOnly);
    QVERIFY2((*result)["ok"].toBool(), qPrintable((*result)["error"].toString() + (*result)["status"].toString() + " | trace: " + QString::fromUtf8(trace.readAll()).simplified()));
    QCOMPARE(k.exitCode(), 0);
}

}  // namespace toonalgo::test
