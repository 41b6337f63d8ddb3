// toonalgo/krita/kra.h — Krita documents (.kra) without Krita: the layer tree of maindoc.xml, vector
// layers (content.svg, in points) as stroke graphs, paint layers (64×64 tiles, LZF or raw) as images,
// and new layers added next to the old ones. Every ZIP entry and XML attribute the adapter does not
// change is written back as it was read (layout notes: ../shared/docs/krita-host.md).
#pragma once

#include "toonalgo/core/stroke_graph.h"

#include <opencv2/core.hpp>

#include <map>
#include <memory>
#include <string>
#include <vector>

namespace toonalgo {

struct KraLayer {
    std::string name;
    std::string nodeType;   // paintlayer, shapelayer, grouplayer, …
    std::string fileName;   // "layer3": the entry under <image>/layers/
    int x = 0, y = 0;       // px offset of a paint layer's pixels
    bool visible = true;
    std::string path;       // "Group/Child": the names from the top of the tree
    std::string keyframes;  // the keyframes.xml entry of an animated layer, or empty
    std::string colorSpace; // a paint layer's colorspacename: RGBA (8-bit), RGBA16, RGBAF16, …
};

class KraDocument {
public:
    KraDocument();
    ~KraDocument();
    KraDocument(KraDocument&&) noexcept;
    KraDocument& operator=(KraDocument&&) noexcept;

    // Throws Error "PATH: …" (one line) for files that are not Krita documents.
    static KraDocument read(const std::string& path);
    static KraDocument fromBytes(const std::string& bytes, const std::string& name = "document");
    // A new, empty document as Krita writes one (maindoc.xml, documentinfo.xml; RGBA 8-bit, sRGB):
    // width × height px at `dpi`, its image named `name`. Layers are then added.
    static KraDocument blank(int width, int height, double dpi, const std::string& name);
    // The ZIP with `mimetype` first and stored; written atomically.
    void write(const std::string& path) const;
    std::string toBytes() const;

    int width() const;   // px
    int height() const;  // px
    double dpi() const;  // x-res
    std::string imageName() const;

    // Every layer, depth first from the top of the stack (as maindoc.xml lists them).
    std::vector<KraLayer> layers() const;
    // The layer named `name` (or with that path); Error naming the layers there are otherwise.
    KraLayer layer(const std::string& name) const;

    // A vector layer's shapes, in px (stroke colours kept in Stroke::color).
    StrokeGraph vectorLayer(const std::string& name) const;
    // A paint layer's pixels on the canvas: CV_8UC4 BGRA, width() × height(), transparent outside.
    cv::Mat paintLayer(const std::string& name) const;
    // An animated paint layer's keyframes (keyframes.xml): time → BGRA pixels on the canvas. A layer
    // without keyframes gives {0: its pixels}.
    std::map<int, cv::Mat> paintLayerFrames(const std::string& name) const;
    // The times of an animated paint layer's keyframes, without decoding them ({0} for a still layer).
    std::vector<int> keyframeTimes(const std::string& name) const;
    // The document's animation: frames per second and the range <animation> holds (0, 0, 0 when none).
    struct Animation {
        double fps = 0;
        int from = 0, to = 0;
    };
    Animation animation() const;

    // New layers go on top of the stack, or inside the group named `parent` (created on top when
    // missing). Names are made unique. Returns the name used.
    std::string addVectorLayer(const std::string& name, const StrokeGraph& graph, const std::string& parent = "");
    std::string addPaintLayer(const std::string& name, const cv::Mat& bgra, const std::string& parent = "");
    // An animated paint layer, one keyframe per entry (time → BGRA canvas image); the document's
    // animation range grows to cover the last time.
    std::string addAnimatedPaintLayer(const std::string& name, const std::map<int, cv::Mat>& frames, const std::string& parent = "");

    // The raw entries (name → bytes), for tests and tools.
    const std::map<std::string, std::string>& entries() const;

private:
    struct Impl;
    std::unique_ptr<Impl> d;
};

// Shapes as Krita stores and pastes them (content.svg, VectorLayer.addShapesFromSvg): SVG in points
// for a width × height px canvas at `dpi`, one round-capped path per stroke in its colour.
std::string kritaShapesSvg(const StrokeGraph& graph, int width, int height, double dpi);

// A label layer's shapes (live Smart Scribbles): the strokes `strokes` (indices into graph.strokes()) in
// `colour`, as few paths as their widths allow — one path per class of widths within 5 % (drawn at the
// class's mean width), each stroke one subpath; the paths' ids (Krita's shape names) are namePrefix0,
// namePrefix1, … from the thinnest. Krita 5.1.5 adds or removes a shape at a fixed cost each (one command
// stroke and a wait for the image), so a label layer of hundreds of strokes changes at the cost of one or
// two shapes. Throws Error for an index out of range.
std::string kritaLabelShapesSvg(const StrokeGraph& graph, const std::vector<int>& strokes, const std::string& colour, int width, int height, double dpi,
                                const std::string& namePrefix);

// Krita's tile format (VERSION 2, 64×64, LZF-compressed planar or raw interleaved tiles) → 8-bit BGRA.
// pixelSize: 4 for 8-bit RGBA, 8 for 16-bit RGBA (little-endian channels, rounded to 8 bits); the
// data's PIXELSIZE must agree. defaultPixel: pixelSize bytes.
cv::Mat decodeKraTiles(const std::string& data, int pixelSize, int width, int height, int offsetX, int offsetY,
                       const std::string& defaultPixel = std::string(4, '\0'));
// Tiles that are not fully transparent, written raw (Krita writes raw tiles where LZF does not pay).
std::string encodeKraTiles(const cv::Mat& bgra);
std::string lzfDecompress(const std::string& in, size_t expected);

}  // namespace toonalgo
