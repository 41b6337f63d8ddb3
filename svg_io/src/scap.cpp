// .scap sketches (StrokeStrip): see scap.h for the layout and the time convention.
#include "toonalgo/io/scap.h"

#include "number_format.h"
#include "toonalgo/core/build_nodes.h"
#include "toonalgo/core/error.h"

#include <cmath>
#include <map>
#include <sstream>

namespace toonalgo {
namespace {

constexpr double kStrokePeriodMs = 1000.0;  // stroke k starts at k·1000 ms
constexpr double kStrokeDurationMs = 500.0;

[[noreturn]] void fail(int line, const std::string& what) { throw Error("scap line " + std::to_string(line) + ": " + what); }

}  // namespace

StrokeGraph readScap(std::string_view text)
{
    std::istringstream in{std::string(text)};
    std::string line;
    int lineNo = 0;
    double width = 0, height = 0, thickness = 1.0;
    bool haveSize = false;
    std::vector<Stroke> strokes;
    Stroke* current = nullptr;
    double strokeThickness = 1.0;
    while (std::getline(in, line)) {
        ++lineNo;
        std::istringstream ls(line);
        std::string tok;
        if (!(ls >> tok)) continue;
        if (tok == "{") {
            if (current) fail(lineNo, "'{' inside a stroke");
            strokes.emplace_back();
            current = &strokes.back();
            strokeThickness = thickness;
            continue;
        }
        if (tok == "}") {
            if (!current) fail(lineNo, "'}' without a stroke");
            current = nullptr;
            continue;
        }
        if (tok[0] == '#') {
            std::istringstream fs(line.substr(line.find('#') + 1));
            if (!current) {
                // After the header, '#' lines between strokes are annotations (StrokeStrip writes
                // split records such as "#154 [0, 18) --> #280"): not geometry, skipped.
                if (haveSize) continue;
                if (!(fs >> width >> height) || !(width > 0) || !(height > 0)) fail(lineNo, "expected '#width height'");
                haveSize = true;
            } else {
                long id = 0, cluster = 0;
                if (!(fs >> id)) fail(lineNo, "expected '#stroke_id cluster_id'");
                current->id = static_cast<int>(id);
                if (fs >> cluster) current->label = std::to_string(cluster);
            }
            continue;
        }
        if (tok[0] == '@') {
            const double t = std::strtod(line.substr(line.find('@') + 1).c_str(), nullptr);
            if (!(t > 0) || !std::isfinite(t)) fail(lineNo, "expected '@thickness' with a positive number");
            (current ? strokeThickness : thickness) = t;
            continue;
        }
        if (!current) fail(lineNo, "point outside a stroke");
        std::istringstream ps(line);
        double x, y, p = 0;
        if (!(ps >> x >> y) || !std::isfinite(x) || !std::isfinite(y)) fail(lineNo, "expected 'x y pressure'");
        ps >> p;
        current->points.emplace_back(x, y);
        current->pressure.push_back(std::isfinite(p) ? p : 0.0);
        current->width.push_back(strokeThickness);
    }
    if (!haveSize) throw Error("not a .scap sketch: missing '#width height' header");
    if (current) throw Error("scap: the last stroke is not closed with '}'");

    std::vector<Stroke> kept;
    std::map<int, int> seen;
    for (size_t k = 0; k < strokes.size(); ++k) {
        Stroke& s = strokes[k];
        if (s.points.size() < 2) continue;  // a tap, not a line
        if (seen.count(s.id)) s.id = -1;    // duplicate id in the file: renumbered below
        else seen[s.id] = 1;
        const double n = static_cast<double>(s.points.size());
        s.time.resize(s.points.size());
        for (size_t i = 0; i < s.points.size(); ++i)
            s.time[i] = static_cast<double>(k) * kStrokePeriodMs + kStrokeDurationMs * static_cast<double>(i) / (n - 1);
        bool anyPressure = false;
        for (double p : s.pressure) anyPressure = anyPressure || p != 0;
        if (!anyPressure) s.pressure.clear();
        kept.push_back(std::move(s));
    }
    int next = 0;
    for (const auto& kv : seen) next = std::max(next, kv.first + 1);
    for (Stroke& s : kept)
        if (s.id < 0) s.id = next++;
    return graphFromStrokes(std::move(kept), width, height, 1e-6 * std::hypot(width, height), true);
}

std::string writeScap(const StrokeGraph& g)
{
    using detail::formatNumber;
    double thickness = 1.0;
    if (g.strokeCount() > 0) thickness = g.stroke(0).meanWidth();
    std::string out = "#" + formatNumber(g.canvasWidth) + "\t" + formatNumber(g.canvasHeight) + "\n@" + formatNumber(thickness) + "\n";
    std::map<std::string, int> clusters;  // labels that are not integers get numbers
    for (const Stroke& s : g.strokes()) {
        int cluster;
        char* end = nullptr;
        const long asNumber = std::strtol(s.label.c_str(), &end, 10);
        if (!s.label.empty() && end && *end == 0) cluster = static_cast<int>(asNumber);
        else {
            auto it = clusters.find(s.label);
            if (it == clusters.end()) it = clusters.emplace(s.label, static_cast<int>(clusters.size())).first;
            cluster = it->second;
        }
        out += "{\n\t#" + std::to_string(s.id) + "\t" + std::to_string(cluster) + "\n\t@" + formatNumber(s.meanWidth()) + "\n";
        const int n = s.size() + (s.closed ? 1 : 0);  // .scap has no loops: repeat the first point
        for (int i = 0; i < n; ++i) {
            const int k = i % s.size();
            out += "\t" + formatNumber(s.points[k].x()) + "\t" + formatNumber(s.points[k].y()) + "\t" +
                   formatNumber(s.hasPressure() ? s.pressure[k] : 0.0) + "\n";
        }
        out += "}\n";
    }
    return out;
}

}  // namespace toonalgo
