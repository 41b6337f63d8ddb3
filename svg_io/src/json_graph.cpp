// The toonalgo-graph v1 reader and writer (manuals/toonalgo-graph.md).
#include "toonalgo/io/json_graph.h"

#include "toonalgo/core/build_nodes.h"
#include "toonalgo/core/error.h"
#include "toonalgo/core/limits.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <unordered_map>
#include <unordered_set>

namespace toonalgo {
namespace {

using json = nlohmann::json;
using ojson = nlohmann::ordered_json;

constexpr const char* kFormat = "toonalgo-graph";
constexpr int kVersion = 1;

// The stroke fields of the format; other string fields are kept as properties.
bool isStrokeField(const std::string& key)
{
    static const char* known[] = {"id", "from", "to", "closed", "points", "width", "time", "pressure", "label", "layer", "color"};
    return std::any_of(std::begin(known), std::end(known), [&](const char* k) { return key == k; });
}

[[noreturn]] void fail(const std::string& field, const std::string& what) { throw Error(field + ": " + what); }

double number(const json& v, const std::string& field)
{
    if (!v.is_number()) fail(field, "expected a number");
    const double x = v.get<double>();
    if (!std::isfinite(x)) fail(field, "not a finite number");
    return x;
}

int integer(const json& v, const std::string& field)
{
    if (!v.is_number_integer()) fail(field, "expected an integer");
    const auto x = v.get<long long>();
    if (x < 0 || x > 2147483647LL) fail(field, "id out of range (0 to 2147483647)");
    return static_cast<int>(x);
}

std::string text(const json& v, const std::string& field)
{
    if (!v.is_string()) fail(field, "expected a string");
    return v.get<std::string>();
}

std::vector<double> numbers(const json& v, const std::string& field, size_t expected)
{
    if (v.is_number()) return std::vector<double>(expected, number(v, field));  // one value for all vertices
    if (!v.is_array()) fail(field, "expected an array of numbers");
    if (v.size() != expected)
        fail(field, "has " + std::to_string(v.size()) + " values for " + std::to_string(expected) + " points");
    std::vector<double> out;
    out.reserve(v.size());
    for (size_t i = 0; i < v.size(); ++i) out.push_back(number(v[i], field + "[" + std::to_string(i) + "]"));
    return out;
}

Stroke readStroke(const json& js, const std::string& field)
{
    if (!js.is_object()) fail(field, "expected an object");
    Stroke s;
    if (!js.contains("points")) fail(field, "missing 'points'");
    const json& pts = js["points"];
    if (!pts.is_array() || pts.empty()) fail(field + ".points", "expected a non-empty array of [x, y]");
    s.points.reserve(pts.size());
    for (size_t i = 0; i < pts.size(); ++i) {
        const std::string pf = field + ".points[" + std::to_string(i) + "]";
        const json& p = pts[i];
        if (!p.is_array() || p.size() != 2) fail(pf, "expected [x, y]");
        s.points.emplace_back(number(p[0], pf + "[0]"), number(p[1], pf + "[1]"));
    }
    const size_t n = s.points.size();
    if (js.contains("closed")) {
        if (!js["closed"].is_boolean()) fail(field + ".closed", "expected true or false");
        s.closed = js["closed"].get<bool>();
    }
    if (s.closed && n < 3) fail(field, "a closed stroke needs at least 3 points");
    if (!s.closed && n < 2) fail(field, "an open stroke needs at least 2 points");
    s.width = js.contains("width") ? numbers(js["width"], field + ".width", n) : std::vector<double>(n, 1.0);
    for (double w : s.width)
        if (w < 0) fail(field + ".width", "widths must not be negative");
    if (js.contains("time")) s.time = numbers(js["time"], field + ".time", n);
    if (js.contains("pressure")) s.pressure = numbers(js["pressure"], field + ".pressure", n);
    if (js.contains("label")) s.label = text(js["label"], field + ".label");
    if (js.contains("layer")) s.layer = text(js["layer"], field + ".layer");
    if (js.contains("color")) s.color = text(js["color"], field + ".color");
    // Unknown string fields travel along (compatible extensions such as a scribble's "locality").
    for (const auto& item : js.items())
        if (item.value().is_string() && !isStrokeField(item.key())) s.properties[item.key()] = item.value().get<std::string>();
    return s;
}

}  // namespace

StrokeGraph readJsonGraph(std::string_view input)
{
    checkLimit("json_depth", jsonNestingDepth(input, limits().jsonDepth), "JSON", "nesting depth");
    json doc;
    try {
        doc = json::parse(input.begin(), input.end());
    } catch (const json::exception& e) {  // parse_error, and out_of_range for numbers like 1e999
        std::string what = e.what();
        const size_t cut = what.find("] ");
        if (cut != std::string::npos) what = what.substr(cut + 2);
        throw Error("malformed JSON: " + what);
    }
    if (!doc.is_object()) throw Error("not a toonalgo-graph document: expected a JSON object");
    if (!doc.contains("format")) fail("format", "missing (expected \"toonalgo-graph\")");
    if (text(doc["format"], "format") != kFormat) fail("format", "expected \"toonalgo-graph\", found \"" + doc["format"].get<std::string>() + "\"");
    if (!doc.contains("version")) fail("version", "missing");
    if (!doc["version"].is_number_integer() || doc["version"].get<long long>() != kVersion)
        fail("version", "unsupported version " + doc["version"].dump() + " (this reader knows version 1)");
    if (!doc.contains("canvas") || !doc["canvas"].is_object()) fail("canvas", "missing {\"width\": W, \"height\": H}");
    const double cw = number(doc["canvas"].value("width", json()), "canvas.width");
    const double ch = number(doc["canvas"].value("height", json()), "canvas.height");
    if (cw <= 0 || ch <= 0) fail("canvas", "width and height must be positive");
    if (!doc.contains("strokes") || !doc["strokes"].is_array()) fail("strokes", "missing array");

    const json& jstrokes = doc["strokes"];
    checkLimit("strokes", static_cast<std::int64_t>(jstrokes.size()), "JSON", "strokes");
    std::vector<Stroke> strokes;
    strokes.reserve(jstrokes.size());
    std::unordered_set<int> strokeIds;
    bool allHaveIds = true;
    std::int64_t vertices = 0;
    for (size_t i = 0; i < jstrokes.size(); ++i) {
        const std::string field = "strokes[" + std::to_string(i) + "]";
        strokes.push_back(readStroke(jstrokes[i], field));
        vertices += strokes.back().size();
        checkLimit("vertices", vertices, "JSON", "vertices");
        if (jstrokes[i].contains("id")) {
            strokes.back().id = integer(jstrokes[i]["id"], field + ".id");
            if (!strokeIds.insert(strokes.back().id).second) fail(field + ".id", "duplicate stroke id " + std::to_string(strokes.back().id));
        } else {
            allHaveIds = false;
        }
    }
    if (!allHaveIds) {
        // Strokes without ids get fresh ones after the largest given id.
        int next = 0;
        for (int id : strokeIds) next = std::max(next, id + 1);
        for (size_t i = 0; i < jstrokes.size(); ++i)
            if (!jstrokes[i].contains("id")) strokes[i].id = next++;
    }

    const double diagonal = std::hypot(cw, ch);
    if (!doc.contains("nodes")) return graphFromStrokes(std::move(strokes), cw, ch, 1e-6 * diagonal, true);

    // Explicit nodes: strokes refer to them by id.
    const json& jnodes = doc["nodes"];
    if (!jnodes.is_array()) fail("nodes", "expected an array");
    StrokeGraph g;
    g.canvasWidth = cw;
    g.canvasHeight = ch;
    std::unordered_map<int, int> nodeIndex;
    for (size_t i = 0; i < jnodes.size(); ++i) {
        const std::string field = "nodes[" + std::to_string(i) + "]";
        const json& jn = jnodes[i];
        if (!jn.is_object()) fail(field, "expected an object");
        if (!jn.contains("id")) fail(field, "missing 'id'");
        const int id = integer(jn["id"], field + ".id");
        if (nodeIndex.count(id)) fail(field + ".id", "duplicate node id " + std::to_string(id));
        const Vec2 pos(number(jn.value("x", json()), field + ".x"), number(jn.value("y", json()), field + ".y"));
        const int index = g.addNode(pos, id);
        if (jn.contains("salient")) {
            if (!jn["salient"].is_boolean()) fail(field + ".salient", "expected true or false");
            g.node(index).salient = jn["salient"].get<bool>();
        }
        nodeIndex[id] = index;
    }
    const double snap = std::max(1e-3 * diagonal, 1e-9);
    for (size_t i = 0; i < strokes.size(); ++i) {
        const std::string field = "strokes[" + std::to_string(i) + "]";
        const json& js = jstrokes[i];
        Stroke& s = strokes[i];
        auto nodeRef = [&](const char* key) {
            if (!js.contains(key)) fail(field, std::string("missing '") + key + "' (the document has nodes)");
            const int id = integer(js[key], field + "." + key);
            auto it = nodeIndex.find(id);
            if (it == nodeIndex.end()) fail(field + "." + key, "no node with id " + std::to_string(id));
            return it->second;
        };
        s.from = nodeRef("from");
        s.to = nodeRef("to");
        if (s.closed && s.from != s.to) fail(field, "a closed stroke must have from == to");
        // The ends must lie on their nodes; tiny offsets (rounding in hand-made files) are snapped.
        const Vec2 first = s.points.front();
        const Vec2 last = s.closed ? s.points.front() : s.points.back();
        if ((first - g.node(s.from).pos).norm() > snap)
            fail(field, "first point is " + std::to_string((first - g.node(s.from).pos).norm()) + " px away from its node " + std::to_string(g.node(s.from).id));
        if ((last - g.node(s.to).pos).norm() > snap)
            fail(field, "last point is " + std::to_string((last - g.node(s.to).pos).norm()) + " px away from its node " + std::to_string(g.node(s.to).id));
        s.points.front() = g.node(s.from).pos;
        if (!s.closed) s.points.back() = g.node(s.to).pos;
        const int id = s.id;
        g.addStroke(std::move(s), id);
    }
    return g;
}

std::string writeJsonGraph(const StrokeGraph& g) { return writeJsonGraph(g, -1); }

namespace {

// A streaming writer of the old nlohmann-built layout, byte for byte: numbers through nlohmann's own
// shortest round-trip formatting (grisu2, "1.0" for integral doubles), strings through its escaping.
// Building an ordered_json per stroke cost most of writing a 505-stroke frame (issue 14).
class GraphWriter {
public:
    explicit GraphWriter(int decimals) : decimals_(decimals), scale_(decimals >= 0 ? std::pow(10.0, decimals) : 0.0) {}
    std::string out;

    void raw(const char* text) { out += text; }
    void integer(long long v)
    {
        char buf[24];
        const auto r = std::to_chars(buf, buf + sizeof buf, v);
        out.append(buf, static_cast<size_t>(r.ptr - buf));
    }
    void real(double v)  // exact
    {
        if (!std::isfinite(v)) { out += "null"; return; }  // as nlohmann writes them
        char buf[64];
        out.append(buf, static_cast<size_t>(nlohmann::detail::to_chars(buf, buf + sizeof buf, v) - buf));
    }
    void rounded(double v)
    {
        if (scale_ <= 0) return real(v);
        const double r = std::round(v * scale_);
        // A value rounded to ≤ 4 decimals below 10¹⁵ has ≤ 15 significant digits, so its shortest form
        // is those digits: printed from the integer, as nlohmann prints the double (0.5, 12.0, -0.0),
        // at a fraction of grisu2's cost (most of a frame's numbers).
        if (decimals_ > 4 || !(std::abs(r) < 1e15)) return real(r / scale_);
        char buf[32];
        char* p = buf + sizeof buf;  // written backwards: fraction, point, whole part, sign
        unsigned long long whole = static_cast<unsigned long long>(std::abs(r));
        int digits = decimals_;
        while (digits > 0 && whole % 10 == 0) { whole /= 10; --digits; }  // trailing zeros of the fraction
        if (digits == 0) *--p = '0';
        for (int d = 0; d < digits; ++d) { *--p = static_cast<char>('0' + whole % 10); whole /= 10; }
        *--p = '.';
        do { *--p = static_cast<char>('0' + whole % 10); whole /= 10; } while (whole);
        if (std::signbit(r)) *--p = '-';
        out.append(p, static_cast<size_t>(buf + sizeof buf - p));
    }
    void string(const std::string& s) { out += ojson(s).dump(); }  // rare: labels, layers, colours
    void reals(const std::vector<double>& v, bool round)
    {
        out += '[';
        for (size_t i = 0; i < v.size(); ++i) {
            if (i) out += ',';
            round ? rounded(v[i]) : real(v[i]);
        }
        out += ']';
    }

private:
    int decimals_;
    double scale_;
};

}  // namespace

std::string writeJsonGraph(const StrokeGraph& g, int decimals)
{
    GraphWriter w(decimals);
    size_t vertices = 0;
    for (const Stroke& s : g.strokes()) vertices += s.points.size();
    w.out.reserve(256 + 64 * static_cast<size_t>(g.nodeCount()) + 96 * static_cast<size_t>(g.strokeCount()) + 40 * vertices);
    // One node or stroke per line: diff-friendly and still compact.
    w.raw("{\"format\": \"toonalgo-graph\", \"version\": 1,\n \"canvas\": {\"width\":");
    w.real(g.canvasWidth);
    w.raw(",\"height\":");
    w.real(g.canvasHeight);
    w.raw("},\n \"nodes\": [");
    for (int i = 0; i < g.nodeCount(); ++i) {
        const Node& n = g.node(i);
        w.raw(i ? ",\n  {\"id\":" : "\n  {\"id\":");
        w.integer(n.id);
        w.raw(",\"x\":");
        w.rounded(n.pos.x());
        w.raw(",\"y\":");
        w.rounded(n.pos.y());
        w.raw(n.salient ? ",\"salient\":true}" : "}");
    }
    w.raw(g.nodeCount() ? "\n ],\n \"strokes\": [" : "],\n \"strokes\": [");
    for (int i = 0; i < g.strokeCount(); ++i) {
        const Stroke& s = g.stroke(i);
        w.raw(i ? ",\n  {\"id\":" : "\n  {\"id\":");
        w.integer(s.id);
        w.raw(",\"from\":");
        w.integer(g.node(s.from).id);
        w.raw(",\"to\":");
        w.integer(g.node(s.to).id);
        w.raw(s.closed ? ",\"closed\":true,\"points\":[" : ",\"closed\":false,\"points\":[");
        for (size_t k = 0; k < s.points.size(); ++k) {
            w.raw(k ? ",[" : "[");
            w.rounded(s.points[k].x());
            w.raw(",");
            w.rounded(s.points[k].y());
            w.raw("]");
        }
        w.raw("],\"width\":");
        w.reals(s.width, true);
        if (s.hasTime()) { w.raw(",\"time\":"); w.reals(s.time, false); }
        if (s.hasPressure()) { w.raw(",\"pressure\":"); w.reals(s.pressure, false); }
        if (!s.label.empty()) { w.raw(",\"label\":"); w.string(s.label); }
        if (!s.layer.empty()) { w.raw(",\"layer\":"); w.string(s.layer); }
        if (!s.color.empty()) { w.raw(",\"color\":"); w.string(s.color); }
        for (const auto& [key, value] : s.properties) {
            // A property named like a field would overwrite it (the reader never makes one).
            if (isStrokeField(key)) continue;
            w.raw(",");
            w.string(key);
            w.raw(":");
            w.string(value);
        }
        w.raw("}");
    }
    w.raw(g.strokeCount() ? "\n ]}\n" : "]}\n");
    return std::move(w.out);
}

}  // namespace toonalgo
