// Krita's tile data (krita_plugin/kra_tiles) and its LZF decompressor, without the ZIP around them:
// the first byte picks the pixel size and a small canvas, the rest is the layer entry.
#include "fuzz_support.h"
#include "toonalgo/krita/kra.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
    using namespace toonalgo;
    if (size < 1) return 0;
    const int pixelSize = (data[0] & 1) ? 8 : 4;
    const int w = 1 + ((data[0] >> 1) & 7) * 40, h = 1 + ((data[0] >> 4) & 7) * 40;
    const std::string body(fuzz::asText(data + 1, size - 1));
    return fuzz::refusedOrRead([&] {
        (void)lzfDecompress(body, 64 * 64 * pixelSize);
        (void)decodeKraTiles(body, pixelSize, w, h, -(w / 3), h / 4, std::string(pixelSize, '\0'));
    });
}
