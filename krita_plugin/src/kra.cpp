// .kra documents: ZIP entries (libzip), maindoc.xml (pugixml), vector and paint layers.
#include "toonalgo/krita/kra.h"

#include "kra_document.h"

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


namespace kra_detail {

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

}  // namespace kra_detail

using namespace kra_detail;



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

}  // namespace toonalgo
