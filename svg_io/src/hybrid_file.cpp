// The `.hybrid` container: header line, JSON header, toonalgo-graph JSON v1, binary splats and anchors.
#include "toonalgo/io/hybrid_file.h"

#include "toonalgo/core/atomic_file.h"
#include "toonalgo/core/error.h"
#include "toonalgo/io/json_graph.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstring>

namespace toonalgo {
namespace {

constexpr std::string_view kMagic = "toonalgo-hybrid 1\n";
constexpr size_t kSplatBytes = 2 + 2 + 4 + 16, kAnchorBytes = 4 + 4 + 4 * 3;

template <typename T>
void put(std::string& out, T v)
{
    static_assert(std::is_trivially_copyable_v<T>);
    char b[sizeof(T)];
    std::memcpy(b, &v, sizeof(T));  // the writers and readers are little-endian machines (x86-64, arm64)
    out.append(b, sizeof(T));
}

template <typename T>
T get(std::string_view bytes, size_t& at)
{
    T v;
    std::memcpy(&v, bytes.data() + at, sizeof(T));
    at += sizeof(T);
    return v;
}

}  // namespace

std::string writeHybrid(const HybridDrawing& d)
{
    const SplatSet& s = d.splats;
    const std::string graph = writeJsonGraph(d.graph);
    nlohmann::ordered_json h;
    h["format"] = "toonalgo-hybrid";
    h["version"] = 1;
    h["width"] = s.width;
    h["height"] = s.height;
    h["kernel"] = {{"reconstruction_sigma", s.kernel.reconstructionSigma},
                   {"prefilter_sigma", s.kernel.prefilterSigma},
                   {"cutoff", s.kernel.cutoff},
                   {"compensated", s.kernel.compensate}};
    h["mapping"] = {{"clone_margin_px", d.mapping.cloneMarginPx}, {"clone_band_px", d.mapping.cloneBandPx}, {"per_layer", d.mapping.perLayer}};
    h["splats"] = s.size();
    h["anchors"] = d.anchors.size();
    h["graph_bytes"] = graph.size();
    std::string out(kMagic);
    out += h.dump();
    out += '\n';
    out += graph;
    out.reserve(out.size() + s.size() * kSplatBytes + d.anchors.size() * kAnchorBytes);
    for (int i = 0; i < s.size(); ++i) {
        put(out, s.px[i]);
        put(out, s.py[i]);
        for (int k = 0; k < 4; ++k) put(out, s.rgba[i][k]);
        for (int k = 0; k < 4; ++k) put(out, s.value[i][k]);
    }
    for (const SplatAnchor& a : d.anchors) {
        put(out, a.splat);
        put(out, a.stroke);
        put(out, a.s);
        put(out, a.n);
        put(out, a.tau);
    }
    return out;
}

HybridDrawing readHybrid(std::string_view bytes)
{
    if (bytes.substr(0, kMagic.size()) != kMagic) {
        if (bytes.substr(0, 16) == "toonalgo-hybrid ") throw Error("unsupported toonalgo-hybrid version (this reader knows version 1)");
        throw Error("not a toonalgo-hybrid file (it must start with \"toonalgo-hybrid 1\")");
    }
    size_t at = kMagic.size();
    const size_t eol = bytes.find('\n', at);
    if (eol == std::string_view::npos) throw Error("header: missing the JSON header line");
    nlohmann::json h;
    try {
        h = nlohmann::json::parse(bytes.substr(at, eol - at));
    } catch (const nlohmann::json::exception&) {
        throw Error("header: not valid JSON");
    }
    at = eol + 1;
    auto field = [&](const char* name) -> const nlohmann::json& {
        if (!h.is_object() || !h.contains(name)) throw Error(std::string("header: missing \"") + name + "\"");
        return h[name];
    };
    auto count = [&](const char* name, double max) {
        const nlohmann::json& v = field(name);
        if (!v.is_number_integer() || v.get<long long>() < 0 || v.get<double>() > max)
            throw Error(std::string("header: \"") + name + "\" must be an integer in [0, " + std::to_string(static_cast<long long>(max)) + "]");
        return v.get<long long>();
    };
    if (field("version") != 1) throw Error("header: unsupported version (this reader knows version 1)");
    HybridDrawing d;
    SplatSet& s = d.splats;
    s.width = static_cast<int>(count("width", 65535));
    s.height = static_cast<int>(count("height", 65535));
    const nlohmann::json& k = field("kernel");
    try {
        s.kernel.reconstructionSigma = k.at("reconstruction_sigma").get<double>();
        s.kernel.prefilterSigma = k.at("prefilter_sigma").get<double>();
        s.kernel.cutoff = k.at("cutoff").get<double>();
        s.kernel.compensate = k.at("compensated").get<bool>();
        const nlohmann::json& m = field("mapping");
        d.mapping.cloneMarginPx = m.at("clone_margin_px").get<double>();
        d.mapping.cloneBandPx = m.at("clone_band_px").get<double>();
        d.mapping.perLayer = m.at("per_layer").get<bool>();
    } catch (const nlohmann::json::exception&) {
        throw Error("header: \"kernel\" or \"mapping\" is incomplete or has the wrong types");
    }
    for (double v : {s.kernel.reconstructionSigma, s.kernel.prefilterSigma, s.kernel.cutoff})
        if (!(v > 0) || !std::isfinite(v) || v > 100) throw Error("header: kernel sizes must be positive numbers");
    const long long splats = count("splats", 4.3e9), anchors = count("anchors", 4.3e9), graphBytes = count("graph_bytes", 4e9);
    const size_t need = static_cast<size_t>(graphBytes) + static_cast<size_t>(splats) * kSplatBytes + static_cast<size_t>(anchors) * kAnchorBytes;
    if (bytes.size() - at != need)
        throw Error("the file has " + std::to_string(bytes.size() - at) + " bytes after its header, the header announces " + std::to_string(need) +
                    " (truncated or damaged)");
    try {
        d.graph = readJsonGraph(bytes.substr(at, static_cast<size_t>(graphBytes)));
    } catch (const Error& e) {
        throw Error(std::string("graph: ") + e.what());
    }
    at += static_cast<size_t>(graphBytes);
    s.px.resize(splats), s.py.resize(splats), s.rgba.resize(splats), s.value.resize(splats);
    for (long long i = 0; i < splats; ++i) {
        s.px[i] = get<std::uint16_t>(bytes, at);
        s.py[i] = get<std::uint16_t>(bytes, at);
        if (s.px[i] >= s.width || s.py[i] >= s.height) throw Error("splats[" + std::to_string(i) + "]: outside the " + std::to_string(s.width) + "x" + std::to_string(s.height) + " raster");
        for (int c = 0; c < 4; ++c) s.rgba[i][c] = get<std::uint8_t>(bytes, at);
        for (int c = 0; c < 4; ++c) {
            s.value[i][c] = get<float>(bytes, at);
            if (!std::isfinite(s.value[i][c]) || std::abs(s.value[i][c]) > 1e3) throw Error("splats[" + std::to_string(i) + "]: value is not a finite number");
        }
    }
    d.anchors.resize(anchors);
    long long previous = -1;
    std::vector<int> clones;
    for (long long i = 0; i < anchors; ++i) {
        SplatAnchor& a = d.anchors[i];
        a.splat = get<std::uint32_t>(bytes, at);
        a.stroke = get<std::int32_t>(bytes, at);
        a.s = get<float>(bytes, at), a.n = get<float>(bytes, at), a.tau = get<float>(bytes, at);
        const std::string where = "anchors[" + std::to_string(i) + "]: ";
        if (a.splat >= splats) throw Error(where + "splat " + std::to_string(a.splat) + " out of range");
        if (static_cast<long long>(a.splat) < previous) throw Error(where + "anchors must be sorted by splat");
        if (a.stroke < 0 || a.stroke >= d.graph.strokeCount()) throw Error(where + "stroke " + std::to_string(a.stroke) + " out of range");
        if (!std::isfinite(a.s) || !std::isfinite(a.n) || !std::isfinite(a.tau)) throw Error(where + "coordinates are not finite numbers");
        previous = a.splat;
    }
    // Clone weights: 1 / the number of anchors of the same splat.
    for (size_t i = 0; i < d.anchors.size();) {
        size_t j = i;
        while (j < d.anchors.size() && d.anchors[j].splat == d.anchors[i].splat) ++j;
        for (size_t k2 = i; k2 < j; ++k2) d.anchors[k2].weight = 1.0f / static_cast<float>(j - i);
        i = j;
    }
    return d;
}

void saveHybrid(const std::string& path, const HybridDrawing& drawing)
{
    writeFileAtomically(path, writeHybrid(drawing));
}

HybridDrawing loadHybrid(const std::string& path)
{
    const std::string bytes = readFile(path);
    try {
        return readHybrid(bytes);
    } catch (const Error& e) {
        throw Error(path + ": " + e.what());
    }
}

}  // namespace toonalgo
