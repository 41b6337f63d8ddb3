#include "kra_output.h"

#include "toonalgo/core/color.h"
#include "toonalgo/render/render.h"
#include "toonalgo/segment/lazybrush.h"
#include "toonalgo/vectorize/vectorize.h"

#include <algorithm>
#include <cmath>
#include <filesystem>

namespace toonalgo::cli {

bool isKra(const std::string& path)
{
    std::string ext = std::filesystem::path(path).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return ext == ".kra";
}

void writeLabelLayers(KraDocument& doc, const StrokeGraph& labelled, const std::vector<std::string>& labels, const std::map<std::string, Rgba>& colours,
                      const std::string& source, bool masks, const ProgressFn& progress)
{
    const std::string group = source + " labels";
    // Layers are named as people read the labels: a scribble colour "#e6194b" becomes "red".
    const std::vector<std::string> names = readableLabels(std::vector<std::string>(labels.begin() + std::min<size_t>(1, labels.size()), labels.end()));
    for (size_t l = 1; l < labels.size(); ++l) {  // label 0 is the background
        reportProgress(progress, static_cast<double>(l) / labels.size(), "layers");
        const std::string& label = labels[l];
        const Rgba colour = colours.count(label) ? colours.at(label) : labelColor(label);
        std::vector<Stroke> strokes;
        for (const Stroke& s : labelled.strokes())
            if (s.label == label) {
                Stroke c = s;
                c.color = formatColor(colour);
                strokes.push_back(std::move(c));
            }
        StrokeGraph g;
        g.canvasWidth = labelled.canvasWidth;
        g.canvasHeight = labelled.canvasHeight;
        for (Stroke& s : strokes) g.addStrokeWithNodes(std::move(s));
        doc.addVectorLayer(names[l - 1], g, group);
        if (!masks) continue;
        LazyBrushParams lp;
        lp.scale = static_cast<double>(doc.width()) / std::max(1.0, labelled.canvasWidth);
        const cv::Mat mask = lazyBrushMask(labelled, label, lp);
        cv::Mat bgra(doc.height(), doc.width(), CV_8UC4, cv::Scalar(0, 0, 0, 0));
        for (int y = 0; y < bgra.rows && y < mask.rows; ++y)
            for (int x = 0; x < bgra.cols && x < mask.cols; ++x) {
                const uchar m = mask.at<uchar>(y, x);
                if (!m) continue;
                bgra.at<cv::Vec4b>(y, x) = cv::Vec4b(static_cast<uchar>(std::lround(255 * colour.b)), static_cast<uchar>(std::lround(255 * colour.g)),
                                                     static_cast<uchar>(std::lround(255 * colour.r)), m);
            }
        doc.addPaintLayer(names[l - 1] + " area", bgra, group);
    }
}

std::map<int, StrokeGraph> vectorizeKeyframes(const KraDocument& doc, const std::string& layer, const ProgressFn& progress)
{
    const std::map<int, cv::Mat> frames = doc.paintLayerFrames(layer);
    std::map<int, StrokeGraph> out;
    size_t k = 0;
    for (const auto& [t, bgra] : frames) {
        reportProgress(progress, static_cast<double>(k++) / frames.size(), "vectorizing frames");
        out[t] = vectorizeImage(lineArtOnWhite(bgra)).graph;
    }
    return out;
}

cv::Mat renderLayerPixels(const StrokeGraph& drawing, int width, int height)
{
    StrokeGraph g = drawing;
    g.canvasWidth = width;
    g.canvasHeight = height;
    RenderOptions o;
    o.background = {0, 0, 0, 0};
    o.ink = {0, 0, 0, 1};
    return renderGraph(g, o).toBgra8();
}

}  // namespace toonalgo::cli
