// Real Krita 5 under Xvfb for the plugin's integration tests: the plugin installed into a private HOME
// with krita_plugin/install.sh (exactly as a user would), Krita started with a self-test job in an
// environment variable, its result JSON read back. Krita and its Xvfb run in a session of their own so
// a timeout kills all of them; one retry on another display when Krita gave no result at all (xvfb-run
// can race another X server starting at the same moment).
#pragma once

#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QStandardPaths>
#include <QTemporaryDir>

#include <csignal>
#include <sys/types.h>

namespace toonalgo::test {

struct KritaRun {
    QString skip;     // why the test cannot run here (no Krita, Xvfb or module), else empty
    QString failure;  // what went wrong, else empty
    QJsonObject result;
};

// The environment of a private Krita with the plugin installed, under `dir`; `skip`/`failure` set when
// it cannot be made.
inline KritaRun installKritaPlugin(const QString& dir, const QString& module, const QString& sourceDir, QProcessEnvironment& env)
{
    KritaRun run;
    if (QStandardPaths::findExecutable("krita").isEmpty() || QStandardPaths::findExecutable("xvfb-run").isEmpty())
        run.skip = "needs krita and xvfb-run (apt-get install krita python3-pyqt5 xvfb xauth)";
    else if (module.isEmpty() || !QFile::exists(module))
        run.skip = "the toonalgo Python module was not built (python3-dev, pybind11-dev)";
    if (!run.skip.isEmpty()) return run;
    env = QProcessEnvironment::systemEnvironment();
    for (const char* k : {"HOME", "XDG_CONFIG_HOME", "XDG_DATA_HOME", "XDG_CACHE_HOME", "TMPDIR", "XDG_RUNTIME_DIR"}) {
        QDir().mkpath(dir + "/env/" + k);
        env.insert(k, dir + "/env/" + k);
    }
    QProcess install;
    install.setProcessEnvironment(env);
    install.start("bash", {sourceDir + "/krita_plugin/install.sh", "--module", module});
    if (!install.waitForFinished(60000) || install.exitCode() != 0) run.failure = "install.sh failed: " + QString::fromUtf8(install.readAllStandardError());
    QFile display(dir + "/env/XDG_CONFIG_HOME/kritadisplayrc");  // the OpenGL canvas crashes under Xvfb
    if (!display.open(QIODevice::WriteOnly)) run.failure = "cannot write kritadisplayrc";
    display.write("[General]\nOpenGLRenderer=none\n");
    return run;
}

// Runs Krita until the self-test writes `resultPath` and exits (at most `timeoutMs`); Krita's output
// goes to `log`, the plugin's progress to `trace`.
inline KritaRun runKrita(QProcessEnvironment env, const QString& resultPath, const QString& log, const QString& trace, int timeoutMs)
{
    KritaRun run;
    env.insert("TOONALGO_KRITA_TRACE", trace);
    env.insert("QT_QPA_PLATFORM", "xcb");
    QProcess k;
    k.setProcessEnvironment(env);
    k.setStandardOutputFile(log);  // a full pipe would block Krita
    k.setStandardErrorFile(log, QIODevice::Append);
    auto readAll = [](const QString& path) {
        QFile f(path);
        f.open(QIODevice::ReadOnly);
        return QString::fromUtf8(f.readAll());
    };
    for (int attempt = 0; attempt < 2; ++attempt) {
        const QString display = QString::number(200 + (QCoreApplication::applicationPid() * 11 + attempt * 17 + 350) % 700);
        k.start("setsid", {"-w", QStandardPaths::findExecutable("xvfb-run"), "-n", display, "-s", "-screen 0 1600x1000x24",
                           QStandardPaths::findExecutable("krita"), "--nosplash"});
        if (!k.waitForStarted()) return run.failure = "setsid/xvfb-run did not start", run;
        if (!k.waitForFinished(timeoutMs)) {
            ::kill(-static_cast<pid_t>(k.processId()), SIGKILL);
            k.waitForFinished(5000);
            run.failure = "Krita did not finish in time; the plugin got to: " + readAll(trace).simplified().right(600);
            return run;
        }
        if (QFile::exists(resultPath)) break;
        qInfo("no result from Krita on :%s after: %s; trying once more", qPrintable(display), qPrintable(readAll(trace).simplified().right(300)));
        QFile::remove(trace);
    }
    QFile rf(resultPath);
    if (!rf.open(QIODevice::ReadOnly)) return run.failure = "no result from the plugin; Krita said: " + readAll(log).right(3000), run;
    run.result = QJsonDocument::fromJson(rf.readAll()).object();
    if (!run.result["ok"].toBool()) run.failure = run.result["error"].toString() + " | trace: " + readAll(trace).simplified().right(600);
    else if (k.exitCode() != 0) run.failure = "Krita exited with " + QString::number(k.exitCode());
    return run;
}

}  // namespace toonalgo::test
