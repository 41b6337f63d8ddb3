// The edits file of `toonalgo inbetween --edits` (toonalgo/io/inbetween_edits.h): any JSON document applied to a
// session of two small keys, a bent arm (the artist's tools of seed 6.4).
#include "fuzz_support.h"
#include "toonalgo/inbetween/session.h"
#include "toonalgo/io/inbetween_edits.h"

#include <nlohmann/json.hpp>

namespace {
toonalgo::StrokeGraph arm(double bend)
{
    toonalgo::StrokeGraph g;
    for (const toonalgo::Polyline& p : {toonalgo::Polyline{{0, 0}, {40, 0}, {80, bend}}, toonalgo::Polyline{{80, bend}, {90, bend + 30}},
                                        toonalgo::Polyline{{10, 10}, {30, 12}, {50, 10}}}) {
        toonalgo::Stroke s;
        s.points = p;
        g.addStrokeWithNodes(s);
    }
    return g;
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
    using namespace toonalgo;
    const nlohmann::json doc = nlohmann::json::parse(fuzz::asText(data, size), nullptr, false);
    if (doc.is_discarded()) return 0;
    return fuzz::refusedOrRead([&] {
        InbetweenSession session(arm(0), arm(25));
        const nlohmann::json edits = doc.is_object() && doc.contains("edits") ? doc["edits"] : doc;
        (void)applyEdits(session, edits, std::filesystem::temp_directory_path(), 0);
        (void)session.frame(0.5);
    });
}
