// toonalgo denoise — continuous control of temporal noise in a sketchy animation (seed chapter 7).
#include "args.h"
#include "gif_writer.h"
#include "json_file.h"
#include "commands.h"
#include "progress_bar.h"
#include "stats.h"
#include "kra_output.h"

#include "toonalgo/core/atomic_file.h"
#include "toonalgo/core/error.h"
#include "toonalgo/denoise/temporal_noise.h"
#include "toonalgo/hybrid/hybrid_denoise.h"
#include "drawing_input.h"
#include "toonalgo/io/graph_file.h"
#include "toonalgo/opentoonz/pli.h"
#include "toonalgo/render/render.h"

#include <nlohmann/json.hpp>

#include <cstdio>
#include <filesystem>
#include <optional>
#include <sstream>

namespace fs = std::filesystem;

namespace toonalgo::cli {
namespace {

Vec2 point(const nlohmann::json& v, const std::string& where)
{
    if (!v.is_array() || v.size() != 2 || !v[0].is_number() || !v[1].is_number()) throw Error(where + ": expected [x, y]");
    return {v[0].get<double>(), v[1].get<double>()};
}

}  // namespace

// Pins: {"pins": [{"frame": k, "from": [x, y], "to": [x, y]}, …]} — k is the first frame of the pair.
std::map<int, std::vector<Pin>> readPins(const std::string& path)
{
    std::map<int, std::vector<Pin>> out;
    const nlohmann::json pins = readJsonMember(path, "pins");
    if (!pins.is_array()) throw Error(path + ": \"pins\" must be an array");
    for (size_t i = 0; i < pins.size(); ++i) {
        const std::string where = path + ": pins[" + std::to_string(i) + "]";
        const nlohmann::json& p = pins[i];
        if (!p.is_object()) throw Error(where + ": expected an object");
        Pin pin;
        pin.from = point(p.value("from", nlohmann::json()), where + ".from");
        pin.to = point(p.value("to", nlohmann::json()), where + ".to");
        out[p.value("frame", 0)].push_back(pin);
    }
    return out;
}

int runDenoise(const Argv& argv)
{
    Args a("denoise", "FRAME... -o OUTDIR [options]",
           "Temporal noise control: a noise-free sequence from representative frames (ARAP registration, Hausdorff\n"
           "stroke correspondence, BetweenIT interpolation), then every frame at noise-reduction level L\n"
           "(0: the input, 1: noise-free). Frames are written with their input names into OUTDIR.\n"
           "OpenToonz: toonalgo denoise LEVEL.pli -o OUT.pli takes the level's frames and writes a new level.");
    a.positionals("FRAME...", 1, -1, "the frames of the animation in order (.json, .svg, .scap), or one .pli level");
    a.option("-o,--output", "OUTDIR", "folder for the frames (created); a .pli for a level; a .kra for a Krita document");
    a.option("--layer", "NAME", "with a .kra: the animated paint layer; its frames go into a new layer '<NAME> denoised'");
    a.flag("--in-place", "with a .kra: add the layer to the document itself (atomically, the old file kept as .bak)");
    a.option("--window", "W", "uniform sampling of representative frames", "7");
    a.option("--keys", "K1,K2,...", "representative frames (0-based) instead of --window");
    a.option("--level", "L", "noise reduction for every frame, 0 … 1", "1");
    a.option("--levels", "CURVE.json", "{\"levels\": [[frame, L], …]} (linear between) or one L per frame");
    a.option("--pins", "PINS.json", "{\"pins\": [{\"frame\": k, \"from\": [x, y], \"to\": [x, y]}]} for the registration");
    a.option("--timing", "TIMING.json", "{\"timing\": [t per frame]}: each frame's t inside its interval");
    a.option("--texture", "splats|lines", "with a .kra: draw each frame with its own pixels carried along its denoised strokes (splats) or as plain lines", "splats");
    a.flag("--baseline", "write the neighbourhood-averaging baseline (7.4.2) instead");
    a.flag("--literal", "the seed's correspondence (every stroke with its best partner) and BetweenIT's interpolation");
    a.flag("--staggered-levels", "levels between 0 and 1 move each paired stroke across in its own region's part of the range instead of all at t = L");
    a.option("--noise-band", "PX", "keep every frame's vertices this close to its input's ink (default: 3x the estimated jitter)");
    a.option("--contact-sheet", "OUT.png", "input (top row) and output (bottom row) side by side");
    a.option("--animation", "OUT.gif", "the output frames as an animated GIF (12 frames per second)");
    declareFitTolerance(a);
    a.option("--stats", "FILE", "write counts and stage timings as JSON");
    if (!a.parse(argv)) return 0;
    const bool inPlace = a.has("--in-place");
    if (inPlace && !(a.inputs().size() == 1 && isKra(a.inputs()[0]))) throw UsageError{"--in-place works on one .kra document"};
    if (!inPlace) a.required("--output");
    if (a.has("--animation")) refuseOverwrite(a.get("--animation"), a.inputs());
    const fs::path outDir = inPlace ? a.inputs()[0] : a.get("--output");
    // An OpenToonz level: its frames are the animation, the result another level.
    const bool levelMode = a.inputs().size() == 1 && isPli(a.inputs()[0]);
    // A Krita document: the keyframes of an animated paint layer, the result a new layer.
    const bool kraMode = a.inputs().size() == 1 && isKra(a.inputs()[0]);
    if (kraMode && !isKra(outDir.string())) throw UsageError{"a .kra document denoises into a new .kra: -o OUT.kra"};
    if (kraMode && !a.has("--layer")) throw UsageError{"a .kra input needs --layer NAME (an animated paint layer)"};
    if (kraMode && !inPlace) refuseOverwrite(outDir.string(), a.inputs());
    if (levelMode && outDir.extension() != ".pli") throw UsageError{"a .pli level denoises into a .pli level: -o OUT.pli"};
    if (levelMode) refuseOverwrite(outDir.string(), a.inputs());
    if (a.has("--contact-sheet")) refuseOverwrite(a.get("--contact-sheet"), a.inputs());
    for (const std::string& in : a.inputs())
        if (!levelMode && !kraMode && fs::exists(outDir / fs::path(in).filename()) && fs::equivalent(outDir / fs::path(in).filename(), in))
            throw Error("refusing to overwrite the input " + in + " (choose another output folder)");

    const std::string texture = a.get("--texture");
    if (texture != "splats" && texture != "lines") throw UsageError{"--texture must be splats or lines"};
    NoiseParams np;
    np.window = a.integer("--window");
    if (np.window < 1) throw UsageError{"--window must be at least 1"};
    if (a.has("--keys")) np.keys = a.integers("--keys", 0);
    np.inbetween.literal = a.has("--literal");
    LevelParams lp;
    lp.inbetween = np.inbetween;
    if (a.has("--staggered-levels")) lp.blend.mode = LevelBlend::staggered;
    if (a.has("--noise-band")) {
        lp.noiseBand = a.number("--noise-band");
        if (!(lp.noiseBand > 0)) throw UsageError{"--noise-band must be a positive number of px"};
    }
    Stats stats("denoise");
    ProgressBar bar;
    stats.stage("read");
    std::vector<StrokeGraph> frames;
    PliLevel level;
    std::optional<KraDocument> doc;
    std::vector<int> times;
    if (kraMode) {
        doc = KraDocument::read(a.inputs()[0]);
        for (auto& [t, g] : vectorizeKeyframes(*doc, a.get("--layer"), bar.callback())) {
            times.push_back(t);
            frames.push_back(std::move(g));
        }
        if (frames.size() < 2) throw Error(a.inputs()[0] + ": layer '" + a.get("--layer") + "' has " + std::to_string(frames.size()) + " keyframe; denoising needs two or more");
    } else if (levelMode) {
        level = loadLevel(a.inputs()[0]);
        for (const PliFrame& f : level.frames) frames.push_back(f.drawing);
        if (frames.empty()) throw Error(a.inputs()[0] + ": the level has no frames");
    } else {
        for (const std::string& f : a.inputs()) frames.push_back(loadGraph(f));
    }
    const int n = static_cast<int>(frames.size());
    stats.count("frames", n);
    double strokes = 0;
    for (const StrokeGraph& g : frames) strokes += g.strokeCount();
    stats.count("input_strokes", strokes);
    if (a.has("--pins")) np.pins = readPins(a.get("--pins"));
    if (a.has("--timing")) {
        const nlohmann::json t = readJsonMember(a.get("--timing"), "timing");
        if (!t.is_array() || static_cast<int>(t.size()) != n) throw Error(a.get("--timing") + ": \"timing\" needs one number per frame");
        for (const auto& v : t) np.timing.push_back(v.get<double>());
    }
    std::vector<double> levels(n, a.number("--level"));
    if (a.has("--levels")) {
        const nlohmann::json c = readJsonMember(a.get("--levels"), "levels");
        if (!c.is_array()) throw Error(a.get("--levels") + ": \"levels\" must be an array");
        if (!c.empty() && c[0].is_number()) {
            if (static_cast<int>(c.size()) != n) throw Error(a.get("--levels") + ": one level per frame, or [frame, level] points");
            for (int k = 0; k < n; ++k) levels[k] = std::clamp(c[k].get<double>(), 0.0, 1.0);
        } else {
            std::vector<std::pair<double, double>> pts;
            for (const auto& v : c) pts.emplace_back(point(v, a.get("--levels")).x(), point(v, a.get("--levels")).y());
            levels = levelCurve(n, pts);
        }
    }

    std::vector<StrokeGraph> out, noiseFreeFrames;
    LevelReport report;
    if (a.has("--baseline")) {
        stats.stage("baseline");
        out = neighbourhoodAverage(frames);
    } else {
        stats.stage("noise-free");
        bar.update(0, "noise-free sequence");
        const std::vector<StrokeGraph> nf = noiseFree(frames, np, {}, &lp.jitter);
        stats.stage("levels");
        bar.update(0.6, "noise levels");
        lp.registration = np.registration;
        out = reduceNoise(frames, nf, levels, lp, &report);
        noiseFreeFrames = nf;
        std::vector<int> reps = representativeFrames(n, np);
        stats.count("representative_frames", static_cast<double>(reps.size()));
        stats.count("sketch_jitter_px", report.jitter);
        stats.count("noise_band_px", report.band);
        stats.count("guarded_frames", static_cast<double>(report.guarded.size()));
        if (!report.guarded.empty()) {
            // The guard's word: which frames it built at a lower level than asked, and at which.
            std::ostringstream note;
            note << "denoise: " << report.guarded.size() << " frame(s) built at a lower level to stay within the " << report.band
                 << " px noise band:";
            for (int k : report.guarded) note << " " << k << " (L " << report.levelUsed[k] << ")";
            std::fprintf(stderr, "%s\n", note.str().c_str());
        }
    }
    stats.stage("write");
    double outStrokes = 0;
    if (kraMode) {
        const std::map<int, cv::Mat> input = doc->paintLayerFrames(a.get("--layer"));
        std::map<int, cv::Mat> pixels;
        for (int k = 0; k < n; ++k) {
            outStrokes += out[k].strokeCount();
            // Level 0: the frame exactly as it was painted.
            if (levels[k] <= 0 && !a.has("--baseline")) pixels[times[k]] = input.at(times[k]);
            else if (texture == "splats" && !a.has("--baseline"))  // the frame's own pixels along its denoised strokes (seed 3.4.1)
                pixels[times[k]] = denoisedFrameTextured(input.at(times[k]), frames[k], noiseFreeFrames[k], out[k], report.levelUsed[k], lp);
            else pixels[times[k]] = renderLayerPixels(out[k], doc->width(), doc->height());
        }
        doc->addAnimatedPaintLayer(a.get("--layer") + " denoised", pixels);
        if (inPlace) replaceFileKeepingBackup(outDir.string(), doc->toBytes());  // the previous document stays as DOC.kra.bak
        else doc->write(outDir.string());
    } else if (levelMode) {
        const PliLevel source = level;  // the frames as read: where the fills come from
        for (int k = 0; k < n; ++k) {
            outStrokes += out[k].strokeCount();
            if (levels[k] <= 0 && !a.has("--baseline")) continue;  // level 0: the frame as it was, every byte
            redrawLevelFrame(level.frames[k], out[k], source, static_cast<size_t>(k));  // fills carried from the source frames
        }
        writeFileAtomically(outDir.string(), writePli(level, levelWriteOptions(a)));
    } else {
        fs::create_directories(outDir);
        for (int k = 0; k < n; ++k) {
            saveGraph((outDir / fs::path(a.inputs()[k]).filename()).string(), out[k]);
            outStrokes += out[k].strokeCount();
        }
    }
    stats.count("output_strokes", outStrokes);
    if (a.has("--contact-sheet")) {
        stats.stage("contact-sheet");
        RenderOptions opt;
        opt.scale = 160.0 / std::max({frames[0].canvasWidth, frames[0].canvasHeight, 1.0});
        std::vector<Raster> tiles;
        std::vector<std::string> captions;
        for (int row = 0; row < 2; ++row)
            for (int k = 0; k < n; ++k) {
                StrokeGraph g = row == 0 ? frames[k] : out[k];
                g.canvasWidth = frames[0].canvasWidth;
                g.canvasHeight = frames[0].canvasHeight;
                tiles.push_back(renderGraph(g, opt));
                captions.push_back((row == 0 ? "in " : "out ") + std::to_string(k));
            }
        writePng(a.get("--contact-sheet"), contactSheet(tiles, captions, n));
    }
    if (a.has("--animation")) {
        stats.stage("animation");
        RenderOptions opt;
        opt.scale = std::min(2.0, 480.0 / std::max({frames[0].canvasWidth, frames[0].canvasHeight, 1.0}));
        std::vector<Raster> pictures;
        for (StrokeGraph g : out) {
            g.canvasWidth = frames[0].canvasWidth;
            g.canvasHeight = frames[0].canvasHeight;
            pictures.push_back(renderGraph(g, opt));
        }
        writeAnimatedGif(a.get("--animation"), pictures, 83);
    }
    bar.finish();
    stats.write(a.get("--stats"));
    return 0;
}

}  // namespace toonalgo::cli
