// toonalgo-graph JSON v1 (svg_io/json_graph): parse, validate, write back and parse again.
#include "fuzz_support.h"
#include "toonalgo/core/validate.h"
#include "toonalgo/io/json_graph.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
    return toonalgo::fuzz::refusedOrRead([&] {
        const toonalgo::StrokeGraph g = toonalgo::readJsonGraph(toonalgo::fuzz::asText(data, size));
        (void)toonalgo::findProblems(g);
        (void)toonalgo::readJsonGraph(toonalgo::writeJsonGraph(g));  // what we write we must read
    });
}
