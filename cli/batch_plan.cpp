// Plan parsing and unit expansion (manuals/batch.md): globs relative to the plan, {stem}-style output
// patterns, stages ordered by "after", dependencies between units found through the files they share.
#include "batch_plan.h"

#include "commands.h"
#include "json_file.h"

#include "toonalgo/core/error.h"

#include <glob.h>
#include <fnmatch.h>

#include <algorithm>
#include <filesystem>
#include <map>
#include <set>

namespace fs = std::filesystem;

namespace toonalgo::cli::batch {
namespace {

std::vector<std::string> stringList(const nlohmann::json& v, const std::string& where)
{
    std::vector<std::string> out;
    if (v.is_string()) return {v.get<std::string>()};
    if (!v.is_array()) throw Error(where + ": expected a string or a list of strings");
    for (const auto& x : v) {
        if (!x.is_string()) throw Error(where + ": expected a string or a list of strings");
        out.push_back(x.get<std::string>());
    }
    return out;
}

std::string normal(const std::string& p) { return fs::path(p).lexically_normal().generic_string(); }

// `p` lies inside the folder `dir` (both normalised).
bool inside(const std::string& p, const std::string& dir)
{
    return p.size() > dir.size() && p.compare(0, dir.size(), dir) == 0 && p[dir.size()] == '/';
}

// Real files and folders matching `pattern` (relative to `folder`), relative again, with folders ending in '/'.
std::vector<std::string> globFiles(const std::string& folder, const std::string& pattern)
{
    const bool absolute = fs::path(pattern).is_absolute();
    const std::string full = absolute ? pattern : folder + "/" + pattern;
    glob_t g{};
    std::vector<std::string> out;
    if (::glob(full.c_str(), GLOB_MARK, nullptr, &g) == 0)
        for (size_t i = 0; i < g.gl_pathc; ++i) {
            std::string p = g.gl_pathv[i];
            if (!absolute) p = p.substr(folder.size() + 1);
            const bool dir = !p.empty() && p.back() == '/';
            p = normal(p);
            if (!p.empty() && p.back() == '/') p.pop_back();
            out.push_back(dir ? p + "/" : p);
        }
    ::globfree(&g);
    return out;
}

struct Names {
    std::string stem, name, dir, value, stage;
};

std::string substitute(const std::string& pattern, const Names& n, const std::string& output, const std::string& where)
{
    std::string out;
    for (size_t i = 0; i < pattern.size(); ++i) {
        if (pattern[i] != '{') {
            out += pattern[i];
            continue;
        }
        const size_t close = pattern.find('}', i);
        if (close == std::string::npos) throw Error(where + ": unclosed '{' in \"" + pattern + "\"");
        const std::string key = pattern.substr(i + 1, close - i - 1);
        if (key == "stem") out += n.stem;
        else if (key == "name") out += n.name;
        else if (key == "dir") out += n.dir;
        else if (key == "stage") out += n.stage;
        else if (key == "value" && !n.value.empty()) out += n.value;
        else if (key == "output" && !output.empty()) out += output;
        else throw Error(where + ": unknown placeholder {" + key + "} in \"" + pattern + "\" (known: {stem} {name} {dir} {stage}" +
                         (n.value.empty() ? "" : " {value}") + (output.empty() ? "" : " {output}") + ")");
        i = close;
    }
    return out;
}

struct StageSpec {
    std::string name, command, output, each = "file", files = "*", outputFlag = "-o";
    std::vector<std::string> inputs, args, after, values;
};

StageSpec readStage(const nlohmann::json& s, const std::string& where)
{
    if (!s.is_object()) throw Error(where + ": expected an object");
    static const std::set<std::string> known = {"name", "command", "inputs", "output", "args", "after", "each", "files", "values", "output_flag"};
    for (const auto& [key, value] : s.items())
        if (!known.count(key)) throw Error(where + ": unknown member \"" + key + "\"");
    StageSpec st;
    auto str = [&](const char* key, std::string& into, bool required) {
        if (!s.contains(key)) {
            if (required) throw Error(where + ": missing \"" + key + "\"");
            return;
        }
        if (!s[key].is_string()) throw Error(where + "." + key + ": expected a string");
        into = s[key].get<std::string>();
    };
    str("name", st.name, true);
    str("command", st.command, true);
    str("output", st.output, false);
    str("each", st.each, false);
    str("files", st.files, false);
    str("output_flag", st.outputFlag, false);
    if (!s.contains("inputs")) throw Error(where + ": missing \"inputs\"");
    st.inputs = stringList(s["inputs"], where + ".inputs");
    if (s.contains("args")) st.args = stringList(s["args"], where + ".args");
    if (s.contains("after")) st.after = stringList(s["after"], where + ".after");
    if (s.contains("values")) {
        if (!s["values"].is_array() || s["values"].empty()) throw Error(where + ".values: expected a non-empty list");
        for (const auto& v : s["values"]) st.values.push_back(v.is_string() ? v.get<std::string>() : v.dump());
    }
    if (st.each != "file" && st.each != "folder" && st.each != "all")
        throw Error(where + ".each: expected \"file\", \"folder\" or \"all\", got \"" + st.each + "\"");
    if (st.name.empty() || st.name.find_first_of("/ \t:") != std::string::npos)
        throw Error(where + ".name: expected a word without '/', ':' or spaces");
    if (st.command == "batch" || st.command == "demo") throw Error(where + ".command: \"" + st.command + "\" cannot be a unit");
    const auto& table = commands();
    if (std::none_of(table.begin(), table.end(), [&](const Command& c) { return st.command == c.name; }))
        throw Error(where + ".command: unknown command \"" + st.command + "\" (see 'toonalgo --help')");
    return st;
}

// Expands one stage. `visible` are planned outputs of its ancestors (they may not exist yet); `others`
// are other stages' planned outputs: a glob matching one of them is a plan error (the units would differ
// between the first run and the next), reported when `strict`.
std::vector<Unit> expand(const StageSpec& st, const std::string& folder, const std::set<std::string>& visible,
                         const std::map<std::string, std::string>& others, bool strict, const std::string& work, const std::string& where)
{
    std::set<std::string> files, folders;
    for (const std::string& pattern : st.inputs) {
        std::vector<std::string> found = globFiles(folder, pattern);
        for (const std::string& v : visible)
            if (::fnmatch(normal(pattern).c_str(), v.c_str(), FNM_PATHNAME) == 0) found.push_back(v);
        for (std::string p : found) {
            const bool dir = p.back() == '/';
            if (dir) p.pop_back();
            if (p == work || inside(p, work) || p.find(".toonalgo-tmp-") != std::string::npos) continue;
            const auto other = others.find(p);
            if (other != others.end() && strict)
                throw Error(where + ": its inputs match " + p + ", which stage " + other->second + " writes (add \"after\": \"" +
                            other->second + "\", or change the patterns)");
            (dir ? folders : files).insert(p);
        }
    }
    if (st.each == "folder") {
        for (const std::string& f : files)
            if (!visible.count(f)) throw Error(where + ": \"" + f + "\" is a file; \"each\": \"folder\" takes folders");
        folders.insert(files.begin(), files.end());
    } else if (!folders.empty()) {
        throw Error(where + ": \"" + *folders.begin() + "\" is a folder (use \"each\": \"folder\", or a glob of files)");
    }
    if (files.empty() && folders.empty()) throw Error(where + ": no input matches " + nlohmann::json(st.inputs).dump());

    struct Group {
        std::vector<std::string> inputs;
        Names names;
    };
    std::vector<Group> groups;
    auto namesOf = [&](const std::string& p) {
        const fs::path path(p);
        const std::string dir = path.parent_path().generic_string();
        return Names{path.stem().string(), path.filename().string(), dir.empty() ? "." : dir, "", st.name};
    };
    if (st.each == "file") {
        for (const std::string& f : files) groups.push_back({{f}, namesOf(f)});
    } else if (st.each == "all") {
        groups.push_back({{files.begin(), files.end()}, Names{st.name, st.name, ".", "", st.name}});
    } else {
        for (const std::string& d : folders) {
            Group g{{}, namesOf(d)};
            if (visible.count(d)) {
                g.inputs = {d};  // an earlier stage's folder output: its files are known only once it ran
            } else {
                for (std::string p : globFiles(folder, d + "/" + st.files))
                    if (p.back() != '/') g.inputs.push_back(p);
                if (g.inputs.empty()) throw Error(where + ": the folder \"" + d + "\" holds no " + st.files);
            }
            groups.push_back(std::move(g));
        }
    }
    std::vector<Unit> units;
    const std::vector<std::string> values = st.values.empty() ? std::vector<std::string>{""} : st.values;
    for (const Group& g : groups)
        for (const std::string& value : values) {
            Names n = g.names;
            n.value = value;
            if (!st.values.empty() && n.value.empty()) n.value = "\"\"";
            Unit u;
            u.inputs = g.inputs;
            u.argv = {st.command};
            u.argv.insert(u.argv.end(), g.inputs.begin(), g.inputs.end());
            if (!st.output.empty()) {
                u.output = normal(substitute(st.output, n, "", where + ".output"));
                if (!st.outputFlag.empty()) u.argv.push_back(st.outputFlag);
                u.outputArg = static_cast<int>(u.argv.size());
                u.argv.push_back(u.output);
            }
            for (const std::string& arg : st.args) u.argv.push_back(substitute(arg, n, u.output, where + ".args"));
            units.push_back(std::move(u));
        }
    return units;
}

// Every output differs from every other unit's output and from every input it does not feed; no input
// lies inside a folder output (the runner replaces that folder as a whole).
void refuseCollisions(const Plan& plan)
{
    std::map<std::string, UnitId> producer;
    for (int s = 0; s < static_cast<int>(plan.stages.size()); ++s)
        for (int i = 0; i < static_cast<int>(plan.stages[s].units.size()); ++i) {
            const std::string& out = plan.stages[s].units[i].output;
            if (out.empty()) continue;
            const std::string abs = normal(plan.folder + "/" + out);
            if (abs == plan.path) throw Error(plan.path + ": " + unitName(plan, {s, i}) + " would overwrite the plan");
            const auto [it, fresh] = producer.emplace(out, UnitId{s, i});
            if (!fresh)
                throw Error(plan.path + ": " + unitName(plan, it->second) + " and " + unitName(plan, {s, i}) + " both write " + out +
                            " (make the output pattern unique, e.g. with {stem})");
        }
    for (int s = 0; s < static_cast<int>(plan.stages.size()); ++s)
        for (int i = 0; i < static_cast<int>(plan.stages[s].units.size()); ++i)
            for (const std::string& in : plan.stages[s].units[i].inputs)
                for (const auto& [out, by] : producer) {
                    const bool same = in == out, within = inside(in, out);
                    if (!same && !within) continue;
                    const auto& deps = plan.stages[s].units[i].deps;
                    if (same && std::find(deps.begin(), deps.end(), by) != deps.end()) continue;  // it reads what an earlier unit wrote
                    throw Error(plan.path + ": the output " + out + " of " + unitName(plan, by) + " would overwrite the input " + in +
                                " of " + unitName(plan, {s, i}) + " (outputs never go over inputs; choose another output pattern)");
                }
}

}  // namespace

std::string unitName(const Plan& plan, UnitId id) { return plan.stages[id.stage].name + "/" + std::to_string(id.index); }

std::string shellQuote(const std::string& a)
{
    if (!a.empty() && a.find_first_of(" \t\n'\"\\$`*?[]{}()<>|&;#~!") == std::string::npos) return a;
    std::string q = "'";
    for (char c : a) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return q + "'";
}

std::string commandLine(const Unit& unit)
{
    std::string line = "toonalgo";
    for (const std::string& a : unit.argv) line += " " + shellQuote(a);
    return line;
}

Plan loadPlan(const std::string& planPath, const std::string& workFolder)
{
    Plan plan;
    std::error_code ec;
    plan.path = normal(fs::absolute(planPath, ec).string());
    plan.folder = fs::path(plan.path).parent_path().string();
    plan.name = fs::path(plan.path).stem().string();
    const nlohmann::json doc = readJsonDocument(planPath);
    if (!doc.is_object() || !doc.contains("stages") || !doc["stages"].is_array() || doc["stages"].empty())
        throw Error(planPath + ": expected {\"stages\": [ … ]} with at least one stage");
    std::vector<StageSpec> specs;
    std::map<std::string, int> index;
    for (size_t s = 0; s < doc["stages"].size(); ++s) {
        const std::string where = planPath + ": stages[" + std::to_string(s) + "]";
        specs.push_back(readStage(doc["stages"][s], where));
        if (!index.emplace(specs.back().name, static_cast<int>(s)).second) throw Error(where + ": a second stage named \"" + specs.back().name + "\"");
        Stage st;
        st.name = specs.back().name;
        st.command = specs.back().command;
        st.after = specs.back().after;
        for (const std::string& a : st.after) {
            const auto it = index.find(a);
            if (it == index.end() || it->second == static_cast<int>(s))
                throw Error(where + ".after: \"" + a + "\" is not an earlier stage (stages run in plan order)");
            st.afterIndex.push_back(it->second);
        }
        plan.stages.push_back(std::move(st));
    }
    const std::string work = normal(fs::relative(workFolder, plan.folder, ec).generic_string());
    // Ancestors: the stages a stage waits for, directly or not.
    std::vector<std::set<int>> ancestors(plan.stages.size());
    for (size_t s = 0; s < plan.stages.size(); ++s)
        for (int a : plan.stages[s].afterIndex) {
            ancestors[s].insert(a);
            ancestors[s].insert(ancestors[a].begin(), ancestors[a].end());
        }
    // Two passes: the first finds every stage's outputs, the second refuses a glob that picks up the output
    // of a stage it does not wait for (else a re-run would expand to other units than the first run).
    std::vector<std::set<std::string>> outputs(plan.stages.size());
    for (int pass = 0; pass < 2; ++pass) {
        std::vector<std::set<std::string>> next(plan.stages.size());
        for (size_t s = 0; s < plan.stages.size(); ++s) {
            std::set<std::string> visible;
            std::map<std::string, std::string> others;
            for (size_t o = 0; o < plan.stages.size(); ++o) {
                const std::set<std::string>& known = o < s ? next[o] : outputs[o];  // later stages: last pass's
                if (ancestors[s].count(static_cast<int>(o))) visible.insert(known.begin(), known.end());
                else if (o != s)  // its own outputs over its inputs: refuseCollisions says so
                    for (const std::string& k : known) others.emplace(k, plan.stages[o].name);
            }
            plan.stages[s].units = expand(specs[s], plan.folder, visible, others, pass == 1, work, planPath + ": stage " + specs[s].name);
            for (const Unit& u : plan.stages[s].units)
                if (!u.output.empty()) next[s].insert(u.output);
        }
        outputs = std::move(next);
    }
    // Dependencies through files; an `after` stage none of whose outputs a unit reads must finish as a whole.
    for (auto& st : plan.stages) {
        st.afterCorresponds.assign(st.afterIndex.size(), true);
        for (size_t i = 0; i < st.units.size(); ++i) {
            Unit& u = st.units[i];
            for (size_t k = 0; k < st.afterIndex.size(); ++k) {
                const int a = st.afterIndex[k];
                const auto& theirs = plan.stages[a].units;
                std::vector<UnitId> found;
                for (size_t j = 0; j < theirs.size(); ++j)
                    for (const std::string& in : u.inputs)
                        if (!theirs[j].output.empty() && (in == theirs[j].output || inside(in, theirs[j].output))) {
                            found.push_back({a, static_cast<int>(j)});
                            break;
                        }
                if (found.empty())
                    for (size_t j = 0; j < theirs.size(); ++j) found.push_back({a, static_cast<int>(j)});
                if (!(theirs.size() == st.units.size() && found.size() == 1 && found[0].index == static_cast<int>(i)))
                    st.afterCorresponds[k] = false;
                u.deps.insert(u.deps.end(), found.begin(), found.end());
            }
        }
    }
    refuseCollisions(plan);
    return plan;
}

}  // namespace toonalgo::cli::batch
