#include "vectorize_junctions.h"
#include "json_file.h"

#include "toonalgo/core/error.h"
#include "toonalgo/io/graph_file.h"
#include "toonalgo/vectorize/junction_editing.h"
#include "toonalgo/vectorize/junction_guides.h"

#include <algorithm>
#include <cmath>
#include <iostream>

namespace toonalgo::cli {
namespace {

nlohmann::ordered_json xy(const Vec2& p) { return {std::round(p.x() * 1000) / 1000, std::round(p.y() * 1000) / 1000}; }

[[noreturn]] void fail(const std::string& path, size_t i, const std::string& what)
{
    throw Error(path + ": edits[" + std::to_string(i) + "]: " + what);
}

Vec2 pointOf(const nlohmann::json& e, const char* field, const std::string& path, size_t i)
{
    const nlohmann::json& p = e[field];
    if (!p.is_array() || p.size() != 2 || !p[0].is_number() || !p[1].is_number()) fail(path, i, std::string(field) + ": expected [x, y]");
    return {p[0].get<double>(), p[1].get<double>()};
}

nlohmann::ordered_json applyJunctionEditsUnchecked(ReverseDrawing& d, const nlohmann::json& doc, const std::string& path, size_t& i)
{
    if (!doc.is_object() || !doc.contains("edits") || !doc["edits"].is_array()) throw Error(path + ": expected {\"edits\": [ … ]}");
    nlohmann::ordered_json results = nlohmann::ordered_json::array();
    const nlohmann::json& edits = doc["edits"];
    for (i = 0; i < edits.size(); ++i) {
        const nlohmann::json& e = edits[i];
        if (!e.is_object()) fail(path, i, "expected an object");
        int j = -1;
        if (e.contains("junction") && e["junction"].is_number_integer()) j = e["junction"].get<int>();
        else if (e.contains("at")) j = findRegion(d, pointOf(e, "at", path, i), 8.0);
        else fail(path, i, "needs \"junction\" (index) or \"at\" ([x, y])");
        if (j < 0 || j >= static_cast<int>(d.regions.size())) fail(path, i, "no such junction");
        AmbiguousRegion& r = d.regions[j];
        int k = -1;
        if (e.contains("entry") && e["entry"].is_number_integer()) k = e["entry"].get<int>();
        else if (e.contains("entryAt")) k = findEntry(r, pointOf(e, "entryAt", path, i), std::max(4.0, r.radius));
        else fail(path, i, "needs \"entry\" (index) or \"entryAt\" ([x, y])");
        if (k < 0 || k >= static_cast<int>(r.entries.size())) fail(path, i, "junction " + std::to_string(j) + " has no such entry");
        if (!e.contains("option") || !e["option"].is_number_integer()) fail(path, i, "needs an integer \"option\" (see --junctions)");
        const std::vector<EntryOption> options = entryOptions(r, k, d.params.turnThreshold);
        const int o = e["option"].get<int>();
        if (o < 0 || o >= static_cast<int>(options.size()))
            fail(path, i, "entry " + std::to_string(k) + " of junction " + std::to_string(j) + " has options 0.." + std::to_string(options.size() - 1));
        const std::vector<int> changed = applyEntryOption(r, k, options[o]);
        results.push_back({{"edit", i}, {"junction", j}, {"entry", k}, {"option", o}, {"label", options[o].describe(r, k)}, {"changed", changed}});
    }
    return results;
}

}  // namespace

nlohmann::ordered_json applyJunctionEdits(ReverseDrawing& d, const std::string& path)
{
    const nlohmann::json doc = readJsonDocument(path);
    size_t i = 0;
    try {
        return applyJunctionEditsUnchecked(d, doc, path, i);
    } catch (const nlohmann::json::exception& e) {  // a value of the wrong type: the edit's own error
        fail(path, i, jsonErrorText(e));
    }
}

nlohmann::ordered_json applyJunctionGuides(VectorizeResult& result, const std::string& path)
{
    const StrokeGraph guides = loadGraph(path);
    if (guides.strokeCount() == 0) throw Error(path + ": no guide strokes");
    nlohmann::ordered_json out = nlohmann::ordered_json::array();
    for (int i = 0; i < guides.strokeCount(); ++i) {
        const JunctionGuideResult r = applyJunctionGuide(result.junctions, guides.stroke(i).points);
        nlohmann::ordered_json choices = nlohmann::ordered_json::array();
        for (const JunctionGuideChoice& c : r.choices)
            choices.push_back({{"junction", c.junction}, {"from", c.from}, {"to", c.to}, {"candidate", c.candidate},
                               {"strokeCurvature", std::round(c.strokeCurvature * 10) / 10}, {"sharp", c.sharp}, {"changed", c.changed}});
        if (r.choices.empty()) std::cerr << "note: " << path << ": guide " << i << " chose nothing: " << r.reason << "\n";
        out.push_back({{"guide", i}, {"choices", choices}, {"reason", r.reason}});
    }
    reassembleCenterlines(result);
    return out;
}

nlohmann::ordered_json listJunctions(const ReverseDrawing& d)
{
    nlohmann::ordered_json out = {{"format", "toonalgo-junctions"}, {"version", 1}, {"turnThreshold", d.params.turnThreshold}};
    nlohmann::ordered_json list = nlohmann::ordered_json::array();
    for (size_t j = 0; j < d.regions.size(); ++j) {
        const AmbiguousRegion& r = d.regions[j];
        nlohmann::ordered_json jr = {{"index", j}, {"centre", xy(r.centre)}, {"radius", std::round(r.radius * 1000) / 1000}, {"edited", !(r.chosen == r.automatic)}};
        nlohmann::ordered_json entries = nlohmann::ordered_json::array();
        for (size_t k = 0; k < r.entries.size(); ++k) {
            const JunctionEntry& e = r.entries[k];
            nlohmann::ordered_json opts = nlohmann::ordered_json::array();
            int n = 0;
            for (const EntryOption& o : entryOptions(r, static_cast<int>(k), d.params.turnThreshold))
                opts.push_back({{"option", n++}, {"label", o.describe(r, static_cast<int>(k))}, {"centerlines", o.centerlines}, {"prolong", o.extend}, {"sharp", o.sharp}});
            entries.push_back({{"index", k}, {"point", xy(e.point)}, {"inward", xy(e.inward)}, {"width", std::round(2000 * e.radius) / 1000}, {"tip", e.tip},
                               {"prolonged", std::count(r.chosen.extended.begin(), r.chosen.extended.end(), static_cast<int>(k)) > 0}, {"options", opts}});
        }
        nlohmann::ordered_json cands = nlohmann::ordered_json::array();
        for (size_t c = 0; c < r.candidates.size(); ++c)
            cands.push_back({{"index", c}, {"entries", {r.candidates[c].a, r.candidates[c].b}}, {"strokeCurvature", std::round(r.candidates[c].strokeCurvature * 10) / 10},
                             {"chosen", std::count(r.chosen.centerlines.begin(), r.chosen.centerlines.end(), static_cast<int>(c)) > 0}});
        jr["entries"] = entries;
        jr["candidates"] = cands;
        list.push_back(jr);
    }
    out["junctions"] = list;
    return out;
}

}  // namespace toonalgo::cli
