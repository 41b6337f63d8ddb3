// toonalgo-graph v1: exact round trips and messages that name the field.
#include "test_support.h"

#include "toonalgo/core/atomic_file.h"
#include "toonalgo/core/build_nodes.h"
#include "toonalgo/core/error.h"
#include "toonalgo/core/validate.h"
#include "toonalgo/io/graph_file.h"
#include "toonalgo/io/json_graph.h"
#include "toonalgo/io/scap.h"

#include <QTest>

#include <nlohmann/json.hpp>

#include <cmath>
#include <random>

using namespace toonalgo;
using toonalgo::test::graphDifference;

namespace {

QString errorOf(const std::string& json)
{
    try {
        readJsonGraph(json);
    } catch (const Error& e) {
        return QString::fromUtf8(e.what());
    }
    return QString();
}

// (A plain literal: moc's scanner miscounts braces inside raw strings.)
const std::string head = "{\"format\": \"toonalgo-graph\", \"version\": 1, \"canvas\": {\"width\": 100, \"height\": 50}, ";

// A document: the header plus `body`; keeps the braces of each literal balanced for moc.
std::string doc(const std::string& body) { return head + body + "}"; }

// The writer as it was before the streaming one (an nlohmann::ordered_json per node and stroke): the
// reference the streaming writer must match byte for byte.
std::string referenceWriter(const StrokeGraph& g, int decimals)
{
    using ojson = nlohmann::ordered_json;
    const double scale = decimals >= 0 ? std::pow(10.0, decimals) : 0.0;
    auto num = [scale](double v) { return scale > 0 ? std::round(v * scale) / scale : v; };
    std::string out = "{\"format\": \"toonalgo-graph\", \"version\": 1,\n";
    ojson canvas;
    canvas["width"] = g.canvasWidth;
    canvas["height"] = g.canvasHeight;
    out += " \"canvas\": " + canvas.dump() + ",\n \"nodes\": [";
    for (int i = 0; i < g.nodeCount(); ++i) {
        const Node& n = g.node(i);
        ojson jn;
        jn["id"] = n.id;
        jn["x"] = num(n.pos.x());
        jn["y"] = num(n.pos.y());
        if (n.salient) jn["salient"] = true;
        out += (i ? ",\n  " : "\n  ") + jn.dump();
    }
    out += g.nodeCount() ? "\n ],\n \"strokes\": [" : "],\n \"strokes\": [";
    for (int i = 0; i < g.strokeCount(); ++i) {
        const Stroke& s = g.stroke(i);
        ojson js;
        js["id"] = s.id;
        js["from"] = g.node(s.from).id;
        js["to"] = g.node(s.to).id;
        js["closed"] = s.closed;
        ojson pts = ojson::array();
        for (const Vec2& p : s.points) pts.push_back({num(p.x()), num(p.y())});
        js["points"] = std::move(pts);
        ojson w = ojson::array();
        for (double v : s.width) w.push_back(num(v));
        js["width"] = std::move(w);
        if (s.hasTime()) js["time"] = s.time;
        if (s.hasPressure()) js["pressure"] = s.pressure;
        if (!s.label.empty()) js["label"] = s.label;
        if (!s.layer.empty()) js["layer"] = s.layer;
        if (!s.color.empty()) js["color"] = s.color;
        for (const auto& [key, value] : s.properties) js[key] = value;
        out += (i ? ",\n  " : "\n  ") + js.dump();
    }
    out += g.strokeCount() ? "\n ]}\n" : "]}\n";
    return out;
}

}  // namespace

// Declared first and defined below: moc's scanner cannot read the JSON raw strings in the bodies.
class TestJsonIo : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void readsTheContractExample();
    void nodesOptionalCoincidentEndsShare();
    void writeReadIsExact();
    void realSketchRoundTrip();
    void malformedInputsNameTheField();
    void streamingWriterMatchesTheOldOne();
};

void TestJsonIo::readsTheContractExample()
{
    const StrokeGraph g = readJsonGraph(doc(R"("nodes": [{"id": 0, "x": 10.5, "y": 20.0}, {"id": 3, "x": 40, "y": 20}],
        "strokes": [{"id": 7, "from": 0, "to": 3, "closed": false, "points": [[10.5, 20], [25, 30], [40, 20]],
                     "width": [1, 2, 3], "time": [0, 10, 20], "label": "hair", "layer": "ink", "color": "#1a1a1a"}])"));
    QCOMPARE(g.strokeCount(), 1);
    QCOMPARE(g.nodeCount(), 2);
    QCOMPARE(g.node(1).id, 3);
    const Stroke& s = g.stroke(0);
    QCOMPARE(s.id, 7);
    QCOMPARE(s.to, 1);
    QCOMPARE(s.width, (std::vector<double>{1, 2, 3}));
    QCOMPARE(s.time, (std::vector<double>{0, 10, 20}));
    QCOMPARE(s.label, std::string("hair"));
    QCOMPARE(s.layer, std::string("ink"));
    QVERIFY(findProblems(g).empty());
}

void TestJsonIo::nodesOptionalCoincidentEndsShare()
{
    const StrokeGraph g = readJsonGraph(doc(R"("strokes": [{"points": [[0, 0], [10, 0]]}, {"points": [[10, 0], [10, 10]]},
        {"points": [[10, 0], [20, 5]], "width": 3}])"));
    QCOMPARE(g.nodeCount(), 4);
    QCOMPARE(g.node(g.stroke(0).to).valence(), 3);
    QCOMPARE(g.stroke(0).width, (std::vector<double>{1, 1}));  // default 1 px
    QCOMPARE(g.stroke(2).width, (std::vector<double>{3, 3}));  // one number for all vertices
    QCOMPARE(g.stroke(2).id, 2);
}

void TestJsonIo::writeReadIsExact()
{
    StrokeGraph g = readJsonGraph(doc(R"("strokes": [{"id": 4, "points": [[0.1, 0.2], [1e-7, 3.3333333333333335], [99.99999999999999, 7]],
        "width": [0.30000000000000004, 2, 1e300], "time": [0, 1.5, 2], "pressure": [0.1, 0.2, 0.3], "label": "a \"quoted\" label", "color": "#123456"},
        {"id": 9, "closed": true, "points": [[50, 10], [60, 10], [55, 20]], "layer": "layer ✓"}])"));
    g.node(0).salient = true;
    const std::string text = writeJsonGraph(g);
    const StrokeGraph back = readJsonGraph(text);
    QCOMPARE(graphDifference(g, back), std::string());
    QCOMPARE(writeJsonGraph(back), text);
}

void TestJsonIo::realSketchRoundTrip()
{
    const StrokeGraph g = loadGraph(std::string(TOONALGO_SAMPLES) + "/strokestrip/phone.scap");
    QCOMPARE(g.strokeCount(), 119);
    QVERIFY(g.stroke(0).hasTime());
    QCOMPARE(g.stroke(1).time.front(), 1000.0);  // drawing order as time
    QCOMPARE(graphDifference(g, readJsonGraph(writeJsonGraph(g))), std::string());
    // .scap → .scap keeps the geometry and the clusters.
    const StrokeGraph again = readScap(writeScap(g));
    QCOMPARE(again.strokeCount(), g.strokeCount());
    QCOMPARE(again.stroke(5).points, g.stroke(5).points);
    QCOMPARE(again.stroke(5).label, g.stroke(5).label);
    // Annotation lines after the strokes (as in StrokeStrip's study inputs) are skipped.
    const StrokeGraph annotated = readScap("#100\t50\n@1\n{\n\t#4\t2\n\t1\t2\t0\n\t5\t6\t0\n}\n\n#4 [0, 18) --> #280\n");
    QCOMPARE(annotated.strokeCount(), 1);
    QCOMPARE(annotated.stroke(0).id, 4);
    QCOMPARE(annotated.stroke(0).label, std::string("2"));
}

void TestJsonIo::malformedInputsNameTheField()
{
    QVERIFY(errorOf(readFile(std::string(TOONALGO_TEST_DATA) + "/bad/truncated.json")).startsWith("malformed JSON"));
    QVERIFY(errorOf(R"({"format": "toonalgo-graph", "version": 2, "canvas": {"width": 1, "height": 1}, "strokes": []})").contains("version: unsupported version 2"));
    QVERIFY(errorOf(R"({"format": "other", "version": 1})").startsWith("format:"));
    QVERIFY(errorOf(R"({"format": "toonalgo-graph", "version": 1, "strokes": []})").startsWith("canvas"));
    QVERIFY(errorOf(doc(R"("strokes": [{"points": [[0, 0], [NaN, 1]]}])")).startsWith("malformed JSON"));
    QCOMPARE(errorOf(doc(R"("strokes": [{"points": [[0, 0]]}, {"points": [[0, 0], [1, "x"]]}])")), QString("strokes[0]: an open stroke needs at least 2 points"));
    QCOMPARE(errorOf(doc(R"("strokes": [{"points": [[0, 0], [1, "x"]]}])")), QString("strokes[0].points[1][1]: expected a number"));
    QVERIFY(errorOf(doc(R"("strokes": [{"points": [[0, 0], [1, 1e999]]}])")).contains("malformed JSON: number overflow parsing '1e999'"));
    QCOMPARE(errorOf(doc(R"("strokes": [{"points": [[0, 0], [1, 1]], "width": [1]}])")), QString("strokes[0].width: has 1 values for 2 points"));
    QCOMPARE(errorOf(doc(R"("nodes": [{"id": 0, "x": 0, "y": 0}], "strokes": [{"from": 0, "to": 5, "points": [[0, 0], [1, 1]]}])")), QString("strokes[0].to: no node with id 5"));
    QVERIFY(errorOf(doc(R"("nodes": [{"id": 0, "x": 0, "y": 0}, {"id": 1, "x": 9, "y": 9}], "strokes": [{"from": 0, "to": 1, "points": [[0, 0], [1, 1]]}])")).contains("away from its node 1"));
    QCOMPARE(errorOf(doc(R"("strokes": [{"id": 1, "points": [[0, 0], [1, 1]]}, {"id": 1, "points": [[0, 0], [1, 1]]}])")), QString("strokes[1].id: duplicate stroke id 1"));
    QVERIFY(!errorOf("").isEmpty());
    for (const QString& e : {errorOf(""), errorOf("[1, 2]"), errorOf(head)}) QVERIFY(!e.contains('\n'));
}

// The streaming writer (issue 14's CLI speed) prints what the nlohmann-built writer printed, byte for
// byte, exact and rounded: a real sketch with times and labels, and random graphs with every kind of
// number (tiny, huge, negative, integral, -0), salient nodes, escaped strings and extra properties.
void TestJsonIo::streamingWriterMatchesTheOldOne()
{
    std::vector<StrokeGraph> graphs{loadGraph(std::string(TOONALGO_SAMPLES) + "/strokestrip/phone.scap")};
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(-1, 1);
    const double magnitudes[] = {1e-7, 1e-3, 0.5, 1, 37, 1e4, 1e9, 1e17};
    for (int gi = 0; gi < 20; ++gi) {
        std::vector<Stroke> strokes;
        for (int si = 0; si < 6; ++si) {
            Stroke s;
            s.id = si * 3 + gi;
            s.closed = si % 3 == 2;
            const double m = magnitudes[(gi + si) % 8];
            for (int k = 0; k < 5; ++k) {
                s.points.emplace_back(k % 2 ? std::round(u(rng) * 100) : u(rng) * m, k == 3 ? -0.0 : u(rng) * m);
                s.width.push_back(std::abs(u(rng)) * 4);
            }
            if (si % 2) s.time = {0, 16.5, 33, 1e-9, 1e12};
            if (si % 3 == 1) s.pressure = {0.1, 0.25, 1, 0, 0.3333333333333333};
            if (si == 4) { s.label = "hair \"front\"\t\\ é"; s.layer = "ink"; s.color = "#1a1a1a"; s.properties["locality"] = "0.5\n"; }
            strokes.push_back(std::move(s));
        }
        StrokeGraph g = graphFromStrokes(std::move(strokes), 512 + gi, 300.5, 1e-9, true);
        if (g.nodeCount() > 1) g.node(1).salient = true;
        graphs.push_back(std::move(g));
    }
    for (const StrokeGraph& g : graphs)
        for (int decimals : {-1, 0, 1, 3, 4, 6}) {
            const std::string text = writeJsonGraph(g, decimals);
            QCOMPARE(text, referenceWriter(g, decimals));
            QVERIFY(nlohmann::json::parse(text) == nlohmann::json::parse(referenceWriter(g, decimals)));
            if (decimals < 0) QCOMPARE(graphDifference(g, readJsonGraph(text)), std::string());
        }
    QCOMPARE(writeJsonGraph(graphs[0]), referenceWriter(graphs[0], -1));
}

QTEST_GUILESS_MAIN(TestJsonIo)
#include "test_json_io.moc"
