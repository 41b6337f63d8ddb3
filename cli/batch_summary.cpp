// The summary page of a batch run: counts, a timeline (one bar per unit from start to end, in as many
// lanes as ran at once) and a table of the units, failures first.
#include "batch_summary.h"

#include "toonalgo/core/atomic_file.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <sstream>

namespace fs = std::filesystem;

namespace toonalgo::cli::batch {
namespace {

std::string escape(const std::string& s)
{
    std::string o;
    for (char c : s) {
        if (c == '<') o += "&lt;";
        else if (c == '>') o += "&gt;";
        else if (c == '&') o += "&amp;";
        else if (c == '"') o += "&quot;";
        else o += c;
    }
    return o;
}

std::string fixed(double v, int digits)
{
    char b[32];
    std::snprintf(b, sizeof b, "%.*f", digits, v);
    return b;
}

const char* colour(const std::string& state)
{
    if (state == "done") return "#3a7";
    if (state == "skipped") return "#9bd";
    if (state == "failed") return "#d33";
    return "#e90";  // blocked, not run
}

std::string timeline(const nlohmann::ordered_json& units)
{
    struct Bar {
        double a, b;
        std::string state, label;
    };
    std::vector<Bar> bars;
    double t0 = INFINITY, t1 = -INFINITY;
    for (const auto& u : units) {
        if (u["state"] != "done" && u["state"] != "failed") continue;  // skipped units ran in an earlier run
        if (!u.contains("started")) continue;
        bars.push_back({u["started"].get<double>(), u["finished"].get<double>(), u["state"], u["unit"]});
        t0 = std::min(t0, bars.back().a);
        t1 = std::max(t1, bars.back().b);
    }
    if (bars.empty()) return "";
    std::sort(bars.begin(), bars.end(), [](const Bar& x, const Bar& y) { return x.a < y.a; });
    std::vector<double> laneEnd;
    std::vector<int> lane(bars.size());
    for (size_t i = 0; i < bars.size(); ++i) {
        size_t l = 0;
        while (l < laneEnd.size() && laneEnd[l] > bars[i].a + 1e-6) ++l;
        if (l == laneEnd.size()) laneEnd.push_back(0);
        laneEnd[l] = bars[i].b;
        lane[i] = static_cast<int>(l);
    }
    const double width = 900, rowH = 14, span = std::max(t1 - t0, 1e-3);
    std::ostringstream s;
    s << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << width + 60 << "\" height=\"" << laneEnd.size() * rowH + 30 << "\" style=\"font:11px sans-serif\">\n";
    for (size_t i = 0; i < bars.size(); ++i)
        s << "<rect x=\"" << fixed(50 + (bars[i].a - t0) / span * width, 1) << "\" y=\"" << lane[i] * rowH << "\" width=\""
          << fixed(std::max(1.0, (bars[i].b - bars[i].a) / span * width), 1) << "\" height=\"" << rowH - 2 << "\" fill=\""
          << colour(bars[i].state) << "\"><title>" << escape(bars[i].label) << ": " << fixed(bars[i].b - bars[i].a, 2) << " s</title></rect>\n";
    for (int k = 0; k <= 4; ++k)
        s << "<text x=\"" << 50 + k * width / 4 << "\" y=\"" << laneEnd.size() * rowH + 20 << "\" text-anchor=\"middle\">"
          << fixed(k * span / 4, 1) << " s</text>\n";
    s << "<text x=\"0\" y=\"10\">" << laneEnd.size() << " lanes</text></svg>\n";
    return s.str();
}

}  // namespace

nlohmann::ordered_json summarize(const Plan& plan, const WorkFolder& work, const Outcomes& outcomes, const std::string& backend,
                                 double wallSeconds)
{
    nlohmann::ordered_json sum = {{"plan", plan.path}, {"backend", backend}, {"wall_seconds", wallSeconds}};
    std::map<std::string, int> counts = {{"done", 0}, {"skipped", 0}, {"failed", 0}, {"blocked", 0}, {"not run", 0}};
    nlohmann::ordered_json stages = nlohmann::ordered_json::array(), units = nlohmann::ordered_json::array();
    for (size_t s = 0; s < plan.stages.size(); ++s) {
        std::map<std::string, int> sc;
        double seconds = 0, cpu = 0;
        for (size_t i = 0; i < plan.stages[s].units.size(); ++i) {
            const UnitId id{static_cast<int>(s), static_cast<int>(i)};
            const Outcome& o = outcomes[s][i];
            const std::string state = stateName(o.state);
            ++counts[state];
            ++sc[state];
            nlohmann::ordered_json u = {{"unit", unitName(plan, id)}, {"state", state},
                                        {"command_line", commandLine(plan.stages[s].units[i])},
                                        {"output", plan.stages[s].units[i].output},
                                        {"log", fs::relative(work.log(plan, id), work.root).string()}};
            if (o.record.is_object()) {
                for (const char* key : {"seconds", "cpu_seconds", "started", "finished", "exit_code", "host", "error"})
                    if (o.record.contains(key)) u[key] = o.record[key];
                if (o.state == State::done) {
                    seconds += o.record.value("seconds", 0.0);
                    cpu += o.record.value("cpu_seconds", 0.0);
                }
            }
            units.push_back(std::move(u));
        }
        nlohmann::ordered_json st = {{"name", plan.stages[s].name}, {"command", plan.stages[s].command},
                                     {"units", plan.stages[s].units.size()}, {"unit_seconds", seconds}, {"unit_cpu_seconds", cpu}};
        for (const auto& [k, n] : sc) st[k] = n;
        stages.push_back(std::move(st));
    }
    sum["counts"] = counts;
    sum["stages"] = stages;
    sum["units"] = units;
    return sum;
}

std::string writeSummary(const WorkFolder& work, const nlohmann::ordered_json& sum)
{
    writeFileAtomically(work.root + "/summary.json", sum.dump(1) + "\n");
    std::ostringstream h;
    h << "<!doctype html><meta charset=\"utf-8\"><title>toonalgo batch</title>\n"
      << "<style>body{font:14px sans-serif;margin:2em}td,th{padding:2px 8px;text-align:left;vertical-align:top}"
         "code{font-size:12px}.failed,.blocked,.not{background:#fdd}</style>\n"
      << "<h1>toonalgo batch</h1>\n<p>" << escape(sum["plan"]) << " on <b>" << escape(sum["backend"]) << "</b>, "
      << fixed(sum["wall_seconds"].get<double>(), 1) << " s wall time.</p>\n<p>";
    for (const auto& [k, n] : sum["counts"].items())
        h << "<span style=\"color:" << colour(k) << "\">■</span> " << k << ": <b>" << n.get<int>() << "</b> &nbsp; ";
    h << "</p>\n<h2>Stages</h2>\n<table><tr><th>stage</th><th>command</th><th>units</th><th>done</th><th>skipped</th><th>failed</th>"
         "<th>blocked</th><th>unit time (s)</th><th>CPU (s)</th></tr>\n";
    for (const auto& st : sum["stages"])
        h << "<tr><td>" << escape(st["name"]) << "</td><td>" << escape(st["command"]) << "</td><td>" << st["units"] << "</td><td>"
          << st.value("done", 0) << "</td><td>" << st.value("skipped", 0) << "</td><td>" << st.value("failed", 0) << "</td><td>"
          << st.value("blocked", 0) + st.value("not run", 0) << "</td><td>" << fixed(st["unit_seconds"], 2) << "</td><td>"
          << fixed(st["unit_cpu_seconds"], 2) << "</td></tr>\n";
    const std::string picture = timeline(sum["units"]);
    if (!picture.empty()) writeFileAtomically(work.root + "/timeline.svg", picture);
    h << "</table>\n<h2>Timeline of this run</h2>\n" << (picture.empty() ? "<p>No unit ran in this run.</p>\n" : picture) << "<h2>Units</h2>\n"
      << "<table><tr><th>unit</th><th>state</th><th>s</th><th>CPU s</th><th>command line (run in the plan's folder)</th><th>log</th></tr>\n";
    std::vector<const nlohmann::ordered_json*> rows;
    for (const auto& u : sum["units"]) rows.push_back(&u);
    std::stable_sort(rows.begin(), rows.end(), [](auto* a, auto* b) {
        auto bad = [](auto* u) { return (*u)["state"] != "done" && (*u)["state"] != "skipped"; };
        return bad(a) && !bad(b);
    });
    for (const auto* u : rows) {
        const std::string state = (*u)["state"];
        h << "<tr class=\"" << state.substr(0, state.find(' ')) << "\"><td>" << escape((*u)["unit"]) << "</td><td>" << state << "</td><td>"
          << (u->contains("seconds") ? fixed((*u)["seconds"], 2) : "") << "</td><td>"
          << (u->contains("cpu_seconds") ? fixed((*u)["cpu_seconds"], 2) : "") << "</td><td><code>" << escape((*u)["command_line"]) << "</code>";
        if (u->contains("error")) h << "<br><code>" << escape((*u)["error"]) << "</code>";
        h << "</td><td><a href=\"" << escape((*u)["log"]) << "\">log</a></td></tr>\n";
    }
    h << "</table>\n";
    const std::string path = work.root + "/summary.html";
    writeFileAtomically(path, h.str());
    return path;
}

}  // namespace toonalgo::cli::batch
