// bench/segment_sweep.h — the generated families scored (mean and worst drawing) and the parameter
// sweeps that calibrate the default energy (bench_segment families / sweep).
#pragma once

#include "segment_families.h"
#include "toonalgo/segment/smart_scribbles.h"

#include <string>
#include <vector>

namespace toonalgo::bench {

// Ours' label per stroke of a generated case (every scribble global).
std::vector<std::string> solveLabels(const LabelledCase& c, const ScribbleParams& p);

// Prints, per family and size: ours (`ours` params), --preset seed and the nearest-scribble baseline.
// half: "dev" (even seeds), "test" (odd seeds) or "all"; `drawings` per half.
// Restricts printFamilies to these families (comma-separated names; empty: all).
void onlyFamilies(const std::string& names);
void printFamilies(const std::vector<double>& sizes, int drawings, const std::string& half, const ScribbleParams& ours);
int families(const std::vector<double>& sizes, int drawings, const std::string& half, const ScribbleParams& ours);
// Coordinate descent of single-parameter sweeps on the dev half; curves as a PNG at plotPath.
int sweep(int drawings, int rounds, const std::string& plotPath, const ScribbleParams& start);

// The containment cue on the families: share of stroke length with a container, and of it, the share whose
// container is its own part (segment_groups.cpp); verboseSeed ≥ 0 lists that drawing's wrong containers.
int groups(const std::vector<double>& sizes, int drawings, const std::string& half, const ScribbleParams& params, int verboseSeed);

// Why strokes are wrong: the wrong stroke length per family split by what the grouping knows of the stroke
// (an outline, inside its own / another part's outline, outside every outline and whose time run it is in).
int causes(const std::vector<double>& sizes, int drawings, const std::string& half, const ScribbleParams& params, const std::string& only);

// One drawing of a family: truth, ours, --preset seed and nearest scribble side by side (PNG).
int picture(Family f, double size, unsigned seed, const std::string& path, const ScribbleParams& ours);

}  // namespace toonalgo::bench
