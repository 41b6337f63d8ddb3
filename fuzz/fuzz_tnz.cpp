// OpenToonz .tnz scenes (opentoonz_plugin/tnz): the levels and the xsheet's cells, and a rewrite of
// the first column with its own exposures.
#include "fuzz_support.h"
#include "toonalgo/opentoonz/tnz.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
    using namespace toonalgo;
    return fuzz::refusedOrRead([&] {
        const std::string_view xml = fuzz::asText(data, size);
        const TnzScene scene = readTnz(xml);
        if (!scene.columns.empty()) {
            const int c = scene.columns.front().index;
            (void)rewriteTnz(xml, c, scene.exposure(c), {});
        }
    });
}
