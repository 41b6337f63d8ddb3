// The temporal-noise part of `toonalgo demo`: a clean icon moved by a known motion and re-sketched on
// every frame, then denoised through the `denoise` and `register` commands themselves.
#include "commands.h"
#include "demo_sections.h"

#include "toonalgo/core/atomic_file.h"
#include "toonalgo/core/transform.h"
#include "toonalgo/denoise/resketch.h"
#include "toonalgo/io/graph_file.h"

#include <nlohmann/json.hpp>

#include <cstdio>

namespace toonalgo::cli {

void demoDenoising(const std::filesystem::path& samples, const std::filesystem::path& out, DemoReport& report)
{
    const auto icon = samples / "tabler" / "bike.svg";
    if (!std::filesystem::exists(icon)) return;
    StrokeGraph clean = loadGraph(icon.string());
    transformGraph(clean, Eigen::Affine2d(Eigen::Scaling(10.0)));
    clean.canvasWidth = clean.canvasHeight = 320;
    for (int i = 0; i < clean.strokeCount(); ++i)
        for (double& w : clean.stroke(i).width) w = 2.5;  // pencil lines, not the icon's 20 px
    const auto in = out / "sketchy-input";
    std::filesystem::create_directories(in);
    std::vector<std::string> args;
    for (int f = 0; f < 9; ++f) {
        StrokeGraph moved = clean;
        const Vec2 c(120, 120);
        transformGraph(moved, Eigen::Affine2d(Eigen::Translation2d(c + Vec2(6.0 * f, 2.0 * f)) * Eigen::Rotation2Dd(0.03 * f) * Eigen::Translation2d(-c)));
        ResketchParams rp;
        rp.seed = 100 + f;
        char name[32];
        std::snprintf(name, sizeof name, "frame_%02d.json", f);
        saveGraph((in / name).string(), resketch(moved, rp));
        args.push_back((in / name).string());
    }
    std::vector<std::string> full = args, half = args;
    for (const std::string& s : {std::string("-o"), (out / "denoised").string(), std::string("--window"), std::string("4"),
                                 std::string("--contact-sheet"), (out / "denoise-sheet.png").string(), std::string("--animation"),
                                 (out / "denoised.gif").string(), std::string("--stats"),
                                 (out / "denoise-stats.json").string()})
        full.push_back(s);
    if (runDenoise(full) != 0) return;
    for (const std::string& s : {std::string("-o"), (out / "denoised-half").string(), std::string("--window"), std::string("4"),
                                 std::string("--level"), std::string("0.5"), std::string("--contact-sheet"), (out / "denoise-half-sheet.png").string()})
        half.push_back(s);
    runDenoise(half);
    runRegister({args[0], args[1], "-o", (out / "motion.json").string(), "--preview", (out / "motion.png").string()});
    const nlohmann::json st = nlohmann::json::parse(readFile((out / "denoise-stats.json").string()));
    char line[200];
    std::snprintf(line, sizeof line, "9 frames, %d strokes; noise-free sequence %.0f ms, levels %.0f ms.", st["counts"]["input_strokes"].get<int>(),
                  st["stages_ms"]["noise-free"].get<double>(), st["stages_ms"]["levels"].get<double>());
    report.section("Temporal noise control",
                   "A clean icon moved by a known motion and re-sketched on every frame (fresh jitter, broken strokes). "
                   "Representative frames every 4 frames are registered (ARAP on distance fields), their strokes paired by "
                   "Hausdorff distance and interpolated with BetweenIT: the noise-free sequence (L = 1), and L = 0.5. " +
                       std::string(line));
    report.figure("denoise-sheet.png", "input (top) and noise-free (bottom, L = 1)", {"denoised/frame_04.json"});
    report.figure("denoised.gif", "the noise-free animation");
    report.figure("denoise-half-sheet.png", "input (top) and L = 0.5 (bottom)");
    report.figure("motion.png", "registration of frame 0 onto frame 1: frame 0 red, frame 1 green, deformed ink, lattice blue", {"motion.json"});
}

}  // namespace toonalgo::cli
