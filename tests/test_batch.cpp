// toonalgo batch: plans expand into units of the existing commands; the local back end and a real Slurm
// (scripts/test-slurm.sh starts one) run them, a failed unit is reported with its command line and does
// not stop the others, a re-run skips finished units, outputs never go over inputs.
#include "test_support.h"

#include <opencv2/imgcodecs.hpp>

#include <QCryptographicHash>
#include <QDir>
#include <QDirIterator>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QTest>

using toonalgo::test::ProcessResult;

namespace {

const QString cli = QStringLiteral(TOONALGO_CLI);
const QString samples = QStringLiteral(TOONALGO_SAMPLES);

ProcessResult runLong(const QStringList& args, const QString& cwd = {})
{
    QProcess p;
    if (!cwd.isEmpty()) p.setWorkingDirectory(cwd);
    p.start(cli, args);
    p.waitForFinished(1800 * 1000);
    return {p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1, QString::fromUtf8(p.readAllStandardOutput()),
            QString::fromUtf8(p.readAllStandardError())};
}

void writeText(const QString& path, const QByteArray& text)
{
    QDir().mkpath(QFileInfo(path).absolutePath());
    QFile f(path);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write(text);
}

QJsonObject readJson(const QString& path)
{
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly)) return {};
    return QJsonDocument::fromJson(f.readAll()).object();
}

// Every file under `dir` with its SHA-1: to see that inputs are untouched.
QMap<QString, QByteArray> hashes(const QString& dir)
{
    QMap<QString, QByteArray> out;
    QDirIterator it(dir, QDir::Files, QDirIterator::Subdirectories);
    while (it.hasNext()) {
        const QString p = it.next();
        QFile f(p);
        if (!f.open(QIODevice::ReadOnly)) continue;
        out[p] = QCryptographicHash::hash(f.readAll(), QCryptographicHash::Sha1);
    }
    return out;
}

// A production in a folder: 6 Tabler icons drawn at 2 scales (12 units), each scan vectorized (13: one
// broken scan among them), each vector drawing previewed (13), a contact sheet of all (1, needs every
// vectorization), and one shot of 7 frames denoised (1) — 40 units.
QString makeProduction(const QTemporaryDir& dir)
{
    const QString root = dir.path();
    QDir().mkpath(root + "/svg");
    for (const QString& icon : QDir(samples + "/tabler").entryList({"*.svg"}, QDir::Files))
        QFile::copy(samples + "/tabler/" + icon, root + "/svg/" + icon);
    writeText(root + "/png/broken.png", "this is not a PNG\n");
    // The shot: 7 frames inbetweened between two keys of an arm.
    const auto ib = runLong({"inbetween", samples + "/keys/arm_a.json", samples + "/keys/arm_b.json", "-o", root + "/shots/arm", "--frames", "5"});
    if (ib.exitCode != 0) qWarning("%s", qPrintable(ib.err));
    writeText(root + "/plan.json", "{\"stages\": [\n"
"  {\"name\": \"draw\", \"command\": \"render\", \"inputs\": \"svg/*.svg\", \"output\": \"png/{stem}-{value}.png\",\n"
"   \"values\": [5, 7], \"args\": [\"--scale\", \"{value}\"]},\n"
"  {\"name\": \"vec\", \"command\": \"vectorize\", \"inputs\": \"png/*.png\", \"output\": \"vec/{stem}.svg\", \"after\": \"draw\"},\n"
"  {\"name\": \"preview\", \"command\": \"render\", \"inputs\": \"vec/*.svg\", \"output\": \"preview/{stem}.png\", \"after\": \"vec\"},\n"
"  {\"name\": \"sheet\", \"command\": \"render\", \"inputs\": \"vec/*.svg\", \"each\": \"all\", \"output\": \"sheet.png\",\n"
"   \"args\": [\"--columns\", \"5\"], \"after\": \"vec\"},\n"
"  {\"name\": \"calm\", \"command\": \"denoise\", \"inputs\": \"shots/*\", \"each\": \"folder\", \"files\": \"inbetween_*.json\",\n"
"   \"output\": \"calm/{stem}\", \"args\": [\"--window\", \"3\"]}\n"
"]}\n"
"");
    return root + "/plan.json";
}

int count(const QJsonObject& summary, const char* state) { return summary["counts"].toObject()[state].toInt(); }

// What a run must leave: every output of a done unit in place and readable, no staging folder left.
void checkOutputs(const QString& root, bool withBroken)
{
    for (const QString& icon : QDir(root + "/svg").entryList({"*.svg"}, QDir::Files)) {
        const QString stem = QFileInfo(icon).completeBaseName();
        for (const char* scale : {"5", "7"}) {
            const QString name = stem + "-" + scale;
            const cv::Mat png = cv::imread((root + "/png/" + name + ".png").toStdString(), cv::IMREAD_UNCHANGED);
            QVERIFY2(!png.empty(), qPrintable(name));
            QCOMPARE(png.cols, 24 * QString(scale).toInt());
            QFile svg(root + "/vec/" + name + ".svg");
            QVERIFY2(svg.open(QIODevice::ReadOnly), qPrintable(name));
            QVERIFY(svg.readAll().contains("<path"));
            QVERIFY(!cv::imread((root + "/preview/" + name + ".png").toStdString()).empty());
        }
    }
    QCOMPARE(QFile::exists(root + "/vec/broken.svg"), withBroken);
    QCOMPARE(QFile::exists(root + "/sheet.png"), withBroken);
    QCOMPARE(QDir(root + "/calm/arm").entryList({"*.json"}, QDir::Files).size(), QDir(root + "/shots/arm").entryList({"inbetween_*.json"}, QDir::Files).size());
    QDirIterator it(root, QDir::AllEntries | QDir::Hidden | QDir::NoDotAndDotDot, QDirIterator::Subdirectories);
    while (it.hasNext()) QVERIFY2(!it.next().contains(".toonalgo-tmp-"), qPrintable(it.filePath()));
}

bool slurmAnswers()
{
    QProcess p;
    p.start("sinfo", {"-h", "-o", "%T"});
    return p.waitForFinished(20000) && p.exitStatus() == QProcess::NormalExit && p.exitCode() == 0 &&
           !p.readAllStandardOutput().trimmed().isEmpty();
}

// The run with the broken scan, then the scan repaired and the plan run again.
void failThenRepair(const QString& backend)
{
    QTemporaryDir dir;
    const QString plan = makeProduction(dir);
    const QString root = dir.path();
    const auto inputs = hashes(root + "/svg");
    const auto shot = hashes(root + "/shots");

    const auto first = runLong({"batch", plan, "--run", backend});
    QVERIFY2(first.exitCode == 1, qPrintable(first.out + first.err));
    QVERIFY2(first.out.contains("40 units in 5 stage(s); 0 finished earlier (skipped), 40 to run"), qPrintable(first.out));
    // The failure names the unit, its whole command line and the command's own error.
    QVERIFY2(first.err.contains(QRegularExpression("failed: vec/[0-9]+: toonalgo vectorize png/broken.png -o vec/broken.svg: "
                                                   "error: png/broken.png: not an image OpenCV can read \\(exit 1\\)")),
             qPrintable(first.err));
    QJsonObject sum = readJson(root + "/plan.batch/summary.json");
    QCOMPARE(count(sum, "done"), 37);
    QCOMPARE(count(sum, "failed"), 1);
    QCOMPARE(count(sum, "blocked") + count(sum, "not run"), 2);  // preview/0 and the sheet
    QCOMPARE(sum["units"].toArray().size(), 40);
    for (const auto& u : sum["units"].toArray()) {
        const QJsonObject o = u.toObject();
        if (o["state"] == "done") QVERIFY(o["seconds"].toDouble() > 0 && o["cpu_seconds"].toDouble() >= 0);
    }
    // The page lists the failure with its command line; the timeline has one bar per unit that ran.
    QFile html(root + "/plan.batch/summary.html");
    QVERIFY(html.open(QIODevice::ReadOnly));
    QVERIFY(html.readAll().contains("toonalgo vectorize png/broken.png -o vec/broken.svg"));
    QFile svg(root + "/plan.batch/timeline.svg");
    QVERIFY(svg.open(QIODevice::ReadOnly));
    QCOMPARE(svg.readAll().count("<rect"), 38);  // 37 done and the failed one
    checkOutputs(root, false);
    QCOMPARE(hashes(root + "/svg"), inputs);
    QCOMPARE(hashes(root + "/shots"), shot);

    // Repaired: only the broken unit and the two it blocked run again.
    QFile::remove(root + "/png/broken.png");
    QVERIFY(QFile::copy(root + "/png/cat-5.png", root + "/png/broken.png"));
    const auto second = runLong({"batch", plan, "--run", backend});
    QVERIFY2(second.exitCode == 0, qPrintable(second.out + second.err));
    QVERIFY2(second.out.contains("37 finished earlier (skipped), 3 to run"), qPrintable(second.out));
    sum = readJson(root + "/plan.batch/summary.json");
    QCOMPARE(count(sum, "done"), 3);
    QCOMPARE(count(sum, "skipped"), 37);
    checkOutputs(root, true);
    const cv::Mat sheet = cv::imread((root + "/sheet.png").toStdString());
    QVERIFY(!sheet.empty());

    // Nothing left to do.
    const auto third = runLong({"batch", plan, "--run", backend});
    QCOMPARE(third.exitCode, 0);
    QVERIFY2(third.out.contains("40 finished earlier (skipped), 0 to run"), qPrintable(third.out));
}

}  // namespace

class TestBatch : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void localRunFailsOneUnitAndResumes() { failThenRepair("local"); }

    void changedInputRunsItsUnitsAgain()
    {
        QTemporaryDir dir;
        QDir().mkpath(dir.path() + "/svg");
        for (const char* icon : {"cat.svg", "star.svg"}) QFile::copy(samples + "/tabler/" + icon, dir.path() + "/svg/" + icon);
        const QString plan = dir.path() + "/p.json";
        writeText(plan, "{\"stages\": [\n"
"  {\"name\": \"json\", \"command\": \"convert\", \"inputs\": \"svg/*.svg\", \"output\": \"json/{stem}.json\"},\n"
"  {\"name\": \"png\", \"command\": \"render\", \"inputs\": \"json/*.json\", \"output\": \"png/{stem}.png\", \"after\": \"json\"}]}");
        QCOMPARE(runLong({"batch", plan, "--run", "local", "-j", "1"}).exitCode, 0);
        // Same bytes, new time: still finished (content hash).
        QFile cat(dir.path() + "/svg/cat.svg");
        QVERIFY(cat.open(QIODevice::ReadWrite));
        const QByteArray bytes = cat.readAll();
        cat.seek(0);
        cat.write(bytes);
        cat.close();
        QVERIFY(runLong({"batch", plan, "--run", "local"}).out.contains("4 finished earlier (skipped), 0 to run"));
        // New content: its two units run, the other icon's are skipped.
        QFile::remove(dir.path() + "/svg/cat.svg");
        QFile::copy(samples + "/tabler/bike.svg", dir.path() + "/svg/cat.svg");
        const auto r = runLong({"batch", plan, "--run", "local"});
        QCOMPARE(r.exitCode, 0);
        QVERIFY2(r.out.contains("2 finished earlier (skipped), 2 to run"), qPrintable(r.out));
        // The dry run lists the command lines of what would run, and runs nothing.
        QFile::remove(dir.path() + "/png/star.png");
        const auto dry = runLong({"batch", plan, "--run", "local", "--dry-run"});
        QCOMPARE(dry.exitCode, 0);
        QVERIFY2(dry.out.contains("toonalgo render json/star.json -o png/star.png"), qPrintable(dry.out));
        QVERIFY(!QFile::exists(dir.path() + "/png/star.png"));
    }

    void badPlansAreRefused_data()
    {
        QTest::addColumn<QByteArray>("plan");
        QTest::addColumn<QString>("expected");
        QTest::newRow("over its input") << QByteArray("{\"stages\": [{\"name\": \"a\", \"command\": \"convert\", \"inputs\": \"svg/*.svg\", \"output\": \"svg/{stem}.svg\"}]}")
                                        << "would overwrite the input svg/cat.svg";
        QTest::newRow("over another's input") << QByteArray("{\"stages\": [{\"name\": \"a\", \"command\": \"convert\", \"inputs\": \"svg/cat.svg\", \"output\": \"svg/star.svg\"},\n"
"            {\"name\": \"b\", \"command\": \"info\", \"inputs\": \"svg/star.svg\"}]}") << "its inputs match svg/star.svg, which stage a writes";
        QTest::newRow("same output twice") << QByteArray("{\"stages\": [{\"name\": \"a\", \"command\": \"convert\", \"inputs\": \"svg/*.svg\", \"output\": \"out.json\"}]}")
                                           << "both write out.json";
        QTest::newRow("folder over inputs") << QByteArray("{\"stages\": [{\"name\": \"a\", \"command\": \"denoise\", \"inputs\": \"svg/*.svg\", \"each\": \"all\", \"output\": \"svg\"}]}")
                                            << "would overwrite the input svg/cat.svg";
        QTest::newRow("unknown command") << QByteArray("{\"stages\": [{\"name\": \"a\", \"command\": \"paint\", \"inputs\": \"svg/*.svg\", \"output\": \"x/{stem}\"}]}")
                                         << "unknown command \"paint\"";
        QTest::newRow("no match") << QByteArray("{\"stages\": [{\"name\": \"a\", \"command\": \"info\", \"inputs\": \"scans/*.png\"}]}") << "no input matches";
        QTest::newRow("later stage") << QByteArray("{\"stages\": [{\"name\": \"a\", \"command\": \"info\", \"inputs\": \"svg/*.svg\", \"after\": \"b\"},\n"
"            {\"name\": \"b\", \"command\": \"info\", \"inputs\": \"svg/*.svg\"}]}") << "\"b\" is not an earlier stage";
        QTest::newRow("placeholder") << QByteArray("{\"stages\": [{\"name\": \"a\", \"command\": \"convert\", \"inputs\": \"svg/*.svg\", \"output\": \"x/{base}.json\"}]}")
                                     << "unknown placeholder {base}";
        QTest::newRow("not json") << QByteArray("{\"stages\": [") << "malformed JSON";
        QTest::newRow("no stages") << QByteArray("{\"jobs\": []}") << "expected {\"stages\"";
    }
    void badPlansAreRefused()
    {
        QFETCH(QByteArray, plan);
        QFETCH(QString, expected);
        QTemporaryDir dir;
        QDir().mkpath(dir.path() + "/svg");
        for (const char* icon : {"cat.svg", "star.svg"}) QFile::copy(samples + "/tabler/" + icon, dir.path() + "/svg/" + icon);
        const auto before = hashes(dir.path());
        writeText(dir.path() + "/plan.json", plan);
        const auto r = runLong({"batch", dir.path() + "/plan.json", "--run", "local"});
        QCOMPARE(r.exitCode, 1);
        QVERIFY2(r.err.startsWith("error: ") && r.err.count('\n') == 1 && r.err.contains(expected), qPrintable(r.err));
        QMap<QString, QByteArray> svgBefore;
        for (auto it = before.begin(); it != before.end(); ++it)
            if (it.key().contains("/svg/")) svgBefore[it.key()] = it.value();
        QCOMPARE(hashes(dir.path() + "/svg"), svgBefore);
        QVERIFY(!QFile::exists(dir.path() + "/plan.batch"));
    }

    void slurmDryRunPrintsTheArrayJobs()
    {
        QTemporaryDir dir;
        const QString plan = makeProduction(dir);
        const auto r = runLong({"batch", plan, "--run", "slurm", "--dry-run"});
        QCOMPARE(r.exitCode, 0);
        QVERIFY2(r.out.contains("#SBATCH --array=0-11"), qPrintable(r.out));  // draw: 12 units
        QVERIFY(r.out.contains("#SBATCH --array=0-12"));                      // vec, preview: 13
        QVERIFY(r.out.contains("--dependency=aftercorr:$JOB_1"));             // preview task i after vec task i
        QVERIFY(r.out.contains("--dependency=afterok:$JOB_1 "));              // the sheet after all of vec
        QVERIFY(r.out.contains("toonalgo vectorize png/broken.png -o vec/broken.svg"));
        QVERIFY(r.out.contains("batch --unit"));
        QVERIFY(!QFile::exists(dir.path() + "/plan.batch"));  // a dry run writes nothing
    }

    void slurmRunFailsOneUnitAndResumes()
    {
        if (!slurmAnswers()) {
            if (qEnvironmentVariableIsSet("TOONALGO_REQUIRE_SLURM")) QFAIL("TOONALGO_REQUIRE_SLURM is set but sinfo does not answer");
            QSKIP("no Slurm answers (sinfo); scripts/test-slurm.sh starts a one-node cluster and runs this test");
        }
        failThenRepair("slurm");
    }

    void slurmNoWaitThenStatus()
    {
        if (!slurmAnswers()) {
            if (qEnvironmentVariableIsSet("TOONALGO_REQUIRE_SLURM")) QFAIL("TOONALGO_REQUIRE_SLURM is set but sinfo does not answer");
            QSKIP("no Slurm answers (sinfo)");
        }
        QTemporaryDir dir;
        QDir().mkpath(dir.path() + "/svg");
        for (const char* icon : {"cat.svg", "star.svg", "bike.svg"}) QFile::copy(samples + "/tabler/" + icon, dir.path() + "/svg/" + icon);
        const QString plan = dir.path() + "/p.json";
        writeText(plan, "{\"stages\": [{\"name\": \"json\", \"command\": \"convert\", \"inputs\": \"svg/*.svg\", \"output\": \"json/{stem}.json\"}]}");
        const auto r = runLong({"batch", plan, "--run", "slurm", "--no-wait"});
        QCOMPARE(r.exitCode, 0);
        QVERIFY2(r.out.contains("submitted json (3 units) as job ") && r.out.contains("--status"), qPrintable(r.out));
        // --status reports "not run" until the tasks have written their records, then exits 0.
        ProcessResult status;
        for (int i = 0; i < 300; ++i) {
            status = runLong({"batch", plan, "--status"});
            if (status.exitCode == 0) break;
            QTest::qWait(1000);
        }
        QVERIFY2(status.exitCode == 0 && status.out.contains("done 3, skipped 0, failed 0"), qPrintable(status.out + status.err));
        for (const char* stem : {"cat", "star", "bike"}) QVERIFY(QFile::exists(dir.path() + "/json/" + stem + ".json"));
    }
};

QTEST_GUILESS_MAIN(TestBatch)
#include "test_batch.moc"
