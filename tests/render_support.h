// Test helper: a drawing rendered as the grey page the vectorizer reads (black ink on white, 8 bit).
#pragma once

#include "toonalgo/core/stroke_graph.h"
#include "toonalgo/render/render.h"

#include <opencv2/imgproc.hpp>

inline cv::Mat grayOf(const toonalgo::StrokeGraph& g)
{
    toonalgo::RenderOptions o;
    o.ink = {0, 0, 0, 1};
    cv::Mat gray;
    cv::cvtColor(toonalgo::renderGraph(g, o).toBgra8(), gray, cv::COLOR_BGRA2GRAY);
    return gray;
}
