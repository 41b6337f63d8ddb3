// .kra new layers: vector, paint and animated paint layers added on top of the stack or in a group.
#include "kra_document.h"

#include "toonalgo/core/error.h"

#include <algorithm>
#include <sstream>
#include <string>

namespace toonalgo {

using namespace kra_detail;

namespace {

std::string uniqueName(const std::vector<KraLayer>& layers, const std::string& base)
{
    auto taken = [&](const std::string& n) { return std::any_of(layers.begin(), layers.end(), [&](const KraLayer& l) { return l.name == n; }); };
    if (!taken(base)) return base;
    for (int k = 2;; ++k)
        if (!taken(base + " " + std::to_string(k))) return base + " " + std::to_string(k);
}

std::string freshFileName(const std::vector<KraLayer>& layers)
{
    int top = 0;
    for (const KraLayer& l : layers)
        if (l.fileName.rfind("layer", 0) == 0) top = std::max(top, std::atoi(l.fileName.c_str() + 5));
    return "layer" + std::to_string(top + 1);
}

pugi::xml_node newLayerNode(pugi::xml_node layers, const std::string& name, const std::string& type, const std::string& file)
{
    pugi::xml_node l = layers.prepend_child("layer");  // maindoc lists the top of the stack first
    for (const auto& [k, v] : std::vector<std::pair<const char*, std::string>>{{"y", "0"}, {"name", name}, {"colorlabel", "0"}, {"compositeop", "normal"},
                                                                              {"collapsed", "0"}, {"intimeline", "0"}, {"locked", "0"}, {"opacity", "255"},
                                                                              {"filename", file}, {"channelflags", ""}, {"visible", "1"}, {"nodetype", type},
                                                                              {"uuid", uuid()}, {"x", "0"}})
        l.append_attribute(k) = v.c_str();
    if (type == "paintlayer") {
        l.append_attribute("onionskin") = "0";
        l.append_attribute("channellockflags") = "";
        l.append_attribute("colorspacename") = "RGBA";
    }
    return l;
}

}  // namespace

namespace {

pugi::xml_node parentLayers(pugi::xml_node image, const std::vector<KraLayer>& all, const std::string& parent, std::vector<KraLayer>& fresh)
{
    pugi::xml_node top = image.child("layers");
    if (parent.empty()) return top;
    pugi::xml_node g = findLayerNode(top, parent);
    if (g && std::string(g.attribute("nodetype").as_string()) != "grouplayer") g = {};
    if (!g) {
        const std::string file = freshFileName(all);
        g = newLayerNode(top, uniqueName(all, parent), "grouplayer", file);
        g.append_attribute("passthrough") = "0";
        KraLayer made;
        made.name = parent;
        made.nodeType = "grouplayer";
        made.fileName = file;
        fresh.push_back(made);
    }
    pugi::xml_node sub = g.child("layers");
    return sub ? sub : g.append_child("layers");
}

}  // namespace

namespace {

// A new <layer> on top of the stack or in group `parent`: its node, its file name and its unique name.
struct NewLayer {
    pugi::xml_node node;
    std::string file, name;
};

NewLayer placeLayer(pugi::xml_node image, const std::vector<KraLayer>& existing, const std::string& name, const std::string& type, const std::string& parent)
{
    std::vector<KraLayer> all = existing, fresh;
    pugi::xml_node where = parentLayers(image, all, parent, fresh);
    all.insert(all.end(), fresh.begin(), fresh.end());
    NewLayer l{{}, freshFileName(all), uniqueName(all, name)};
    l.node = newLayerNode(where, l.name, type, l.file);
    return l;
}

}  // namespace

std::string KraDocument::addVectorLayer(const std::string& name, const StrokeGraph& graph, const std::string& parent)
{
    const NewLayer l = placeLayer(d->image(), layers(), name, "shapelayer", parent);
    const std::string &file = l.file, &used = l.name;
    d->put(d->layerEntry(file) + ".shapelayer/content.svg", kritaShapesSvg(graph, width(), height(), dpi()));
    d->saveMaindoc();
    return used;
}

std::string KraDocument::addPaintLayer(const std::string& name, const cv::Mat& bgra, const std::string& parent)
{
    if (bgra.type() != CV_8UC4 || bgra.cols != width() || bgra.rows != height())
        throw Error("addPaintLayer: expected a " + std::to_string(width()) + "×" + std::to_string(height()) + " BGRA image");
    const NewLayer l = placeLayer(d->image(), layers(), name, "paintlayer", parent);
    const std::string &file = l.file, &used = l.name;
    d->put(d->layerEntry(file), encodeKraTiles(bgra));
    d->put(d->layerEntry(file) + ".defaultpixel", std::string(4, '\0'));
    if (const std::string icc = d->profile(); !icc.empty()) d->put(d->layerEntry(file) + ".icc", icc);
    d->saveMaindoc();
    return used;
}

std::string KraDocument::addAnimatedPaintLayer(const std::string& name, const std::map<int, cv::Mat>& frames, const std::string& parent)
{
    if (frames.empty()) throw Error("addAnimatedPaintLayer: no frames");
    for (const auto& [t, m] : frames)
        if (t < 0 || m.type() != CV_8UC4 || m.cols != width() || m.rows != height())
            throw Error("addAnimatedPaintLayer: frame " + std::to_string(t) + " is not a " + std::to_string(width()) + "×" + std::to_string(height()) + " BGRA image at a time ≥ 0");
    const NewLayer l = placeLayer(d->image(), layers(), name, "paintlayer", parent);
    const std::string &file = l.file, &used = l.name;
    pugi::xml_node node = l.node;
    node.append_attribute("keyframes") = (file + ".keyframes.xml").c_str();
    // The layer's own pixels are its first keyframe.
    d->put(d->layerEntry(file), encodeKraTiles(frames.begin()->second));
    d->put(d->layerEntry(file) + ".defaultpixel", std::string(4, '\0'));
    if (const std::string icc = d->profile(); !icc.empty()) d->put(d->layerEntry(file) + ".icc", icc);
    pugi::xml_document kx;
    pugi::xml_node decl = kx.append_child(pugi::node_declaration);
    decl.append_attribute("version") = "1.0";
    decl.append_attribute("encoding") = "UTF-8";
    kx.append_child(pugi::node_doctype).set_value(
        "keyframes PUBLIC '-//KDE//DTD krita-keyframes 1.0//EN' 'http://www.calligra.org/DTD/krita-keyframes-1.0.dtd'");
    pugi::xml_node root = kx.append_child("keyframes");
    root.append_attribute("xmlns") = "http://www.calligra.org/DTD/krita-keyframes";
    pugi::xml_node channel = root.append_child("channel");
    channel.append_attribute("name") = "content";
    // As Krita saves: the first keyframe is the layer's own file, the others layerN.f1, layerN.f2, …
    int n = 0;
    for (const auto& [t, m] : frames) {
        const std::string frame = n == 0 ? file : file + ".f" + std::to_string(n);
        ++n;
        pugi::xml_node k = channel.append_child("keyframe");
        k.append_attribute("color-label") = 0;
        k.append_attribute("frame") = frame.c_str();
        k.append_attribute("time") = t;
        pugi::xml_node off = k.append_child("offset");
        off.append_attribute("type") = "point";
        off.append_attribute("x") = 0;
        off.append_attribute("y") = 0;
        if (n > 1) {
            d->put(d->layerEntry(frame), encodeKraTiles(m));
            d->put(d->layerEntry(frame) + ".defaultpixel", std::string(4, '\0'));
        }
    }
    std::ostringstream xml;
    kx.save(xml, " ", pugi::format_default, pugi::encoding_utf8);
    d->put(d->layerEntry(file + ".keyframes.xml"), xml.str());
    // Make the document's animation range cover the new frames.
    pugi::xml_node anim = d->image().child("animation");
    if (!anim) anim = d->image().append_child("animation");
    pugi::xml_node range = anim.child("range");
    if (!range) {
        range = anim.append_child("range");
        range.append_attribute("from") = 0;
        range.append_attribute("to") = 0;
        range.append_attribute("type") = "timerange";
    }
    const int last = frames.rbegin()->first;
    if (range.attribute("to").as_int() < last) range.attribute("to").set_value(last);
    d->saveMaindoc();
    return used;
}

}  // namespace toonalgo
