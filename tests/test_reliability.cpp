// Reliability: every limit refuses an input just over it with one line (and accepts one at it), and a
// process killed while it writes leaves the old file intact and no partial file behind
// (manuals/reliability.md).
#include "test_support.h"

#include "toonalgo/core/atomic_file.h"
#include "toonalgo/core/error.h"
#include "toonalgo/core/image_file.h"
#include "toonalgo/core/limits.h"
#include "toonalgo/io/json_graph.h"
#include "toonalgo/io/svg_read.h"
#include "toonalgo/krita/kra.h"
#include "toonalgo/opentoonz/pli.h"
#include "toonalgo/opentoonz/tnz.h"
#include "toonalgo/render/raster.h"

#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QProcess>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QThread>
#include <QTest>

#include <csignal>
#include <cstring>
#include <functional>
#include <set>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>

using namespace toonalgo;
using toonalgo::test::run;

namespace {

const QString cli = QStringLiteral(TOONALGO_CLI);
const QString data = QStringLiteral(TOONALGO_TEST_DATA);
const QString samples = QStringLiteral(TOONALGO_SAMPLES);

// The message `f` throws as Error, or "" when it does not throw.
std::string refusal(const std::function<void()>& f)
{
    try {
        f();
    } catch (const Error& e) {
        return e.what();
    }
    return {};
}

bool names(const std::string& message, const std::string& limit)
{
    return message.find("(" + limit + "; raise it with --limit " + limit + "=N)") != std::string::npos;
}

// Sets one limit for the scope of a test and puts the default back.
struct ScopedLimit {
    std::string name;
    std::int64_t old;
    ScopedLimit(const std::string& n, std::int64_t v) : name(n)
    {
        for (const LimitInfo& l : limitList())
            if (l.name == n) old = l.value;
        setLimit(n, v);
    }
    ~ScopedLimit() { setLimit(name, old); }
};

std::string jsonGraph(int strokes, int pointsPerStroke)
{
    std::string s = R"({"format": "toonalgo-graph", "version": 1, "canvas": {"width": 100, "height": 100}, "strokes": [)";
    for (int i = 0; i < strokes; ++i) {
        s += i ? ", " : "";
        s += R"({"points": [)";
        for (int k = 0; k < pointsPerStroke; ++k) s += (k ? ", [" : "[") + std::to_string(10 + k) + ", " + std::to_string(10 + 5 * i) + "]";
        s += "]}";
    }
    return s + "]}";
}

std::string nestedSvg(int groups)
{
    std::string s = R"(<svg xmlns="http://www.w3.org/2000/svg" width="10" height="10">)";
    for (int i = 0; i < groups; ++i) s += "<g>";
    s += R"(<path d="M1 1 L5 5" stroke="black"/>)";
    for (int i = 0; i < groups; ++i) s += "</g>";
    return s + "</svg>";
}

std::string scene(int row, int count)
{
    return "<tnz version=\"71.1\" framecount=\"10\"><levelSet><levels><level id=\"1\" name=\"A\">A<path>\"+drawings/A.pli\"</path></level>"
           "</levels></levelSet><xsheet><columns><levelColumn><cells><cell>" +
           std::to_string(row) + " " + std::to_string(count) + " <level id='1'/>1 0</cell></cells></levelColumn></columns></xsheet></tnz>";
}

// A PNG header (signature + IHDR) declaring width × height; no pixel data follows.
std::string pngHeader(std::uint32_t w, std::uint32_t h)
{
    std::string s("\x89PNG\r\n\x1a\n\0\0\0\x0dIHDR", 16);
    for (std::uint32_t v : {w, h})
        for (int b = 3; b >= 0; --b) s += static_cast<char>((v >> (8 * b)) & 0xff);
    s += std::string("\x08\x06\0\0\0", 5);
    return s + std::string(4, '\0');
}

// A ZIP whose directory says the entry `name` inflates to `size` bytes (local header and central
// directory both patched): what a ZIP bomb's directory looks like.
std::string declareEntrySize(std::string zip, const std::string& name, std::uint32_t size)
{
    auto put32 = [&](size_t at) {
        for (int b = 0; b < 4; ++b) zip[at + b] = static_cast<char>((size >> (8 * b)) & 0xff);
    };
    auto u16 = [&](size_t at) { return static_cast<size_t>(static_cast<unsigned char>(zip[at]) | static_cast<unsigned char>(zip[at + 1]) << 8); };
    for (size_t i = 0; i + 46 < zip.size(); ++i) {
        if (zip.compare(i, 4, std::string("PK\1\2", 4)) == 0 && zip.compare(i + 46, name.size(), name) == 0 && u16(i + 28) == name.size()) put32(i + 24);
        if (zip.compare(i, 4, std::string("PK\3\4", 4)) == 0 && zip.compare(i + 30, name.size(), name) == 0 && u16(i + 26) == name.size()) put32(i + 22);
    }
    return zip;
}

std::set<QString> filesIn(const QString& dir)
{
    std::set<QString> out;
    for (const QString& f : QDir(dir).entryList(QDir::Files | QDir::Hidden | QDir::NoDotAndDotDot)) out.insert(f);
    return out;
}

QByteArray contents(const QString& path)
{
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

}  // namespace

class TestReliability : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void limitsAreNamedAndOverridable()
    {
        QVERIFY(limitList().size() >= 10);
        QVERIFY(names(refusal([] { setLimit("bogus", 3); }), "bogus") || refusal([] { setLimit("bogus", 3); }).find("unknown limit 'bogus'") == 0);
        QVERIFY(!refusal([] { setLimit("strokes", 0); }).empty());
        QVERIFY(!refusal([] { setLimits("strokes=x"); }).empty());
        const std::int64_t before = limits().strokes;
        setLimits("strokes=77,vertices=123456");
        QCOMPARE(limits().strokes, std::int64_t(77));
        QCOMPARE(limits().vertices, std::int64_t(123456));
        setLimit("strokes", before);
        setLimit("vertices", 50'000'000);
    }

    void jsonDepth()
    {
        const std::int64_t limit = limits().jsonDepth;
        auto doc = [](std::int64_t depth) { return std::string(depth - 1, '[') + "{}" + std::string(depth - 1, ']'); };
        QCOMPARE(jsonNestingDepth(doc(limit), 1000), limit);
        const std::string tricky = "{\"a\": \"[[[[\", \"b\": [1, \"]\\\"[\"]}";  // {"a": "[[[[", "b": [1, "]\"["]}
        QCOMPARE(jsonNestingDepth(tricky, 1000), std::int64_t(2));  // strings and escapes skipped
        QVERIFY(names(refusal([&] { readJsonGraph(doc(limit + 1)); }), "json_depth"));
        const std::string atLimit = refusal([&] { readJsonGraph(doc(limit)); });
        QVERIFY2(!names(atLimit, "json_depth"), atLimit.c_str());  // refused for not being a graph, not for its depth
    }

    void strokeAndVertexCounts()
    {
        {
            ScopedLimit l("strokes", 3);
            QVERIFY(readJsonGraph(jsonGraph(3, 2)).strokeCount() == 3);
            QVERIFY(names(refusal([] { readJsonGraph(jsonGraph(4, 2)); }), "strokes"));
        }
        {
            ScopedLimit l("vertices", 10);
            QCOMPARE(readJsonGraph(jsonGraph(2, 5)).strokeCount(), 2);
            QVERIFY(names(refusal([] { readJsonGraph(jsonGraph(1, 11)); }), "vertices"));
            // SVG: the flattened vertices count, within one path and over the document.
            const std::string head = "<svg xmlns='http://www.w3.org/2000/svg' width='100' height='100'>";
            const std::string ten = head + "<path d='M0 0 L1 1 L2 2 L3 3 L4 4 L5 5 L6 6 L7 7 L8 8 L9 9' stroke='black'/></svg>";
            const std::string eleven = head + "<path d='M0 0 L1 1 L2 2 L3 3 L4 4 L5 5 L6 6 L7 7 L8 8 L9 9 L10 10' stroke='black'/></svg>";
            const std::string twoPaths = head + "<path d='M0 0 L1 1 L2 2 L3 3 L4 4 L5 5' stroke='black'/><path d='M0 9 L1 9 L2 9 L3 9 L4 9 L5 9' stroke='black'/></svg>";
            QCOMPARE(readSvg(ten).strokeCount(), 1);
            QVERIFY(names(refusal([&] { readSvg(eleven); }), "vertices"));
            QVERIFY(names(refusal([&] { readSvg(twoPaths); }), "vertices"));
        }
        // The default stops a circle of absurd radius flattened at 0.1 px long before memory runs out.
        std::string huge = "<svg xmlns='http://www.w3.org/2000/svg' width='100' height='100'>";
        for (int i = 0; i < 600; ++i) huge += "<circle cx='0' cy='0' r='1e12' stroke='black'/>";
        huge += "</svg>";
        QVERIFY(names(refusal([&] { readSvg(huge); }), "vertices"));
    }

    void xmlDepth()
    {
        const std::int64_t limit = limits().xmlDepth;
        // <svg> + groups + <path>: limit − 2 groups are at the limit.
        QCOMPARE(readSvg(nestedSvg(static_cast<int>(limit) - 2)).strokeCount(), 1);
        QVERIFY(names(refusal([&] { readSvg(nestedSvg(static_cast<int>(limit) - 1)); }), "xml_depth"));
        // Far deeper than any stack holds for a recursive walk: refused, not a crash.
        QVERIFY(names(refusal([] { readSvg(nestedSvg(200000)); }), "xml_depth"));
    }

    void useChains()
    {
        const std::int64_t limit = limits().useDepth;
        // use0 → use1 → … → use(n−1) → the path: a chain of n <use>s.
        auto chain = [](int n) {
            std::string s = "<svg xmlns='http://www.w3.org/2000/svg' xmlns:xlink='http://www.w3.org/1999/xlink' width='10' height='10'><defs>"
                            "<path id='p0' d='M1 1 L5 5' stroke='black'/>";
            for (int i = 1; i <= n; ++i) s += "<use id='p" + std::to_string(i) + "' href='#p" + std::to_string(i - 1) + "'/>";
            return s + "</defs><use href='#p" + std::to_string(n) + "'/></svg>";
        };
        QCOMPARE(readSvg(chain(static_cast<int>(limit) - 1)).strokeCount(), 1);  // limit − 1 in defs + the drawn one
        QVERIFY(names(refusal([&] { readSvg(chain(static_cast<int>(limit))); }), "use_depth"));
        // Ten <use>s of the level below, eight levels deep: 10⁸ expansions, refused after 10⁶.
        std::string laughs = "<svg xmlns='http://www.w3.org/2000/svg' width='10' height='10'><defs><g id='l0'/>";
        for (int level = 1; level <= 8; ++level) {
            laughs += "<g id='l" + std::to_string(level) + "'>";
            for (int k = 0; k < 10; ++k) laughs += "<use href='#l" + std::to_string(level - 1) + "'/>";
            laughs += "</g>";
        }
        laughs += "</defs><use href='#l8'/></svg>";
        QVERIFY(names(refusal([&] { readSvg(laughs); }), "use_instances"));
    }

    void sceneRows()
    {
        const std::int64_t limit = limits().sceneRows;
        QCOMPARE(readTnz(scene(static_cast<int>(limit) - 2, 2)).columns.size(), size_t(1));
        QVERIFY(names(refusal([&] { readTnz(scene(static_cast<int>(limit) - 1, 2)); }), "scene_rows"));
        QVERIFY(!refusal([] { readTnz(scene(-5, 2)); }).empty());  // negative rows never index the xsheet
        QVERIFY(!refusal([] { readTnz(scene(0, 0)); }).empty());
    }

    void kraEntrySizes()
    {
        const std::string bytes = readFile((data + "/krita/tee.kra").toStdString());
        const KraDocument doc = KraDocument::fromBytes(bytes);
        std::int64_t largest = 0, total = 0;
        for (const auto& [name, content] : doc.entries()) {
            largest = std::max<std::int64_t>(largest, static_cast<std::int64_t>(content.size()));
            total += static_cast<std::int64_t>(content.size());
        }
        {
            ScopedLimit l("entry_bytes", largest);
            QCOMPARE(KraDocument::fromBytes(bytes).width(), 200);
        }
        {
            ScopedLimit l("entry_bytes", largest - 1);
            QVERIFY(names(refusal([&] { KraDocument::fromBytes(bytes); }), "entry_bytes"));
        }
        {
            ScopedLimit l("archive_bytes", total);
            QCOMPARE(KraDocument::fromBytes(bytes).height(), 160);
        }
        {
            ScopedLimit l("archive_bytes", total - 1);
            QVERIFY(names(refusal([&] { KraDocument::fromBytes(bytes); }), "archive_bytes"));
        }
        // A bomb's directory (maindoc.xml "inflates to 3.75 GiB") is refused from the directory alone.
        const std::string bomb = declareEntrySize(bytes, "maindoc.xml", 0xF0000000u);
        const std::string why = refusal([&] { KraDocument::fromBytes(bomb, "bomb.kra"); });
        QVERIFY2(names(why, "entry_bytes") && why.find("bomb.kra: entry maindoc.xml") == 0, why.c_str());
    }

    void imagePixels()
    {
        QTemporaryDir dir;
        const std::int64_t limit = limits().imagePixels;
        const QString big = dir.path() + "/big.png";
        writeFileAtomically(big.toStdString(), pngHeader(20000, 20000));  // 33 bytes declaring 4·10⁸ px
        QVERIFY(names(refusal([&] { readImageFile(big.toStdString()); }), "image_pixels"));
        QVERIFY(!refusal([] { checkImageSize(-1, 5, "x"); }).empty());
        checkImageSize(limit, 1, "x");
        QVERIFY(names(refusal([&] { checkImageSize(limit + 1, 1, "x"); }), "image_pixels"));
        QVERIFY(names(refusal([] { checkImageSize(std::int64_t(1) << 40, std::int64_t(1) << 40, "x"); }), "image_pixels"));  // no overflow
        QVERIFY(names(refusal([] { Raster(100000, 100000, Rgba{1, 1, 1, 1}); }), "image_pixels"));
        // Through the command line: one line, exit 1, at once.
        const auto r = run(cli, {"vectorize", big, "-o", dir.path() + "/out.svg"});
        QCOMPARE(r.exitCode, 1);
        QVERIFY2(r.err.trimmed().count(QLatin1Char('\n')) == 0 && r.err.contains("image_pixels"), qPrintable(r.err));
        QVERIFY(!QFile::exists(dir.path() + "/out.svg"));
    }

    void pliCount()
    {
        const std::string bytes = readFile((samples + "/opentoonz/ant.pli").toStdString());
        size_t most = 0;
        for (const PliFrame& f : readPli(bytes).frames) most = std::max(most, f.fills.size());
        QVERIFY(most > 1);
        {
            ScopedLimit l("pli_count", static_cast<std::int64_t>(most));
            QVERIFY(!readPli(bytes).frames.empty());
        }
        ScopedLimit l("pli_count", static_cast<std::int64_t>(most) - 1);
        QVERIFY(names(refusal([&] { readPli(bytes); }), "pli_count"));
    }

    // `info` describes every format the tool reads, and a ZIP bomb is refused at once with one line.
    void infoDescribesEveryFormat()
    {
        auto info = [](const QString& path) {
            const auto r = run(cli, {"info", path, "--json"});
            return r.exitCode == 0 ? QJsonDocument::fromJson(r.out.toUtf8()).object() : QJsonObject{{"error", r.err}};
        };
        const QJsonObject kra = info(data + "/krita/anim.kra");
        QCOMPARE(kra["document"].toString(), QString("kra"));
        QVERIFY(!kra["layers"].toArray().isEmpty());
        bool keys = false;
        for (const auto& l : kra["layers"].toArray())
            if (l.toObject()["path"].toString() == "Paint Layer 1") keys = l.toObject()["keyframes"].toArray() == QJsonArray{0, 4};
        QVERIFY2(keys, qPrintable(QJsonDocument(kra).toJson()));
        const QJsonObject tee = info(data + "/krita/tee.kra");
        QCOMPARE(tee["canvas"].toObject()["width"].toInt(), 200);
        const QJsonObject tnz = info(data + "/opentoonz/scenes/ant_holds.tnz");
        QCOMPARE(tnz["document"].toString(), QString("tnz"));
        QVERIFY(!tnz["levels"].toArray().isEmpty() && !tnz["columns"].toArray().isEmpty());
        QVERIFY(tnz["columns"].toArray()[0].toObject()["exposed_rows"].toInt() > 0);
        const QJsonObject tpl = info(data + "/opentoonz/basics.tpl");
        QCOMPARE(tpl["document"].toString(), QString("tpl"));
        QVERIFY(tpl["styles"].toInt() > 0 && !tpl["pages"].toArray().isEmpty());
        QCOMPARE(run(cli, {"info", data + "/opentoonz/basics.tpl"}).exitCode, 0);

        QTemporaryDir dir;
        const QString bomb = dir.path() + "/bomb.kra";
        writeFileAtomically(bomb.toStdString(), declareEntrySize(readFile((data + "/krita/tee.kra").toStdString()), "maindoc.xml", 0xF0000000u));
        for (const QStringList& args : {QStringList{"info", bomb}, QStringList{"segment", bomb, "--layer", "Ink", "--scribbles-layer", "Sketch", "-o", dir.path() + "/x.kra"}}) {
            const auto r = run(cli, args);
            QCOMPARE(r.exitCode, 1);
            QVERIFY2(r.err.contains("entry_bytes") && r.err.trimmed().count(QLatin1Char('\n')) == 0, qPrintable(r.err));
        }
    }

    // Every input a fuzzer crashed on (tests/data/bad/fuzz/, named after what it broke) is read or
    // refused with Error; under the sanitizer suite (.ci/sanitize.sh) also without undefined behaviour.
    void fuzzFindingsReadOrRefuse()
    {
        const QDir dir(data + "/bad/fuzz");
        QVERIFY(dir.entryList(QDir::Files).size() >= 3);
        for (const QString& f : dir.entryList(QDir::Files)) {
            const std::string bytes = readFile(dir.filePath(f).toStdString());
            try {
                if (f.endsWith(".svg")) (void)readSvg(bytes);
                else if (f.endsWith(".pli")) (void)readPli(writePli(readPli(bytes)));
                else if (f.endsWith(".kra")) (void)KraDocument::fromBytes(bytes, f.toStdString());
                else QFAIL(qPrintable("no reader for " + f));
            } catch (const Error&) {
            }
        }
        // The style parameter byte 0xff of the .pli finding survives a round trip as the byte it was.
        const PliLevel level = readPli(readFile((data + "/bad/fuzz/pli_style_byte_255.pli").toStdString()));
        QCOMPARE(readPli(writePli(level)).styles.size(), level.styles.size());
    }

    void commandLineLimits()
    {
        QTemporaryDir dir;
        const QString g = dir.path() + "/g.json";
        writeFileAtomically(g.toStdString(), jsonGraph(4, 3));
        QCOMPARE(run(cli, {"info", g}).exitCode, 0);
        auto r = run(cli, {"info", g, "--limit", "strokes=3"});
        QCOMPARE(r.exitCode, 1);
        QVERIFY2(r.err.contains("--limit strokes=N") && r.err.trimmed().count(QLatin1Char('\n')) == 0, qPrintable(r.err));
        QCOMPARE(run(cli, {"info", "--limit=strokes=4", g}).exitCode, 0);
        r = run(cli, {"info", g, "--limit", "bogus=3"});
        QCOMPARE(r.exitCode, 2);
        QVERIFY(r.err.contains("unknown limit 'bogus'"));
        QProcess p;
        QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
        env.insert("TOONALGO_LIMITS", "strokes=2");
        p.setProcessEnvironment(env);
        p.start(cli, {"info", g});
        p.waitForFinished();
        QCOMPARE(p.exitCode(), 1);
        QVERIFY(QString::fromUtf8(p.readAllStandardError()).contains("strokes"));
        r = run(cli, {"--limits"});
        QCOMPARE(r.exitCode, 0);
        QVERIFY(r.out.contains("image_pixels") && r.out.contains("entry_bytes") && r.out.contains("xml_depth"));
    }

    // A dead writer's temporary file beside the target goes on the next write of that target; a running
    // writer's, another target's and an unrelated file stay.
    void deadWritersTemporariesAreRemoved()
    {
        QTemporaryDir dir;
        const pid_t dead = ::fork();
        if (dead == 0) ::_exit(0);
        ::waitpid(dead, nullptr, 0);
        const QString d = dir.path() + "/";
        const QString deadTmp = QStringLiteral("a.json.tmp-%1-0badf00d").arg(dead);
        const QString liveTmp = QStringLiteral("a.json.tmp-%1-0badf00d").arg(::getppid());
        const QString otherTmp = QStringLiteral("b.json.tmp-%1-0badf00d").arg(dead);
        for (const QString& f : {deadTmp, liveTmp, otherTmp, QStringLiteral("a.json.tmp-notes")})
            writeFileAtomically((d + f).toStdString(), "x");
        writeFileAtomically((d + "a.json").toStdString(), "{}");
        QCOMPARE(filesIn(dir.path()), (std::set<QString>{"a.json", liveTmp, otherTmp, "a.json.tmp-notes"}));
    }

    // The core's atomic write, killed while it writes 384 MiB: the old file is intact and nothing else is
    // left in the directory, whenever the kill lands.
    void killedWriteLeavesOldFile()
    {
        QTemporaryDir dir;
        const std::string target = (dir.path() + "/level.pli").toStdString();
        writeFileAtomically(target, "old content");
        const std::string bytes(size_t(384) << 20, 'x');
        int killedWhileWriting = 0;
        for (int delayMs : {2, 10, 40, 120}) {
            const pid_t child = ::fork();
            if (child == 0) {
                writeFileAtomically(target, bytes);
                ::_exit(0);
            }
            std::this_thread::sleep_for(std::chrono::milliseconds(delayMs));
            ::kill(child, SIGKILL);
            int status = 0;
            ::waitpid(child, &status, 0);
            const bool killed = WIFSIGNALED(status);
            killedWhileWriting += killed;
            const QByteArray now = contents(QString::fromStdString(target));
            QVERIFY2(now == "old content" || now.size() == static_cast<int>(bytes.size()), "the target is neither old nor complete");
            // Beside it at most the dead writer's finished temporary file (killed between naming and
            // renaming it), which the next write removes.
            const QString killedTemporary = QStringLiteral("level.pli.tmp-%1-").arg(child);
            for (const QString& f : filesIn(dir.path()))
                QVERIFY2(f == "level.pli" || f.startsWith(killedTemporary), qPrintable("left behind: " + f));
            writeFileAtomically(target, "old content");
            QCOMPARE(filesIn(dir.path()), (std::set<QString>{"level.pli"}));
        }
        QVERIFY2(killedWhileWriting >= 3, "the writes finished before the kills: nothing was tested");
    }

    // The command line, killed at ten moments spread over its run: a .pli written over an old one, a
    // .kra replaced --in-place, a folder of frames. Each output is its old self or complete, and no
    // partial file is ever left.
    void killedCommandsLeaveNoPartialFiles_data()
    {
        QTest::addColumn<QString>("kind");
        QTest::newRow("pli") << "pli";
        QTest::newRow("kra in place") << "kra";
        QTest::newRow("frame folder") << "frames";
    }
    void killedCommandsLeaveNoPartialFiles()
    {
        QFETCH(QString, kind);
        QTemporaryDir dir;
        const QString work = dir.path() + "/work", reference = dir.path() + "/reference";
        auto prepare = [&](const QString& at) {
            QDir().mkpath(at);
            QFile::copy(samples + "/opentoonz/ant.pli", at + "/ant.pli");
            QFile::copy(data + "/krita/tee.kra", at + "/tee.kra");
            QFile::copy(samples + "/keys/arm_a.json", at + "/a.json");
            QFile::copy(samples + "/keys/arm_b.json", at + "/b.json");
            writeFileAtomically((at + "/out.pli").toStdString(), readFile((samples + "/opentoonz/ant.pli").toStdString()));
        };
        auto args = [&](const QString& at) -> QStringList {
            if (kind == "pli") return {"inbetween", at + "/ant.pli", "--keys", "1,3", "--frames", "3", "-o", at + "/out.pli"};
            if (kind == "kra") return {"vectorize", at + "/tee.kra", "--layer", "Ink", "--in-place"};
            return {"inbetween", at + "/a.json", at + "/b.json", "--frames", "24", "-o", at + "/frames"};
        };
        prepare(reference);
        QElapsedTimer clock;
        clock.start();
        const auto whole = run(cli, args(reference));
        const qint64 duration = std::max<qint64>(clock.elapsed(), 20);
        QCOMPARE(whole.exitCode, 0);
        // What an uninterrupted run leaves: every file, by folder.
        std::map<QString, std::set<QString>> finished;
        for (const QString& sub : {QString(), QStringLiteral("/frames")}) finished[sub] = filesIn(reference + sub);
        prepare(work);
        std::map<QString, QByteArray> before;
        for (const QString& f : filesIn(work)) before[f] = contents(work + "/" + f);
        for (int k = 1; k <= 10; ++k) {
            QProcess p;
            p.start(cli, args(work));
            QVERIFY(p.waitForStarted());
            QThread::msleep(static_cast<unsigned long>(duration * k / 11));
            const qint64 pid = p.processId();  // taken while it runs: QProcess reports 0 once it has ended
            if (pid > 0) ::kill(static_cast<pid_t>(pid), SIGKILL);  // (kill(0) would signal this whole group)
            p.waitForFinished();
            const QString killedTag = QStringLiteral(".tmp-%1-").arg(pid);
            for (const auto& [sub, expected] : finished) {
                for (const QString& f : filesIn(work + sub)) {
                    const QString path = work + sub + "/" + f;
                    // SIGKILL between naming the finished temporary file and renaming it can leave
                    // it; it must be the killed writer's, beside a file the run writes, and the next
                    // run removes it (checked below).
                    const int tag = f.indexOf(killedTag);
                    if (tag > 0 && expected.count(f.left(tag))) continue;
                    QVERIFY2(expected.count(f), qPrintable("left behind: " + path));
                    const QByteArray now = contents(path);
                    if (sub.isEmpty() && before.count(f) && now == before[f]) continue;  // untouched
                    // Written: complete, so it reads back.
                    const std::string why = refusal([&] {
                        if (f.endsWith(".pli")) (void)readPli(now.toStdString());
                        else if (f.endsWith(".kra") || f.endsWith(".bak")) (void)KraDocument::fromBytes(now.toStdString());
                        else if (f.endsWith(".json") && f != "report.json") (void)readJsonGraph(now.toStdString());
                    });
                    QVERIFY2(why.empty(), qPrintable(path + ": " + QString::fromStdString(why)));
                }
            }
        }
        // A run to the end clears what the killed runs left: exactly the files of an uninterrupted run.
        QCOMPARE(run(cli, args(work)).exitCode, 0);
        for (const auto& [sub, expected] : finished) QCOMPARE(filesIn(work + sub), expected);
    }
};

QTEST_GUILESS_MAIN(TestReliability)
#include "test_reliability.moc"
