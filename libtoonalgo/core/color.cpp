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

Rgba valenceColor(int valence)
{
    if (valence <= 0) return {0.5, 0.5, 0.5, 1};
    if (valence == 1) return {0.1, 0.65, 0.2, 1};   // endpoint: green
    if (valence == 2) return {0.15, 0.35, 0.9, 1};  // joint / salient point: blue
    return {0.9, 0.1, 0.1, 1};                      // junction: red
}

}  // namespace toonalgo
