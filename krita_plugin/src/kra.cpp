// .kra documents: ZIP entries (libzip), maindoc.xml (pugixml), vector and paint layers.
#include "toonalgo/krita/kra.h"

#include "toonalgo/core/atomic_file.h"
#include "toonalgo/core/error.h"
#include "toonalgo/core/limits.h"
#include "toonalgo/io/xml_depth.h"
#include "toonalgo/io/svg_read.h"

#include <pugixml.hpp>
#include <zip.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <random>
#include <sstream>

namespace toonalgo {

struct KraDocument::Impl {
    std::map<std::string, std::string> entries;
    std::vector<std::string> order;  // entry order as read (mimetype first)
    pugi::xml_document maindoc;
    std::string source;

    pugi::xml_node image() const { return maindoc.child("DOC").child("IMAGE"); }
    std::string layerEntry(const std::string& file) const { return std::string(image().attribute("name").as_string()) + "/layers/" + file; }
    void saveMaindoc()
    {
        std::ostringstream out;
        maindoc.save(out, " ", pugi::format_default, pugi::encoding_utf8);
        entries["maindoc.xml"] = out.str();
    }
    // The colour profile a new paint layer carries: Krita will not open a paint layer without its
    // <file>.icc (it waits on a dialog). Taken from the document (its own profile or another layer's).
    std::string profile() const
    {
        const std::string base = std::string(image().attribute("name").as_string());
        const auto doc = entries.find(base + "/annotations/icc");
        if (doc != entries.end()) return doc->second;
        for (const auto& [name, bytes] : entries)
            if (name.size() > 4 && name.compare(name.size() - 4, 4, ".icc") == 0) return bytes;
        return {};
    }
    void put(const std::string& name, std::string bytes)
    {
        if (!entries.count(name)) order.push_back(name);
        entries[name] = std::move(bytes);
    }
};

KraDocument::KraDocument() : d(std::make_unique<Impl>()) {}
KraDocument::~KraDocument() = default;
KraDocument::KraDocument(KraDocument&&) noexcept = default;
KraDocument& KraDocument::operator=(KraDocument&&) noexcept = default;

KraDocument KraDocument::read(const std::string& path) { return fromBytes(readFile(path), path); }

KraDocument KraDocument::fromBytes(const std::string& bytes, const std::string& name)
{
    KraDocument doc;
    doc.d->source = name;
    zip_error_t err;
    zip_error_init(&err);
    zip_source_t* src = zip_source_buffer_create(bytes.data(), bytes.size(), 0, &err);
    zip_t* z = src ? zip_open_from_source(src, ZIP_RDONLY, &err) : nullptr;
    if (!z) {
        const std::string why = zip_error_strerror(&err);
        if (src) zip_source_free(src);
        zip_error_fini(&err);
        throw Error(name + ": not a Krita document (" + why + ")");
    }
    const zip_int64_t n = zip_get_num_entries(z, 0);
    std::int64_t inflated = 0;
    // Sizes come from the ZIP's directory, before anything is inflated: a bomb is refused at once.
    auto refuse = [&](const std::string& name, std::int64_t size, const char* limit, const std::string& what) {
        try {
            checkLimit(limit, size, name, what);
        } catch (const Error&) {
            zip_close(z);
            throw;
        }
    };
    for (zip_int64_t i = 0; i < n; ++i) {
        zip_stat_t st;
        if (zip_stat_index(z, i, 0, &st) != 0) continue;
        const std::string entryName = st.name;  // st.name lives in the archive, gone after zip_close
        const std::string entry = name + ": entry " + entryName;
        const auto size = static_cast<std::int64_t>(st.size);
        refuse(entry, size, "entry_bytes", "inflated size");
        refuse(name, inflated += size, "archive_bytes", "inflated size of all entries");
        zip_file_t* f = zip_fopen_index(z, i, 0);
        if (!f) {
            zip_close(z);
            throw Error(name + ": cannot read entry " + entryName);
        }
        std::string data(st.size, '\0');
        const zip_int64_t got = st.size ? zip_fread(f, data.data(), st.size) : 0;
        zip_fclose(f);
        if (got != static_cast<zip_int64_t>(st.size)) {
            zip_close(z);
            throw Error(name + ": truncated entry " + entryName);
        }
        doc.d->put(entryName, std::move(data));
    }
    zip_close(z);
    zip_error_fini(&err);
    const auto mt = doc.d->entries.find("mimetype");
    if (mt == doc.d->entries.end() || mt->second.rfind("application/x-krita", 0) != 0) throw Error(name + ": not a Krita document (no application/x-krita mimetype)");
    const auto md = doc.d->entries.find("maindoc.xml");
    if (md == doc.d->entries.end()) throw Error(name + ": no maindoc.xml");
    const pugi::xml_parse_result r = doc.d->maindoc.load_buffer(md->second.data(), md->second.size(), pugi::parse_default | pugi::parse_doctype | pugi::parse_declaration);
    if (!r) throw Error(name + ": maindoc.xml: " + r.description() + " at offset " + std::to_string(r.offset));
    checkXmlDepth(doc.d->maindoc, name + ": maindoc.xml");  // the layer tree is walked recursively
    if (!doc.d->image()) throw Error(name + ": maindoc.xml has no <IMAGE>");
    return doc;
}

KraDocument KraDocument::blank(int width, int height, double dpi, const std::string& name)
{
    if (width < 1 || height < 1 || width > 100000 || height > 100000) throw Error("a Krita document needs a size of 1 … 100000 px");
    if (!(dpi > 0)) throw Error("a Krita document needs a positive resolution");
    std::string image;  // an image name Krita accepts as a folder name
    for (char c : name) image += std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' ? c : '_';
    if (image.empty()) image = "drawing";
    KraDocument doc;
    doc.d->source = name;
    doc.d->put("mimetype", "application/x-krita");
    // The elements a Krita 5 document has (tests/data/krita/tee.kra, saved by Krita 5.1.5).
    std::ostringstream md;
    md << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
          "<!DOCTYPE DOC PUBLIC '-//KDE//DTD krita 2.0//EN' 'http://www.calligra.org/DTD/krita-2.0.dtd'>\n"
          "<DOC xmlns=\"http://www.calligra.org/DTD/krita\" kritaVersion=\"5.1.5\" syntaxVersion=\"2.0\" editor=\"Krita\">\n"
          " <IMAGE name=\"" << image << "\" width=\"" << width << "\" height=\"" << height
       << "\" mime=\"application/x-kra\" colorspacename=\"RGBA\" x-res=\"" << dpi << "\" y-res=\"" << dpi
       << "\" description=\"\" profile=\"sRGB-elle-V2-srgbtrc.icc\">\n"
          "  <layers/>\n"
          "  <ProjectionBackgroundColor ColorData=\"AAAAAA==\"/>\n"
          "  <GlobalAssistantsColor SimpleColorData=\"176,176,176,255\"/>\n"
          "  <Palettes/>\n"
          "  <resources/>\n"
          "  <animation>\n"
          "   <framerate value=\"24\" type=\"value\"/>\n"
          "   <range from=\"0\" to=\"100\" type=\"timerange\"/>\n"
          "   <currentTime value=\"0\" type=\"value\"/>\n"
          "  </animation>\n"
          " </IMAGE>\n"
          "</DOC>\n";
    doc.d->put("maindoc.xml", md.str());
    doc.d->put("documentinfo.xml",
               "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
               "<!DOCTYPE document-info PUBLIC '-//KDE//DTD document-info 1.1//EN' 'http://www.calligra.org/DTD/document-info-1.1.dtd'>\n"
               "<document-info xmlns=\"http://www.calligra.org/DTD/document-info\">\n <about>\n  <title>" + image +
                   "</title>\n </about>\n</document-info>\n");
    const std::string& bytes = doc.d->entries["maindoc.xml"];
    const pugi::xml_parse_result r = doc.d->maindoc.load_buffer(bytes.data(), bytes.size(), pugi::parse_default | pugi::parse_doctype | pugi::parse_declaration);
    if (!r) throw Error("blank Krita document: " + std::string(r.description()));
    return doc;
}

std::string KraDocument::toBytes() const
{
    zip_error_t err;
    zip_error_init(&err);
    zip_source_t* out = zip_source_buffer_create(nullptr, 0, 0, &err);
    zip_t* z = zip_open_from_source(out, ZIP_TRUNCATE, &err);
    if (!z) throw Error("cannot create the ZIP archive");
    zip_source_keep(out);
    std::vector<std::string> names = d->order;
    // mimetype first and stored: that is how file managers (and Krita) recognise the document.
    names.erase(std::remove(names.begin(), names.end(), "mimetype"), names.end());
    names.insert(names.begin(), "mimetype");
    for (const std::string& name : names) {
        const std::string& data = d->entries.at(name);
        zip_source_t* s = zip_source_buffer(z, data.data(), data.size(), 0);
        const zip_int64_t idx = zip_file_add(z, name.c_str(), s, ZIP_FL_ENC_UTF_8 | ZIP_FL_OVERWRITE);
        if (idx < 0) {
            zip_source_free(s);
            zip_discard(z);
            throw Error("cannot add " + name + " to the archive");
        }
        if (name == "mimetype") zip_set_file_compression(z, idx, ZIP_CM_STORE, 0);
    }
    if (zip_close(z) != 0) throw Error("cannot write the ZIP archive");
    zip_stat_t st;
    zip_source_stat(out, &st);
    std::string bytes(st.size, '\0');
    zip_source_open(out);
    zip_source_read(out, bytes.data(), st.size);
    zip_source_close(out);
    zip_source_free(out);
    zip_error_fini(&err);
    return bytes;
}

void KraDocument::write(const std::string& path) const { writeFileAtomically(path, toBytes()); }

int KraDocument::width() const { return d->image().attribute("width").as_int(); }
int KraDocument::height() const { return d->image().attribute("height").as_int(); }
double KraDocument::dpi() const { return d->image().attribute("x-res").as_double(72.0); }
std::string KraDocument::imageName() const { return d->image().attribute("name").as_string(); }
const std::map<std::string, std::string>& KraDocument::entries() const { return d->entries; }

namespace {

void collect(const pugi::xml_node& layers, const std::string& prefix, std::vector<KraLayer>& out)
{
    for (pugi::xml_node l : layers.children("layer")) {
        KraLayer k;
        k.name = l.attribute("name").as_string();
        k.nodeType = l.attribute("nodetype").as_string();
        k.fileName = l.attribute("filename").as_string();
        k.x = l.attribute("x").as_int();
        k.y = l.attribute("y").as_int();
        k.visible = l.attribute("visible").as_int(1) != 0;
        k.colorSpace = l.attribute("colorspacename").as_string();
        k.path = prefix.empty() ? k.name : prefix + "/" + k.name;
        k.keyframes = l.attribute("keyframes").as_string();
        out.push_back(k);
        if (pugi::xml_node sub = l.child("layers")) collect(sub, k.path, out);
    }
}

pugi::xml_node findLayerNode(pugi::xml_node layers, const std::string& name)
{
    for (pugi::xml_node l : layers.children("layer")) {
        if (name == l.attribute("name").as_string()) return l;
        if (pugi::xml_node sub = l.child("layers"))
            if (pugi::xml_node f = findLayerNode(sub, name)) return f;
    }
    return {};
}

std::string uuid()
{
    static std::mt19937_64 rng(std::random_device{}());
    char buf[40];
    const unsigned long long a = rng(), b = rng();
    std::snprintf(buf, sizeof buf, "{%08llx-%04llx-4%03llx-a%03llx-%012llx}", a >> 32, (a >> 16) & 0xffff, a & 0xfff, (b >> 48) & 0xfff, b & 0xffffffffffffULL);
    return buf;
}

}  // namespace

std::vector<KraLayer> KraDocument::layers() const
{
    std::vector<KraLayer> out;
    collect(d->image().child("layers"), "", out);
    return out;
}

KraLayer KraDocument::layer(const std::string& name) const
{
    std::string names;
    for (const KraLayer& l : layers()) {
        if (l.name == name || l.path == name) return l;
        names += (names.empty() ? "" : ", ") + l.path + " (" + l.nodeType + ")";
    }
    throw Error(d->source + ": no layer '" + name + "' (layers: " + names + ")");
}

StrokeGraph KraDocument::vectorLayer(const std::string& name) const
{
    const KraLayer l = layer(name);
    if (l.nodeType != "shapelayer") throw Error(d->source + ": layer '" + name + "' is a " + l.nodeType + ", not a vector layer");
    const auto it = d->entries.find(d->layerEntry(l.fileName) + ".shapelayer/content.svg");
    StrokeGraph g;
    if (it != d->entries.end() && !it->second.empty()) {
        SvgReadOptions o;
        o.dpi = dpi();  // content.svg is in points
        g = readSvg(it->second, o);
    }
    g.canvasWidth = width();
    g.canvasHeight = height();
    return g;
}

namespace {

// Bytes per pixel of the paint-layer colour spaces we read: 8- and 16-bit (integer) RGBA.
int readablePixelSize(const KraLayer& l, const std::string& source)
{
    if (l.colorSpace.empty() || l.colorSpace == "RGBA") return 4;
    if (l.colorSpace == "RGBA16") return 8;
    throw Error(source + ": layer '" + l.name + "' is in colour space " + l.colorSpace + ": only 8- and 16-bit RGBA paint layers are read");
}

}  // namespace

cv::Mat KraDocument::paintLayer(const std::string& name) const
{
    const KraLayer l = layer(name);
    if (l.nodeType != "paintlayer") throw Error(d->source + ": layer '" + name + "' is a " + l.nodeType + ", not a paint layer");
    const std::string entry = d->layerEntry(l.fileName);
    const auto it = d->entries.find(entry);
    if (it == d->entries.end()) throw Error(d->source + ": the pixels of layer '" + name + "' (" + entry + ") are missing");
    const auto def = d->entries.find(entry + ".defaultpixel");
    try {
        const int bytes = readablePixelSize(l, d->source);
        return decodeKraTiles(it->second, bytes, width(), height(), l.x, l.y, def != d->entries.end() ? def->second : std::string(bytes, '\0'));
    } catch (const Error& e) {
        throw Error(d->source + ": layer '" + name + "': " + e.what());
    }
}

namespace {

// One content keyframe of keyframes.xml: <keyframe time="5" frame="layerN.f1"><offset x y/></keyframe>.
struct KeyframeEntry {
    int time = 0;
    std::string frame;  // the layer entry's file name
    int dx = 0, dy = 0;
};

// The keyframes of an animated paint layer (`l.keyframes` not empty), in file order.
std::vector<KeyframeEntry> keyframeEntries(const KraLayer& l, const std::string& entry, const std::map<std::string, std::string>& entries,
                                                  const std::string& source)
{
    const auto it = entries.find(entry);
    if (it == entries.end()) throw Error(source + ": the keyframes of layer '" + l.name + "' (" + entry + ") are missing");
    pugi::xml_document kx;
    if (!kx.load_buffer(it->second.data(), it->second.size())) throw Error(source + ": " + entry + " is not XML");
    std::vector<KeyframeEntry> out;
    for (pugi::xml_node ch : kx.document_element().children("channel")) {
        if (std::string(ch.attribute("name").as_string()) != "content") continue;
        for (pugi::xml_node k : ch.children("keyframe")) {
            const pugi::xml_node off = k.child("offset");
            out.push_back({k.attribute("time").as_int(), k.attribute("frame").as_string(), off.attribute("x").as_int(), off.attribute("y").as_int()});
        }
    }
    if (out.empty()) throw Error(source + ": layer '" + l.name + "' has a keyframes file without content keyframes");
    return out;
}

}  // namespace

std::map<int, cv::Mat> KraDocument::paintLayerFrames(const std::string& name) const
{
    const KraLayer l = layer(name);
    if (l.nodeType != "paintlayer") throw Error(d->source + ": layer '" + name + "' is a " + l.nodeType + ", not a paint layer");
    std::map<int, cv::Mat> out;
    if (l.keyframes.empty()) {
        out[0] = paintLayer(name);
        return out;
    }
    for (const KeyframeEntry& k : keyframeEntries(l, d->layerEntry(l.keyframes), d->entries, d->source)) {
        const std::string frame = d->layerEntry(k.frame);
        const auto f = d->entries.find(frame);
        if (f == d->entries.end()) throw Error(d->source + ": keyframe " + std::to_string(k.time) + " of layer '" + name + "': " + frame + " is missing");
        const auto def = d->entries.find(frame + ".defaultpixel");
        try {
            const int bytes = readablePixelSize(l, d->source);
            out[k.time] = decodeKraTiles(f->second, bytes, width(), height(), l.x + k.dx, l.y + k.dy, def != d->entries.end() ? def->second : std::string(bytes, '\0'));
        } catch (const Error& e) {
            throw Error(d->source + ": layer '" + name + "', keyframe " + std::to_string(k.time) + ": " + e.what());
        }
    }
    return out;
}

std::vector<int> KraDocument::keyframeTimes(const std::string& name) const
{
    const KraLayer l = layer(name);
    if (l.keyframes.empty()) return {0};
    std::vector<int> times;
    for (const KeyframeEntry& k : keyframeEntries(l, d->layerEntry(l.keyframes), d->entries, d->source)) times.push_back(k.time);
    std::sort(times.begin(), times.end());
    times.erase(std::unique(times.begin(), times.end()), times.end());
    return times;
}

KraDocument::Animation KraDocument::animation() const
{
    const pugi::xml_node anim = d->image().child("animation");
    Animation a;
    a.fps = anim.child("framerate").attribute("value").as_double(0);
    a.from = anim.child("range").attribute("from").as_int(0);
    a.to = anim.child("range").attribute("to").as_int(0);
    return a;
}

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
