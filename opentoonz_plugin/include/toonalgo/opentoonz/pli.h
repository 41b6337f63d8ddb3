// toonalgo/opentoonz/pli.h — OpenToonz vector levels (.pli) as stroke graphs (reading).
//
// Byte-level notes: ../shared/docs/opentoonz-pli.md. Every version in the wild (5.5 to 150, little- and
// big-endian, 1/2/4-byte dynamic integers, old and new thickness encodings, precision scale, frames with
// letters or suffixes). Each frame becomes a stroke graph: thick quadratic chains and loops flattened
// adaptively with per-vertex width (2 × thickness), palette styles → colours, stroke groups → labels.
//
// Coordinates: OpenToonz stage units (1 inch = 53.33333 units), origin at the camera centre, y up. They
// are mapped to the pixels of a camera of cameraWidth × cameraHeight px spanning cameraInches across
// (OpenToonz's default 16 × 9 inch, 1920 × 1080 px: 1 unit = 2.25 px), origin top-left, y down.
#pragma once

#include "toonalgo/core/color.h"
#include "toonalgo/core/stroke_graph.h"

#include <map>
#include <string>
#include <string_view>
#include <vector>

namespace toonalgo {

struct PliStyle {
    int id = 0;
    int page = 0;
    std::string name;
    int tagId = 0;          // 3: solid colour
    Rgba color{0, 0, 0, 1};
    bool hasColor = false;
    // The STYLE tag's parameters as read, little-endian (written back as they were: textures, flags,
    // stroke styles, …); empty for styles made here (written as solid colours).
    std::string params;
};

// One branch of a frame's fill regions as OpenToonz stores them (INTERSECTION_DATA, notes §4): the
// serialized region graph of its vector image, whose fill styles are the frame's colours of areas.
struct PliFillBranch {
    long stroke = 0;            // stroke index in the frame's load order
    long intersection = 0;      // ±(intersection index + 1), the sign telling getting in or out
    unsigned long next = 0;     // next branch
    unsigned style = 0;         // fill style id
    double w = 0;               // parameter on the stroke, [0, 1]
    bool operator==(const PliFillBranch& o) const
    {
        return stroke == o.stroke && intersection == o.intersection && next == o.next && style == o.style && w == o.w;
    }
};

// A control point of a thick quadratic chain as the file holds it: stage units, thickness = half width.
struct PliControlPoint {
    double x = 0, y = 0, thickness = 0;
};

struct PliFrame {
    int number = 0;
    std::string suffix;  // letter or suffix of the frame id ("a", "b", …), empty when none
    StrokeGraph drawing;
    // Where the frame's tags lie in PliLevel::source. A frame read from a file and not modified is
    // written back from these bytes (fill regions, outline options and all), only its offsets moved.
    size_t rawBegin = 0, rawEnd = 0;
    bool modified = false;  // set after changing `drawing` of a frame that was read
    // The frame's fill regions, naming its strokes by load order. Read from the file; written with the
    // frame whether it is copied or encoded from `drawing`, so whoever replaces `drawing` replaces
    // these too (transferFills) or clears them.
    std::vector<PliFillBranch> fills;
    // Per stroke of `drawing`: its index in the frame's load order (what fill branches name) and the
    // OpenToonz stroke parameter w of each of its vertices. Empty for frames not read from a file.
    std::vector<int> loadIndex;
    std::vector<std::vector<double>> vertexW;
    std::vector<int> quadratics;  // per stroke: its chain's quadratics (w = (quadratic + t) / quadratics)
    double sourcePrecision = 128;  // the precision scale in force when the frame began (it persists)
    // Per stroke of `drawing` read from a file: its chain's 2m + 1 control points, decoded as OpenToonz
    // decodes them (for checks of exactness; the writer works from the strokes).
    std::vector<std::vector<PliControlPoint>> controlPoints;
    // The camera map the reader drew `drawing` with: px = pxCentre + pxPerUnit · (x, −y) (0: not read).
    double pxPerUnit = 0;
    Vec2 pxCentre = Vec2(0, 0);

    // Whether loadIndex, vertexW and quadratics still describe `drawing` stroke for stroke (a frame
    // read from a level whose strokes kept their vertices): its fill data's w then apply to it.
    bool hasSourceChains() const;

    // A new drawing for a frame that was read: encoded from the graph on write, without the fill
    // regions of the strokes it replaces (set `fills` afterwards, e.g. from transferFills).
    void replaceDrawing(StrokeGraph g)
    {
        drawing = std::move(g);
        modified = true;
        fills.clear();
        loadIndex.clear();
        vertexW.clear();
        quadratics.clear();
        controlPoints.clear();
    }
};

struct PliLevel {
    int versionMajor = 0, versionMinor = 0;
    std::string creator;
    double autocloseTolerance = 0;
    bool bigEndian = false;
    std::vector<PliStyle> styles;
    std::vector<std::string> pageNames;  // the palette's pages (styles' `page` index them); none before 5.6
    std::vector<PliFrame> frames;  // sorted by frame id
    std::string source;            // the bytes read (for the frames written back unchanged)
    std::map<int, int> tagCounts;  // tags by type, as read (diagnostics, tests)
    int headerMaxThickness = 255;  // versions before 5.7: the header's thickness scale
    // Frames of 6.6 ≤ version < 150, little-endian, can be copied into a 71.0/120.0 file.
    bool framesCopyable() const;
    // Frames of older little-endian versions (5.5–6.5) are transcoded tag by tag into 71.0 instead:
    // control points exact, thickness requantised, fill regions and outline options kept.
    bool framesTranscodable() const;
};

struct PliReadOptions {
    double cameraWidth = 1920, cameraHeight = 1080;  // px
    double cameraInches = 16;                        // camera width in inches
    double unitsPerInch = 53.33333;                  // stage units per inch
    double tolerance = 0.1;                          // px, flattening of the quadratics
    double fitTolerance = 0.25;                      // px, writing: quadratics fitted to new strokes (0: one per segment)
};

// Throws Error "pli: …" naming the byte offset for malformed files.
PliLevel readPli(std::string_view bytes, const PliReadOptions& options = {});

// Writes version 71.0 (120.0 when the source level was 120) as OpenToonz does (notes §3, §4, §7): the
// palette group (the level's styles with their parameters as read, on their pages, plus one solid style
// per stroke colour they lack), then every frame — IMAGE_BEGIN, the SET_DATA byte OpenToonz readers
// skip, PRECISION_SCALE 16384, COLOR before each change of style, one THICK_QUADRATIC_CHAIN (or LOOP)
// per stroke, a stroke GROUP per label, the fill data, the IMAGE tag — and END.
// - Frames read from a compatible file and not modified are copied tag by tag (fill regions, outline
//   options and everything else kept), their internal offsets relocated; unmodified frames of older
//   little-endian levels are transcoded tag by tag (framesTranscodable).
// - Other frames read from a level (big-endian ones, frames marked modified) get their strokes' chains
//   back from their vertices' w (chainFromParameters), and their fill data as it was.
// - New strokes are fitted with thick quadratics within options.fitTolerance (fitThickQuadratics);
//   their frame's fill data, in polyline parameters (transferFills), is moved onto the chains.
// Control points are quantised once on absolute points, so deltas do not drift; thicknesses to 1/255 of
// the stroke's largest.
std::string writePli(const PliLevel& level, const PliReadOptions& options = {});

}  // namespace toonalgo
