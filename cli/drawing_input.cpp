#include "drawing_input.h"

#include "args.h"

#include "toonalgo/core/atomic_file.h"
#include "toonalgo/core/error.h"
#include "toonalgo/io/graph_file.h"
#include "toonalgo/opentoonz/pli.h"

#include <algorithm>
#include <cctype>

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
