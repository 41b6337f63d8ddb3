#include "toonalgo/core/image_file.h"

#include "codecs_module.h"
#include "toonalgo/core/error.h"
#include "toonalgo/core/limits.h"
#include "toonalgo/core/png_codec.h"

#include <opencv2/imgproc.hpp>

#include <fstream>
#include <iterator>

namespace toonalgo {
namespace {

constexpr int kUnchanged = -1, kGrayscale = 0, kColor = 1;  // cv::IMREAD_UNCHANGED, _GRAYSCALE, _COLOR

// cv::imread's conversions for the flags the callers use, applied to an IMREAD_UNCHANGED decode.
cv::Mat convertLikeImread(cv::Mat image, int flags)
{
    if (flags == kUnchanged) return image;
    if (flags != kGrayscale && flags != kColor)
        throw Error("readImageFile: only IMREAD_UNCHANGED, IMREAD_GRAYSCALE and IMREAD_COLOR are supported for PNG");
    if (image.depth() == CV_16U) image.convertTo(image, CV_8U, 1.0 / 257.0);  // imread's default is 8-bit
    cv::Mat out;
    const int cn = image.channels();
    if (flags == kGrayscale) {
        if (cn == 1) return image;
        cv::cvtColor(image, out, cn == 4 ? cv::COLOR_BGRA2GRAY : cv::COLOR_BGR2GRAY);
    } else {
        if (cn == 3) return image;
        cv::cvtColor(image, out, cn == 4 ? cv::COLOR_BGRA2BGR : cv::COLOR_GRAY2BGR);
    }
    return out;
}

}  // namespace

cv::Mat readImageFile(const std::string& path, int flags)
{
    std::ifstream in(path, std::ios::binary);
    if (!in) throw Error(path + ": cannot open");
    char signature[8] = {};
    in.read(signature, sizeof signature);
    if (looksLikePng(std::string_view(signature, static_cast<size_t>(in.gcount())))) {
        std::string bytes(signature, sizeof signature);
        bytes.append(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
        return convertLikeImread(decodePng(bytes, path), flags);
    }
    std::string why;
    const CodecsRead read = opencvCodecsRead(why);
    if (!read) throw Error(path + ": not a PNG, and " + why);
    cv::Mat image;
    char error[300] = "";
    if (!read(path.c_str(), flags, &image, error, sizeof error)) throw Error(path + ": " + error);
    checkImageSize(image.cols, image.rows, path);  // OpenCV refuses more than 2^30 pixels itself
    return image;
}

}  // namespace toonalgo
