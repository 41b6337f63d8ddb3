// toonalgo/hybrid/ewa_render.h — the EWA splat renderer (Zwicker et al. 2002, seed 3.4.1).
//
// In: placed splats (px of the drawing, see splat_deform.h), the kernel they were built with, a screen
// scale S and output size. Each splat's screen-space resampling filter is the Gaussian of covariance
// V = S² Σ + σ_h² I (its warped reconstruction kernel convolved with the pixel prefilter), evaluated at
// every pixel centre inside the cutoff ellipse, as a density (|J| S² / (2π √det V) · exp(−r²/2), so the
// weights sum to ≈ 1 wherever splats cover the plane); colours and weights accumulate and every pixel is
// normalised by max(weight sum, coverageFloor), so any zoom has neither pixel blocks nor holes. Output: premultiplied
// RGBA (CV_32FC4, [0, 1]) and the weight sum (CV_32F; 0 where no splat reaches: paper).
// Rows are split into bands, one per core; a band visits the splats whose ellipse meets it.
#pragma once

#include "toonalgo/core/color.h"
#include "toonalgo/hybrid/splat_deform.h"

#include <opencv2/core.hpp>

namespace toonalgo {

struct EwaRenderParams {
    double scale = 1.0;        // output px per drawing px
    cv::Size size{0, 0};       // output size in px (required)
    Vec2 origin{0, 0};         // drawing px shown at the output's top-left corner
    int threads = 0;           // 0: hybridThreads()
};

struct EwaImage {
    cv::Mat premultiplied;  // CV_32FC4 RGBA
    cv::Mat weight;         // CV_32F, Σ of the kernels at each pixel
};

EwaImage renderSplats(const std::vector<PlacedSplat>& splats, const SplatKernel& kernel, const EwaRenderParams& params);

// The render composited over paper: 8-bit BGR (opaque paper) or BGRA straight alpha (paper.a < 1).
cv::Mat overPaper(const EwaImage& image, const Rgba& paper = {1, 1, 1, 1});

// The whole canvas (width × height drawing px) at `scale`: renderSplats then overPaper.
cv::Mat renderCanvas(const std::vector<PlacedSplat>& splats, const SplatKernel& kernel, int width, int height, double scale = 1.0,
                     const Rgba& paper = {1, 1, 1, 1});

}  // namespace toonalgo
