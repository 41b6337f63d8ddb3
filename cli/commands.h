// cli/commands.h — the `toonalgo` subcommands, one file each (cmd_<name>.cpp).
#pragma once

#include "toonalgo/denoise/arap_registration.h"

#include <map>
#include <string>
#include <vector>

namespace toonalgo::cli {

using Argv = std::vector<std::string>;

int runRender(const Argv& args);
int runConvert(const Argv& args);
int runInfo(const Argv& args);
int runDemo(const Argv& args);
int runSegment(const Argv& args);
int runInbetween(const Argv& args);
int runDenoise(const Argv& args);
int runRegister(const Argv& args);
int runVectorize(const Argv& args);
int runBatch(const Argv& args);
int runHybrid(const Argv& args);

struct Command {
    const char* name;
    const char* summary;
    int (*run)(const Argv&);
};

// The table main() dispatches on; a toolset adds its line here.
inline const std::vector<Command>& commands()
{
    static const std::vector<Command> table = {
        {"render", "render drawings to PNG (overlays, onion skins, contact sheets)", runRender},
        {"convert", "convert between toonalgo-graph JSON, SVG and .scap", runConvert},
        {"info", "counts of a drawing: strokes, nodes by valence, canvas", runInfo},
        {"segment", "Smart Scribbles: label strokes from a few scribbles; LazyBrush area masks", runSegment},
        {"inbetween", "BetweenIT: inbetweens between keys (spiral motion, intrinsic interpolation)", runInbetween},
        {"vectorize", "clean line art (an image) to centerlines with widths (base method of chapter 4)", runVectorize},
        {"denoise", "temporal noise control of a sketchy animation (0: input … 1: noise-free)", runDenoise},
        {"register", "ARAP motion field between two frames, with a picture of the lattice", runRegister},
        {"batch", "a whole production: a plan of units of these commands, run locally or on Slurm", runBatch},
        {"hybrid", "vector–splats hybrid: pencil texture that follows the lines (build, render)", runHybrid},
        {"demo", "run every toolset on the bundled samples and write an HTML report", runDemo},
    };
    return table;
}

// {"pins": [{"frame": k, "from": [x, y], "to": [x, y]}, …]} by frame (cmd_denoise.cpp; register uses it too).
std::map<int, std::vector<Pin>> readPins(const std::string& path);

// Refuses to write over one of the inputs (the brief: inputs are never damaged).
void refuseOverwrite(const std::string& output, const std::vector<std::string>& inputs);

}  // namespace toonalgo::cli
