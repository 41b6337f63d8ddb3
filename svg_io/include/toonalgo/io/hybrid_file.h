// toonalgo/io/hybrid_file.h — the `.hybrid` file: a vector–splats hybrid drawing (manuals/hybrid.md).
//
// One file, three parts: a text line "toonalgo-hybrid 1", a one-line JSON header (sizes, kernel, mapping
// parameters, byte counts), the stroke graph as a complete toonalgo-graph JSON v1 document, then the
// splats and anchors in little-endian binary (8 + 16 bytes per splat, 20 per anchor). Readers refuse
// anything malformed with a one-line Error naming the part ("D.hybrid: anchors[12]: stroke 9 out of range").
#pragma once

#include "toonalgo/hybrid/hybrid_drawing.h"

#include <string>
#include <string_view>

namespace toonalgo {

std::string writeHybrid(const HybridDrawing& drawing);
HybridDrawing readHybrid(std::string_view bytes);

void saveHybrid(const std::string& path, const HybridDrawing& drawing);  // atomic
HybridDrawing loadHybrid(const std::string& path);                       // errors prefixed by the path

}  // namespace toonalgo
