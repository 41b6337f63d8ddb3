// toonalgo convert → .pli levels and .kra documents (see convert_outputs.h).
#include "convert_outputs.h"

#include "drawing_input.h"

#include "toonalgo/core/atomic_file.h"
#include "toonalgo/core/color.h"
#include "toonalgo/core/error.h"
#include "toonalgo/core/transform.h"
#include "toonalgo/krita/kra.h"
#include "toonalgo/opentoonz/pli_shape_fills.h"
#include "toonalgo/opentoonz/tpl.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>

namespace toonalgo::cli {

namespace {

// The level's solid style of `colour` ("#rrggbb"), added when it has none.
int styleForColour(PliLevel& level, const std::string& colour)
{
    const std::string c = colour.empty() ? "#000000" : colour;
    for (const PliStyle& s : level.styles)
        if (s.hasColor && s.tagId == 3 && formatColor(s.color) == c) return s.id;
    int id = 1;
    for (const PliStyle& s : level.styles) id = std::max(id, s.id + 1);
    PliStyle s;
    s.id = id;
    s.name = "color_" + std::to_string(id);
    s.tagId = 3;
    s.color = parseColor(c).value_or(Rgba{0, 0, 0, 1});
    s.hasColor = true;
    level.styles.push_back(s);
    return id;
}

}  // namespace

int levelToLevel(const std::string& in, const std::string& out, const PliReadOptions& writing)
{
    const PliLevel level = loadLevel(in);
    writeFileAtomically(out, writePli(level, writing));
    size_t strokes = 0;
    for (const PliFrame& f : level.frames) strokes += static_cast<size_t>(f.drawing.strokeCount());
    std::printf("%s: %zu frames, %zu strokes, version %d.%d re-saved as %s\n", out.c_str(), level.frames.size(), strokes, level.versionMajor,
                level.versionMinor, level.framesCopyable() && level.versionMajor >= 120 ? "120.0" : "71.0");
    return 0;
}

void putDrawingInLevel(PliLevel& level, StrokeGraph g, int number, const std::string& suffix, const PliReadOptions& writing)
{
    // Centred on the camera: the canvas centre on the camera's, 1 px for 1 px.
    if (g.canvasWidth > 0 && g.canvasHeight > 0) {
        Eigen::Affine2d shift = Eigen::Affine2d::Identity();
        shift.translate(Vec2(writing.cameraWidth / 2 - g.canvasWidth / 2, writing.cameraHeight / 2 - g.canvasHeight / 2));
        transformGraph(g, shift, false);
    }
    g.canvasWidth = writing.cameraWidth;
    g.canvasHeight = writing.cameraHeight;
    std::vector<unsigned> fillStyle(static_cast<size_t>(g.strokeCount()), 0);
    for (int i = 0; i < g.strokeCount(); ++i) {
        Stroke& s = g.stroke(i);
        s.properties["pli_style"] = std::to_string(styleForColour(level, s.color));
        auto fill = s.properties.find("fill");
        if (fill != s.properties.end() && parseColor(fill->second)) fillStyle[static_cast<size_t>(i)] = static_cast<unsigned>(styleForColour(level, fill->second));
    }
    ShapeFills shapes = closedShapeFills(g, fillStyle);
    for (int i : shapes.notFilled)
        std::fprintf(stderr, "note: stroke %d has a fill but no fill region: it is open, or crosses another stroke\n", i);
    auto same = std::find_if(level.frames.begin(), level.frames.end(), [&](const PliFrame& f) { return f.number == number && f.suffix == suffix; });
    if (same == level.frames.end()) {
        PliFrame f;
        f.number = number;
        f.suffix = suffix;
        level.frames.push_back(std::move(f));
        same = level.frames.end() - 1;
    }
    same->replaceDrawing(std::move(g));
    same->fills = std::move(shapes.fills);
    std::sort(level.frames.begin(), level.frames.end(), [](const PliFrame& a, const PliFrame& b) {
        return a.number != b.number ? a.number < b.number : a.suffix < b.suffix;
    });
}

int drawingToLevel(const Args& a, const StrokeGraph& drawing, const std::string& out)
{
    const bool inPlace = a.has("--in-place");
    const std::string into = a.get("--into");
    if (inPlace && into.empty()) throw UsageError{"--in-place needs the level to change: --into LEVEL.pli"};
    PliLevel level;
    if (!into.empty()) {
        if (!isPli(into)) throw UsageError{"--into takes an OpenToonz level (.pli)"};
        level = loadLevel(into);
    }
    // The frame: --frame N[letter]; by default 1 in a new level, the next free number in an existing one.
    std::string id = a.get("--frame");
    int number = 1;
    std::string suffix;
    if (id.empty() || id == "0") {
        if (!level.frames.empty()) number = level.frames.back().number + 1;
    } else {
        size_t digits = 0;
        while (digits < id.size() && std::isdigit(static_cast<unsigned char>(id[digits]))) ++digits;
        suffix = id.substr(digits);
        if (digits == 0 || digits > 5 || suffix.size() > 1 || (suffix.size() == 1 && !std::isalpha(static_cast<unsigned char>(suffix[0]))))
            throw UsageError{"--frame must be a frame number, with its letter for a lettered frame (12, 1b)"};
        number = std::stoi(id.substr(0, digits));
        if (number < 1 || number > 65535) throw UsageError{"--frame must be in 1 … 65535"};
    }
    const PliReadOptions writing = levelWriteOptions(a);
    putDrawingInLevel(level, drawing, number, suffix, writing);
    const std::string bytes = writePli(level, writing);
    if (inPlace) replaceFileKeepingBackup(out, bytes);
    else writeFileAtomically(out, bytes);
    if (a.has("--palette")) {
        const std::string tpl = a.get("--palette");
        writeFileAtomically(tpl, levelPalette(level, std::filesystem::path(out).stem().string()));
    }
    std::printf("%s: frame %d%s, %d strokes, %zu styles%s\n", out.c_str(), number, suffix.c_str(), drawing.strokeCount(), level.styles.size(),
                inPlace ? " (the old level kept as .bak)" : "");
    return 0;
}

int drawingToKra(const StrokeGraph& drawing, const std::string& name, const std::string& out)
{
    const int w = std::max(1, static_cast<int>(std::ceil(drawing.canvasWidth))), h = std::max(1, static_cast<int>(std::ceil(drawing.canvasHeight)));
    KraDocument doc = KraDocument::blank(w, h, 72, name);
    doc.addVectorLayer(name, drawing);
    doc.write(out);
    std::printf("%s: %d × %d px, vector layer '%s' with %d strokes\n", out.c_str(), w, h, name.c_str(), drawing.strokeCount());
    return 0;
}

std::string levelPalette(const PliLevel& level, const std::string& name)
{
    TplPalette p;
    p.name = name;
    p.version = "71 0";
    int maxId = 0;
    for (const PliStyle& s : level.styles) maxId = std::max(maxId, s.id);
    auto solid = [](const std::string& styleName, const Rgba& c) {
        TplStyle t;
        t.name = styleName;
        t.tagId = 3;
        for (double v : {c.r, c.g, c.b, c.a}) t.params.push_back(std::to_string(std::lround(std::clamp(v, 0.0, 1.0) * 255)));
        return t;
    };
    TplPage page;
    page.name = "colors";
    for (int id = 0; id <= maxId; ++id) {  // a palette's style ids are their places in <styles>
        auto s = std::find_if(level.styles.begin(), level.styles.end(), [&](const PliStyle& x) { return x.id == id; });
        if (id == 0) p.styles.push_back(solid("color_0", Rgba{1, 1, 1, 0}));
        else if (s == level.styles.end()) p.styles.push_back(solid("color_" + std::to_string(id), Rgba{0, 0, 0, 1}));
        else p.styles.push_back(solid(s->name.empty() ? "color_" + std::to_string(id) : s->name, s->hasColor ? s->color : Rgba{0, 0, 0, 1}));
        page.indices.push_back(id);
    }
    p.pages.push_back(page);
    return writeTpl(p);
}

}  // namespace toonalgo::cli
