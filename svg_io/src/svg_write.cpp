// Stroke graph → SVG (see svg_write.h). The data-toonalgo-* attributes are read back by svg_read.cpp.
#include "toonalgo/io/svg_write.h"

#include "number_format.h"

#include <pugixml.hpp>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <map>
#include <sstream>

namespace toonalgo {
namespace {

using detail::formatNumber;

std::string joinNumbers(const std::vector<double>& v)
{
    std::string out;
    for (size_t i = 0; i < v.size(); ++i) {
        if (i) out += ' ';
        out += formatNumber(v[i]);
    }
    return out;
}

std::string pointText(const Vec2& p) { return formatNumber(p.x()) + " " + formatNumber(p.y()); }

std::string centerlinePath(const Stroke& s)
{
    std::string d = "M" + pointText(s.points[0]);
    for (int i = 1; i < s.size(); ++i) d += (i == 1 ? " L" : " ") + pointText(s.points[i]);
    if (s.closed) d += " Z";
    return d;
}

// The exact outline of one segment's uneven capsule (hull of discs (a, ra) and (b, rb)): two tangent
// lines and two circular arcs, always wound the same way so that nonzero filling gives the union.
void capsuleOutline(const Vec2& a, double ra, const Vec2& b, double rb, std::string& d)
{
    const double len = (b - a).norm();
    auto circle = [&](const Vec2& c, double r) {
        if (r <= 0) return;
        const std::string rr = formatNumber(r);
        d += "M" + pointText(c + Vec2(r, 0)) + " A" + rr + " " + rr + " 0 1 0 " + pointText(c - Vec2(r, 0)) + " A" + rr +
             " " + rr + " 0 1 0 " + pointText(c + Vec2(r, 0)) + " Z";
    };
    if (len <= std::abs(ra - rb) + 1e-12) {  // one disc contains the other
        circle(ra >= rb ? a : b, std::max(ra, rb));
        return;
    }
    const Vec2 u = (b - a) / len;
    const Vec2 n(-u.y(), u.x());
    const double sinT = (ra - rb) / len;
    const double cosT = std::sqrt(std::max(0.0, 1.0 - sinT * sinT));
    const Vec2 np = -sinT * u + cosT * n;
    const Vec2 nm = -sinT * u - cosT * n;
    const std::string ras = formatNumber(ra), rbs = formatNumber(rb);
    // The arc around b spans π + 2θ, the one around a π − 2θ (θ = asin(sinT)).
    const char* largeB = sinT > 0 ? "1" : "0";
    const char* largeA = sinT < 0 ? "1" : "0";
    d += "M" + pointText(a + ra * np) + " L" + pointText(b + rb * np);
    d += " A" + rbs + " " + rbs + " 0 " + largeB + " 0 " + pointText(b + rb * nm);
    d += " L" + pointText(a + ra * nm);
    d += " A" + ras + " " + ras + " 0 " + largeA + " 0 " + pointText(a + ra * np) + " Z";
}

std::string outlinePath(const Stroke& s)
{
    std::string d;
    const int n = s.size();
    if (n == 1) capsuleOutline(s.points[0], 0.5 * s.width[0], s.points[0], 0.5 * s.width[0], d);
    const int segments = s.closed ? n : n - 1;
    for (int i = 0; i < segments; ++i) {
        const int j = (i + 1) % n;
        if (!d.empty()) d += ' ';
        capsuleOutline(s.points[i], 0.5 * s.width[i], s.points[j], 0.5 * s.width[j], d);
    }
    return d;
}

// data-<key> must be an XML name: lower-case letters, digits, '-', '_' (and not our own prefix).
bool validPropertyName(const std::string& key)
{
    if (key.empty() || key.rfind("toonalgo-", 0) == 0 || !std::islower(static_cast<unsigned char>(key[0]))) return false;
    return std::all_of(key.begin(), key.end(), [](char c) { return std::islower(static_cast<unsigned char>(c)) || std::isdigit(static_cast<unsigned char>(c)) || c == '-' || c == '_'; });
}

}  // namespace

std::string writeSvg(const StrokeGraph& g, const SvgWriteOptions& opt)
{
    pugi::xml_document doc;
    pugi::xml_node decl = doc.append_child(pugi::node_declaration);
    decl.append_attribute("version") = "1.0";
    decl.append_attribute("encoding") = "UTF-8";
    pugi::xml_node svg = doc.append_child("svg");
    svg.append_attribute("xmlns") = "http://www.w3.org/2000/svg";
    svg.append_attribute("xmlns:inkscape") = "http://www.inkscape.org/namespaces/inkscape";
    const std::string w = formatNumber(g.canvasWidth), h = formatNumber(g.canvasHeight);
    svg.append_attribute("width") = w.c_str();
    svg.append_attribute("height") = h.c_str();
    svg.append_attribute("viewBox") = ("0 0 " + w + " " + h).c_str();
    if (opt.metadata) {
        svg.append_attribute("data-toonalgo-format") = "toonalgo-graph";
        svg.append_attribute("data-toonalgo-version") = "1";
        std::string nodes;
        for (const Node& n : g.nodes()) {
            if (!nodes.empty()) nodes += ';';
            nodes += std::to_string(n.id) + " " + pointText(n.pos) + (n.salient ? " s" : "");
        }
        svg.append_attribute("data-toonalgo-nodes") = nodes.c_str();
    }

    // Layers (Inkscape layers) and labels (groups) in order of first appearance.
    std::vector<std::string> layerOrder;
    std::map<std::string, std::vector<std::string>> labelOrder;
    std::map<std::pair<std::string, std::string>, std::vector<int>> members;
    for (int i = 0; i < g.strokeCount(); ++i) {
        const Stroke& s = g.stroke(i);
        if (!labelOrder.count(s.layer)) layerOrder.push_back(s.layer);
        auto& labels = labelOrder[s.layer];
        if (std::find(labels.begin(), labels.end(), s.label) == labels.end()) labels.push_back(s.label);
        members[{s.layer, s.label}].push_back(i);
    }
    int groupCounter = 0;
    if (!opt.areas.empty()) {
        pugi::xml_node fills = svg.append_child("g");
        fills.append_attribute("id") = "fills";
        fills.append_attribute("inkscape:groupmode") = "layer";
        fills.append_attribute("inkscape:label") = "fills";
        for (const SvgArea& a : opt.areas) {
            if (a.polygon.size() < 3) continue;
            std::string d;
            auto subpath = [&](const std::vector<Vec2>& polygon) {
                for (size_t i = 0; i < polygon.size(); ++i) d += (i ? " L" : (d.empty() ? "M" : " M")) + pointText(polygon[i]);
                d += " Z";
            };
            subpath(a.polygon);
            for (const auto& hole : a.holes)
                if (hole.size() >= 3) subpath(hole);
            pugi::xml_node path = fills.append_child("path");
            path.append_attribute("d") = d.c_str();
            path.append_attribute("fill") = a.color.c_str();
            if (!a.holes.empty()) path.append_attribute("fill-rule") = "evenodd";
            if (a.opacity < 1) path.append_attribute("fill-opacity") = formatNumber(a.opacity).c_str();
            path.append_attribute("stroke") = "none";
        }
    }
    for (const std::string& layer : layerOrder) {
        pugi::xml_node layerNode = svg;
        if (!layer.empty()) {
            layerNode = svg.append_child("g");
            layerNode.append_attribute("id") = ("layer" + std::to_string(++groupCounter)).c_str();
            layerNode.append_attribute("inkscape:groupmode") = "layer";
            layerNode.append_attribute("inkscape:label") = layer.c_str();
        }
        for (const std::string& label : labelOrder[layer]) {
            pugi::xml_node parent = layerNode;
            if (!label.empty()) {
                parent = layerNode.append_child("g");
                parent.append_attribute("id") = ("group" + std::to_string(++groupCounter)).c_str();
                parent.append_attribute("inkscape:label") = label.c_str();
                if (opt.metadata) parent.append_attribute("data-toonalgo-label") = label.c_str();
            }
            for (int i : members[{layer, label}]) {
                const Stroke& s = g.stroke(i);
                if (s.points.empty()) continue;
                const std::string color = s.color.empty() ? opt.defaultColor : s.color;
                pugi::xml_node path = parent.append_child("path");
                path.append_attribute("id") = ("stroke-" + std::to_string(s.id)).c_str();
                const auto fill = s.properties.find("fill");
                if (s.closed && fill != s.properties.end()) {
                    // A filled area (vectorize/filled_areas.h): its boundary with the holes that name it,
                    // filled even-odd; a hole itself is unpainted (it travels for the graph's sake).
                    std::string d = centerlinePath(s);
                    if (fill->second != "none")
                        for (const Stroke& h : g.strokes())
                            if (const auto of = h.properties.find("hole-of"); h.closed && of != h.properties.end() && of->second == std::to_string(s.id))
                                d += " " + centerlinePath(h);
                    path.append_attribute("d") = d.c_str();
                    path.append_attribute("fill") = fill->second.c_str();
                    path.append_attribute("fill-rule") = "evenodd";
                    path.append_attribute("stroke") = "none";
                } else if (opt.outlines) {
                    path.append_attribute("d") = outlinePath(s).c_str();
                    path.append_attribute("fill") = color.c_str();
                    path.append_attribute("fill-rule") = "nonzero";
                    path.append_attribute("stroke") = "none";
                } else {
                    path.append_attribute("d") = centerlinePath(s).c_str();
                    path.append_attribute("fill") = "none";
                    path.append_attribute("stroke") = color.c_str();
                    path.append_attribute("stroke-width") = formatNumber(s.meanWidth()).c_str();
                    path.append_attribute("stroke-linecap") = "round";
                    path.append_attribute("stroke-linejoin") = "round";
                }
                if (!opt.metadata) continue;
                path.append_attribute("data-toonalgo-id") = s.id;
                path.append_attribute("data-toonalgo-order") = i;
                path.append_attribute("data-toonalgo-from") = g.node(s.from).id;
                path.append_attribute("data-toonalgo-to") = g.node(s.to).id;
                if (s.closed) path.append_attribute("data-toonalgo-closed") = "true";
                if (opt.outlines) {
                    std::string pts;
                    for (const Vec2& p : s.points) pts += (pts.empty() ? "" : " ") + pointText(p);
                    path.append_attribute("data-toonalgo-points") = pts.c_str();
                }
                path.append_attribute("data-toonalgo-width") = joinNumbers(s.width).c_str();
                if (s.hasTime()) path.append_attribute("data-toonalgo-time") = joinNumbers(s.time).c_str();
                if (s.hasPressure()) path.append_attribute("data-toonalgo-pressure") = joinNumbers(s.pressure).c_str();
                if (!s.color.empty()) path.append_attribute("data-toonalgo-color") = s.color.c_str();
                for (const auto& [key, value] : s.properties) {
                    if (!validPropertyName(key)) continue;  // not expressible as an XML attribute name
                    path.append_attribute(("data-" + key).c_str()) = value.c_str();
                }
            }
        }
    }
    std::ostringstream out;
    doc.save(out, "  ", pugi::format_indent, pugi::encoding_utf8);
    return out.str();
}

}  // namespace toonalgo
