// toonalgo render — drawings to PNG: plain, node/label overlays, onion skins, contact sheets.
#include "args.h"
#include "commands.h"
#include "drawing_input.h"
#include "level_preview.h"
#include "progress_bar.h"
#include "stats.h"

#include "toonalgo/core/bounds.h"
#include "toonalgo/core/error.h"
#include "toonalgo/io/graph_file.h"
#include "toonalgo/render/render.h"

#include <filesystem>
#include <memory>

namespace toonalgo::cli {

int runRender(const Argv& argv)
{
    Args a("render", "IN... -o OUT.png [options]",
           "Renders drawings with per-vertex widths and round joins/caps, anti-aliased.\n"
           "One input: the drawing. Several inputs: a contact sheet, or an onion skin with --onion.");
    a.positionals("IN...", 1, -1, "drawings (.json, .svg, .scap), or OpenToonz .pli levels (every frame, with its fill regions)");
    a.option("--frame", "N", "a .pli level: only its frame N (12, or 1b for a lettered frame)");
    a.flag("--crop", "crop to the drawings (all inputs' bounds and a 20 px margin), e.g. a level small in its camera");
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
    std::vector<std::string> names;
    // A level's frames keep their fill regions: (level, frame) per entry of `frames`, or none.
    std::vector<std::unique_ptr<PliLevel>> levels;
    std::vector<std::pair<const PliLevel*, const PliFrame*>> levelFrames;
    for (size_t i = 0; i < a.inputs().size(); ++i) {
        const std::string& in = a.inputs()[i];
        const std::string name = std::filesystem::path(in).filename().string();
        if (isPli(in)) {
            levels.push_back(std::make_unique<PliLevel>(loadLevel(in)));
            const PliFrame* only = a.has("--frame") ? &levelFrameById(*levels.back(), a.get("--frame"), in) : nullptr;
            for (const PliFrame& f : levels.back()->frames) {
                if (only && &f != only) continue;
                frames.push_back(f.drawing);
                names.push_back(name + " frame " + std::to_string(f.number) + f.suffix);
                levelFrames.emplace_back(levels.back().get(), &f);
            }
        } else {
            frames.push_back(loadDrawing(in));
            names.push_back(name);
            levelFrames.emplace_back(nullptr, nullptr);
        }
        stats.graphCounts("input" + std::to_string(i), frames.back());
        bar.update(static_cast<double>(i + 1) / a.inputs().size(), "loading");
    }
    Box2 crop;
    for (const StrokeGraph& g : frames) crop.add(graphBounds(g));
    crop.inflate(20);
    const bool cropping = a.has("--crop") && !crop.empty();
    auto draw = [&](size_t i, const StrokeGraph& g) {
        if (levelFrames[i].first) return renderLevelFrame(*levelFrames[i].first, *levelFrames[i].second, opt, cropping ? &crop : nullptr);
        if (!cropping) return renderGraph(g, opt);
        StrokeGraph c = g;
        cropToBox(c, crop);
        return renderGraph(c, opt);
    };
    stats.stage("render");
    bar.update(0, "rendering");
    Raster image(1, 1, opt.background);
    if (a.has("--onion")) {
        const int k = a.integer("--onion");
        if (k < 0 || k >= static_cast<int>(frames.size())) throw UsageError{"--onion frame out of range"};
        if (cropping)
            for (StrokeGraph& g : frames) cropToBox(g, crop);
        image = renderOnionSkin(frames, k, opt);
    } else if (frames.size() == 1) {
        image = draw(0, frames[0]);
    } else {
        std::vector<Raster> tiles;
        std::vector<std::string> captions;
        // Tiles share the first frame's size so that frames stay comparable.
        for (size_t i = 0; i < frames.size(); ++i) {
            StrokeGraph f = frames[i];
            f.canvasWidth = frames[0].canvasWidth;
            f.canvasHeight = frames[0].canvasHeight;
            tiles.push_back(draw(i, f));
            captions.push_back(names[i]);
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
