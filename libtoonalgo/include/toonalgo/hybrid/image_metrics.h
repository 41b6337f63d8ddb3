// toonalgo/hybrid/image_metrics.h — the measures the hybrid's tests and benchmark report.
#pragma once

#include <opencv2/core.hpp>

#include <vector>

namespace toonalgo {

// PSNR in dB of two 8-bit images of the same size and channels over `roi` (whole image when empty);
// +inf when they are equal there.
double psnr(const cv::Mat& a, const cv::Mat& b, cv::Rect roi = {});
// Bounding box of the pixels that are not white paper (any channel < 250), inflated by `margin`, clipped.
cv::Rect inkBox(const cv::Mat& image, int margin = 0);
// Normalised cross-correlation of two equal-length signals, in [−1, 1] (0 when either is constant).
double ncc(const std::vector<double>& a, const std::vector<double>& b);
// Pixel blocks of an upscale by `factor`: the mean |step| between neighbours that straddle a source
// pixel's border divided by the mean |step| between neighbours inside one (gray, both directions).
// 1 for a smooth upscale; far above 1 for a nearest-neighbour one.
double blockiness(const cv::Mat& upscaled, int factor);

}  // namespace toonalgo
