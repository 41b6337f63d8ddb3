// toonalgo/core/image_file.h — raster images from files (scans, paint layers exported as PNG, keys).
//
// In: a path to any format OpenCV's imgcodecs reads (PNG, JPEG, TIFF, BMP, …). Out: the pixels as
// cv::imread decodes them with `flags` (cv::IMREAD_UNCHANGED by default: 1–4 channels, 8 or 16 bit;
// PNG also takes IMREAD_GRAYSCALE and IMREAD_COLOR).
// PNG is decoded by libpng in the core (png_codec.h), its declared size checked against the
// image_pixels limit before any row is decoded, so a small file that declares a huge image is refused at
// once. Other formats go through the OpenCV codecs module, loaded on first use (core/codecs_module.h),
// and are checked after decoding (OpenCV refuses more than 2^30 pixels itself). Errors are one line
// naming the file.
#pragma once

#include <opencv2/core.hpp>

#include <string>

namespace toonalgo {

cv::Mat readImageFile(const std::string& path, int flags = -1 /* cv::IMREAD_UNCHANGED */);

}  // namespace toonalgo
