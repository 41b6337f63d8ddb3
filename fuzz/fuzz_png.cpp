// PNG through the core's libpng decoder (core/png_codec): decoded, written back and decoded again.
#include "fuzz_support.h"
#include "toonalgo/core/png_codec.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
    return toonalgo::fuzz::refusedOrRead([&] {
        const cv::Mat image = toonalgo::decodePng(toonalgo::fuzz::asText(data, size), "fuzz.png");
        (void)toonalgo::decodePng(toonalgo::encodePng(image), "again.png");
    });
}
