#include "info_documents.h"

#include "toonalgo/core/atomic_file.h"
#include "toonalgo/core/color.h"
#include "toonalgo/core/error.h"
#include "toonalgo/krita/kra.h"
#include "toonalgo/opentoonz/tnz.h"
#include "toonalgo/opentoonz/tpl.h"

#include <cctype>
#include <cstdio>
#include <filesystem>
#include <map>

namespace toonalgo::cli {
namespace {

std::string extension(const std::string& path)
{
    std::string e = std::filesystem::path(path).extension().string();
    for (char& c : e) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return e;
}

// The file read by `reader` (text → document), its errors prefixed by the path.
template <class Reader>
auto readNamed(const std::string& path, Reader reader)
{
    try {
        return reader(readFile(path));
    } catch (const Error& e) {
        throw Error(path + ": " + e.what());
    }
}

// Layers (type, visibility, keyframes), canvas and animation range.
DocumentInfo describeKra(const std::string& path)
{
    const KraDocument doc = KraDocument::read(path);
    DocumentInfo info;
    auto& j = info.json;
    j["document"] = "kra";
    j["canvas"] = {{"width", doc.width()}, {"height", doc.height()}, {"dpi", doc.dpi()}};
    const KraDocument::Animation anim = doc.animation();
    j["animation"] = {{"fps", anim.fps}, {"from", anim.from}, {"to", anim.to}};
    nlohmann::ordered_json layers = nlohmann::ordered_json::array();
    std::map<std::string, int> byType;
    std::string lines;
    for (const KraLayer& l : doc.layers()) {
        nlohmann::ordered_json jl = {{"path", l.path}, {"type", l.nodeType}, {"visible", l.visible}};
        std::string detail;
        if (l.nodeType == "paintlayer") {
            const std::vector<int> times = doc.keyframeTimes(l.path);
            jl["color_space"] = l.colorSpace;
            jl["keyframes"] = times;
            detail = l.colorSpace + (l.keyframes.empty() ? "" : ", " + std::to_string(times.size()) + " keyframes");
        } else if (l.nodeType == "shapelayer") {
            const StrokeGraph g = doc.vectorLayer(l.path);
            jl["strokes"] = g.strokeCount();
            detail = std::to_string(g.strokeCount()) + " strokes";
        }
        ++byType[l.nodeType];
        layers.push_back(jl);
        lines += "  " + l.path + " (" + l.nodeType + (l.visible ? "" : ", hidden") + (detail.empty() ? "" : ", " + detail) + ")\n";
    }
    j["layers"] = layers;
    char head[200];
    std::snprintf(head, sizeof head, "document    Krita, %d x %d px at %g dpi\nanimation   ", doc.width(), doc.height(), doc.dpi());
    info.text = head;
    info.text += anim.fps > 0 ? std::to_string(anim.from) + "–" + std::to_string(anim.to) + " at " + std::to_string(static_cast<int>(anim.fps)) + " fps\n" : "none\n";
    info.text += "layers      " + std::to_string(layers.size()) + "\n" + lines;
    return info;
}

// Levels, and per level column its cell runs and the rows it exposes.
DocumentInfo describeTnz(const std::string& path)
{
    const TnzScene scene = readNamed(path, readTnz);
    DocumentInfo info;
    auto& j = info.json;
    j["document"] = "tnz";
    j["version"] = scene.version;
    j["frame_count"] = scene.frameCount;
    nlohmann::ordered_json levels = nlohmann::ordered_json::array();
    info.text = "scene       OpenToonz " + scene.version + ", " + std::to_string(scene.frameCount) + " frames\nlevels      " +
                std::to_string(scene.levels.size()) + "\n";
    for (const TnzLevel& l : scene.levels) {
        levels.push_back({{"id", l.id}, {"name", l.name}, {"path", l.path}});
        info.text += "  " + std::to_string(l.id) + " " + l.name + " (" + l.path + ")\n";
    }
    j["levels"] = levels;
    nlohmann::ordered_json columns = nlohmann::ordered_json::array();
    info.text += "columns     " + std::to_string(scene.columns.size()) + "\n";
    for (const TnzColumn& c : scene.columns) {
        int exposed = 0;
        for (const TnzExposure& e : scene.exposure(c.index)) exposed += e.level >= 0;
        nlohmann::ordered_json runs = nlohmann::ordered_json::array();
        for (const TnzCellRun& r : c.runs)
            runs.push_back({{"row", r.row}, {"count", r.count}, {"level", r.level}, {"frame", std::to_string(r.frame) + r.suffix}, {"increment", r.increment}});
        columns.push_back({{"index", c.index}, {"exposed_rows", exposed}, {"runs", runs}});
        info.text += "  column " + std::to_string(c.index) + ": " + std::to_string(c.runs.size()) + " cell runs, " + std::to_string(exposed) + " exposed rows\n";
    }
    j["columns"] = columns;
    return info;
}

// Pages and their styles (solid colours as #rrggbb).
DocumentInfo describeTpl(const std::string& path)
{
    const TplPalette p = readNamed(path, readTpl);
    DocumentInfo info;
    auto& j = info.json;
    j["document"] = "tpl";
    j["name"] = p.name;
    j["version"] = p.version;
    j["styles"] = p.styles.size();
    nlohmann::ordered_json pages = nlohmann::ordered_json::array();
    info.text = "palette     " + p.name + (p.version.empty() ? "" : " (version " + p.version + ")") + ", " + std::to_string(p.styles.size()) +
                " styles\npages       " + std::to_string(p.pages.size()) + "\n";
    for (const TplPage& page : p.pages) {
        nlohmann::ordered_json styles = nlohmann::ordered_json::array();
        for (int i : page.indices) {
            if (i < 0 || i >= static_cast<int>(p.styles.size())) continue;
            const TplStyle& s = p.styles[i];
            nlohmann::ordered_json js = {{"index", i}, {"name", s.name}, {"tag", s.tagId}};
            if (s.hasColor()) js["color"] = formatColor(s.color());
            styles.push_back(js);
        }
        pages.push_back({{"name", page.name}, {"styles", styles}});
        info.text += "  " + page.name + ": " + std::to_string(styles.size()) + " styles\n";
    }
    j["pages"] = pages;
    return info;
}

}  // namespace

bool isDocumentForInfo(const std::string& path)
{
    const std::string e = extension(path);
    return e == ".kra" || e == ".tnz" || e == ".tpl";
}

DocumentInfo describeDocument(const std::string& path)
{
    const std::string e = extension(path);
    if (e == ".kra") return describeKra(path);
    if (e == ".tnz") return describeTnz(path);
    return describeTpl(path);
}

}  // namespace toonalgo::cli
