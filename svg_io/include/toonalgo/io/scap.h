// toonalgo/io/scap.h — the .scap sketch format (StrokeStrip, TOG 2021; ../shared/docs/datasets.md).
//
// "#width height", "@thickness", then strokes "{ #stroke_id cluster_id [@thickness] x y pressure … }".
// Strokes come in drawing order. The cluster id becomes the stroke's label. Since .scap stores no
// time, the order is turned into time: stroke k is drawn during [k·1000, k·1000 + 500] ms, its vertices
// evenly spread in that span (σ_time = 1000 ms of the segmentation energy then relates neighbours in
// drawing order).
#pragma once

#include "toonalgo/core/stroke_graph.h"

#include <string>
#include <string_view>

namespace toonalgo {

StrokeGraph readScap(std::string_view text);
std::string writeScap(const StrokeGraph& graph);

}  // namespace toonalgo
