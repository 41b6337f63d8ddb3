// toonalgo render — drawings to PNG: plain, node/label overlays, onion skins, contact sheets.
#include "args.h"
#include "commands.h"
#include "drawing_input.h"
#include "progress_bar.h"
#include "stats.h"

#include "toonalgo/core/error.h"
#include "toonalgo/io/graph_file.h"
#include "toonalgo/render/render.h"

#include <filesystem>

namespace toonalgo::cli {

int runRender(const Argv& argv)
{
    Args a("render", "IN... -o OUT.png [options]",
           "Renders drawings with per-vertex widths and round joins/caps, anti-aliased.\n"
           "One input: the drawing. Several inputs: a contact sheet, or an onion skin with --onion.");
    a.positionals("IN...", 1, -1, "drawings (.json, .svg, .scap, or an OpenToonz .pli level's first frame)");
    a.option("-o,--output", "OUT.png", "the PNG to write");
    a.option("--scale", "S", "output pixels per canvas pixel", "1");
    a.option("--color", "MODE", "stroke (own colours), label (colour by label) or fixed", "stroke");
    a.flag("--nodes", "overlay nodes coloured by valence (green endpoints, blue joints, red junctions)");
    a.flag("--transparent", "transparent background instead of white");
    a.option("--onion", "K", "onion skin of the inputs as frames, with frame K (0-based) current");
    a.option("--columns", "N", "contact sheet columns", "4");
    a.option("--stats", "FILE", "write counts and stage timings as JSON");
    if (!a.parse(argv)) return 0;
    const std::string out = a.required("--output");
    refuseOverwrite(out, a.inputs());

    RenderOptions opt;
    opt.scale = a.number("--scale");
    if (!(opt.scale > 0 && opt.scale <= 64)) throw UsageError{"--scale must be in (0, 64]"};
    const std::string mode = a.get("--color");
    if (mode == "stroke") opt.colorMode = ColorMode::StrokeColor;
    else if (mode == "label") opt.colorMode = ColorMode::Label;
    else if (mode == "fixed") opt.colorMode = ColorMode::Fixed;
    else throw UsageError{"--color must be stroke, label or fixed"};
    opt.showNodes = a.has("--nodes");
    if (a.has("--transparent")) opt.background = {1, 1, 1, 0};

    Stats stats("render");
    ProgressBar bar;
    stats.stage("load");
    std::vector<StrokeGraph> frames;
    for (size_t i = 0; i < a.inputs().size(); ++i) {
        frames.push_back(loadDrawing(a.inputs()[i]));
        stats.graphCounts("input" + std::to_string(i), frames.back());
        bar.update(static_cast<double>(i + 1) / a.inputs().size(), "loading");
    }
    stats.stage("render");
    bar.update(0, "rendering");
    Raster image(1, 1, opt.background);
    if (a.has("--onion")) {
        const int k = a.integer("--onion");
        if (k < 0 || k >= static_cast<int>(frames.size())) throw UsageError{"--onion frame out of range"};
        image = renderOnionSkin(frames, k, opt);
    } else if (frames.size() == 1) {
        image = renderGraph(frames[0], opt);
    } else {
        std::vector<Raster> tiles;
        std::vector<std::string> captions;
        // Tiles share the first frame's size so that frames stay comparable.
        for (size_t i = 0; i < frames.size(); ++i) {
            StrokeGraph f = frames[i];
            f.canvasWidth = frames[0].canvasWidth;
            f.canvasHeight = frames[0].canvasHeight;
            tiles.push_back(renderGraph(f, opt));
            captions.push_back(std::filesystem::path(a.inputs()[i]).filename().string());
            bar.update(static_cast<double>(i + 1) / frames.size(), "rendering");
        }
        image = contactSheet(tiles, captions, a.integer("--columns"));
    }
    stats.stage("write");
    writePng(out, image);
    bar.finish();
    stats.count("output_width", image.width());
    stats.count("output_height", image.height());
    stats.write(a.get("--stats"));
    return 0;
}

}  // namespace toonalgo::cli
