// The `.hybrid` file (svg_io/hybrid_file): header, graph, splats and anchors; written back and read again.
#include "fuzz_support.h"
#include "toonalgo/io/hybrid_file.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
    return toonalgo::fuzz::refusedOrRead([&] {
        const toonalgo::HybridDrawing d = toonalgo::readHybrid(toonalgo::fuzz::asText(data, size));
        (void)toonalgo::readHybrid(toonalgo::writeHybrid(d));
    });
}
