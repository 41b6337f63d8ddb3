// toonalgo/segment/lazybrush.h — area masks of labelled strokes (seed 5.4, after LazyBrush, Sýkora et
// al. 2009). The label's strokes are rendered and used both as the intensity image and as foreground
// soft scribbles; the image border is a hard background scribble; strokes of other labels are
// background soft scribbles, so masks can have holes. One pixel graph cut per label.
#pragma once

#include "toonalgo/core/stroke_graph.h"

#include <opencv2/core.hpp>
#include <string>
#include <vector>

namespace toonalgo {

struct LazyBrushParams {
    double scale = 1.0;         // mask pixels per canvas pixel
    double softness = 0.05;     // λ of LazyBrush: soft scribbles cost λ·K when violated
    double strokeWidth = 0.0;   // px: draw strokes at least this wide (0: their own widths)
};

// Mask (CV_8U, 255 inside) of the area enclosed by the strokes labelled `label`.
cv::Mat lazyBrushMask(const StrokeGraph& drawing, const std::string& label, const LazyBrushParams& params = {});

}  // namespace toonalgo
