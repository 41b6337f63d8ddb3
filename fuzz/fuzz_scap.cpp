// .scap sketches (svg_io/scap): parse, write back, parse again.
#include "fuzz_support.h"
#include "toonalgo/io/scap.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
    return toonalgo::fuzz::refusedOrRead([&] {
        const toonalgo::StrokeGraph g = toonalgo::readScap(toonalgo::fuzz::asText(data, size));
        (void)toonalgo::readScap(toonalgo::writeScap(g));
    });
}
