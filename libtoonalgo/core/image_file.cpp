#include "toonalgo/core/image_file.h"

#include "toonalgo/core/error.h"
#include "toonalgo/core/limits.h"

#include <opencv2/imgcodecs.hpp>

#include <fstream>

namespace toonalgo {
namespace {

// A PNG's IHDR (width, height: big-endian u32 at bytes 16–23), or false for anything else.
bool pngSize(const std::string& path, std::int64_t& width, std::int64_t& height)
{
    std::ifstream in(path, std::ios::binary);
    unsigned char h[24];
    if (!in.read(reinterpret_cast<char*>(h), sizeof h)) return false;
    static const unsigned char signature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
    if (!std::equal(signature, signature + 8, h) || std::string(reinterpret_cast<char*>(h + 12), 4) != "IHDR") return false;
    auto u32 = [&](int at) { return std::int64_t(h[at]) << 24 | std::int64_t(h[at + 1]) << 16 | std::int64_t(h[at + 2]) << 8 | h[at + 3]; };
    width = u32(16);
    height = u32(20);
    return true;
}

}  // namespace

cv::Mat readImageFile(const std::string& path, int flags)
{
    std::int64_t w = 0, h = 0;
    if (pngSize(path, w, h)) checkImageSize(w, h, path);
    cv::Mat image;
    try {
        image = cv::imread(path, flags);
    } catch (const cv::Exception& e) {
        throw Error(path + ": not an image OpenCV can read (" + e.msg + ")");
    }
    if (image.empty()) throw Error(path + ": not an image OpenCV can read");
    checkImageSize(image.cols, image.rows, path);
    return image;
}

}  // namespace toonalgo
