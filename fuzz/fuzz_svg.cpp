// SVG documents (svg_io/svg_read), with and without unstroked shapes, then written and read back.
#include "fuzz_support.h"
#include "toonalgo/io/svg_read.h"
#include "toonalgo/io/svg_write.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
    using namespace toonalgo;
    return fuzz::refusedOrRead([&] {
        SvgReadOptions o;
        o.includeUnstroked = size % 2 == 1;  // both paths, decided by the input so runs reproduce
        const StrokeGraph g = readSvg(fuzz::asText(data, size), o);
        (void)readSvg(writeSvg(g));
    });
}
