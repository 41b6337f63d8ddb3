#include "inbetween_edits.h"
#include "json_file.h"

#include "toonalgo/core/atomic_file.h"
#include "toonalgo/core/error.h"
#include "toonalgo/io/graph_file.h"

namespace toonalgo::cli {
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

nlohmann::json readEdits(const std::string& path)
{
    const nlohmann::json j = readJsonDocument(path);
    if (!j.is_object() || !j.contains("edits") || !j["edits"].is_array()) throw Error(path + ": expected {\"edits\": [ … ]}");
    return j["edits"];
}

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
            if (!e.contains("file") || !e["file"].is_string()) fail(i, "missing 'file' (the breakdown drawing)");
            if (!e.contains("t") || !e["t"].is_number()) fail(i, "missing number 't'");
            const std::filesystem::path file = base / e["file"].get<std::string>();
            s.addBreakdown(loadGraph(file.string()), e["t"].get<double>());
            r["applied"] = true;
        } else {
            fail(i, "unknown op '" + op + "' (unmatch, seed, lasso, split, merge, trajectory, occlusion, visibility, breakdown)");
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
        fail(i, jsonErrorText(e));
    }
}

}  // namespace toonalgo::cli
