// toonalgo/core/image_file.h — raster images from files (scans, paint layers exported as PNG, keys).
//
// In: a path to any format OpenCV's imgcodecs reads (PNG, JPEG, TIFF, BMP, …). Out: the pixels as
// OpenCV decodes them with `flags` (cv::IMREAD_UNCHANGED by default: 1–4 channels, 8 or 16 bit).
// A PNG's size is read from its header and checked against the image_pixels limit before anything is
// decoded, so a small file that declares a huge image is refused at once; other formats are checked
// after decoding (OpenCV refuses more than 2^30 pixels itself). Errors are one line naming the file.
#pragma once

#include <opencv2/core.hpp>

#include <string>

namespace toonalgo {

cv::Mat readImageFile(const std::string& path, int flags = -1 /* cv::IMREAD_UNCHANGED */);

}  // namespace toonalgo
