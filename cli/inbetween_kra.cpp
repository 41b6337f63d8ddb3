#include "inbetween_kra.h"

#include "commands.h"
#include "inbetween_level.h"
#include "kra_output.h"
#include "progress_bar.h"
#include "stats.h"

#include "toonalgo/core/atomic_file.h"
#include "toonalgo/core/error.h"
#include "toonalgo/hybrid/hybrid_drawing.h"
#include "toonalgo/hybrid/hybrid_inbetween.h"
#include "toonalgo/inbetween/session.h"
#include "toonalgo/krita/kra.h"
#include "toonalgo/vectorize/vectorize.h"

#include <algorithm>
#include <cstdio>

namespace toonalgo::cli {

int inbetweenKra(const Args& a)
{
    const std::string in = a.inputs()[0];
    if (a.inputs().size() != 1) throw UsageError{"give one .kra document (its keyframes are the keys)"};
    const bool inPlace = a.has("--in-place");
    const std::string out = inPlace ? in : a.required("--output");
    if (!isKra(out)) throw UsageError{"a .kra input is inbetweened into a new .kra: -o OUT.kra (or --in-place)"};
    if (!inPlace) refuseOverwrite(out, a.inputs());
    if (!a.has("--layer")) throw UsageError{"a .kra input needs --layer NAME (an animated paint layer)"};
    const std::string layer = a.get("--layer");
    const Ease ease = easeOption(a);
    MatchParams mp;
    mp.threshold = a.number("--threshold");
    const std::string texture = a.get("--texture");
    if (texture != "splats" && texture != "lines") throw UsageError{"--texture must be splats or lines"};

    Stats stats("inbetween");
    ProgressBar bar;
    stats.stage("read");
    KraDocument doc = KraDocument::read(in);
    const std::map<int, cv::Mat> pixels = doc.paintLayerFrames(layer);
    std::vector<int> keys;
    if (a.has("--keys")) {
        keys = a.integers("--keys", 0);
        for (int k : keys)
            if (!pixels.count(k)) throw Error(in + ": layer '" + layer + "' has no keyframe at " + std::to_string(k));
    } else {
        for (const auto& [t, m] : pixels) keys.push_back(t);
    }
    if (keys.size() < 2 || !std::is_sorted(keys.begin(), keys.end()) || std::adjacent_find(keys.begin(), keys.end()) != keys.end())
        throw UsageError{"inbetweening needs two or more increasing keyframe times (layer '" + layer + "' has " + std::to_string(pixels.size()) + ")"};

    stats.stage("vectorize keys");
    std::map<int, StrokeGraph> graphs;
    for (size_t k = 0; k < keys.size(); ++k) {
        bar.update(0.5 * k / keys.size(), "vectorizing keys");
        graphs[keys[k]] = vectorizeImage(lineArtOnWhite(pixels.at(keys[k]))).graph;
    }
    stats.stage("inbetween");
    std::map<int, cv::Mat> frames;
    int made = 0;
    for (size_t k = 0; k + 1 < keys.size(); ++k) {
        bar.update(0.5 + 0.5 * k / keys.size(), "inbetweening");
        const int ta = keys[k], tb = keys[k + 1];
        frames[ta] = pixels.at(ta);
        const InbetweenSession session(graphs[ta], graphs[tb], mp);
        if (texture == "lines") {
            for (int t = ta + 1; t < tb; ++t, ++made)
                frames[t] = renderLayerPixels(session.frame(applyEase(static_cast<double>(t - ta) / (tb - ta), ease)), doc.width(), doc.height());
            continue;
        }
        // The keys' own pixels carried along the inbetween strokes (seed 3.4.1): the splats are mapped to
        // the session's keys, whose strokes the matching may have split.
        const HybridDrawing hybridA = buildHybrid(pixels.at(ta), session.key(Key::A));
        const HybridDrawing hybridB = buildHybrid(pixels.at(tb), session.key(Key::B));
        for (int t = ta + 1; t < tb; ++t, ++made)
            frames[t] = texturedLayerFrame(session, hybridA, hybridB, applyEase(static_cast<double>(t - ta) / (tb - ta), ease));
    }
    frames[keys.back()] = pixels.at(keys.back());
    stats.count("keys", static_cast<double>(keys.size()));
    stats.count("inbetweens", made);
    stats.stage("write");
    const std::string name = doc.addAnimatedPaintLayer(layer + " inbetweens", frames);
    if (inPlace) replaceFileKeepingBackup(out, doc.toBytes());  // the previous document stays as DOC.kra.bak
    else doc.write(out);
    bar.finish();
    std::printf("%s: layer '%s' with %zu keys and %d inbetweens\n", out.c_str(), name.c_str(), keys.size(), made);
    stats.write(a.get("--stats"));
    return 0;
}

}  // namespace toonalgo::cli
