// OpenToonz .tpl palettes (opentoonz_plugin/tpl): read, write, read again.
#include "fuzz_support.h"
#include "toonalgo/opentoonz/tpl.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
    return toonalgo::fuzz::refusedOrRead([&] {
        const toonalgo::TplPalette p = toonalgo::readTpl(toonalgo::fuzz::asText(data, size));
        (void)toonalgo::readTpl(toonalgo::writeTpl(p));
    });
}
