// toonalgo/opentoonz/tnz.h — OpenToonz scenes (.tnz, XML; ../shared/docs/opentoonz-scene.md): the levels,
// the level columns of the xsheet and their cell runs (which drawing is exposed on which frame — the
// timing chart), and rewriting one column's cells while keeping every other part of the scene.
#pragma once

#include <map>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace toonalgo {

struct TnzLevel {
    int id = 0;
    std::string name;
    std::string path;  // as written, aliases (+drawings, $scenefolder) unresolved, quotes removed
};

struct TnzCellRun {
    int row = 0, count = 1;   // scene rows row … row + count − 1 (0-based)
    int level = 0;            // level id
    int frame = 1;            // level frame number at the first row
    std::string suffix;       // frame letter ("0001a" → 1, "a")
    int increment = 0;        // added per row (0: a hold)
};

struct TnzColumn {
    int index = 0;  // 1-based, in xsheet order
    std::vector<TnzCellRun> runs;
};

struct TnzExposure {
    int level = -1;  // −1: an empty cell
    int frame = 0;
    std::string suffix;  // the frame id's letter ("0004a" → 4, "a"); OpenToonz holds a lettered drawing as one cell per row
    TnzExposure() = default;
    TnzExposure(int level_, int frame_, std::string suffix_ = {}) : level(level_), frame(frame_), suffix(std::move(suffix_)) {}
    bool operator==(const TnzExposure& o) const { return level == o.level && frame == o.frame && suffix == o.suffix; }
};

struct TnzScene {
    std::string version;
    int frameCount = 0;
    std::vector<TnzLevel> levels;
    std::vector<TnzColumn> columns;
    const TnzLevel* level(int id) const;
    // One entry per row of the column, up to its last exposed row. A run's letter belongs to its first
    // row only, as TXshLevelColumn::loadData reads it (OpenToonz never writes a lettered run longer than 1).
    std::vector<TnzExposure> exposure(int column) const;
};

TnzScene readTnz(std::string_view xml);

// The scene with column `column`'s cells replaced by `rows` (runs of holds and of consecutive frames),
// level paths changed as given (level id → path as to write it), and framecount grown to fit. The
// text is edited in place: every other byte is kept, and the new cells are laid out as OpenToonz
// writes them (checked against scenes OpenToonz saved: tests/data/opentoonz/scenes).
// A lettered row is a run of its own (count 1, increment 0), as TXshLevelColumn::saveData writes it.
// The runs alone: cellRuns.
std::vector<TnzCellRun> cellRuns(const std::vector<TnzExposure>& rows);
std::string rewriteTnz(std::string_view xml, int column, const std::vector<TnzExposure>& rows, const std::map<int, std::string>& levelPaths);

}  // namespace toonalgo
