// SVG attribute values (see svg_values.h).
#include "svg_values.h"

#include "toonalgo/core/error.h"

#include <Eigen/SVD>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <cstring>

namespace toonalgo::detail {

std::string localName(const char* name)
{
    const char* colon = std::strrchr(name, ':');
    return colon ? colon + 1 : name;
}

std::string trim(std::string_view s)
{
    size_t b = 0, e = s.size();
    while (b < e && std::isspace(static_cast<unsigned char>(s[b]))) ++b;
    while (e > b && std::isspace(static_cast<unsigned char>(s[e - 1]))) --e;
    return std::string(s.substr(b, e - b));
}

std::vector<double> numberList(const std::string& text, const std::string& what)
{
    std::vector<double> out;
    const char* p = text.c_str();
    while (*p) {
        while (*p && (std::isspace(static_cast<unsigned char>(*p)) || *p == ',')) ++p;
        if (!*p) break;
        char* end = nullptr;
        const double v = std::strtod(p, &end);
        if (end == p || !std::isfinite(v)) throw Error(what + ": '" + text.substr(0, 40) + "' is not a list of numbers");
        out.push_back(v);
        p = end;
    }
    return out;
}

std::optional<double> parseLength(const std::string& raw, double dpi, double percentBase)
{
    const std::string s = trim(raw);
    if (s.empty()) return std::nullopt;
    char* end = nullptr;
    const double v = std::strtod(s.c_str(), &end);
    if (end == s.c_str() || !std::isfinite(v)) return std::nullopt;
    std::string unit = trim(end);
    std::transform(unit.begin(), unit.end(), unit.begin(), [](unsigned char c) { return std::tolower(c); });
    if (unit.empty() || unit == "px") return v;
    if (unit == "pt") return v * dpi / 72.0;
    if (unit == "pc") return v * dpi / 6.0;
    if (unit == "in") return v * dpi;
    if (unit == "mm") return v * dpi / 25.4;
    if (unit == "cm") return v * dpi / 2.54;
    if (unit == "q") return v * dpi / 101.6;
    if (unit == "em") return v * 16.0;
    if (unit == "ex") return v * 8.0;
    if (unit == "%") return v * percentBase / 100.0;
    return std::nullopt;
}

Affine parseTransform(const std::string& text)
{
    Affine result = Affine::Identity();
    size_t pos = 0;
    while (true) {
        while (pos < text.size() && (std::isspace(static_cast<unsigned char>(text[pos])) || text[pos] == ',')) ++pos;
        if (pos >= text.size()) break;
        const size_t open = text.find('(', pos);
        const size_t close = text.find(')', pos);
        if (open == std::string::npos || close == std::string::npos || close < open)
            throw Error("malformed transform '" + text + "'");
        const std::string name = trim(text.substr(pos, open - pos));
        const std::vector<double> a = numberList(text.substr(open + 1, close - open - 1), "transform");
        Affine t = Affine::Identity();
        auto need = [&](size_t lo, size_t hi) {
            if (a.size() < lo || a.size() > hi) throw Error("malformed transform '" + text + "': " + name + " takes " + std::to_string(lo) + (lo == hi ? "" : "–" + std::to_string(hi)) + " numbers");
        };
        if (name == "matrix") {
            need(6, 6);
            t.matrix() << a[0], a[2], a[4], a[1], a[3], a[5], 0, 0, 1;
        } else if (name == "translate") {
            need(1, 2);
            t.translate(Eigen::Vector2d(a[0], a.size() > 1 ? a[1] : 0.0));
        } else if (name == "scale") {
            need(1, 2);
            t.scale(Eigen::Vector2d(a[0], a.size() > 1 ? a[1] : a[0]));
        } else if (name == "rotate") {
            if (a.size() != 1 && a.size() != 3) throw Error("malformed transform '" + text + "': rotate takes 1 or 3 numbers");
            const Eigen::Vector2d c = a.size() == 3 ? Eigen::Vector2d(a[1], a[2]) : Eigen::Vector2d(0, 0);
            t.translate(c);
            t.rotate(a[0] * M_PI / 180.0);
            t.translate(-c);
        } else if (name == "skewX") {
            need(1, 1);
            t.matrix()(0, 1) = std::tan(a[0] * M_PI / 180.0);
        } else if (name == "skewY") {
            need(1, 1);
            t.matrix()(1, 0) = std::tan(a[0] * M_PI / 180.0);
        } else {
            throw Error("malformed transform '" + text + "': unknown '" + name + "'");
        }
        result = result * t;
        pos = close + 1;
    }
    return result;
}

double maxScale(const Affine& a)
{
    Eigen::JacobiSVD<Eigen::Matrix2d> svd(a.linear());
    return std::max(svd.singularValues()(0), 1e-12);
}

}  // namespace toonalgo::detail
