// ta_dump_pli — what ToonAlgo's .pli reader reads, in the layout `ot_load_pli --points` prints for
// OpenToonz's reader, so that scripts/opentoonz-check.sh can compare the two stroke by stroke: per
// style its colour (0–255 RGBA), per frame and stroke its style and its chain's control points as the
// file encodes them (stage units; thickness = half width), the fill styles of its filled regions. Built by the check script against
// build/ci/lib, never by CI or CTest.
// In: level paths. Out: one JSON line per level; exit 1 when a level fails to read.
#include "toonalgo/opentoonz/pli.h"
#include "toonalgo/opentoonz/pli_regions.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <string>

int main(int argc, char** argv)
{
    int failed = 0;
    for (int a = 1; a < argc; ++a) {
        const std::string path = argv[a];
        try {
            std::ifstream in(path, std::ios::binary);
            const std::string bytes{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
            if (!in.good() && !in.eof()) throw std::runtime_error("cannot read");
            const toonalgo::PliLevel level = toonalgo::readPli(bytes);
            std::string out = "{\"file\": \"" + path + "\", \"style_colors\": {";
            bool first = true;
            for (const toonalgo::PliStyle& s : level.styles) {
                if (!s.hasColor) continue;
                auto byte = [](double v) { return std::to_string(static_cast<int>(std::lround(v * 255))); };
                out += (first ? "\"" : ", \"") + std::to_string(s.id) + "\": [" + byte(s.color.r) + ", " + byte(s.color.g) + ", " +
                       byte(s.color.b) + ", " + byte(s.color.a) + "]";
                first = false;
            }
            out += "}, \"frames\": [";
            for (size_t f = 0; f < level.frames.size(); ++f) {
                const toonalgo::PliFrame& fr = level.frames[f];
                out += (f ? ", " : "") + std::string("{\"id\": \"") + std::to_string(fr.number) + fr.suffix + "\", \"fills\": [";
                std::vector<unsigned> fills;  // the fill styles of its filled regions, in increasing order
                for (const toonalgo::PliRegion& r : toonalgo::fillRegions(fr))
                    if (r.style != 0) fills.push_back(r.style);
                std::sort(fills.begin(), fills.end());
                for (size_t k = 0; k < fills.size(); ++k) out += (k ? ", " : "") + std::to_string(fills[k]);
                out += "], \"strokes\": [";
                for (size_t s = 0; s < fr.controlPoints.size(); ++s) {
                    const toonalgo::Stroke& st = fr.drawing.stroke(static_cast<int>(s));
                    const auto style = st.properties.find("pli_style");
                    out += (s ? ", " : "") + std::string("{\"style\": ") + (style == st.properties.end() ? "-1" : style->second) + ", \"cp\": [";
                    for (size_t k = 0; k < fr.controlPoints[s].size(); ++k) {
                        const toonalgo::PliControlPoint& p = fr.controlPoints[s][k];
                        char buf[96];
                        std::snprintf(buf, sizeof buf, "%s[%.9g, %.9g, %.9g]", k ? ", " : "", p.x, p.y, p.thickness);
                        out += buf;
                    }
                    out += "]}";
                }
                out += "]}";
            }
            std::printf("%s]}\n", out.c_str());
        } catch (const std::exception& e) {
            std::printf("{\"file\": \"%s\", \"error\": \"%s\"}\n", path.c_str(), e.what());
            ++failed;
        }
    }
    return failed ? 1 : 0;
}
