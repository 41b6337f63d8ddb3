// toonalgo/hybrid/splat_set.h — the pixels of a raster drawing as elliptical Gaussian splats (seed
// 3.4.1, EWA splatting after Zwicker et al. 2002).
//
// In: an 8-bit image (gray, BGR or BGRA) of ink on white paper (or on transparency). Out: one splat per
// ink pixel plus a ring of `ringPx` paper pixels around the ink (so the ink's edge fades to paper under any
// deformation), centred on the pixel centre (x + 0.5, y + 0.5) in source px.
//
// Every splat's reconstruction kernel is the Gaussian of variance σ_r² I (source px²); rendered through a
// deformation J and a screen scale S its screen-space resampling filter is the Gaussian of variance
// V = S J σ_r² Jᵀ S + σ_h² I (the reconstruction kernel convolved with the pixel prefilter, Zwicker's
// eq. 6 / 19), truncated at a Mahalanobis radius `cutoff`. Colours are premultiplied RGBA in [0, 1].
//
// With `compensate` the splats carry coefficients, not raw pixel values: they are solved (conjugate
// gradients on the splat grid) so that the normalised accumulation at scale 1 and no deformation gives
// back the input pixel exactly, the way a cardinal spline's coefficients interpolate its samples.
// Without it (the literal EWA preset) the splat value is the pixel, and the render is the input blurred
// by the resampling filter.
#pragma once

#include <opencv2/core.hpp>

#include <array>
#include <cstdint>
#include <vector>

namespace toonalgo {

struct SplatKernel {
    double reconstructionSigma = 0.6;  // σ_r, source px (the pixel spacing is 1)
    double prefilterSigma = 0.3;       // σ_h, screen px
    double cutoff = 3.0;               // the kernel is zero past this Mahalanobis radius
    bool compensate = true;            // coefficients that reproduce the input at scale 1 (see above)
    int compensationIterations = 10;   // at most, conjugate-gradient steps (stops earlier at a relative residual of 3e-5)
    // Normalisation divides by max(weight sum, this): the kernels are densities (they sum to ≈ 1 where
    // splats cover the plane), so past the ink's ring the missing weight counts as transparent paper
    // instead of stretching the ring's values outwards.
    double coverageFloor = 0.9;

    // Zwicker et al.'s literal choice: unit-variance prefilter, pixel values as splat values.
    static SplatKernel literalEwa() { return {0.5, 1.0, 3.0, false, 0, 0.9}; }
};

// The one Gaussian profile the builder and the renderer share: exp(−r²/2) for r² < cutoff², else 0.
double ewaProfile(double r2);

struct SplatBuildParams {
    SplatKernel kernel;
    double inkThreshold = 2.0 / 255.0;  // a pixel is ink when its alpha (after colour-to-alpha) exceeds this
    int ringPx = 3;                     // paper pixels kept around the ink, as transparent splats
};

struct SplatSet {
    int width = 0, height = 0;                       // source raster, px
    SplatKernel kernel;
    std::vector<std::uint16_t> px, py;               // pixel column and row (centre at +0.5)
    std::vector<std::array<std::uint8_t, 4>> rgba;   // the input pixel: straight RGBA, 8 bit
    std::vector<std::array<float, 4>> value;         // premultiplied RGBA splat value (coefficient), [0, 1]-ish

    int size() const { return static_cast<int>(px.size()); }
    float x(int i) const { return px[i] + 0.5f; }
    float y(int i) const { return py[i] + 0.5f; }
    // Recomputes `value` from `rgba` and the kernel (compensation when the kernel asks for it).
    void computeValues();
};

// Straight RGBA of an image (gray, BGR, BGRA; 8/16 bit) where paper is white or transparent: an opaque
// pixel gets GIMP-style colour-to-alpha against white (alpha = 1 − min channel, colour = the ink that
// over white gives the pixel back), so the ink can move without dragging paper along. CV_8UC4, RGBA.
cv::Mat inkRgba(const cv::Mat& image);

// Splats of `image` (any layout inkRgba takes). Throws Error when the image is empty or larger than
// 65535 px on a side.
SplatSet buildSplats(const cv::Mat& image, const SplatBuildParams& params = {});

}  // namespace toonalgo
