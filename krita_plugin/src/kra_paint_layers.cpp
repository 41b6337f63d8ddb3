// .kra paint layers: their pixels (8- and 16-bit RGBA tiles) and keyframes.
#include "kra_document.h"

#include "toonalgo/core/error.h"

#include <algorithm>
#include <string>

namespace toonalgo {

using namespace kra_detail;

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

}  // namespace toonalgo
