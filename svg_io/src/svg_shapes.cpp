// SVG drawable elements → flattened subpaths (see svg_shapes.h).
#include "svg_shapes.h"

#include "svg_values.h"

#include "toonalgo/core/error.h"

#include <algorithm>
#include <cmath>

namespace toonalgo::detail {
namespace {

// A rect (§9.2) with its corner radii: rx and ry default to each other and are clamped to half the size.
FlatSubpath rect(const pugi::xml_node& el, const SvgViewport& vp, double tol)
{
    const auto length = [&](const pugi::xml_node& e, const char* n, double base) { return attributeLength(e, n, vp.dpi, base); };
    const double x = length(el, "x", vp.width), y = length(el, "y", vp.height);
    const double w = length(el, "width", vp.width), h = length(el, "height", vp.height);
    if (w <= 0 || h <= 0) return {};
    double rx = length(el, "rx", vp.width), ry = length(el, "ry", vp.height);
    if (!el.attribute("rx")) rx = ry;
    if (!el.attribute("ry")) ry = rx;
    rx = std::min(std::max(rx, 0.0), w / 2);
    ry = std::min(std::max(ry, 0.0), h / 2);
    FlatSubpath sp;
    sp.closed = true;
    if (rx <= 0 || ry <= 0) {
        sp.points = {Vec2(x, y), Vec2(x + w, y), Vec2(x + w, y + h), Vec2(x, y + h)};
        return sp;
    }
    Polyline& p = sp.points;
    p.emplace_back(x + rx, y);
    p.emplace_back(x + w - rx, y);
    flattenArc(p.back(), rx, ry, 0, false, true, Vec2(x + w, y + ry), tol, p);
    p.emplace_back(x + w, y + h - ry);
    flattenArc(p.back(), rx, ry, 0, false, true, Vec2(x + w - rx, y + h), tol, p);
    p.emplace_back(x + rx, y + h);
    flattenArc(p.back(), rx, ry, 0, false, true, Vec2(x, y + h - ry), tol, p);
    p.emplace_back(x, y + ry);
    flattenArc(p.back(), rx, ry, 0, false, true, Vec2(x + rx, y), tol, p);
    p.pop_back();  // back at the start
    // Drop repeated vertices where a corner arc meets a straight side of zero length.
    p.erase(std::unique(p.begin(), p.end(), [](const Vec2& a, const Vec2& b) { return (a - b).norm() < 1e-12; }), p.end());
    return sp;
}

}  // namespace

double attributeLength(const pugi::xml_node& el, const char* name, double dpi, double base)
{
    const pugi::xml_attribute a = el.attribute(name);
    if (!a) return 0.0;
    const auto v = parseLength(a.value(), dpi, base);
    if (!v) throw Error("malformed SVG: <" + std::string(el.name()) + "> " + name + "='" + a.value() + "' is not a length");
    return *v;
}

std::optional<std::vector<FlatSubpath>> shapeSubpaths(const pugi::xml_node& el, const std::string& name, const SvgViewport& vp, double tol)
{
    const auto length = [&](const pugi::xml_node& e, const char* n, double base) { return attributeLength(e, n, vp.dpi, base); };
    std::vector<FlatSubpath> subpaths;
        if (name == "path") {
            try {
                subpaths = flattenPathData(el.attribute("d").as_string(), tol);
            } catch (const Error& e) {
                const std::string id = el.attribute("id").as_string();
                throw Error(std::string(e.what()) + (id.empty() ? "" : " (path id '" + id + "')"));
            }
        } else if (name == "line") {
            subpaths.push_back({{Vec2(length(el, "x1", vp.width), length(el, "y1", vp.height)),
                                 Vec2(length(el, "x2", vp.width), length(el, "y2", vp.height))}, false});
        } else if (name == "polyline" || name == "polygon") {
            const std::vector<double> v = numberList(el.attribute("points").as_string(), "<" + name + "> points");
            FlatSubpath sp;
            for (size_t i = 0; i + 1 < v.size(); i += 2) sp.points.emplace_back(v[i], v[i + 1]);
            sp.closed = name == "polygon";
            if (sp.closed && sp.points.size() > 1 && (sp.points.back() - sp.points.front()).norm() < 1e-12) sp.points.pop_back();
            subpaths.push_back(std::move(sp));
        } else if (name == "rect") {
            subpaths.push_back(rect(el, vp, tol));
        } else if (name == "circle") {
            const double r = length(el, "r", vp.width);
            if (r > 0) subpaths.push_back({flattenEllipse(Vec2(length(el, "cx", vp.width), length(el, "cy", vp.height)), r, r, tol), true});
        } else if (name == "ellipse") {
            const double rx = length(el, "rx", vp.width), ry = length(el, "ry", vp.height);
            if (rx > 0 && ry > 0)
                subpaths.push_back({flattenEllipse(Vec2(length(el, "cx", vp.width), length(el, "cy", vp.height)), rx, ry, tol), true});
        } else {
            return std::nullopt;
        }
    return subpaths;
}

}  // namespace toonalgo::detail
