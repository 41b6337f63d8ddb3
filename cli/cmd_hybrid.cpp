// toonalgo hybrid — the vector–splats hybrid drawing (seed 3.4.1): build it from a raster, render it,
// optionally through an edited graph; `texture` draws procedural test drawings.
#include "args.h"
#include "commands.h"
#include "progress_bar.h"
#include "stats.h"

#include "toonalgo/core/error.h"
#include "toonalgo/core/image_file.h"
#include "toonalgo/hybrid/ewa_render.h"
#include "toonalgo/hybrid/hybrid_inbetween.h"
#include "toonalgo/hybrid/medial_axis.h"
#include "toonalgo/hybrid/textured_drawings.h"
#include "toonalgo/io/graph_file.h"
#include "toonalgo/io/hybrid_file.h"
#include "toonalgo/render/render.h"
#include "toonalgo/vectorize/vectorize.h"


#include <cstdio>
#include <filesystem>
#include <iostream>

namespace toonalgo::cli {
namespace {

int build(const Argv& argv)
{
    Args a("hybrid build", "SCAN.png [--graph G.json] -o D.hybrid",
           "Every ink pixel of SCAN becomes an EWA splat anchored to its nearest centerline (clones at junctions).\n"
           "Without --graph the centerlines come from the vectorizer (manuals/vectorization.md).");
    a.positionals("SCAN", 1, 1, "the drawing: PNG/JPEG/TIFF, ink on white paper or on transparency");
    a.option("-o,--output", "D.hybrid", "the hybrid drawing (manuals/hybrid.md)");
    a.option("--graph", "G.json", "its stroke graph (.json, .svg) in the image's pixels");
    a.option("--graph-out", "G.json", "also write the graph used (e.g. the vectorizer's) for editing");
    a.option("--centerlines", "vectorize|scale-axis",
             "without --graph: the vectorizer's lines, or the ink's medial axis pruned by the scale axis (areas drawn as knotty strokes)",
             "vectorize");
    a.option("--axis-scale", "S", "with --centerlines scale-axis: the scale s (1 = the raw medial axis)", "1.5");
    a.flag("--literal", "Zwicker's literal EWA (unit prefilter, pixel values as splat values): blurrier, see the manual");
    a.option("--stats", "FILE", "write counts and stage timings as JSON");
    if (!a.parse(argv)) return 0;
    const std::string in = a.inputs()[0], out = a.required("--output");
    refuseOverwrite(out, {in, a.get("--graph")});
    Stats stats("hybrid build");
    stats.stage("read");
    const cv::Mat image = readImageFile(in);
    StrokeGraph graph;
    const std::string centerlines = a.get("--centerlines");
    if (centerlines != "vectorize" && centerlines != "scale-axis") throw UsageError{"--centerlines must be vectorize or scale-axis"};
    if (a.has("--graph")) {
        graph = loadGraph(a.get("--graph"));
    } else if (centerlines == "scale-axis") {
        stats.stage("scale axis");
        ScaleAxisParams axis;
        axis.scale = a.number("--axis-scale");
        if (!(axis.scale >= 1.0 && axis.scale <= 4.0)) throw UsageError{"--axis-scale must be between 1 and 4"};
        graph = centerlinesFromArea(inkRgba(image), axis);
        if (graph.strokeCount() == 0) throw Error(in + ": no ink to take a medial axis of (an empty page?)");
    } else {
        stats.stage("vectorize");
        ProgressBar bar;
        VectorizeParams lines;
        lines.areas.enabled = false;  // splats map to centerlines; an area's boundary has no width to carry them
        graph = vectorizeImage(lineArtOnWhite(image), lines, bar.callback()).graph;
        bar.finish();
        if (graph.strokeCount() == 0) throw Error(in + ": the vectorizer found no line (an empty page?)");
    }
    stats.stage("build");
    HybridBuildParams params;
    if (a.has("--literal")) params.splats.kernel = SplatKernel::literalEwa();
    const HybridDrawing d = buildHybrid(image, graph, params);
    stats.count("splats", d.splats.size());
    stats.count("clones", d.cloneCount());
    stats.count("strokes", d.graph.strokeCount());
    stats.stage("write");
    saveHybrid(out, d);
    if (a.has("--graph-out")) saveGraph(a.get("--graph-out"), d.graph);
    stats.write(a.get("--stats"));
    return 0;
}

int render(const Argv& argv)
{
    Args a("hybrid render", "D.hybrid [--deform EDITED.json] [--scale S] -o OUT.png",
           "Renders the splats by EWA splatting over paper; with --deform, through the edited centerlines\n"
           "(strokes matched by id: splats follow their stroke's frame, thickness changes scale the normal offsets).");
    a.positionals("D.hybrid", 1, 1, "a hybrid drawing (hybrid build)");
    a.option("-o,--output", "OUT.png", "the picture");
    a.option("--deform", "EDITED.json", "the drawing's graph after an edit (same stroke ids)");
    a.option("--scale", "S", "output px per drawing px (zoom)", "1");
    a.flag("--transparent", "transparent paper (a BGRA PNG) instead of white");
    a.flag("--keep-width", "with --deform: ignore width changes (normal offsets kept)");
    a.option("--stats", "FILE", "write counts and stage timings as JSON");
    if (!a.parse(argv)) return 0;
    const std::string in = a.inputs()[0], out = a.required("--output");
    refuseOverwrite(out, {in, a.get("--deform")});
    const double scale = a.number("--scale");
    if (!(scale > 0 && scale <= 64)) throw UsageError{"--scale: expected a number in (0, 64]"};
    Stats stats("hybrid render");
    stats.stage("read");
    const HybridDrawing d = loadHybrid(in);
    stats.stage("place");
    std::vector<PlacedSplat> placed;
    if (a.has("--deform")) {
        LineEditParams lp;
        lp.followWidth = !a.has("--keep-width");
        placed = placeSplats(d, loadGraph(a.get("--deform")), lp);
    } else {
        placed = placeSplats(d);
    }
    stats.count("splats", static_cast<double>(placed.size()));
    stats.stage("render");
    const Rgba paper = a.has("--transparent") ? Rgba{1, 1, 1, 0} : Rgba{1, 1, 1, 1};
    const cv::Mat picture = renderCanvas(placed, d.splats.kernel, d.splats.width, d.splats.height, scale, paper);
    stats.stage("write");
    writePng(out, picture);
    stats.write(a.get("--stats"));
    return 0;
}

int texture(const Argv& argv)
{
    Args a("hybrid texture", "G.json --medium pencil|charcoal|brush [--seed N] -o SCAN.png",
           "Draws a stroke graph as a procedural 'scanned' drawing (a test input with a known seed).");
    a.positionals("G.json", 1, 1, "the strokes (.json, .svg), with a canvas size");
    a.option("-o,--output", "SCAN.png", "the drawing");
    a.option("--medium", "NAME", "pencil, charcoal or brush", "pencil");
    a.option("--seed", "N", "the texture's seed", "1");
    if (!a.parse(argv)) return 0;
    const std::string out = a.required("--output");
    refuseOverwrite(out, a.inputs());
    const StrokeGraph g = loadGraph(a.inputs()[0]);
    writePng(out, drawTextured(g, mediumFromName(a.get("--medium")), static_cast<std::uint32_t>(a.integer("--seed"))));
    return 0;
}

int inbetween(const Argv& argv)
{
    Args a("hybrid inbetween", "A.hybrid B.hybrid --frames N -o DIR [--scale S]",
           "BetweenIT inbetweens of two raster keys, each key's splats carried along its strokes and the two\n"
           "textures cross-faded: an inbetween of pencil keys is drawn in pencil. Writes DIR/frame_001.png …");
    a.positionals("A.hybrid B.hybrid", 2, 2, "the two keys (hybrid build)");
    a.option("-o,--output", "DIR", "folder for the frames (created)");
    a.option("--frames", "N", "inbetweens between the keys", "3");
    a.option("--scale", "S", "output px per drawing px", "1");
    a.flag("--keys", "also write the keys themselves (frame_000 and the last)");
    if (!a.parse(argv)) return 0;
    const int frames = a.integer("--frames");
    if (frames < 1 || frames > 1000) throw UsageError{"--frames: expected 1 … 1000"};
    const double scale = a.number("--scale");
    if (!(scale > 0 && scale <= 64)) throw UsageError{"--scale: expected a number in (0, 64]"};
    const HybridDrawing ka = loadHybrid(a.inputs()[0]), kb = loadHybrid(a.inputs()[1]);
    const std::string dir = a.required("--output");
    std::filesystem::create_directories(dir);
    const HybridInbetween ib(ka, kb);
    ProgressBar bar;
    const int first = a.has("--keys") ? 0 : 1, last = a.has("--keys") ? frames + 1 : frames;
    for (int i = first; i <= last; ++i) {
        char name[32];
        std::snprintf(name, sizeof name, "frame_%03d.png", i);
        writePng((std::filesystem::path(dir) / name).string(), ib.picture(static_cast<double>(i) / (frames + 1), scale));
        bar.update(static_cast<double>(i - first + 1) / (last - first + 1), "inbetweens");
    }
    bar.finish();
    return 0;
}

}  // namespace

int runHybrid(const Argv& argv)
{
    const std::string sub = argv.empty() ? "" : argv[0];
    const Argv rest(argv.begin() + (argv.empty() ? 0 : 1), argv.end());
    if (sub == "build") return build(rest);
    if (sub == "render") return render(rest);
    if (sub == "texture") return texture(rest);
    if (sub == "inbetween") return inbetween(rest);
    if (sub == "--help" || sub == "-h" || sub.empty()) {
        std::cout << "usage: toonalgo hybrid build|render|texture …   (toonalgo hybrid <sub> --help)\n"
                     "  build    SCAN.png [--graph G.json] -o D.hybrid   splats anchored to centerlines\n"
                     "  render   D.hybrid [--deform EDITED.json] [--scale S] -o OUT.png\n"
                     "  texture  G.json --medium pencil|charcoal|brush -o SCAN.png   procedural test drawings\n"
                     "  inbetween A.hybrid B.hybrid --frames N -o DIR    inbetweens of raster keys in their own texture\n";
        return sub.empty() ? 2 : 0;
    }
    throw UsageError{"hybrid: unknown subcommand '" + sub + "' (build, render, texture, inbetween)"};
}

}  // namespace toonalgo::cli
