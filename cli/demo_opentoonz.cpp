// The OpenToonz part of `toonalgo demo`: a stock vector level, its frames 2 and 3 replaced by BetweenIT
// inbetweens of frames 1 and 4 through the `inbetween` command itself, drawn with their fill regions.
#include "commands.h"
#include "demo_sections.h"
#include "level_preview.h"

#include "toonalgo/core/atomic_file.h"
#include "toonalgo/core/bounds.h"
#include "toonalgo/opentoonz/pli.h"
#include "toonalgo/render/render.h"

namespace toonalgo::cli {

void demoOpenToonz(const std::filesystem::path& samples, const std::filesystem::path& out, DemoReport& report)
{
    const auto level = samples / "opentoonz" / "ant.pli";
    if (!std::filesystem::exists(level)) return;
    const auto result = out / "ant_inbetweened.pli";
    if (runInbetween({level.string(), "--keys", "1,4", "-o", result.string()}) != 0) return;
    const PliLevel before = readPli(readFile(level.string())), after = readPli(readFile(result.string()));
    // Tiles cropped to the drawing (the level sits small in a 1920 × 1080 camera).
    Box2 box;
    for (const auto* l : {&before, &after})
        for (size_t f = 0; f < 4 && f < l->frames.size(); ++f) box.add(graphBounds(l->frames[f].drawing));
    box.inflate(20);
    std::vector<Raster> tiles;
    std::vector<std::string> captions;
    RenderOptions opt;
    opt.scale = 240.0 / std::max({box.size().x(), box.size().y(), 1.0});
    // As OpenToonz shows them: fill regions (the inbetweens carry their nearer key's), lines on top.
    for (const auto* l : {&before, &after})
        for (size_t f = 0; f < 4 && f < l->frames.size(); ++f) {
            tiles.push_back(renderLevelFrame(*l, l->frames[f], opt, &box));
            captions.push_back(std::string(l == &before ? "level " : "inbetweened ") + "frame " + std::to_string(l->frames[f].number) +
                               (l->frames[f].fills.empty() ? ", unfilled" : ""));
        }
    writePng((out / "opentoonz-ant.png").string(), contactSheet(tiles, captions, 4));
    report.section("OpenToonz level",
                   "A stock OpenToonz vector level (ant.pli, version 5.5) read as stroke graphs; frames 2 and 3 replaced by "
                   "inbetweens of keys 1 and 4 with `toonalgo inbetween ant.pli --keys 1,4 -o ant_inbetweened.pli`, written back as "
                   "a level OpenToonz loads. The inbetweens carry the fill regions of their nearer key: the same region graph, "
                   "its crossings found again on the moved strokes.");
    report.figure("opentoonz-ant.png", "top: the level's frames 1–4; bottom: frames 2 and 3 inbetweened, filled as their keys",
                  {"ant_inbetweened.pli"});
}

}  // namespace toonalgo::cli
