// The OpenCV image-codecs module: a small shared object the core loads (dlopen) only when it reads an
// image that is not a PNG — JPEG, TIFF, BMP, WebP, EXR… everything cv::imread reads. Kept out of the
// core's link line because Debian's libopencv_imgcodecs pulls in GDAL and ~130 libraries at start-up
// (see toonalgo/core/png_codec.h). The core and this module share libopencv_core, so a cv::Mat crosses.
#include <opencv2/imgcodecs.hpp>

#include <cstdio>

extern "C" __attribute__((visibility("default"))) int toonalgo_codecs_read(const char* path, int flags, cv::Mat* out,
                                                                           char* error, int errorSize)
{
    try {
        *out = cv::imread(path, flags);
        if (out->empty()) std::snprintf(error, static_cast<size_t>(errorSize), "not an image OpenCV can read");
        return out->empty() ? 0 : 1;
    } catch (const cv::Exception& e) {
        std::snprintf(error, static_cast<size_t>(errorSize), "not an image OpenCV can read (%s)", e.msg.c_str());
    } catch (const std::exception& e) {
        std::snprintf(error, static_cast<size_t>(errorSize), "%s", e.what());
    }
    return 0;
}
