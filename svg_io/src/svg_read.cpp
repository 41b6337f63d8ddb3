// SVG → stroke graph (see svg_read.h for what is supported).
#include "toonalgo/io/svg_read.h"
#include "toonalgo/io/xml_depth.h"

#include "number_format.h"
#include "svg_css.h"
#include "svg_path.h"
#include "svg_shapes.h"
#include "svg_values.h"
#include "toonalgo/core/build_nodes.h"
#include "toonalgo/core/color.h"
#include "toonalgo/core/error.h"
#include "toonalgo/core/limits.h"

#include <pugixml.hpp>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <map>
#include <optional>
#include <set>
#include <sstream>
#include <unordered_map>

namespace toonalgo {
namespace {

using detail::FlatSubpath;
using Affine = Eigen::Affine2d;

using detail::localName;
using detail::maxScale;
using detail::numberList;
using detail::parseLength;
using detail::parseTransform;
using detail::shapeSubpaths;
using detail::trim;

struct Style {
    Affine ctm = Affine::Identity();
    bool strokeNone = true;  // SVG's initial stroke is none
    bool strokeCurrent = false;
    Rgba stroke{0, 0, 0, 1};
    double strokeWidth = 1.0;  // user units
    Rgba color{0, 0, 0, 1};
    bool fillNone = false;
    bool fillSet = false;  // a fill declared somewhere in the cascade (the initial black is not recorded)
    bool fillCurrent = false;
    Rgba fill{0, 0, 0, 1};
    bool hidden = false;  // visibility: hidden or collapse (inherited; a child may be visible again)
    std::string layer;
    std::string label;
};

struct Loose {
    Stroke stroke;
    long order = -1;  // data-toonalgo-order, −1 when absent
};

class SvgReader {
public:
    SvgReader(const SvgReadOptions& opt, SvgReadReport* report) : opt_(opt), report_(report ? report : &ownReport_) {}

    StrokeGraph read(std::string_view text)
    {
        pugi::xml_document doc;
        const pugi::xml_parse_result res = doc.load_buffer(text.data(), text.size(), pugi::parse_default | pugi::parse_ws_pcdata_single);
        if (!res) throw Error(std::string("malformed SVG: ") + res.description() + " at byte " + std::to_string(res.offset));
        const pugi::xml_node root = doc.document_element();
        if (!root || localName(root.name()) != "svg")
            throw Error(std::string("not an SVG document (root element is <") + (root ? root.name() : "nothing") + ">)");
        checkXmlDepth(root, "SVG");  // walk() recurses per group
        setupViewport(root);
        collect(root);
        Style style;
        style.ctm = viewBoxTransform_;
        if (applyStyle(root, style)) walk(root, style);  // the root's own paint is inherited too
        else ++report_->hidden;
        StrokeGraph g = build(root);
        report_->strokes = g.strokeCount();
        return g;
    }

private:
    void setupViewport(const pugi::xml_node& root)
    {
        std::optional<std::array<double, 4>> vb;
        if (auto a = root.attribute("viewBox")) {
            const std::vector<double> v = numberList(a.value(), "viewBox");
            if (v.size() != 4 || v[2] <= 0 || v[3] <= 0) throw Error("malformed SVG: viewBox must be 'x y width height' with positive size");
            vb = std::array<double, 4>{v[0], v[1], v[2], v[3]};
        }
        auto dimension = [&](const char* name, int axis) -> double {
            const pugi::xml_attribute a = root.attribute(name);
            const double base = vb ? (*vb)[2 + axis] : 0.0;
            if (a) {
                const std::string s = trim(a.value());
                if (!s.empty() && s.back() == '%') return vb ? base : 0.0;  // relative to an unknown viewport
                const auto v = parseLength(s, opt_.dpi, base);
                if (!v || *v <= 0) throw Error(std::string("malformed SVG: ") + name + "='" + a.value() + "' is not a positive length");
                return *v;
            }
            return base;
        };
        width_ = dimension("width", 0);
        height_ = dimension("height", 1);
        if (vb) {
            if (width_ <= 0) width_ = (*vb)[2];
            if (height_ <= 0) height_ = (*vb)[3];
        }
        viewBoxTransform_ = viewportTransform(root, 0, 0, width_, height_);
    }

    // The viewBox of `el` (root, nested <svg>, <symbol>) fitted into the viewport x y w h (user units
    // of the parent) as preserveAspectRatio says (SVG 1.1 §7.8); without a viewBox, a translation.
    Affine viewportTransform(const pugi::xml_node& el, double x, double y, double w, double h) const
    {
        Affine t = Affine::Identity();
        t.translate(Eigen::Vector2d(x, y));
        const pugi::xml_attribute a = el.attribute("viewBox");
        if (!a) return t;
        const std::vector<double> vb = numberList(a.value(), "viewBox");
        if (vb.size() != 4 || vb[2] <= 0 || vb[3] <= 0) throw Error("malformed SVG: viewBox must be 'x y width height' with positive size");
        if (w <= 0 || h <= 0) return t;
        const double sx = w / vb[2], sy = h / vb[3];
        const std::string par = trim(el.attribute("preserveAspectRatio").as_string("xMidYMid meet"));
        Eigen::Vector2d scale(sx, sy), offset(0, 0);
        if (par.rfind("none", 0) != 0) {
            const bool slice = par.find("slice") != std::string::npos;
            const double s = slice ? std::max(sx, sy) : std::min(sx, sy);
            scale = Eigen::Vector2d(s, s);
            auto align = [&](const std::string& minKey, const std::string& midKey, double extra) {
                if (par.find(minKey) != std::string::npos) return 0.0;
                if (par.find(midKey) != std::string::npos) return 0.5 * extra;
                return extra;  // *Max
            };
            offset.x() = align("xMin", "xMid", w - s * vb[2]);
            offset.y() = align("YMin", "YMid", h - s * vb[3]);
        }
        t.translate(offset);
        t.scale(scale);
        t.translate(Eigen::Vector2d(-vb[0], -vb[1]));
        return t;
    }

    // The document's style sheets (every <style> of type text/css) and its elements by id.
    void collect(const pugi::xml_node& root)
    {
        std::vector<pugi::xml_node> stack{root};
        while (!stack.empty()) {
            const pugi::xml_node el = stack.back();
            stack.pop_back();
            if (localName(el.name()) == "style") {
                const std::string type = trim(el.attribute("type").as_string("text/css"));
                if (type.empty() || type == "text/css") {
                    std::string css;
                    for (pugi::xml_node t = el.first_child(); t; t = t.next_sibling())
                        if (t.type() == pugi::node_pcdata || t.type() == pugi::node_cdata) css += t.value();
                    sheet_.add(css);
                }
                continue;
            }
            if (auto id = el.attribute("id")) ids_.emplace(id.value(), el);
            std::vector<pugi::xml_node> children;
            for (pugi::xml_node c = el.first_child(); c; c = c.next_sibling())
                if (c.type() == pugi::node_element) children.push_back(c);
            stack.insert(stack.end(), children.rbegin(), children.rend());
        }
    }

    // The cascade (CSS 2.1 §6.4.1, SVG 1.1 §6.4): presentation attributes, then the style sheets'
    // rules by specificity and order, then style="…"; !important declarations above all of these.
    std::map<std::string, std::string> properties(const pugi::xml_node& el) const
    {
        static const char* names[] = {"stroke", "stroke-width", "color", "display", "visibility", "fill"};
        std::map<std::string, std::string> props;
        for (const char* n : names)
            if (auto a = el.attribute(n)) props[n] = trim(a.value());
        std::vector<detail::CssDeclaration> normal, important;
        if (!sheet_.empty()) sheet_.matching(el, normal, important);
        std::vector<detail::CssDeclaration> inline_;
        if (auto st = el.attribute("style")) inline_ = detail::parseDeclarations(st.value());
        for (const auto& d : inline_) (d.important ? important : normal).push_back(d);
        for (const auto* list : {&normal, &important})
            for (const detail::CssDeclaration& d : *list) props[d.property] = d.value;
        return props;
    }

    bool applyStyle(const pugi::xml_node& el, Style& s) const
    {
        const auto props = properties(el);
        auto get = [&](const char* k) -> const std::string* {
            auto it = props.find(k);
            return it == props.end() || it->second == "inherit" ? nullptr : &it->second;
        };
        if (const auto* v = get("display"); v && *v == "none") return false;
        if (const auto* v = get("visibility")) s.hidden = *v == "hidden" || *v == "collapse";
        if (const auto* v = get("color"))
            if (auto c = parseColor(*v)) s.color = *c;
        if (const auto* v = get("stroke")) {
            bool none = false;
            if (*v == "currentColor") { s.strokeNone = false; s.strokeCurrent = true; }
            else if (auto c = parseColor(*v, &none)) { s.strokeNone = false; s.strokeCurrent = false; s.stroke = *c; }
            else if (none) s.strokeNone = true;
            else if (v->rfind("url(", 0) == 0) { s.strokeNone = false; s.strokeCurrent = false; s.stroke = {0, 0, 0, 1}; }
        }
        if (const auto* v = get("fill")) {
            bool none = false;
            const auto c = parseColor(*v, &none);
            s.fillNone = none;
            s.fillSet = !none && (c || *v == "currentColor");
            s.fillCurrent = *v == "currentColor";
            if (c) s.fill = *c;
        }
        if (const auto* v = get("stroke-width")) {
            const double diag = std::sqrt(0.5 * (width_ * width_ + height_ * height_));
            if (auto w = parseLength(*v, opt_.dpi, diag); w && *w >= 0) s.strokeWidth = *w;
        }
        if (auto t = el.attribute("transform")) s.ctm = s.ctm * parseTransform(t.value());
        const std::string mode = el.attribute("inkscape:groupmode").as_string();
        if (mode == "layer") {
            const char* label = el.attribute("inkscape:label").as_string(el.attribute("id").as_string());
            s.layer = label;
        }
        if (auto l = el.attribute("data-toonalgo-label")) s.label = l.value();
        return true;
    }

    // SVG 1.1 §5.8.2 conditional processing: the first child of a <switch> whose conditions hold
    // (no extensions are supported; the reader's language is English).
    static bool conditionsHold(const pugi::xml_node& el)
    {
        if (el.attribute("requiredExtensions")) return false;  // even an empty list is false
        if (auto l = el.attribute("systemLanguage")) {
            std::stringstream ss(l.value());
            std::string lang;
            bool any = false;
            while (std::getline(ss, lang, ',')) {
                lang = trim(lang);
                any = any || lang == "en" || lang.rfind("en-", 0) == 0;
            }
            return any;
        }
        return true;
    }

    void walk(const pugi::xml_node& parent, const Style& parentStyle)
    {
        const bool isSwitch = localName(parent.name()) == "switch";
        for (pugi::xml_node el = parent.first_child(); el; el = el.next_sibling()) {
            if (el.type() != pugi::node_element) continue;
            if (isSwitch && !conditionsHold(el)) continue;
            element(el, parentStyle);
            if (isSwitch) break;  // only the first child that passes is rendered
        }
    }

    void element(const pugi::xml_node& el, const Style& parentStyle)
    {
        const std::string name = localName(el.name());
        static const char* skipped[] = {"defs", "symbol", "clipPath", "mask", "marker", "pattern", "linearGradient",
                                        "radialGradient", "metadata", "title", "desc", "style", "script",
                                        "namedview", "filter"};
        if (std::any_of(std::begin(skipped), std::end(skipped), [&](const char* s) { return name == s; })) return;
        if (name == "text" || name == "image" || name == "foreignObject") {
            ++report_->skipped["<" + name + ">"];
            return;
        }
        Style style = parentStyle;
        if (!applyStyle(el, style)) {
            ++report_->hidden;
            return;
        }
        if (name == "svg") {  // a nested viewport (§7.9): x, y, width, height and its viewBox
            const double w = el.attribute("width") ? length(el, "width", width_) : width_;
            const double h = el.attribute("height") ? length(el, "height", height_) : height_;
            style.ctm = style.ctm * viewportTransform(el, length(el, "x", width_), length(el, "y", height_), w, h);
            walk(el, style);
            return;
        }
        if (name == "g" || name == "a" || name == "switch") {
            walk(el, style);
            return;
        }
        if (name == "use") {
            use(el, style);
            return;
        }
        shape(el, name, style);
    }

    // <use> (SVG 1.1 §5.6): the referenced element drawn as if a child of the <use> (inheriting its
    // style), moved by x, y after the use's own transform; a <symbol> or <svg> becomes a viewport of
    // the use's width and height (100 % by default) fitted by its viewBox.
    void use(const pugi::xml_node& el, Style style)
    {
        std::string href = el.attribute("href").as_string(el.attribute("xlink:href").as_string());
        if (href.empty() || href[0] != '#') {
            ++report_->skipped[href.empty() ? "<use> without href" : "<use> of another file"];
            return;
        }
        auto target = ids_.find(href.substr(1));
        if (target == ids_.end()) {
            ++report_->skipped["<use> of a missing id"];
            return;
        }
        if (active_.count(href)) throw Error("malformed SVG: <use> of '" + href + "' refers to itself");
        // A chain of <use>s, and their expansions in all (a <use> of a group of <use>s of …: a
        // "billion laughs" multiplies them), are bounded before the walk can run away.
        checkLimit("use_depth", static_cast<std::int64_t>(active_.size()) + 1, "SVG <use> of '" + href + "'", "chain depth");
        checkLimit("use_instances", ++useInstances_, "SVG", "<use> expansions");
        active_.insert(href);
        const double x = length(el, "x", width_), y = length(el, "y", height_);
        Affine shift = Affine::Identity();
        shift.translate(Eigen::Vector2d(x, y));
        const pugi::xml_node ref = target->second;
        const std::string refName = localName(ref.name());
        if (refName == "symbol" || refName == "svg") {
            Style inner = style;
            if (applyStyle(ref, inner)) {
                const double w = el.attribute("width") ? length(el, "width", width_) : (ref.attribute("width") ? length(ref, "width", width_) : width_);
                const double h = el.attribute("height") ? length(el, "height", height_) : (ref.attribute("height") ? length(ref, "height", height_) : height_);
                inner.ctm = style.ctm * viewportTransform(ref, x, y, w, h);
                walk(ref, inner);
            }
        } else {
            style.ctm = style.ctm * shift;
            element(ref, style);
        }
        active_.erase(href);
    }

    double length(const pugi::xml_node& el, const char* name, double base = 0.0) const { return detail::attributeLength(el, name, opt_.dpi, base); }

    void shape(const pugi::xml_node& el, const std::string& name, const Style& st)
    {
        const bool stroked = !st.strokeNone;
        const bool meta = el.attribute("data-toonalgo-id");  // ours: taken whatever its paint
        static const char* drawable[] = {"path", "line", "polyline", "polygon", "rect", "circle", "ellipse"};
        const bool known = std::any_of(std::begin(drawable), std::end(drawable), [&](const char* d) { return name == d; });
        if (known && st.hidden && !meta) {
            ++report_->hidden;
            return;
        }
        if (!meta && !stroked && !(opt_.includeUnstroked && !st.fillNone)) {
            if (known && !st.fillNone) ++report_->skipped["filled shape without stroke (--include-fills takes them)"];
            return;
        }
        const double tol = opt_.tolerance / maxScale(st.ctm);
        const auto flat = shapeSubpaths(el, name, {width_, height_, opt_.dpi}, tol);
        if (!flat) {
            ++report_->skipped["<" + name + ">"];
            return;  // unknown element: ignored
        }
        const std::vector<FlatSubpath>& subpaths = *flat;

        const double widthScale = std::sqrt(std::abs(st.ctm.linear().determinant()));
        const Rgba paint = st.strokeCurrent ? st.color : st.stroke;
        const long order = el.attribute("data-toonalgo-order").as_llong(-1);
        auto makeStroke = [&](const FlatSubpath& sp) {
            Loose loose;
            Stroke& s = loose.stroke;
            s.closed = sp.closed;
            vertices_ += static_cast<std::int64_t>(sp.points.size());
            checkLimit("vertices", vertices_, "SVG", "vertices");
            for (const Vec2& p : sp.points) s.points.push_back(st.ctm * p);
            s.width.assign(s.points.size(), stroked ? st.strokeWidth * widthScale : opt_.defaultWidth);
            s.color = stroked ? formatColor(paint) : std::string();
            // A closed shape's declared fill, for formats that keep areas (OpenToonz fill regions).
            if (sp.closed && st.fillSet && !meta) s.properties["fill"] = formatColor(st.fillCurrent ? st.color : st.fill);
            s.layer = st.layer;
            s.label = st.label;
            loose.order = order;
            return loose;
        };
        auto readProperties = [&](Stroke& stroke) {
            for (pugi::xml_attribute a = el.first_attribute(); a; a = a.next_attribute()) {
                const std::string n = a.name();
                if (n.rfind("data-", 0) != 0 || n.rfind("data-toonalgo-", 0) == 0) continue;
                if (n == "data-label") { if (stroke.label.empty()) stroke.label = a.value(); continue; }
                stroke.properties[n.substr(5)] = a.value();
            }
        };
        if (meta) {
            // One stroke per element; its centerline is in d, or in data-toonalgo-points (outlines).
            Loose loose = makeStroke(subpaths.empty() ? FlatSubpath() : subpaths.front());
            readMetadata(el, st, widthScale, loose.stroke);
            readProperties(loose.stroke);
            if (loose.stroke.points.size() < (loose.stroke.closed ? 3u : 2u))
                throw Error("malformed SVG: path '" + std::string(el.attribute("id").as_string()) + "' has too few points");
            tagged_.push_back(std::move(loose));
            return;
        }
        for (const FlatSubpath& sp : subpaths)
            if (sp.points.size() >= (sp.closed ? 3u : 2u)) {
                loose_.push_back(makeStroke(sp));
                readProperties(loose_.back().stroke);
            }
    }

    // Exact per-vertex data written by writeSvg (svg_write.cpp).
    void readMetadata(const pugi::xml_node& el, const Style& st, double widthScale, Stroke& s) const
    {
        const std::string where = "path '" + std::string(el.attribute("id").as_string()) + "'";
        s.id = el.attribute("data-toonalgo-id").as_int();
        if (auto pts = el.attribute("data-toonalgo-points")) {
            const std::vector<double> v = numberList(pts.value(), where + " data-toonalgo-points");
            if (v.size() < 4 || v.size() % 2) throw Error("malformed SVG: " + where + " data-toonalgo-points needs x y pairs");
            s.points.clear();
            for (size_t i = 0; i < v.size(); i += 2) s.points.push_back(st.ctm * Vec2(v[i], v[i + 1]));
        }
        const size_t n = s.points.size();
        auto array = [&](const char* attr, std::vector<double>& dst, double scale) {
            const pugi::xml_attribute a = el.attribute(attr);
            if (!a) return false;
            std::vector<double> v = numberList(a.value(), where + " " + attr);
            if (v.size() != n)
                throw Error("malformed SVG: " + where + " " + attr + " has " + std::to_string(v.size()) + " values for " + std::to_string(n) + " points");
            if (scale != 1.0)
                for (double& x : v) x *= scale;
            dst = std::move(v);
            return true;
        };
        array("data-toonalgo-width", s.width, widthScale);
        array("data-toonalgo-time", s.time, 1.0);
        array("data-toonalgo-pressure", s.pressure, 1.0);
        s.color = el.attribute("data-toonalgo-color").as_string();
        s.from = el.attribute("data-toonalgo-from").as_int(-1);
        s.to = el.attribute("data-toonalgo-to").as_int(-1);
        s.closed = el.attribute("data-toonalgo-closed").as_bool(false);  // authoritative (outlines' d is closed)
        if (s.width.size() != s.points.size()) s.width.assign(s.points.size(), st.strokeWidth * widthScale);
    }

    StrokeGraph build(const pugi::xml_node& root)
    {
        const double tolerance = 1e-6 * std::hypot(width_, height_);
        const pugi::xml_attribute nodesAttr = root.attribute("data-toonalgo-nodes");
        if (!nodesAttr || tagged_.empty()) {
            std::vector<Stroke> strokes;
            for (auto& l : tagged_) loose_.push_back(std::move(l));
            for (auto& l : loose_) strokes.push_back(std::move(l.stroke));
            return graphFromStrokes(std::move(strokes), width_, height_, tolerance);
        }
        // A ToonAlgo document: nodes and strokes by id, in their original order.
        StrokeGraph g;
        g.canvasWidth = width_;
        g.canvasHeight = height_;
        std::unordered_map<int, int> nodeIndex;
        std::stringstream ss(nodesAttr.value());
        std::string item;
        while (std::getline(ss, item, ';')) {
            if (trim(item).empty()) continue;
            std::istringstream is(item);
            long long id;
            std::string xs, ys, flag;
            if (!(is >> id >> xs >> ys)) throw Error("malformed SVG: data-toonalgo-nodes entry '" + trim(item) + "'");
            is >> flag;
            const Vec2 p = viewBoxTransform_ * Vec2(std::strtod(xs.c_str(), nullptr), std::strtod(ys.c_str(), nullptr));
            const int index = g.addNode(p, static_cast<int>(id));
            g.node(index).salient = flag == "s";
            nodeIndex[static_cast<int>(id)] = index;
        }
        std::stable_sort(tagged_.begin(), tagged_.end(), [](const Loose& a, const Loose& b) { return a.order < b.order; });
        for (Loose& l : tagged_) {
            Stroke& s = l.stroke;
            auto from = nodeIndex.find(s.from), to = nodeIndex.find(s.to);
            if (from == nodeIndex.end() || to == nodeIndex.end())
                throw Error("malformed SVG: stroke " + std::to_string(s.id) + " refers to a node missing from data-toonalgo-nodes");
            s.from = from->second;
            s.to = to->second;
            const int id = s.id;
            if (g.findStroke(id) >= 0) throw Error("malformed SVG: duplicate data-toonalgo-id " + std::to_string(id));
            g.addStroke(std::move(s), id);
        }
        // Paths added by other tools: new strokes whose ends snap onto existing nodes.
        for (Loose& l : loose_) {
            Stroke& s = l.stroke;
            auto nodeNear = [&](const Vec2& p) {
                for (int i = 0; i < g.nodeCount(); ++i)
                    if ((g.node(i).pos - p).norm() <= tolerance) return i;
                return g.addNode(p);
            };
            s.from = nodeNear(s.points.front());
            s.to = s.closed ? s.from : nodeNear(s.points.back());
            g.addStroke(std::move(s));
        }
        return g;
    }

    SvgReadOptions opt_;
    SvgReadReport ownReport_;
    SvgReadReport* report_;
    detail::StyleSheet sheet_;
    std::map<std::string, pugi::xml_node> ids_;
    std::set<std::string> active_;  // the <use> references being drawn (a cycle is an error)
    double width_ = 0, height_ = 0;
    Affine viewBoxTransform_ = Affine::Identity();
    std::vector<Loose> tagged_;
    std::vector<Loose> loose_;
    std::int64_t vertices_ = 0;      // flattened so far, against the vertices limit
    std::int64_t useInstances_ = 0;  // <use> expansions so far, against use_instances
};

}  // namespace

StrokeGraph readSvg(std::string_view text, const SvgReadOptions& options, SvgReadReport* report)
{
    if (!(options.tolerance > 0)) throw Error("SVG flattening tolerance must be positive");
    if (report) *report = {};
    return SvgReader(options, report).read(text);
}

std::string SvgReadReport::emptyWarning() const
{
    if (strokes > 0 || (skipped.empty() && hidden == 0)) return {};
    std::string what;
    for (const auto& [kind, count] : skipped) what += (what.empty() ? "" : ", ") + std::to_string(count) + " " + kind;
    if (hidden) what += (what.empty() ? "" : ", ") + std::to_string(hidden) + " hidden (display:none or visibility:hidden)";
    return "no strokes read; skipped: " + what;
}

}  // namespace toonalgo
