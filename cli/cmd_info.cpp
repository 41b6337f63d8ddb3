// toonalgo info — what a drawing holds.
#include "args.h"
#include "commands.h"
#include "drawing_input.h"
#include "info_documents.h"

#include "toonalgo/core/arc_length.h"
#include "toonalgo/core/components.h"
#include "toonalgo/core/validate.h"
#include "toonalgo/io/graph_file.h"
#include "toonalgo/opentoonz/pli_regions.h"

#include <nlohmann/json.hpp>

#include <cstdio>
#include <iostream>
#include <map>
#include <optional>
#include <set>

namespace toonalgo::cli {

int runInfo(const Argv& argv)
{
    Args a("info", "IN [--json]", "Prints counts: strokes, vertices, nodes by valence, components, canvas, labels, layers.");
    a.positionals("IN", 1, 1, "the drawing (.json, .svg, .scap, .pli: also the level's version, frames and fill regions), or a document: "
                              ".kra (layers, canvas, keyframes), .tnz (levels, columns, cell runs), .tpl (pages, styles)");
    a.flag("--json", "print a JSON object instead of text");
    a.option("--frame", "N", "OpenToonz .pli input: the frame, 12 or 1b (default: the first)", "0");
    if (!a.parse(argv)) return 0;
    const std::string path = a.inputs()[0];
    if (isDocumentForInfo(path)) {
        const DocumentInfo info = describeDocument(path);
        std::fputs(a.has("--json") ? (info.json.dump(2) + "\n").c_str() : info.text.c_str(), stdout);
        return 0;
    }
    const std::optional<PliLevel> level = isPli(path) ? std::optional<PliLevel>(loadLevel(path)) : std::nullopt;
    const StrokeGraph g = level ? levelFrameById(*level, a.get("--frame"), path).drawing : loadDrawing(path);

    std::map<int, int> valence;
    for (const Node& n : g.nodes()) ++valence[n.valence()];
    std::set<std::string> labels, layers;
    double length = 0, vertices = 0;
    int closed = 0, timed = 0;
    for (const Stroke& s : g.strokes()) {
        length += strokeLength(s);
        vertices += s.size();
        closed += s.closed;
        timed += s.hasTime();
        if (!s.label.empty()) labels.insert(s.label);
        if (!s.layer.empty()) layers.insert(s.layer);
    }
    const Components comp = connectedComponents(g);
    const std::vector<std::string> problems = findProblems(g);

    nlohmann::ordered_json j;
    j["canvas"] = {{"width", g.canvasWidth}, {"height", g.canvasHeight}};
    j["strokes"] = g.strokeCount();
    j["closed_strokes"] = closed;
    j["strokes_with_time"] = timed;
    j["vertices"] = vertices;
    j["total_length_px"] = length;
    j["nodes"] = g.nodeCount();
    nlohmann::ordered_json byValence = nlohmann::ordered_json::object();
    for (const auto& [v, c] : valence) byValence[std::to_string(v)] = c;
    j["nodes_by_valence"] = byValence;
    j["components"] = comp.count;
    j["labels"] = labels;
    j["layers"] = layers;
    j["problems"] = problems;
    // An OpenToonz level: its version, and per frame the strokes, fill-region branches and filled
    // regions, with what a write does to the frames it leaves unchanged.
    std::string levelText;
    if (level) {
        nlohmann::ordered_json frames = nlohmann::ordered_json::array();
        std::vector<int> filled;  // per frame: its regions with a fill style, as OpenToonz traces them
        for (const PliFrame& f : level->frames) {
            int n = 0;
            for (const PliRegion& r : fillRegions(f)) n += r.style != 0;
            filled.push_back(n);
            frames.push_back({{"id", std::to_string(f.number) + f.suffix},
                              {"strokes", f.drawing.strokeCount()},
                              {"fill_branches", f.fills.size()},
                              {"filled_regions", n}});
        }
        const char* unchanged = level->framesCopyable() ? "copied" : level->framesTranscodable() ? "transcoded, fills kept" : "re-encoded from their strokes, fills kept";
        j["level"] = {{"version", std::to_string(level->versionMajor) + "." + std::to_string(level->versionMinor)},
                      {"big_endian", level->bigEndian},
                      {"creator", level->creator},
                      {"styles", level->styles.size()},
                      {"unchanged_frames_on_write", unchanged},
                      {"frames", frames}};
        levelText = "level       version " + j["level"]["version"].get<std::string>() + (level->bigEndian ? " (big-endian)" : "") + ", " +
                    std::to_string(level->frames.size()) + " frames, " + std::to_string(level->styles.size()) + " styles; unchanged frames are " +
                    unchanged + " on write\n";
        for (size_t k = 0; k < level->frames.size(); ++k) {
            const PliFrame& f = level->frames[k];
            levelText += "  frame " + std::to_string(f.number) + f.suffix + ": " + std::to_string(f.drawing.strokeCount()) + " strokes, " +
                         std::to_string(f.fills.size()) + " fill branches, " + std::to_string(filled[k]) + " filled regions\n";
        }
    }
    if (a.has("--json")) {
        std::cout << j.dump(2) << "\n";
        return 0;
    }
    std::printf("canvas      %g x %g px\n", g.canvasWidth, g.canvasHeight);
    std::printf("strokes     %d (%d closed, %d with time), %g vertices, %.1f px total length\n", g.strokeCount(), closed,
                timed, vertices, length);
    std::printf("nodes       %d:", g.nodeCount());
    for (const auto& [v, c] : valence)
        std::printf(" %d %s", c, v == 1 ? "endpoints" : v == 2 ? "valence-2" : ("valence-" + std::to_string(v)).c_str());
    std::printf("\ncomponents  %d\n", comp.count);
    std::printf("labels      %zu\nlayers      %zu\n", labels.size(), layers.size());
    std::printf("problems    %zu\n", problems.size());
    for (const std::string& p : problems) std::printf("  %s\n", p.c_str());
    std::fputs(levelText.c_str(), stdout);
    return 0;
}

}  // namespace toonalgo::cli
