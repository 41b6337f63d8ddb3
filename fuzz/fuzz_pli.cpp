// OpenToonz .pli levels (opentoonz_plugin): frames, palette, fill data; the regions OpenToonz would
// trace from them; and the level written back as 71.0 and read again.
#include "fuzz_support.h"
#include "toonalgo/opentoonz/pli.h"
#include "toonalgo/opentoonz/pli_regions.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
    using namespace toonalgo;
    return fuzz::refusedOrRead([&] {
        const PliLevel level = readPli(fuzz::asText(data, size));
        for (const PliFrame& f : level.frames) (void)fillRegions(f);
        (void)readPli(writePli(level));
    });
}
