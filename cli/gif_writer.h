// cli/gif_writer.h — animated GIF previews (giflib), written atomically. A front-end concern: the core
// stays free of image-format libraries beyond OpenCV.
#pragma once

#include "toonalgo/render/raster.h"

#include <string>
#include <vector>

namespace toonalgo::cli {

// Frames of one size, `delayMs` each, looping forever. Colours are reduced to a 6×6×6 cube plus 40
// grays, plenty for line drawings.
void writeAnimatedGif(const std::string& path, const std::vector<Raster>& frames, int delayMs);

}  // namespace toonalgo::cli
