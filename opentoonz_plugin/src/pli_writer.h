// The .pli writer's state across its stages (pli_write.cpp: the palette and frames drawn from a graph;
// pli_write_source_frames.cpp: frames copied or transcoded from the level's source bytes).
#pragma once

#include "toonalgo/opentoonz/pli.h"
#include "toonalgo/opentoonz/quadratic_fit.h"

#include <map>
#include <string>
#include <vector>

namespace toonalgo {

class PliWriter {
public:
    explicit PliWriter(const PliReadOptions& o) : opt_(o), k_(o.cameraWidth / (o.cameraInches * o.unitsPerInch)) {}
    std::string write(const PliLevel& level);

private:
    // Bytes at the end of the output.
    void putU16(unsigned v);
    void putU32(unsigned long v);
    void putString(const std::string& s);
    // SET_DATA when the dynamic-integer width changes.
    void setWidth(int w);
    // Tag header (§2) + payload; returns the tag's offset.
    size_t tag(unsigned type, const std::string& payload);

    // The stroke's own palette style when it came from a level and kept its colour (a style without a
    // colour — a texture, a brush — is read as the default ink), else −1.
    int ownStyle(const Stroke& s) const;
    void palette(const PliLevel& level);
    size_t group(unsigned type, const std::vector<size_t>& children);
    Vec2 toUnits(const Vec2& px) const { return Vec2((px.x() - opt_.cameraWidth / 2) / k_, (opt_.cameraHeight / 2 - px.y()) / k_); }

    // A stroke as a THICK_QUADRATIC_CHAIN (or LOOP). A stroke read from a level comes back as the chain
    // it was flattened from (its vertices' w known: chainFromParameters), any other is fitted within
    // the fit tolerance. Returns the tag's offset; `chain` receives the chain (its vertex parameters
    // carry fill data onto it).
    size_t chain(const Stroke& s, const std::vector<double>* sourceW, int sourceQuadratics, bool regionGrid, ThickQuadraticChain& c);

    // Fill data in polyline parameters (w = vertex parameter / segments, as transferFills gives it) on
    // the chains written: w = g / m at the same place.
    static std::vector<PliFillBranch> onChains(std::vector<PliFillBranch> fills, const StrokeGraph& g, const std::vector<ThickQuadraticChain>& chains);

    // A frame's fill regions after its strokes, at a width that holds every index (autoclose strokes
    // have indices of −10⁶ and more). Computed ones must name the frame's strokes in its load order;
    // read ones are written as they were (OpenToonz ignores branches on strokes it lacks).
    size_t fillTag(const PliFrame& f, const std::vector<PliFillBranch>& fills, bool computed);
    void frame(const PliFrame& f);

    // A frame read from a compatible file, copied tag by tag (§2): offsets inside GROUP and IMAGE tags
    // are mapped to the copies' new positions; a wider dynamic-integer width is set around a relocated
    // tag when its offsets need it, and the original width restored after it.
    void copyFrame(const std::string& src, const PliFrame& f);

    // A frame of an older little-endian level (5.5–6.5) rewritten tag by tag in 71.0's layout (§3, §4):
    // the frame header gains its letter byte; chains are decoded with the source's rules (thickness
    // scheme, precision scale) and re-encoded at precision 16384 (the points stay exact for the usual
    // source scales, powers of two) with thickness requantised; every dynamic integer — colours,
    // groups, fill branches, outline options — is rewritten at W = 4; fill regions (INTERSECTION_DATA)
    // are kept, their strokes keeping their indices since the objects keep their order.
    void transcodeFrame(const PliLevel& level, const PliFrame& f);

    const PliLevel* level_ = nullptr;
    PliReadOptions opt_;
    double k_;
    std::string out_;
    int width_ = 2;
    std::map<std::string, int> styleOf_;
    std::map<int, PliStyle> styleById_;
};

}  // namespace toonalgo
