#include "drawing_input.h"

#include "args.h"

#include "toonalgo/core/atomic_file.h"
#include "toonalgo/core/error.h"
#include "toonalgo/io/graph_file.h"
#include "toonalgo/opentoonz/pli.h"
#include "toonalgo/opentoonz/pli_regions.h"
#include "toonalgo/opentoonz/pli_shape_fills.h"

#include <algorithm>
#include <cctype>
#include <cstdio>

namespace toonalgo::cli {

bool isPli(const std::string& path)
{
    std::string ext = path.size() >= 4 ? path.substr(path.size() - 4) : "";
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
    return ext == ".pli";
}

PliLevel loadLevel(const std::string& path)
{
    try {
        return readPli(readFile(path));
    } catch (const Error& e) {
        throw Error(path + ": " + e.what());
    }
}

const PliFrame& levelFrameById(const PliLevel& level, const std::string& id, const std::string& path)
{
    if (level.frames.empty()) throw Error(path + ": the level has no frames");
    if (id.empty() || id == "0") return level.frames.front();
    size_t digits = 0;
    while (digits < id.size() && std::isdigit(static_cast<unsigned char>(id[digits]))) ++digits;
    const std::string suffix = id.substr(digits);
    if (digits == 0 || digits > 5 || suffix.size() > 1 || (suffix.size() == 1 && !std::isalpha(static_cast<unsigned char>(suffix[0]))))
        throw UsageError{"--frame must be a frame number, with its letter for a lettered frame (12, 1b)"};
    const int number = std::stoi(id.substr(0, digits));
    for (const PliFrame& f : level.frames)
        if (f.number == number && f.suffix == suffix) return f;
    throw Error(path + ": no frame " + id + " (the level has frames " + std::to_string(level.frames.front().number) + level.frames.front().suffix +
                " to " + std::to_string(level.frames.back().number) + level.frames.back().suffix + ")");
}

StrokeGraph loadDrawing(const std::string& path, int frame)
{
    if (!isPli(path)) return loadGraph(path);
    const PliLevel level = loadLevel(path);
    return levelFrameById(level, std::to_string(frame), path).drawing;
}

namespace {

// The filled area (px²) OpenToonz traces on a frame: for a new drawing, after writing it as a level
// and reading it back (the regions are traced on the chains as written).
double filledArea(const PliFrame& f)
{
    double area = 0;
    for (const PliRegion& r : fillRegions(f))
        if (r.style) area += r.area;
    return area;
}

double filledAreaWritten(const PliLevel& source, const StrokeGraph& drawing, const std::vector<PliFillBranch>& fills)
{
    PliLevel one;
    one.styles = source.styles;
    one.pageNames = source.pageNames;
    PliFrame f;
    f.number = 1;
    f.drawing = drawing;
    f.fills = fills;
    one.frames.push_back(std::move(f));
    return filledArea(readPli(writePli(one)).frames.front());
}

}  // namespace

void redrawLevelFrame(PliFrame& frame, StrokeGraph drawing, const PliLevel& source, size_t k)
{
    const PliFrame& own = source.frames.at(k);
    const double ownArea = filledArea(own);
    RedrawnFills best;
    const PliFrame* from = nullptr;
    for (const double reach : {4.0, 12.0}) {
        for (size_t step = 0; step <= 3 && !from; ++step)
            for (const long j : {static_cast<long>(k) - static_cast<long>(step), static_cast<long>(k) + static_cast<long>(step)}) {
                if (j < 0 || j >= static_cast<long>(source.frames.size()) || (step == 0 && j != static_cast<long>(k))) continue;
                const PliFrame& candidate = source.frames[static_cast<size_t>(j)];
                if (candidate.fills.empty() || !candidate.hasSourceChains()) continue;
                StrokeGraph trial = drawing;
                RedrawnFills r = fillsForRedrawn(candidate, trial, reach);
                // Carried, and OpenToonz would trace about the frame's own filled area on it.
                const double area = r.carried ? filledAreaWritten(source, trial, r.fills) : 0.0;
                if (r.carried && area >= 0.5 * ownArea && area <= 2 * ownArea) {
                    best = std::move(r);
                    drawing = std::move(trial);  // with its contacts kept
                    from = &candidate;
                    break;
                }
                if (step == 0 && reach == 4.0) best = std::move(r);  // the frame's own problem, and its computed fills
            }
        if (from) break;
    }
    if (!from && !own.fills.empty()) {
        StrokeGraph trial = drawing;
        best = fillsForRedrawn(own, trial, 4.0);  // computed fills, if any, on the drawing they name
        // Carried, yet OpenToonz would trace little of the frame's filled area on it: the same area check
        // the other candidates pass, so a carry that went wrong is never written; the closed shapes are
        // filled from the areas they lie in instead (no stroke descends within a negative distance, so
        // nothing is carried). bubb2.pli's frame 2 once came here, its bubble judged reversed
        // (fillsForRedrawn now takes a stroke's way from its steps; test_pli_fills aRedrawnLoopKeepsItsFillInside).
        if (best.carried && filledAreaWritten(source, trial, best.fills) < 0.5 * ownArea) {
            trial = drawing;
            best = fillsForRedrawn(own, trial, -1.0);
        }
        drawing = std::move(trial);
    }
    frame.replaceDrawing(std::move(drawing));
    frame.fills = std::move(best.fills);
    if (!own.fills.empty() && !from)
        std::fprintf(stderr, "note: frame %d%s: its fill regions could not be carried (%s); %d closed shapes filled from the areas they lie in\n",
                     own.number, own.suffix.c_str(), best.problem.c_str(), best.computed);
}

void declareFitTolerance(Args& a)
{
    a.option("--fit-tolerance", "PX", "writing a .pli: new strokes become thick quadratics within PX px (0: one per segment)", "0.25");
}

PliReadOptions levelWriteOptions(const Args& a, PliReadOptions options)
{
    options.fitTolerance = a.number("--fit-tolerance");
    if (!(options.fitTolerance >= 0 && options.fitTolerance <= 100)) throw UsageError{"--fit-tolerance must be in [0, 100] px"};
    return options;
}

}  // namespace toonalgo::cli
