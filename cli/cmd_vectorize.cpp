// toonalgo vectorize — clean line art (a scan or painting) to a stroke graph (seed chapter 4): gradient
// clustering, topology by MST with loop fixing, base centerlines, reverse drawing at junctions; the
// junction listing and edits files (Fig. 4.20) live in vectorize_junctions.cpp.
#include "args.h"
#include "commands.h"
#include "convert_outputs.h"
#include "drawing_input.h"
#include "progress_bar.h"
#include "stats.h"

#include "toonalgo/core/atomic_file.h"
#include "toonalgo/core/error.h"
#include "toonalgo/core/image_file.h"
#include "toonalgo/io/graph_file.h"
#include "toonalgo/opentoonz/pli.h"
#include "toonalgo/render/render.h"
#include "toonalgo/vectorize/vectorize.h"
#include "vectorize_junctions.h"
#include "kra_output.h"
#include "json_file.h"

#include <opencv2/imgproc.hpp>

#include <filesystem>
#include <optional>

namespace toonalgo::cli {
int runVectorize(const Argv& argv)
{
    Args a("vectorize", "IMAGE -o OUT [options]",
           "Vectorizes a clean line drawing (dark lines on light paper): gradient clustering, topology (MST, pruning,\n"
           "loop fixing), base centerlines with widths, reverse drawing at junctions (Algorithm 1).\n"
           "OUT: .json, .svg, or .pli (OpenToonz; --frame adds to a level).");
    a.positionals("IMAGE", 1, 1, "a PNG/JPEG/TIFF/BMP image, or a Krita document (.kra) with --layer");
    a.option("-o,--output", "OUT", "the drawing to write (.json, .svg, .pli; .kra: the input document with a new vector layer)");
    a.option("--layer", "NAME", "with a .kra input: the paint layer of line art");
    a.flag("--in-place", "with a .kra: add the layer to the document itself (atomically, the old file kept as .bak)");
    a.option("--frame", "N", "with a .pli output that exists: add the drawing as frame N (default: a new level)", "0");
    a.flag("--base", "the seed's base method: no reverse drawing at junctions");
    a.option("--supersample", "auto|1|2|4", "samples per pixel along each axis (bicubic); auto: 2 or 4 for strokes under 3 or 1.5 px", "auto");
    a.option("--epsilon", "E", "gradient threshold ε as a share of the largest gradient", "0.1");
    a.option("--turn-threshold", "DEG", "stroke-curvature t above which a candidate is a sharp turn (calibrated; the seed's value is 50)", "20");
    a.option("--junctions", "OUT.json", "list the ambiguous junctions, their entry points and each entry's options");
    a.option("--edits", "EDITS.json", "junction choices: {\"edits\": [{\"junction\", \"entry\", \"option\"}]} (see --junctions)");
    a.option("--guides", "GUIDES", "junction choices by guide strokes: a drawing (.json, .svg) whose strokes, in order, each run through\n"
             "junctions from one line into the line it should continue (or stop inside one to end a line there)");
    a.option("--preview", "OUT.png", "the result over the image: centerlines in red, nodes by valence");
    declareFitTolerance(a);
    a.option("--stats", "FILE", "write counts and stage timings as JSON");
    if (!a.parse(argv)) return 0;
    const std::string in = a.inputs()[0];
    const bool inPlace = a.has("--in-place");
    if (inPlace && !isKra(in)) throw UsageError{"--in-place works on a .kra document"};
    const std::string out = inPlace ? in : a.required("--output");
    if (!inPlace) refuseOverwrite(out, a.inputs());
    Stats stats("vectorize");
    ProgressBar bar;
    stats.stage("read");
    const bool kra = isKra(in);
    if (kra && !a.has("--layer")) throw UsageError{"a .kra input needs --layer NAME (the paint layer of line art)"};
    if (isKra(out) && !kra) throw UsageError{"-o .kra needs a .kra input (the document the layer is added to)"};
    std::optional<KraDocument> doc;
    if (kra) doc = KraDocument::read(in);
    cv::Mat gray;
    if (kra) {
        gray = lineArtOnWhite(doc->paintLayer(a.get("--layer")));
    } else {
        gray = lineArtOnWhite(readImageFile(in));
    }
    stats.count("pixels", static_cast<double>(gray.total()));
    VectorizeParams params;
    params.reverseDrawing = !a.has("--base");
    const std::string ss = a.get("--supersample");
    if (ss == "auto") params.supersample = 0;
    else if (ss == "1" || ss == "2" || ss == "4") params.supersample = std::stoi(ss);
    else throw Error("--supersample: expected auto, 1, 2 or 4, got '" + ss + "'");
    params.clustering.gradientThreshold = a.number("--epsilon");
    if (!(params.clustering.gradientThreshold > 0 && params.clustering.gradientThreshold < 1)) throw Error("--epsilon: expected a value in (0, 1)");
    params.reverse.turnThreshold = a.number("--turn-threshold");
    if (!(params.reverse.turnThreshold >= 0 && params.reverse.turnThreshold <= 180)) throw Error("--turn-threshold: expected degrees in [0, 180]");
    if (params.reverseDrawing == false && (a.has("--edits") || a.has("--junctions") || a.has("--guides"))) throw Error("--edits, --guides and --junctions need reverse drawing (drop --base)");
    stats.stage("vectorize");
    VectorizeResult res = vectorizeImage(gray, params, bar.callback());
    for (const auto& [stage, seconds] : res.stageSeconds) stats.count("seconds_" + stage, seconds);
    stats.count("supersample", res.supersample);
    stats.count("moving_pixels", res.movingPixels);
    stats.count("clustered_pixels", res.clusteredPixels);
    stats.count("endpoints", res.endpoints);
    stats.count("junctions", res.junctionCount);
    stats.count("ambiguous_regions", static_cast<double>(res.junctions.regions.size()));
    stats.count("filled_areas", static_cast<double>(res.areas.size()));
    if (a.has("--edits")) {
        stats.stage("edits");
        const nlohmann::ordered_json applied = applyJunctionEdits(res.junctions, a.get("--edits"));
        stats.count("junction_edits", static_cast<double>(applied.size()));
        reassembleCenterlines(res);
    }
    nlohmann::ordered_json guided;
    if (a.has("--guides")) {
        stats.stage("guides");
        guided = applyJunctionGuides(res, a.get("--guides"));
        stats.count("junction_guides", static_cast<double>(guided.size()));
    }
    if (a.has("--junctions")) {
        refuseOverwrite(a.get("--junctions"), a.inputs());
        nlohmann::ordered_json listing = listJunctions(res.junctions);
        if (!guided.is_null()) listing["guides"] = guided;
        writeFileAtomically(a.get("--junctions"), listing.dump(1) + "\n");
    }
    const StrokeGraph& g = res.graph;
    stats.graphCounts("output", g);
    stats.stage("write");
    if (isKra(out)) {
        doc->addVectorLayer(a.get("--layer") + " centerlines", g);
        if (inPlace) replaceFileKeepingBackup(out, doc->toBytes());  // the previous document stays as DOC.kra.bak
        else doc->write(out);
    } else if (isPli(out)) {
        PliLevel level;
        const int frame = a.integer("--frame");
        if (frame > 0 && std::filesystem::exists(out)) level = readPli(readFile(out));
        PliReadOptions cam;
        cam.cameraWidth = gray.cols;
        cam.cameraHeight = gray.rows;
        cam.cameraInches = 16.0 * gray.cols / 1920.0;  // the image's pixels at OpenToonz's default camera scale
        // As `convert` puts a drawing in a level: a style per ink colour, and the filled areas (closed
        // strokes with "fill") as fill regions, so OpenToonz shows them filled.
        putDrawingInLevel(level, g, frame > 0 ? frame : 1, "", levelWriteOptions(a, cam));
        writeFileAtomically(out, writePli(level, levelWriteOptions(a, cam)));
    } else {
        saveGraph(out, g);
    }
    if (a.has("--preview")) {
        stats.stage("preview");
        const double scale = std::max(1.0, 600.0 / std::max(gray.cols, gray.rows));
        Raster r(static_cast<int>(std::ceil(gray.cols * scale)), static_cast<int>(std::ceil(gray.rows * scale)), {1, 1, 1, 1});
        cv::Mat big, cov;
        cv::resize(gray, big, cv::Size(r.width(), r.height()), 0, 0, cv::INTER_LINEAR);
        big.convertTo(cov, CV_32F, -1.0 / 255.0, 1.0);  // ink coverage
        r.fillCoverage(cov, {0.6, 0.6, 0.6, 0.5});
        RenderOptions opt;
        opt.scale = scale;
        opt.showNodes = true;
        opt.widthScale = 0.25;
        const Rgba red{0.85, 0.1, 0.1, 1};
        drawGraph(r, g, opt, &red);
        drawNodes(r, g, opt);
        writePng(a.get("--preview"), r);
    }
    bar.finish();
    stats.write(a.get("--stats"));
    return 0;
}

}  // namespace toonalgo::cli
