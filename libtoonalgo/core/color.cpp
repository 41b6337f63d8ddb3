#include "toonalgo/core/color.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>

namespace toonalgo {
namespace {

int hexDigit(char c)
{
    if (c >= '0' && c <= '9') return c - '0';
    if (c >= 'a' && c <= 'f') return c - 'a' + 10;
    if (c >= 'A' && c <= 'F') return c - 'A' + 10;
    return -1;
}

std::string trimLower(const std::string& s)
{
    size_t a = 0, b = s.size();
    while (a < b && std::isspace(static_cast<unsigned char>(s[a]))) ++a;
    while (b > a && std::isspace(static_cast<unsigned char>(s[b - 1]))) --b;
    std::string out = s.substr(a, b - a);
    std::transform(out.begin(), out.end(), out.begin(), [](unsigned char c) { return std::tolower(c); });
    return out;
}

}  // namespace

std::optional<Rgba> parseColor(const std::string& text, bool* isNone)
{
    if (isNone) *isNone = false;
    const std::string s = trimLower(text);
    if (s == "none" || s == "transparent") {
        if (isNone) *isNone = true;
        return std::nullopt;
    }
    if (!s.empty() && s[0] == '#') {
        std::string h = s.substr(1);
        for (char c : h)
            if (hexDigit(c) < 0) return std::nullopt;
        if (h.size() == 3 || h.size() == 4) {
            std::string e;
            for (char c : h) { e += c; e += c; }
            h = e;
        }
        if (h.size() != 6 && h.size() != 8) return std::nullopt;
        auto byte = [&](int i) { return (hexDigit(h[2 * i]) * 16 + hexDigit(h[2 * i + 1])) / 255.0; };
        return Rgba{byte(0), byte(1), byte(2), h.size() == 8 ? byte(3) : 1.0};
    }
    if (s.rfind("rgb", 0) == 0) {
        const size_t open = s.find('('), close = s.find(')');
        if (open == std::string::npos || close == std::string::npos) return std::nullopt;
        double v[4] = {0, 0, 0, 1};
        int count = 0;
        const char* p = s.c_str() + open + 1;
        while (count < 4 && p < s.c_str() + close) {
            char* end = nullptr;
            double x = std::strtod(p, &end);
            if (end == p) return std::nullopt;
            p = end;
            while (*p == ' ') ++p;
            if (*p == '%') { x = x * (count < 3 ? 2.55 : 0.01); ++p; }
            v[count++] = x;
            while (*p == ' ' || *p == ',' || *p == '/') ++p;
        }
        if (count < 3) return std::nullopt;
        return Rgba{std::clamp(v[0] / 255.0, 0.0, 1.0), std::clamp(v[1] / 255.0, 0.0, 1.0),
                    std::clamp(v[2] / 255.0, 0.0, 1.0), std::clamp(v[3], 0.0, 1.0)};
    }
    static const std::map<std::string, unsigned> named = {
        {"black", 0x000000}, {"white", 0xffffff}, {"red", 0xff0000},    {"green", 0x008000},
        {"lime", 0x00ff00},  {"blue", 0x0000ff},  {"yellow", 0xffff00}, {"cyan", 0x00ffff},
        {"aqua", 0x00ffff},  {"magenta", 0xff00ff}, {"fuchsia", 0xff00ff}, {"gray", 0x808080},
        {"grey", 0x808080},  {"silver", 0xc0c0c0}, {"maroon", 0x800000}, {"olive", 0x808000},
        {"navy", 0x000080},  {"purple", 0x800080}, {"teal", 0x008080},  {"orange", 0xffa500},
        {"brown", 0xa52a2a}, {"pink", 0xffc0cb},  {"darkgray", 0xa9a9a9}, {"lightgray", 0xd3d3d3},
    };
    auto it = named.find(s);
    if (it == named.end()) return std::nullopt;
    const unsigned v = it->second;
    return Rgba{((v >> 16) & 0xff) / 255.0, ((v >> 8) & 0xff) / 255.0, (v & 0xff) / 255.0, 1.0};
}

std::string formatColor(const Rgba& c)
{
    auto byte = [](double x) { return static_cast<int>(std::lround(std::clamp(x, 0.0, 1.0) * 255.0)); };
    char buf[8];
    std::snprintf(buf, sizeof buf, "#%02x%02x%02x", byte(c.r), byte(c.g), byte(c.b));
    return buf;
}

Rgba labelColor(const std::string& label)
{
    // FNV-1a hash → hue by the golden angle, fixed saturation/value: distinct and stable.
    unsigned h = 2166136261u;
    for (unsigned char c : label) h = (h ^ c) * 16777619u;
    const double hue = std::fmod((h % 1000) * 0.618033988749895, 1.0) * 6.0;
    const double s = 0.75, v = 0.85;
    const int i = static_cast<int>(hue);
    const double f = hue - i, p = v * (1 - s), q = v * (1 - s * f), t = v * (1 - s * (1 - f));
    switch (i % 6) {
    case 0: return {v, t, p, 1};
    case 1: return {q, v, p, 1};
    case 2: return {p, v, t, 1};
    case 3: return {p, q, v, 1};
    case 4: return {t, p, v, 1};
    default: return {v, p, q, 1};
    }
}

namespace {

struct Lab {
    double l, a, b;
};

Lab toLab(const Rgba& c)
{
    // sRGB → linear → XYZ (D65) → CIELAB.
    auto lin = [](double v) { return v <= 0.04045 ? v / 12.92 : std::pow((v + 0.055) / 1.055, 2.4); };
    const double r = lin(c.r), g = lin(c.g), b = lin(c.b);
    const double x = (0.4124 * r + 0.3576 * g + 0.1805 * b) / 0.95047, y = 0.2126 * r + 0.7152 * g + 0.0722 * b,
                 z = (0.0193 * r + 0.1192 * g + 0.9505 * b) / 1.08883;
    auto f = [](double t) { return t > 0.008856 ? std::cbrt(t) : 7.787 * t + 16.0 / 116.0; };
    return {116 * f(y) - 16, 500 * (f(x) - f(y)), 200 * (f(y) - f(z))};
}

}  // namespace

std::string commonColorName(const Rgba& c)
{
    // Everyday names with representative sRGB values (the 20 of Trubetskoy's distinct-colour palette plus
    // basics), so the palette scribble tools use maps to distinct words.
    static const struct {
        const char* name;
        int r, g, b;
    } names[] = {
        {"red", 230, 25, 75},       {"red", 255, 0, 0},          {"dark red", 139, 0, 0},    {"green", 60, 180, 75},
        {"green", 0, 160, 0},       {"dark green", 0, 90, 30},   {"yellow", 255, 225, 25},   {"yellow", 255, 255, 0},
        {"blue", 0, 130, 200},      {"blue", 67, 99, 216},      {"blue", 0, 0, 255},         {"dark blue", 0, 0, 128},   {"orange", 245, 130, 48},
        {"purple", 145, 30, 180},   {"cyan", 70, 240, 240},      {"cyan", 0, 255, 255},      {"magenta", 240, 50, 230},
        {"magenta", 255, 0, 255},   {"lime", 210, 245, 60},      {"pink", 250, 190, 212},    {"teal", 0, 128, 128},
        {"lavender", 220, 190, 255}, {"brown", 170, 110, 40},    {"beige", 255, 250, 200},   {"maroon", 128, 0, 0},
        {"mint", 170, 255, 195},    {"olive", 128, 128, 0},      {"apricot", 255, 215, 180}, {"navy", 0, 0, 117},
        {"grey", 128, 128, 128},    {"light grey", 200, 200, 200}, {"dark grey", 64, 64, 64}, {"white", 255, 255, 255},
        {"black", 0, 0, 0},         {"light blue", 135, 190, 240}, {"light green", 150, 230, 130}, {"violet", 120, 60, 220},
    };
    const Lab q = toLab(c);
    double best = 1e300;
    std::string out;
    for (const auto& n : names) {
        const Lab p = toLab({n.r / 255.0, n.g / 255.0, n.b / 255.0, 1});
        const double d = (p.l - q.l) * (p.l - q.l) + (p.a - q.a) * (p.a - q.a) + (p.b - q.b) * (p.b - q.b);
        if (d < best) { best = d; out = n.name; }
    }
    return out;
}

std::string readableLabel(const std::string& label)
{
    if (label.empty() || label[0] != '#') return label;
    const std::optional<Rgba> c = parseColor(label);
    return c ? commonColorName(*c) : label;
}

std::vector<std::string> readableLabels(const std::vector<std::string>& labels)
{
    std::vector<std::string> out;
    std::map<std::string, int> seen;
    for (const std::string& l : labels) seen[l] = 0;  // a plain label keeps its name; colours avoid it
    std::map<std::string, int> used;
    for (const std::string& l : labels) {
        std::string name = readableLabel(l);
        if (name != l || used.count(name)) {
            const std::string base = name;
            for (int k = 2; used.count(name) || (name != l && seen.count(name)); ++k) name = base + " " + std::to_string(k);
        }
        used[name] = 1;
        out.push_back(name);
    }
    return out;
}

Rgba valenceColor(int valence)
{
    if (valence <= 0) return {0.5, 0.5, 0.5, 1};
    if (valence == 1) return {0.1, 0.65, 0.2, 1};   // endpoint: green
    if (valence == 2) return {0.15, 0.35, 0.9, 1};  // joint / salient point: blue
    return {0.9, 0.1, 0.1, 1};                      // junction: red
}

}  // namespace toonalgo
