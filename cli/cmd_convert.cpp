// toonalgo convert — between toonalgo-graph JSON, SVG and .scap (by extension).
#include "args.h"
#include "commands.h"
#include "drawing_input.h"
#include "stats.h"

#include "toonalgo/core/validate.h"
#include "toonalgo/io/graph_file.h"

namespace toonalgo::cli {

int runConvert(const Argv& argv)
{
    Args a("convert", "IN -o OUT [options]",
           "Converts a drawing; formats come from the extensions (.json, .svg, .scap; .pli levels as input).\n"
           "JSON -> SVG -> JSON is exact: the SVG keeps the graph in data-toonalgo-* attributes.");
    a.positionals("IN", 1, 1, "the drawing to read");
    a.option("-o,--output", "OUT", "the file to write");
    a.option("--tolerance", "PX", "SVG input: curve flattening tolerance in pixels", "0.1");
    a.option("--dpi", "D", "SVG input: pixels per inch for pt/mm/in units", "96");
    a.flag("--include-fills", "SVG input: also take filled shapes without stroke");
    a.flag("--outlines", "SVG output: variable-width strokes as filled outlines");
    a.flag("--no-metadata", "SVG output: leave out the data-toonalgo-* attributes");
    a.flag("--cleanup", "remove duplicate vertices and degenerate strokes before writing");
    a.option("--frame", "N", "OpenToonz .pli input: the frame number to convert (default: the first)", "0");
    a.option("--stats", "FILE", "write counts and stage timings as JSON");
    if (!a.parse(argv)) return 0;
    if (!a.has("--output")) throw UsageError{"missing -o OUT (see 'toonalgo convert --help')"};
    const std::string in = a.inputs()[0], out = a.get("--output");
    refuseOverwrite(out, a.inputs());
    formatFromPath(out);  // fail on a bad output type before any work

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
    StrokeGraph g = isPli(in) ? loadDrawing(in, a.integer("--frame")) : loadGraph(in, ro);
    stats.graphCounts("input", g);
    if (a.has("--cleanup")) {
        stats.stage("cleanup");
        const CleanupReport r = cleanup(g);
        stats.count("removed_vertices", r.removedVertices);
        stats.count("removed_strokes", r.removedStrokes);
    }
    stats.stage("write");
    saveGraph(out, g, wo);
    stats.graphCounts("output", g);
    stats.write(a.get("--stats"));
    return 0;
}

}  // namespace toonalgo::cli
