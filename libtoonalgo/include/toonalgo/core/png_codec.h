// toonalgo/core/png_codec.h — PNG in and out through libpng, without OpenCV's image codecs.
//
// Why not cv::imread/imencode: Debian's libopencv_imgcodecs links GDAL and ~130 shared libraries, and
// loading them was half of a short `toonalgo` command's wall time. PNG is the format every front end
// reads and writes, so it goes through libpng directly; other formats load OpenCV's codecs on demand
// (image_file.h).
//
// decodePng: In: a whole PNG file's bytes. Out: the pixels as cv::imread(…, cv::IMREAD_UNCHANGED)
//   gives them — 8 or 16 bit (16-bit samples in host order); grey stays 1 channel; grey+alpha, RGBA and
//   RGB or palette with a tRNS chunk become 4 channels BGRA; RGB and palette without tRNS 3 channels
//   BGR; 1/2/4-bit samples scaled to 8 bit. No gamma or colour-profile conversion (as OpenCV). The
//   header's size goes through the image_pixels limit before any row is decoded.
//   Throws toonalgo::Error("<what>: <libpng's reason>") on a damaged or truncated file.
// encodePng: In: CV_8U or CV_16U, 1, 3 (BGR) or 4 (BGRA) channels. Out: the PNG file's bytes
//   (grey, RGB or RGBA; zlib level 3, adaptive filters).
#pragma once

#include <opencv2/core.hpp>

#include <string>
#include <string_view>

namespace toonalgo {

bool looksLikePng(std::string_view bytes);
cv::Mat decodePng(std::string_view bytes, const std::string& what);
std::string encodePng(const cv::Mat& image);

}  // namespace toonalgo
