// ot_load_pli — loads .pli levels with OpenToonz's own code (tnzcore and the image library's
// TLevelReaderPli, built from OpenToonz's source by scripts/opentoonz-check.sh) and prints, per level,
// what OpenToonz reads: its styles, and per frame its strokes, control points, the regions it computes
// on load (top-level, sub-regions, filled ones) — one JSON object per level, to be compared with
// `toonalgo info LEVEL --json`. With --points, per style its main colour (0–255 RGBA) and per frame
// and stroke its style and control points (stage units; thickness = half width) and the fill styles of
// its filled regions, in the layout of
// ta_dump_pli, for a stroke-by-stroke comparison. A manual check, never built by CI or CTest.
// In: [--points] level paths. Out: one JSON line per level on stdout; exit 1 when a level fails to load.
#include "tiio_pli.h"
#include "tlevel.h"
#include "tpalette.h"
#include "tcolorstyles.h"
#include "tregion.h"
#include "tstroke.h"
#include "tvectorimage.h"
#include "tfilepath.h"
#include "texception.h"

#include <QCoreApplication>

#include <algorithm>
#include <cstdio>
#include <functional>
#include <string>

namespace {

struct RegionCounts {
    int all = 0, sub = 0, filled = 0;
    double filledArea = 0;  // of the regions' boxes, stage units², a rough size only
};

void countRegion(TRegion* r, bool top, RegionCounts& c)
{
    ++c.all;
    if (!top) ++c.sub;
    if (r->getStyle() != 0) {
        ++c.filled;
        const TRectD b = r->getBBox();
        c.filledArea += b.getLx() * b.getLy();
    }
    for (UINT i = 0; i < r->getSubregionCount(); ++i) countRegion(r->getSubregion(i), false, c);
}

// The level's frame index and palette, and one frame as OpenToonz loads it (its regions read from its
// fill data or computed).
TLevelP levelInfo(TLevelReaderPli& reader)
{
    TLevelP level = reader.loadInfo();
    if (!level) throw std::runtime_error("no level");
    return level;
}

TVectorImageP loadFrame(TLevelReaderPli& reader, const TFrameId& id)
{
    TVectorImageP vi = reader.getFrameReader(id)->load();
    if (!vi) throw std::runtime_error("frame " + id.expand() + " is not a vector image");
    return vi;
}

// Styles' colours and every stroke's control points, as ta_dump_pli prints ToonAlgo's reading.
std::string dumpPoints(const std::string& path)
{
    TLevelReaderPli reader{TFilePath(path)};
    TLevelP level = levelInfo(reader);
    std::string out = "{\"file\": \"" + path + "\", \"style_colors\": {";
    TPalette* palette = level->getPalette();
    for (int i = 1; palette && i < palette->getStyleCount(); ++i) {
        const TPixel32 c = palette->getStyle(i)->getMainColor();
        out += (i > 1 ? ", \"" : "\"") + std::to_string(i) + "\": [" + std::to_string(c.r) + ", " + std::to_string(c.g) + ", " +
               std::to_string(c.b) + ", " + std::to_string(c.m) + "]";
    }
    out += "}, \"frames\": [";
    bool firstFrame = true;
    for (auto it = level->begin(); it != level->end(); ++it) {
        TVectorImageP vi = loadFrame(reader, it->first);
        out += (firstFrame ? "" : ", ") + std::string("{\"id\": \"") + it->first.expand(TFrameId::NO_PAD) + "\", ";
        firstFrame = false;
        // The fill styles of its filled regions, sub-regions included, in increasing order.
        std::vector<int> fills;
        std::function<void(TRegion*)> collect = [&](TRegion* r) {
            if (r->getStyle() != 0) fills.push_back(r->getStyle());
            for (UINT i = 0; i < r->getSubregionCount(); ++i) collect(r->getSubregion(i));
        };
        for (UINT r = 0; r < vi->getRegionCount(); ++r) collect(vi->getRegion(r));
        std::sort(fills.begin(), fills.end());
        out += "\"fills\": [";
        for (size_t k = 0; k < fills.size(); ++k) out += (k ? ", " : "") + std::to_string(fills[k]);
        out += "], \"strokes\": [";
        for (UINT s = 0; s < vi->getStrokeCount(); ++s) {
            const TStroke* st = vi->getStroke(s);
            out += (s ? ", " : "") + std::string("{\"style\": ") + std::to_string(st->getStyle()) +
                   ", \"loop\": " + (st->isSelfLoop() ? "true" : "false") + ", \"cp\": [";
            for (int k = 0; k < st->getControlPointCount(); ++k) {
                const TThickPoint p = st->getControlPoint(k);
                char buf[96];
                std::snprintf(buf, sizeof buf, "%s[%.9g, %.9g, %.9g]", k ? ", " : "", p.x, p.y, p.thick);
                out += buf;
            }
            out += "]}";
        }
        out += "]}";
    }
    return out + "]}";
}

}  // namespace

int main(int argc, char** argv)
{
    QCoreApplication app(argc, argv);  // OpenToonz's TFileStatus sees no file without one
    int failed = 0;
    const bool points = argc > 1 && std::string(argv[1]) == "--points";
    for (int a = points ? 2 : 1; a < argc; ++a) {
        const std::string path = argv[a];
        try {
            if (points) {
                std::printf("%s\n", dumpPoints(path).c_str());
                continue;
            }
            TLevelReaderPli reader{TFilePath(path)};
            TLevelP level = levelInfo(reader);
            std::string out = "{\"file\": \"" + path + "\"";
            TPalette* palette = level->getPalette();
            out += ", \"styles\": " + std::to_string(palette ? palette->getStyleCount() : -1);
            out += ", \"frames\": [";
            bool first = true;
            for (auto it = level->begin(); it != level->end(); ++it) {
                TVectorImageP vi = loadFrame(reader, it->first);
                int points = 0;
                std::string styles;
                for (UINT s = 0; s < vi->getStrokeCount(); ++s) {
                    points += vi->getStroke(s)->getControlPointCount();
                    if (s < 8) styles += (s ? "," : "") + std::to_string(vi->getStroke(s)->getStyle());
                }
                RegionCounts c;
                for (UINT r = 0; r < vi->getRegionCount(); ++r) countRegion(vi->getRegion(r), true, c);
                char buf[512];
                std::snprintf(buf, sizeof buf,
                              "%s{\"id\": \"%s\", \"strokes\": %u, \"control_points\": %d, \"first_stroke_styles\": [%s], "
                              "\"regions\": %d, \"top_regions\": %u, \"sub_regions\": %d, \"filled_regions\": %d}",
                              first ? "" : ", ", it->first.expand(TFrameId::NO_PAD).c_str(), vi->getStrokeCount(), points, styles.c_str(),
                              c.all, vi->getRegionCount(), c.sub, c.filled);
                out += buf;
                first = false;
            }
            out += "]}";
            std::printf("%s\n", out.c_str());
        } catch (const TException& e) {
            std::printf("{\"file\": \"%s\", \"error\": \"%ls\"}\n", path.c_str(), e.getMessage().c_str());
            ++failed;
        } catch (const std::exception& e) {
            std::printf("{\"file\": \"%s\", \"error\": \"%s\"}\n", path.c_str(), e.what());
            ++failed;
        } catch (...) {
            std::printf("{\"file\": \"%s\", \"error\": \"unknown exception\"}\n", path.c_str());
            ++failed;
        }
    }
    return failed ? 1 : 0;
}
