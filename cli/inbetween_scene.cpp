#include "inbetween_scene.h"
#include "drawing_input.h"
#include "inbetween_level.h"

#include "commands.h"
#include "stats.h"

#include "toonalgo/core/atomic_file.h"
#include "toonalgo/core/error.h"
#include "toonalgo/inbetween/session.h"
#include "toonalgo/opentoonz/pli.h"
#include "toonalgo/opentoonz/tnz.h"

#include <algorithm>
#include <optional>
#include <filesystem>

namespace fs = std::filesystem;

namespace toonalgo::cli {
namespace {

// OpenToonz path aliases: $scenefolder is the scene's folder; +drawings the project's drawings folder
// (--drawings, else <scene>/drawings, <scene>/../drawings, or the scene's folder).
fs::path resolveLevelPath(const std::string& path, const fs::path& sceneDir, const std::string& drawings)
{
    auto replacePrefix = [&](const std::string& prefix, const fs::path& dir) -> std::optional<fs::path> {
        if (path.rfind(prefix, 0) != 0) return std::nullopt;
        std::string rest = path.substr(prefix.size());
        while (!rest.empty() && (rest[0] == '/' || rest[0] == '\\')) rest.erase(0, 1);
        return dir / rest;
    };
    if (auto p = replacePrefix("$scenefolder", sceneDir)) return *p;
    if (path.rfind("+drawings", 0) == 0) {
        std::vector<fs::path> dirs;
        if (!drawings.empty()) dirs.push_back(drawings);
        dirs.push_back(sceneDir / "drawings");
        dirs.push_back(sceneDir.parent_path() / "drawings");
        dirs.push_back(sceneDir);
        for (const fs::path& d : dirs)
            if (auto p = replacePrefix("+drawings", d); p && fs::exists(*p)) return *p;
        return *replacePrefix("+drawings", dirs.front());
    }
    const fs::path p(path);
    return p.is_absolute() ? p : sceneDir / p;
}

}  // namespace

int inbetweenScene(const Args& a)
{
    const std::string in = a.inputs()[0];
    if (a.inputs().size() != 1) throw UsageError{"give one .tnz scene"};
    const bool inPlace = a.has("--in-place");
    if (!a.has("--output") && !inPlace) throw UsageError{"missing -o OUT.tnz (or --in-place)"};
    const fs::path out = inPlace ? fs::path(in) : fs::path(a.get("--output"));
    if (out.extension() != ".tnz") throw UsageError{"-o must name a .tnz scene for a .tnz input"};
    if (!inPlace) refuseOverwrite(out.string(), a.inputs());
    const int column = a.integer("--column");

    Stats stats("inbetween");
    stats.stage("read");
    const std::string xml = readFile(in);
    TnzScene scene;
    try {
        scene = readTnz(xml);
    } catch (const Error& e) {
        throw Error(in + ": " + e.what());
    }
    std::vector<TnzExposure> rows = scene.exposure(column);
    if (rows.empty()) throw Error(in + ": column " + std::to_string(column) + " exposes nothing");
    int levelId = -1;
    for (const TnzExposure& e : rows)
        if (e.level >= 0) { levelId = e.level; break; }
    for (const TnzExposure& e : rows)
        if (e.level >= 0 && e.level != levelId) throw Error(in + ": column " + std::to_string(column) + " mixes levels; give a column of one vector level");
    const TnzLevel* level = scene.level(levelId);
    if (!level) throw Error(in + ": column " + std::to_string(column) + " refers to a level the scene does not define");
    const fs::path levelPath = resolveLevelPath(level->path, fs::path(in).parent_path(), a.get("--drawings"));
    if (levelPath.extension() != ".pli") throw Error(in + ": level '" + level->name + "' is not a vector level (.pli): " + levelPath.string());
    PliLevel pli = loadLevel(levelPath.string());

    // Keys: runs of rows showing one drawing (its number and letter); a run held for n rows gets n − 1
    // inbetweens towards the next key.
    auto frameOf = [&](const TnzExposure& e) -> size_t {
        for (size_t i = 0; i < pli.frames.size(); ++i)
            if (pli.frames[i].number == e.frame && pli.frames[i].suffix == e.suffix) return i;
        throw Error(levelPath.string() + ": the scene exposes frame " + std::to_string(e.frame) + e.suffix + ", which the level lacks");
    };
    struct Key { TnzExposure drawing; int row; int length; };
    std::vector<Key> keys;
    for (int r = 0; r < static_cast<int>(rows.size());) {
        if (rows[r].level < 0) { ++r; continue; }
        int n = 1;
        while (r + n < static_cast<int>(rows.size()) && rows[r + n] == rows[r]) ++n;
        keys.push_back({rows[r], r, n});
        r += n;
    }
    int nextFrame = 1;
    for (const PliFrame& f : pli.frames) nextFrame = std::max(nextFrame, f.number + 1);
    stats.stage("interpolate");
    int added = 0, inOrder = 0;
    LevelInbetweens made;
    const Ease ease = easeOption(a);
    for (size_t k = 0; k + 1 < keys.size(); ++k) {
        if (keys[k].length < 2 || keys[k + 1].row != keys[k].row + keys[k].length) continue;  // nothing held, or a gap
        const size_t keyFrame = frameOf(keys[k].drawing), nextKeyFrame = frameOf(keys[k + 1].drawing);
        InbetweenSession session(pli.frames[keyFrame].drawing, pli.frames[nextKeyFrame].drawing);
        inOrder += matchLevelKeys(a, session);
        for (int j = 1; j < keys[k].length; ++j) {
            PliFrame f;
            f.number = nextFrame++;
            const double t = applyEase(static_cast<double>(j) / keys[k].length, ease);
            made.make(session, pli.frames[keyFrame], pli.frames[nextKeyFrame], t, f);
            pli.frames.push_back(std::move(f));
            rows[keys[k].row + j] = {levelId, pli.frames.back().number, ""};
            ++added;
        }
    }
    // The new level beside the new scene; the scene points at it.
    stats.stage("write");
    const fs::path newLevel = out.parent_path() / (levelPath.stem().string() + "_inbetweened.pli");
    refuseOverwrite(newLevel.string(), {levelPath.string(), in});
    fs::create_directories(out.parent_path().empty() ? fs::path(".") : out.parent_path());
    writeFileAtomically(newLevel.string(), writePli(pli, levelWriteOptions(a)));
    const std::string newScene = rewriteTnz(xml, column, rows, {{levelId, "$scenefolder/" + newLevel.filename().string()}});
    if (inPlace) replaceFileKeepingBackup(out.string(), newScene);  // the previous scene stays as SCENE.tnz.bak
    else writeFileAtomically(out.string(), newScene);
    stats.count("inbetweens", added);
    stats.count("keys", static_cast<double>(keys.size()));
    stats.count("inbetweens_filled", made.carried);
    stats.count("inbetweens_unfilled", made.notCarried);
    stats.count("contacts_kept", made.contactsKept);
    stats.count("key_pairs_matched_in_order", inOrder);
    stats.write(a.get("--stats"));
    return 0;
}

}  // namespace toonalgo::cli
