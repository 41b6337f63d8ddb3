// toonalgo demo — runs what exists on the bundled samples (samples/) and writes an HTML report.
#include "args.h"
#include "commands.h"
#include "demo_report.h"
#include "demo_sections.h"
#include "progress_bar.h"

#include "toonalgo/core/arc_length.h"
#include "toonalgo/core/components.h"
#include "toonalgo/io/graph_file.h"
#include "toonalgo/render/render.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <map>

#ifndef TOONALGO_SAMPLES_DIR
#define TOONALGO_SAMPLES_DIR "samples"
#endif

namespace fs = std::filesystem;

namespace toonalgo::cli {
namespace {

std::string fmt(double v, int decimals = 1)
{
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
    return buf;
}

// Scale so the longer canvas side becomes about `target` output pixels.
double previewScale(const StrokeGraph& g, double target)
{
    const double longSide = std::max({g.canvasWidth, g.canvasHeight, 1.0});
    return target / longSide;
}

std::vector<fs::path> sampleFiles(const fs::path& dir)
{
    std::vector<fs::path> files;
    for (const auto& e : fs::recursive_directory_iterator(dir)) {
        if (!e.is_regular_file()) continue;
        const std::string ext = e.path().extension().string();
        // Scribble files are inputs of the toolsets, not drawings of their own.
        const std::string folder = e.path().parent_path().filename().string();
        if (folder == "scribbles" || folder == "keys" || folder == "opentoonz") continue;
        if (ext == ".svg" || ext == ".scap" || ext == ".json") files.push_back(e.path());
    }
    std::sort(files.begin(), files.end());
    return files;
}

// Foundation: every sample read, written as JSON/SVG/outline SVG, rendered plain and with overlays.
void demoDrawings(const std::vector<fs::path>& files, const fs::path& out, DemoReport& report, ProgressBar& bar)
{
    report.section("Drawings as stroke graphs",
                   "Each bundled sample read into the stroke graph, written back as toonalgo-graph JSON, SVG "
                   "(centerlines with the graph in data-toonalgo-* attributes) and SVG outlines, and rendered with "
                   "nodes coloured by valence (green endpoints, blue valence 2, red junctions) and strokes coloured "
                   "by label.");
    std::vector<std::vector<std::string>> rows;
    std::vector<Raster> tiles;
    std::vector<std::string> captions;
    for (size_t i = 0; i < files.size(); ++i) {
        const auto t0 = std::chrono::steady_clock::now();
        const std::string name = files[i].stem().string();
        bar.update(static_cast<double>(i) / files.size(), "drawings: " + name);
        const StrokeGraph g = loadGraph(files[i].string());
        saveGraph((out / (name + ".json")).string(), g);
        saveGraph((out / (name + ".svg")).string(), g);
        SvgWriteOptions outlines;
        outlines.outlines = true;
        saveGraph((out / (name + ".outline.svg")).string(), g, outlines);

        RenderOptions opt;
        opt.scale = previewScale(g, 400);
        writePng((out / (name + ".png")).string(), renderGraph(g, opt));
        RenderOptions overlay = opt;
        overlay.colorMode = ColorMode::Label;
        overlay.showNodes = true;
        overlay.nodeRadiusPx = 3.5;
        writePng((out / (name + ".nodes.png")).string(), renderGraph(g, overlay));
        report.figure(name + ".png", name, {name + ".json", name + ".svg", name + ".outline.svg"});
        report.figure(name + ".nodes.png", name + ": nodes by valence, strokes by label");

        RenderOptions tile;
        tile.scale = 200.0 / std::max({g.canvasWidth, g.canvasHeight, 1.0});
        StrokeGraph square = g;  // tiles of one size: centre each drawing on a square canvas
        square.canvasWidth = square.canvasHeight = std::max(g.canvasWidth, g.canvasHeight);
        tiles.push_back(renderGraph(square, tile));
        captions.push_back(name);

        std::map<int, int> valence;
        for (const Node& n : g.nodes()) ++valence[std::min(n.valence(), 3)];
        double length = 0;
        for (const Stroke& s : g.strokes()) length += strokeLength(s);
        const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
        rows.push_back({name, fmt(g.canvasWidth, 0) + " x " + fmt(g.canvasHeight, 0), std::to_string(g.strokeCount()),
                        std::to_string(valence[1]), std::to_string(valence[2]), std::to_string(valence[3]),
                        std::to_string(connectedComponents(g).count), fmt(length), fmt(ms)});
    }
    report.table({"sample", "canvas px", "strokes", "endpoints", "valence 2", "junctions", "components", "length px", "ms"}, rows);
    writePng((out / "contact-sheet.png").string(), contactSheet(tiles, captions, 4));
    report.figure("contact-sheet.png", "contact sheet of all samples");
}

// Onion skin and contact sheet of a sketch's drawing progress (stroke order as time).
void demoProgress(const fs::path& file, const fs::path& out, DemoReport& report)
{
    const StrokeGraph g = loadGraph(file.string());
    std::vector<StrokeGraph> frames;
    for (int k = 1; k <= 6; ++k) {
        StrokeGraph f = g;
        std::vector<int> later;
        const int keep = g.strokeCount() * k / 6;
        for (int i = keep; i < g.strokeCount(); ++i) later.push_back(i);
        f.removeStrokes(later);
        f.removeIsolatedNodes();
        frames.push_back(std::move(f));
    }
    RenderOptions opt;
    opt.scale = previewScale(g, 400);
    writePng((out / "progress-onion.png").string(), renderOnionSkin(frames, 3, opt, 0.5, 3));
    std::vector<Raster> tiles;
    std::vector<std::string> captions;
    RenderOptions small;
    small.scale = previewScale(g, 220);
    for (size_t i = 0; i < frames.size(); ++i) {
        tiles.push_back(renderGraph(frames[i], small));
        captions.push_back("frame " + std::to_string(i + 1) + ": " + std::to_string(frames[i].strokeCount()) + " strokes");
    }
    writePng((out / "progress-sheet.png").string(), contactSheet(tiles, captions, 3));
    report.section("Onion skin and contact sheet",
                   "The sketch " + file.stem().string() + " cut into six frames by drawing order. Onion skin of frame 4: "
                   "earlier frames in red, later ones in green, opacity halving per frame.");
    report.figure("progress-onion.png", "onion skin, frame 4 current");
    report.figure("progress-sheet.png", "contact sheet of the six frames");
}

}  // namespace

int runDemo(const Argv& argv)
{
    Args a("demo", "[-o DIR] [--samples DIR]",
           "Runs every available toolset on the bundled samples and writes SVG/JSON/PNG results plus index.html.");
    a.option("-o,--output", "DIR", "folder for the results (created)", "toonalgo-demo");
    a.option("--samples", "DIR", "folder of sample drawings", TOONALGO_SAMPLES_DIR);
    if (!a.parse(argv)) return 0;
    const fs::path samples = a.get("--samples");
    const fs::path out = a.get("--output");
    if (!fs::is_directory(samples)) throw Error("samples folder " + samples.string() + " does not exist (use --samples DIR)");
    fs::create_directories(out);
    const std::vector<fs::path> files = sampleFiles(samples);
    if (files.empty()) throw Error("no .svg, .scap or .json samples in " + samples.string());

    ProgressBar bar;
    DemoReport report;
    demoDrawings(files, out, report, bar);
    const auto sketch = std::find_if(files.begin(), files.end(), [](const fs::path& p) { return p.extension() == ".scap"; });
    if (sketch != files.end()) {
        bar.update(0.95, "onion skin");
        demoProgress(*sketch, out, report);
    }
    bar.update(0.97, "segmentation");
    demoSegmentation(samples, out, report);
    bar.update(0.99, "inbetweening");
    demoInbetweening(samples, out, report);
    demoDenoising(samples, out, report);
    demoOpenToonz(samples, out, report);
    demoVectorization(samples, out, report);
    demoHybrid(samples, out, report);
    report.write((out / "index.html").string());
    bar.finish();
    std::cout << "demo results written to " << fs::absolute(out).string() << "/index.html\n";
    return 0;
}

}  // namespace toonalgo::cli
