// toonalgo/core/limits.h — the sizes a reader accepts before it refuses a file (manuals/reliability.md).
//
// Every reader checks what a file declares (an image's size, a scene's rows, a ZIP entry's inflated size,
// nesting depth) against these limits *before* it allocates, and refuses with one line naming the limit
// and how to raise it, instead of exhausting memory or the stack. The defaults hold every real drawing
// we know of with room to spare (an 11k × 11k page, 10⁷ strokes) and keep one process under a few GiB.
//
// They are process-wide: set once at start-up from the environment (TOONALGO_LIMITS="name=value,…")
// and from `--limit name=value` on the command line, before any reading starts.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace toonalgo {

struct Limits {
    std::int64_t imagePixels = std::int64_t(1) << 27;        // image_pixels: width × height of any raster read or made (11585², 2 GiB as float RGBA)
    std::int64_t strokes = 10'000'000;                        // strokes: per drawing or level frame
    std::int64_t vertices = 50'000'000;                       // vertices: per drawing (about 1.2 GB of points and widths)
    std::int64_t xmlDepth = 256;                              // xml_depth: element nesting of SVG, .tnz, .tpl, maindoc.xml
    std::int64_t useDepth = 16;                               // use_depth: SVG <use> referring to <use> …
    std::int64_t useInstances = 1'000'000;                    // use_instances: SVG <use> expansions in one document
    std::int64_t jsonDepth = 128;                             // json_depth: array/object nesting of JSON files
    std::int64_t entryBytes = std::int64_t(512) << 20;        // entry_bytes: one inflated ZIP entry of a .kra (512 MiB)
    std::int64_t archiveBytes = std::int64_t(2) << 30;        // archive_bytes: all inflated entries of a .kra (2 GiB)
    std::int64_t sceneRows = 1'000'000;                       // scene_rows: xsheet rows of a .tnz (11.5 h at 24 fps)
    std::int64_t pliCount = 1 << 24;                          // pli_count: a count a .pli declares (branches, control points)
};

// The limits in force (defaults until changed).
const Limits& limits();
// Sets one limit by its name ("image_pixels", …); Error for an unknown name or a value < 1.
void setLimit(const std::string& name, std::int64_t value);
// "name=value,name=value" (TOONALGO_LIMITS's format); Error naming the bad entry.
void setLimits(const std::string& list);
// Reads TOONALGO_LIMITS if set. Front ends call it once at start-up.
void setLimitsFromEnvironment();
// Every limit as (name, value, what it bounds), for --help and the manual.
struct LimitInfo {
    std::string name;
    std::int64_t value;
    std::string what;
};
std::vector<LimitInfo> limitList();

// Throws Error "<where>: <what> <value> exceeds the limit <limit> (<name>; raise it with --limit <name>=N)"
// when value > the named limit.
void checkLimit(const std::string& name, std::int64_t value, const std::string& where, const std::string& what);

// Throws Error "<where>: image W × H …" for a negative size or more pixels than image_pixels, before
// anything of that size is allocated.
void checkImageSize(std::int64_t width, std::int64_t height, const std::string& where);

// The deepest array/object nesting of a JSON text (strings and escapes skipped), stopping as soon as
// it exceeds `stopAbove`: a linear pre-scan so that a recursive parser never sees a too-deep document.
std::int64_t jsonNestingDepth(std::string_view text, std::int64_t stopAbove);

}  // namespace toonalgo
