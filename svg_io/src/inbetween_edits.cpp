// The edits of an inbetweening session, and guide strokes, as JSON (manuals/inbetweening.md).
#include "toonalgo/io/inbetween_edits.h"

#include "toonalgo/core/error.h"
#include "toonalgo/io/graph_file.h"
#include "toonalgo/io/json_graph.h"

#include <cmath>
#include <cstdlib>

namespace toonalgo {
namespace {

[[noreturn]] void fail(size_t i, const std::string& what) { throw Error("edits[" + std::to_string(i) + "]: " + what); }

Polyline polyline(const nlohmann::json& e, const char* field, size_t i, size_t minPoints)
{
    if (!e.contains(field) || !e[field].is_array()) fail(i, std::string("missing '") + field + "' ([[x, y], …])");
    Polyline out;
    for (const auto& p : e[field]) {
        if (!p.is_array() || p.size() != 2 || !p[0].is_number() || !p[1].is_number()) fail(i, std::string(field) + ": expected [x, y] pairs");
        out.emplace_back(p[0].get<double>(), p[1].get<double>());
    }
    if (out.size() < minPoints) fail(i, std::string(field) + " needs at least " + std::to_string(minPoints) + " points");
    return out;
}

Key keyOf(const nlohmann::json& e, size_t i)
{
    const std::string k = e.value("key", "a");
    if (k == "a" || k == "A") return Key::A;
    if (k == "b" || k == "B") return Key::B;
    fail(i, "key must be \"a\" or \"b\"");
}

int integer(const nlohmann::json& e, const char* field, size_t i)
{
    if (!e.contains(field) || !e[field].is_number_integer()) fail(i, std::string("missing integer '") + field + "'");
    return e[field].get<int>();
}

}  // namespace

namespace {

// The edits in order; a value of the wrong JSON type anywhere (nlohmann's type_error, out_of_range)
// is reported as the edit's own one-line error, like every other malformed entry.
nlohmann::ordered_json applyEditsUnchecked(InbetweenSession& s, const nlohmann::json& edits, const std::filesystem::path& base, int interval,
                                           size_t& i)
{
    nlohmann::ordered_json results = nlohmann::ordered_json::array();
    for (i = 0; i < edits.size(); ++i) {
        const nlohmann::json& e = edits[i];
        if (!e.is_object() || !e.contains("op") || !e["op"].is_string()) fail(i, "expected an object with an \"op\"");
        if (e.value("interval", 0) != interval) continue;
        const std::string op = e["op"];
        nlohmann::ordered_json r = {{"edit", i}, {"op", op}};
        if (op == "unmatch") {
            const int n = s.unmatchAlong(keyOf(e, i), polyline(e, "guide", i, 2), e.value("radius", 4.0));
            r["applied"] = n > 0;
            r["unmatched"] = n;
        } else if (op == "seed") {
            r["applied"] = s.addSeed(integer(e, "a", i), integer(e, "b", i));
        } else if (op == "lasso") {
            r["applied"] = s.addLassoSeed(polyline(e, "polygon", i, 3));
        } else if (op == "split") {
            r["applied"] = s.splitAlong(polyline(e, "guide", i, 2), e.value("radius", 6.0));
        } else if (op == "merge") {
            r["applied"] = s.mergeAlong(keyOf(e, i), polyline(e, "guide", i, 2), e.value("radius", 6.0));
        } else if (op == "trajectory") {
            r["applied"] = s.redrawTrajectory(polyline(e, "guide", i, 2), e.value("radius", 6.0));
        } else if (op == "occlusion") {
            const int pieces = s.extendOccluded(keyOf(e, i), polyline(e, "guide", i, 2), e.value("radius", 6.0));
            r["applied"] = pieces > 0;
            r["pieces"] = pieces;
        } else if (op == "visibility") {
            if (!e.contains("visible") || !e["visible"].is_boolean()) fail(i, "missing boolean 'visible'");
            s.setPieceVisible(keyOf(e, i), integer(e, "stroke", i), integer(e, "piece", i), e["visible"].get<bool>());
            r["applied"] = true;
        } else if (op == "breakdown") {
            if (!e.contains("t") || !e["t"].is_number()) fail(i, "missing number 't'");
            // The drawing in a file (relative to the edits file) or inline (a toonalgo-graph object).
            if (e.contains("graph") && e["graph"].is_object()) {
                s.addBreakdown(readJsonGraph(e["graph"].dump()), e["t"].get<double>());
            } else {
                if (!e.contains("file") || !e["file"].is_string()) fail(i, "missing 'file' or 'graph' (the breakdown drawing)");
                s.addBreakdown(loadGraph((base / e["file"].get<std::string>()).string()), e["t"].get<double>());
            }
            r["applied"] = true;
        } else if (op == "timing") {
            // The interval's t values ("t", default: the current ones), eased by "ease" (default linear).
            std::vector<double> t = s.timing();
            if (e.contains("t")) {
                if (!e["t"].is_array() || e["t"].empty()) fail(i, "'t' must be a non-empty array of numbers in [0, 1]");
                t = e["t"].get<std::vector<double>>();
            }
            const std::string ease = e.value("ease", "linear");
            Ease mode = Ease::Linear;
            if (ease == "in") mode = Ease::In;
            else if (ease == "out") mode = Ease::Out;
            else if (ease == "inout") mode = Ease::InOut;
            else if (ease != "linear") fail(i, "ease must be linear, in, out or inout");
            for (double& x : t) x = applyEase(x, mode);
            s.setTiming(t);
            r["applied"] = true;
            r["t"] = s.timing();
        } else {
            fail(i, "unknown op '" + op + "' (unmatch, seed, lasso, split, merge, trajectory, occlusion, visibility, breakdown, timing)");
        }
        results.push_back(r);
    }
    return results;
}

}  // namespace

nlohmann::ordered_json applyEdits(InbetweenSession& s, const nlohmann::json& edits, const std::filesystem::path& base, int interval)
{
    if (!edits.is_array()) throw Error("edits: expected an array");
    size_t i = 0;
    try {
        return applyEditsUnchecked(s, edits, base, interval, i);
    } catch (const nlohmann::json::exception& e) {
        const std::string what = e.what();  // without nlohmann's "[json.exception.…] " prefix
        const size_t cut = what.find("] ");
        fail(i, cut == std::string::npos ? what : what.substr(cut + 2));
    }
}

namespace {

nlohmann::ordered_json points(const Polyline& line)
{
    nlohmann::ordered_json out = nlohmann::ordered_json::array();
    for (const Vec2& p : line) out.push_back({p.x(), p.y()});
    return out;
}

}  // namespace

nlohmann::ordered_json guideResultJson(const GuideResult& r)
{
    const char* key = r.key == Key::A ? "a" : "b";
    nlohmann::ordered_json j = {{"mode", guideModeName(r.mode)}, {"op", r.op}, {"applied", r.applied}, {"detail", r.detail}};
    nlohmann::ordered_json edit;
    if (r.op == "unmatch") {
        j["key"] = key;
        j["unmatched"] = r.count;
        edit = {{"op", "unmatch"}, {"key", key}, {"guide", points(r.guide)}, {"radius", GuideParams{}.alongRadius}};
    } else if (r.op == "seed") {
        j["a"] = r.strokeA;
        j["b"] = r.strokeB;
        j["new_pairs"] = r.count;
        edit = {{"op", "seed"}, {"a", r.strokeA}, {"b", r.strokeB}};
    } else if (r.op == "split") {
        j["a"] = r.strokeA;
        j["b"] = r.strokeB;
        edit = {{"op", "split"}, {"guide", points(r.guide)}};
    } else if (r.op == "merge") {
        j["key"] = key;
        j["stroke"] = r.strokeA;
        edit = {{"op", "merge"}, {"key", key}, {"guide", points(r.guide)}};
    } else if (r.op == "trajectory") {
        j["node"] = r.node;
        edit = {{"op", "trajectory"}, {"guide", points(r.guide)}};
    } else if (r.op == "occlusion") {
        j["key"] = key;
        j["stroke"] = r.strokeA;
        j["pieces"] = r.count;
        edit = {{"op", "occlusion"}, {"key", key}, {"guide", points(r.guide)}};
    }
    if (r.applied) j["edit"] = edit;
    return j;
}

nlohmann::ordered_json applyGuides(InbetweenSession& session, const StrokeGraph& guides, int interval)
{
    nlohmann::ordered_json results = nlohmann::ordered_json::array();
    for (int i = 0; i < guides.strokeCount(); ++i) {
        const Stroke& g = guides.stroke(i);
        const std::string where = "guides: stroke " + std::to_string(i) + " (id " + std::to_string(g.id) + ")";
        auto number = [&](const char* name, double fallback) {
            const auto it = g.properties.find(name);
            if (it == g.properties.end()) return fallback;
            char* end = nullptr;
            const double v = std::strtod(it->second.c_str(), &end);
            if (it->second.empty() || *end || !std::isfinite(v) || v < 0) throw Error(where + ": '" + name + "' must be a number ≥ 0, got '" + it->second + "'");
            return v;
        };
        if (static_cast<int>(number("interval", 0)) != interval) continue;
        const auto mode = g.properties.find("mode");
        if (mode == g.properties.end()) throw Error(where + ": missing \"mode\" (correspondence, salient, trajectory, occlusion)");
        GuideMode m;
        try {
            m = guideModeFromName(mode->second);
        } catch (const Error& e) {
            throw Error(where + ": " + e.what());
        }
        GuideParams p;
        p.radius = number("radius", p.radius);
        Polyline line = g.points;
        if (g.closed) line.push_back(line.front());
        nlohmann::ordered_json r = {{"guide", i}};
        r.update(guideResultJson(applyGuide(session, m, line, p)));
        results.push_back(r);
    }
    return results;
}

}  // namespace toonalgo
