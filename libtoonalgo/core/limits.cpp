#include "toonalgo/core/limits.h"

#include "toonalgo/core/error.h"

#include <algorithm>
#include <cstdlib>
#include <sstream>

namespace toonalgo {
namespace {

Limits& current()
{
    static Limits l;
    return l;
}

struct Field {
    const char* name;
    std::int64_t Limits::*member;
    const char* what;
};

const Field kFields[] = {
    {"image_pixels", &Limits::imagePixels, "width × height of any raster read or made"},
    {"strokes", &Limits::strokes, "strokes in one drawing or level frame"},
    {"vertices", &Limits::vertices, "vertices in one drawing"},
    {"xml_depth", &Limits::xmlDepth, "element nesting of SVG, .tnz, .tpl and maindoc.xml"},
    {"use_depth", &Limits::useDepth, "SVG <use> chains (a <use> of a <use> …)"},
    {"use_instances", &Limits::useInstances, "SVG <use> expansions in one document"},
    {"json_depth", &Limits::jsonDepth, "array and object nesting of JSON files"},
    {"entry_bytes", &Limits::entryBytes, "bytes of one inflated ZIP entry of a .kra"},
    {"archive_bytes", &Limits::archiveBytes, "bytes of all inflated entries of a .kra"},
    {"scene_rows", &Limits::sceneRows, "xsheet rows of a .tnz scene"},
    {"pli_count", &Limits::pliCount, "a count a .pli level declares"},
};

const Field& field(const std::string& name)
{
    for (const Field& f : kFields)
        if (name == f.name) return f;
    std::string names;
    for (const Field& f : kFields) names += std::string(names.empty() ? "" : ", ") + f.name;
    throw Error("unknown limit '" + name + "' (limits: " + names + ")");
}

}  // namespace

const Limits& limits() { return current(); }

void setLimit(const std::string& name, std::int64_t value)
{
    const Field& f = field(name);
    if (value < 1) throw Error("limit " + name + " must be at least 1");
    current().*f.member = value;
}

void setLimits(const std::string& list)
{
    std::stringstream in(list);
    std::string item;
    while (std::getline(in, item, ',')) {
        if (item.empty()) continue;
        const size_t eq = item.find('=');
        if (eq == std::string::npos) throw Error("limit '" + item + "': expected name=value");
        const std::string value = item.substr(eq + 1);
        char* end = nullptr;
        const long long v = std::strtoll(value.c_str(), &end, 10);
        if (value.empty() || *end != '\0') throw Error("limit '" + item + "': the value must be an integer");
        setLimit(item.substr(0, eq), v);
    }
}

void setLimitsFromEnvironment()
{
    if (const char* env = std::getenv("TOONALGO_LIMITS")) setLimits(env);
}

std::vector<LimitInfo> limitList()
{
    std::vector<LimitInfo> out;
    for (const Field& f : kFields) out.push_back({f.name, current().*f.member, f.what});
    return out;
}

void checkLimit(const std::string& name, std::int64_t value, const std::string& where, const std::string& what)
{
    const std::int64_t limit = current().*field(name).member;
    if (value <= limit) return;
    throw Error(where + ": " + what + " " + std::to_string(value) + " exceeds the limit " + std::to_string(limit) + " (" + name +
                "; raise it with --limit " + name + "=N)");
}

void checkImageSize(std::int64_t width, std::int64_t height, const std::string& where)
{
    if (width < 0 || height < 0) throw Error(where + ": image size " + std::to_string(width) + " × " + std::to_string(height) + " is negative");
    const std::int64_t side = std::int64_t(1) << 31;  // larger sides saturate, so the product cannot overflow
    const std::int64_t pixels = width == 0 || height == 0 ? 0 : std::min(width, side) * std::min(height, side);
    checkLimit("image_pixels", pixels, where, "image of " + std::to_string(width) + " × " + std::to_string(height) + " px: pixels");
}

std::int64_t jsonNestingDepth(std::string_view text, std::int64_t stopAbove)
{
    std::int64_t depth = 0, deepest = 0;
    bool inString = false;
    for (size_t i = 0; i < text.size(); ++i) {
        const char c = text[i];
        if (inString) {
            if (c == '\\') ++i;
            else if (c == '"') inString = false;
            continue;
        }
        if (c == '"') inString = true;
        else if (c == '[' || c == '{') {
            if (++depth > deepest && (deepest = depth) > stopAbove) return deepest;
        } else if ((c == ']' || c == '}') && depth > 0) --depth;
    }
    return deepest;
}

}  // namespace toonalgo
