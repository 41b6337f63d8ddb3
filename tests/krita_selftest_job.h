// The plugin's docker self-test (krita_plugin/pykrita/toonalgo_krita/selftest.py) in real Krita, on top
// of krita_run.h: the job (a JSON object: the document, the layers, screenshot paths, …) written to
// `dir`/job.json with its "result" and "trace" paths, TOONALGO_KRITA_SELFTEST pointing at it, Krita run.
// Needs TOONALGO_PYTHON_MODULE, TOONALGO_SOURCE_DIR (tests/CMakeLists.txt).
#pragma once

#include "krita_run.h"

#include <QJsonDocument>
#include <QJsonObject>

namespace toonalgo::test {

// skip: why Krita cannot run here; failure: what went wrong; result: the self-test's result JSON.
inline KritaRun runDockerSelftest(const QString& dir, QJsonObject job, const QString& shots, int timeoutMs = 180000)
{
    QProcessEnvironment env;
    KritaRun run = installKritaPlugin(dir, QStringLiteral(TOONALGO_PYTHON_MODULE), QStringLiteral(TOONALGO_SOURCE_DIR), env);
    if (!run.skip.isEmpty() || !run.failure.isEmpty()) return run;
    QDir().mkpath(shots);
    const QString resultPath = dir + "/result.json", trace = shots + "/trace.txt";
    job["result"] = resultPath;
    job["trace"] = trace;
    QFile::remove(trace);
    QFile jf(dir + "/job.json");
    if (!jf.open(QIODevice::WriteOnly)) return run.failure = "cannot write " + jf.fileName(), run;
    jf.write(QJsonDocument(job).toJson());
    jf.close();
    env.insert("TOONALGO_KRITA_SELFTEST", dir + "/job.json");
    return runKrita(env, resultPath, shots + "/krita.log", trace, timeoutMs);
}

}  // namespace toonalgo::test
