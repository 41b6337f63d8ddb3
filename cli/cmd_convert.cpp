// toonalgo convert — between toonalgo-graph JSON, SVG and .scap (by extension).
#include "args.h"
#include "commands.h"
#include "convert_outputs.h"
#include "kra_output.h"
#include "drawing_input.h"
#include "level_preview.h"
#include "stats.h"

#include "toonalgo/core/validate.h"
#include "toonalgo/core/atomic_file.h"
#include "toonalgo/core/error.h"
#include "toonalgo/io/graph_file.h"
#include "toonalgo/opentoonz/pli.h"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <filesystem>

namespace toonalgo::cli {

namespace {

bool isDirectoryTarget(const std::string& path)
{
    return (!path.empty() && (path.back() == '/' || path.back() == '\\')) || std::filesystem::is_directory(path);
}

// LEVEL.pli -o DIR/: one drawing per frame (DIR/<level>_0001.json, …_0001a.json for lettered frames).
int levelToFolder(const Args& a, const std::string& in, const std::string& dir)
{
    const PliLevel level = loadLevel(in);
    std::filesystem::create_directories(dir);
    const std::string ext = a.get("--format") == "svg" ? ".svg" : ".json";
    for (const PliFrame& f : level.frames) {
        char name[32];
        std::snprintf(name, sizeof name, "_%04d", f.number);
        const std::filesystem::path out = std::filesystem::path(dir) / (std::filesystem::path(in).stem().string() + name + f.suffix + ext);
        SvgWriteOptions svg;
        svg.areas = levelFrameAreas(level, f);  // SVG frames show the level's fill regions
        saveGraph(out.string(), f.drawing, svg);
    }
    std::printf("%zu frames written to %s\n", level.frames.size(), dir.c_str());
    return 0;
}

// DIR/ -o LEVEL.pli: the folder's drawings (sorted by name) as frames 1, 2, … of a new level; a trailing
// number in a file name ("walk_0007.json") is kept as its frame number.
int folderToLevel(const std::string& dir, const std::string& out, const PliReadOptions& writing)
{
    std::vector<std::filesystem::path> files;
    for (const auto& e : std::filesystem::directory_iterator(dir)) {
        const std::string ext = e.path().extension().string();
        if (ext == ".json" || ext == ".svg" || ext == ".scap") files.push_back(e.path());
    }
    std::sort(files.begin(), files.end());
    if (files.empty()) throw Error(dir + ": no drawings (.json, .svg, .scap) to make frames of");
    PliLevel level;
    int next = 1;
    for (const auto& f : files) {
        PliFrame frame;  // its id
        const std::string stem = f.stem().string();
        size_t end = stem.size();
        std::string suffix;
        if (end > 0 && std::isalpha(static_cast<unsigned char>(stem[end - 1])) && end > 1 && std::isdigit(static_cast<unsigned char>(stem[end - 2]))) suffix = stem.substr(--end);
        size_t begin = end;
        while (begin > 0 && std::isdigit(static_cast<unsigned char>(stem[begin - 1]))) --begin;
        frame.number = begin < end ? std::stoi(stem.substr(begin, end - begin)) : next;
        frame.suffix = begin < end ? suffix : "";
        next = frame.number + 1;
        if (frame.number < 1 || frame.number > 65535) throw Error(f.string() + ": frame number " + std::to_string(frame.number) + " is out of range (1 … 65535)");
        for (const PliFrame& seen : level.frames)
            if (seen.number == frame.number && seen.suffix == frame.suffix)
                throw Error(f.string() + ": frame " + std::to_string(frame.number) + frame.suffix + " comes twice in " + dir);
        putDrawingInLevel(level, loadGraph(f.string()), frame.number, frame.suffix, writing);
    }
    writeFileAtomically(out, writePli(level, writing));
    std::printf("%s: %zu frames from %s\n", out.c_str(), level.frames.size(), dir.c_str());
    return 0;
}

}  // namespace

int runConvert(const Argv& argv)
{
    Args a("convert", "IN -o OUT [options]",
           "Converts a drawing; formats come from the extensions (.json, .svg, .scap; OpenToonz .pli levels; Krita .kra).\n"
           "JSON -> SVG -> JSON is exact: the SVG keeps the graph in data-toonalgo-* attributes.\n"
           "A .pli from a .pli re-saves the level as 71.0 with everything kept; a .pli from a drawing is a new level\n"
           "(or, with --into, a frame of an existing one); a .kra from a drawing is a new document with one vector layer.");
    a.positionals("IN", 1, 1, "the drawing to read");
    a.option("-o,--output", "OUT", "the file to write");
    a.option("--tolerance", "PX", "SVG input: curve flattening tolerance in pixels", "0.1");
    a.option("--dpi", "D", "SVG input: pixels per inch for pt/mm/in units", "96");
    a.flag("--include-fills", "SVG input: also take filled shapes without stroke");
    a.flag("--outlines", "SVG output: variable-width strokes as filled outlines");
    a.flag("--no-metadata", "SVG output: leave out the data-toonalgo-* attributes");
    a.flag("--cleanup", "remove duplicate vertices and degenerate strokes before writing");
    a.option("--frame", "N", "OpenToonz .pli input: the frame to convert, 12 or 1b (default: the first);\n"
             ".pli output from a drawing: its frame id (default 1, or the next free one with --into)", "0");
    a.option("--into", "LEVEL.pli", ".pli output: the existing level the drawing becomes a frame of (written to -o)");
    a.flag("--in-place", "with --into: replace that level itself (atomically, the old file kept as .bak)");
    a.option("--palette", "OUT.tpl", ".pli output from a drawing: also write the level's palette as an OpenToonz .tpl");
    a.option("--format", "json|svg", "LEVEL.pli -o DIR/: the format of the frame files", "json");
    declareFitTolerance(a);
    a.option("--stats", "FILE", "write counts and stage timings as JSON");
    if (!a.parse(argv)) return 0;
    const std::string in = a.inputs()[0];
    const bool inPlace = a.has("--in-place");
    if (inPlace && !a.has("--into")) throw UsageError{"--in-place needs the level to change: --into LEVEL.pli"};
    const std::string out = inPlace ? a.get("--into") : a.required("--output");
    std::vector<std::string> inputs = a.inputs();
    if (a.has("--into") && !inPlace) inputs.push_back(a.get("--into"));
    if (!inPlace) refuseOverwrite(out, inputs);
    if (a.has("--palette")) refuseOverwrite(a.get("--palette"), inputs);
    if (isPli(in) && isDirectoryTarget(out)) return levelToFolder(a, in, out);
    if (std::filesystem::is_directory(in)) {
        if (!isPli(out)) throw UsageError{"a folder of drawings converts to a .pli level: -o LEVEL.pli"};
        return folderToLevel(in, out, levelWriteOptions(a));
    }
    if ((a.has("--into") || a.has("--palette")) && (!isPli(out) || isPli(in))) throw UsageError{"--into and --palette are for a .pli made from a drawing"};
    if (isPli(in) && isPli(out)) return levelToLevel(in, out, levelWriteOptions(a));
    if (!isPli(out) && !isKra(out)) formatFromPath(out);  // fail on a bad output type before any work

    SvgReadOptions ro;
    ro.tolerance = a.number("--tolerance");
    ro.dpi = a.number("--dpi");
    ro.includeUnstroked = a.has("--include-fills");
    if (!(ro.tolerance > 0)) throw UsageError{"--tolerance must be positive"};
    if (!(ro.dpi > 0)) throw UsageError{"--dpi must be positive"};
    SvgWriteOptions wo;
    wo.outlines = a.has("--outlines");
    wo.metadata = !a.has("--no-metadata");

    Stats stats("convert");
    stats.stage("read");
    StrokeGraph g;
    if (isPli(in)) {
        const PliLevel level = loadLevel(in);
        const PliFrame& f = levelFrameById(level, a.get("--frame"), in);
        g = f.drawing;
        wo.areas = levelFrameAreas(level, f);  // its fill regions
    } else {
        g = loadGraph(in, ro);
    }
    stats.graphCounts("input", g);
    if (a.has("--cleanup")) {
        stats.stage("cleanup");
        const CleanupReport r = cleanup(g);
        stats.count("removed_vertices", r.removedVertices);
        stats.count("removed_strokes", r.removedStrokes);
    }
    stats.stage("write");
    if (isPli(out)) {
        stats.write(a.get("--stats"));
        return drawingToLevel(a, g, out);
    }
    if (isKra(out)) {
        stats.write(a.get("--stats"));
        return drawingToKra(g, std::filesystem::path(in).stem().string(), out);
    }
    saveGraph(out, g, wo);
    stats.graphCounts("output", g);
    stats.write(a.get("--stats"));
    return 0;
}

}  // namespace toonalgo::cli
