// cli/kra_output.h — what the commands write into Krita documents (manuals/krita.md).
#pragma once

#include "toonalgo/core/progress.h"
#include "toonalgo/krita/kra.h"
#include "toonalgo/core/color.h"

#include <map>
#include <string>
#include <vector>

namespace toonalgo::cli {

bool isKra(const std::string& path);

// Smart Scribbles results: one vector layer per label (strokes in the label's colour) inside a group
// "<source> labels"; with `masks`, a LazyBrush area mask per label as a paint layer in the same group.
void writeLabelLayers(KraDocument& doc, const StrokeGraph& labelled, const std::vector<std::string>& labels,
                      const std::map<std::string, Rgba>& colours, const std::string& source, bool masks, const ProgressFn& progress);

// Each keyframe of an animated paint layer vectorized (time → centerline graph), with progress.
std::map<int, StrokeGraph> vectorizeKeyframes(const KraDocument& doc, const std::string& layer, const ProgressFn& progress);

// A drawing rendered back as paint-layer pixels: its strokes' colours (default black) on transparent
// paper, width × height BGRA.
cv::Mat renderLayerPixels(const StrokeGraph& drawing, int width, int height);

}  // namespace toonalgo::cli
