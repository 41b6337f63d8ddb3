// Krita's vector-layer shapes (content.svg, VectorLayer.addShapesFromSvg) from stroke graphs: one path per
// stroke, or one path per width class for a label layer (kritaLabelShapesSvg).
#include "toonalgo/krita/kra.h"

#include "toonalgo/core/error.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <sstream>

namespace toonalgo {

namespace {

// Appends v as "%.4f" without trailing zeros ("1.5", "0", "-2.25"), through std::to_chars: a dense label
// layer formats tens of thousands of coordinates per live update (snprintf and streams took ~10 ms).
void appendNumber(std::string& out, double v)
{
    char buf[64];
    char* end = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::fixed, 4).ptr;
    while (end[-1] == '0') --end;  // fixed with 4 decimals always has a '.'
    if (end[-1] == '.') --end;
    if (end - buf == 2 && buf[0] == '-' && buf[1] == '0') return out += '0', void();
    out.append(buf, end);
}

std::string fmt(double v)
{
    std::string s;
    appendNumber(s, v);
    return s;
}

void openSvg(std::ostringstream& svg, int width, int height, double k)
{
    svg << "<?xml version=\"1.0\" standalone=\"no\"?>\n"
        << "<!DOCTYPE svg PUBLIC \"-//W3C//DTD SVG 20010904//EN\" \"http://www.w3.org/TR/2001/REC-SVG-20010904/DTD/svg10.dtd\">\n"
        << "<!-- Created using ToonAlgo -->\n"
        << "<svg xmlns=\"http://www.w3.org/2000/svg\" xmlns:xlink=\"http://www.w3.org/1999/xlink\" xmlns:krita=\"http://krita.org/namespaces/svg/krita\" "
           "xmlns:sodipodi=\"http://sodipodi.sourceforge.net/DTD/sodipodi-0.dtd\" width=\""
        << fmt(width * k) << "pt\" height=\"" << fmt(height * k) << "pt\" viewBox=\"0 0 " << fmt(width * k) << " " << fmt(height * k) << "\">\n"
        << "<defs/>\n";
}

// A stroke as one subpath: "M x y L x y …" in points (k = 72 / dpi), " Z" when closed.
void subpath(std::ostringstream& svg, const Stroke& s, double k)
{
    std::string d;
    d.reserve(20 * s.points.size());
    for (int i = 0; i < s.size(); ++i) {
        d += i ? " L" : "M";
        appendNumber(d, s.points[i].x() * k);
        d += ' ';
        appendNumber(d, s.points[i].y() * k);
    }
    if (s.closed) d += " Z";
    svg << d;
}

}  // namespace

std::string kritaShapesSvg(const StrokeGraph& graph, int width, int height, double dpi)
{
    // In points, as Krita writes content.svg: one path per stroke, round caps and joins.
    const double k = 72.0 / dpi;
    std::ostringstream svg;
    openSvg(svg, width, height, k);
    int id = 0;
    auto ring = [&](const Stroke& s) {  // a filled area's outline or hole: closed whatever s.closed says
        subpath(svg, s, k);
        if (!s.closed) svg << " Z";
    };
    for (const Stroke& s : graph.strokes()) {
        if (s.points.empty()) continue;
        if (const auto fill = s.properties.find("fill"); s.closed && fill != s.properties.end()) {
            // A filled area (vectorize/filled_areas.h): a filled shape, its holes as even-odd subpaths.
            // A closed shape drawn with a line and filled (another tool's SVG) keeps its line too.
            if (fill->second == "none") continue;
            const bool line = s.meanWidth() > 0;
            svg << "<path id=\"shape" << id++ << "\" krita:type=\"" << (line ? "toonalgo-stroke" : "toonalgo-area") << "\" fill=\"" << fill->second
                << "\" fill-rule=\"evenodd\" ";
            if (line)
                svg << "stroke=\"" << (s.color.empty() ? "#000000" : s.color) << "\" stroke-width=\"" << fmt(s.meanWidth() * k)
                    << "\" stroke-linecap=\"round\" stroke-linejoin=\"round\" d=\"";
            else
                svg << "stroke=\"none\" d=\"";
            ring(s);
            for (const Stroke& h : graph.strokes())
                if (const auto of = h.properties.find("hole-of"); h.closed && of != h.properties.end() && of->second == std::to_string(s.id)) {
                    svg << " ";
                    ring(h);
                }
            svg << "\"/>\n";
            continue;
        }
        svg << "<path id=\"shape" << id++ << "\" krita:type=\"toonalgo-stroke\" fill=\"none\" stroke=\"" << (s.color.empty() ? "#000000" : s.color)
            << "\" stroke-opacity=\"1\" stroke-width=\"" << fmt(std::max(0.01, s.meanWidth()) * k)
            << "\" stroke-linecap=\"round\" stroke-linejoin=\"round\" d=\"";
        subpath(svg, s, k);
        svg << "\"/>\n";
    }
    svg << "</svg>\n";
    return svg.str();
}

std::string kritaLabelShapesSvg(const StrokeGraph& graph, const std::vector<int>& strokes, const std::string& colour, int width, int height, double dpi,
                                const std::string& namePrefix)
{
    // Width classes from the thinnest: a class takes every stroke up to 5 % wider than its first, drawn at
    // the class's mean width (≤ 2.5 % off). A sketch drawn with one brush is one path.
    std::vector<std::pair<double, int>> byWidth;
    for (const int i : strokes) {
        if (i < 0 || i >= graph.strokeCount()) throw Error("kritaLabelShapesSvg: no stroke " + std::to_string(i));
        if (graph.stroke(i).size() >= 1) byWidth.emplace_back(std::max(0.01, graph.stroke(i).meanWidth()), i);
    }
    std::sort(byWidth.begin(), byWidth.end());
    std::vector<std::vector<int>> classes;
    double first = 0;  // the width of the current class's thinnest stroke
    for (const auto& [w, i] : byWidth) {
        if (classes.empty() || w > 1.05 * first) classes.emplace_back(), first = w;
        classes.back().push_back(i);
    }
    const double k = 72.0 / dpi;
    std::ostringstream svg;
    openSvg(svg, width, height, k);
    int id = 0;
    for (std::vector<int>& members : classes) {
        double sum = 0;
        for (const int i : members) sum += std::max(0.01, graph.stroke(i).meanWidth());
        std::sort(members.begin(), members.end());  // drawing order within the path
        svg << "<path id=\"" << namePrefix << id++ << "\" krita:type=\"toonalgo-stroke\" fill=\"none\" stroke=\"" << (colour.empty() ? "#000000" : colour)
            << "\" stroke-opacity=\"1\" stroke-width=\"" << fmt(sum / members.size() * k) << "\" stroke-linecap=\"round\" stroke-linejoin=\"round\" d=\"";
        for (size_t m = 0; m < members.size(); ++m) {
            if (m) svg << " ";
            subpath(svg, graph.stroke(members[m]), k);
        }
        svg << "\"/>\n";
    }
    svg << "</svg>\n";
    return svg.str();
}

}  // namespace toonalgo
