// cli/batch_plan.h — a batch plan (PLAN.json) and its expansion into units: one deterministic call of an
// existing `toonalgo` command per drawing, shot or value. Paths are relative to the plan's folder.
//
// In:  PLAN.json {"stages": [{"name", "command", "inputs": GLOB | [GLOB…], "output": PATTERN, "args": […],
//                 "after": NAME | [NAME…], "each": "file"|"folder"|"all", "files": GLOB, "values": […]}]}
// Out: the stages in plan order, each with its units (inputs, output, argv) and each unit's dependencies.
#pragma once

#include <string>
#include <vector>

namespace toonalgo::cli::batch {

struct UnitId {
    int stage = 0;  // index into Plan::stages
    int index = 0;  // index into Stage::units
    bool operator==(const UnitId& o) const { return stage == o.stage && index == o.index; }
};

struct Unit {
    std::vector<std::string> inputs;  // relative to the plan folder, sorted
    std::string output;               // relative to the plan folder: a file, or a folder (e.g. denoise -o DIR)
    std::vector<std::string> argv;    // the command and its arguments, without the leading "toonalgo"
    int outputArg = -1;               // argv[outputArg] is `output` (the runner stages it in a temporary place)
    std::vector<UnitId> deps;         // units of earlier stages whose outputs this unit reads
};

struct Stage {
    std::string name, command;
    std::vector<std::string> after;  // names of earlier stages
    std::vector<int> afterIndex;     // the same, as indices into Plan::stages
    std::vector<Unit> units;
    // Per `after` stage: each unit i reads exactly unit i of it (same count), so Slurm's aftercorr applies;
    // otherwise the whole stage must finish first (afterok).
    std::vector<bool> afterCorresponds;
};

struct Plan {
    std::string path;    // the plan file, absolute
    std::string folder;  // its folder, absolute: every unit runs there
    std::string name;    // the plan's file name without extension
    std::vector<Stage> stages;
};

// Reads and expands a plan. Throws Error with one line naming the plan and the stage when the plan is
// malformed, names an unknown command or stage, matches no input, or when an output would overwrite an
// input or another unit's output. `workFolder` (absolute) is excluded from globbing.
Plan loadPlan(const std::string& planPath, const std::string& workFolder);

// "toonalgo vectorize scans/a.png -o out/a.svg": the unit's command line as a person would re-run it
// in the plan folder (arguments with spaces or quotes are single-quoted).
std::string commandLine(const Unit& unit);

// A word as the shell reads it: unchanged when safe, else single-quoted.
std::string shellQuote(const std::string& word);

// "vec/3" — a unit's name in logs, records and messages.
std::string unitName(const Plan& plan, UnitId id);

}  // namespace toonalgo::cli::batch
