// toonalgo segment — Smart Scribbles: label the strokes of a drawing from a few coloured scribbles
// (seed chapter 5), with LazyBrush area masks and the applications of 5.4.
#include "args.h"
#include "commands.h"
#include "progress_bar.h"
#include "stats.h"
#include "kra_output.h"

#include "toonalgo/core/atomic_file.h"
#include "toonalgo/core/error.h"
#include "toonalgo/io/graph_file.h"
#include "toonalgo/render/render.h"
#include "toonalgo/segment/lazybrush.h"
#include "toonalgo/segment/smart_scribbles.h"

#include <filesystem>
#include <map>
#include <optional>

namespace fs = std::filesystem;

namespace toonalgo::cli {
namespace {

std::string fileSafe(const std::string& label)
{
    std::string out;
    for (unsigned char c : label) out += std::isalnum(c) || c == '-' || c == '_' ? static_cast<char>(c) : '_';
    return out.empty() ? "background" : out;
}

// The colour each label is shown in: its scribbles' colour, else a stable palette colour.
std::map<std::string, Rgba> labelColours(const StrokeGraph& scribbles)
{
    std::map<std::string, Rgba> out;
    for (const Stroke& s : scribbles.strokes()) {
        const std::string label = s.label.empty() ? s.color : s.label;
        if (out.count(label)) continue;
        out[label] = s.color.empty() ? labelColor(label) : parseColor(s.color).value_or(labelColor(label));
    }
    return out;
}

}  // namespace

int runSegment(const Argv& argv)
{
    Args a("segment", "DRAWING --scribbles SCRIBBLES -o OUT [options]",
           "Smart Scribbles: every stroke gets the label its nearby, similar scribbles mean (energy of seed eq. 5.1,\n"
           "minimised by successive binary max-flow cuts). Scribbles: strokes with a label (JSON) or a stroke colour /\n"
           "data-label (SVG); a scribble's locality property (\"local\", \"global\", \"speed\") overrides --locality.\n"
           "A labelled drawing works as scribbles for the next one (on-the-fly labelling).");
    a.positionals("DRAWING", 1, 1, "the drawing (.json, .svg, .scap), or a Krita document (.kra) with --layer");
    a.option("--scribbles", "FILE", "the scribbles (.json, .svg, .scap)");
    a.option("--layer", "NAME", "with a .kra: the vector layer to segment");
    a.option("--scribbles-layer", "NAME", "with a .kra: the vector layer of scribbles (stroke colours are labels)");
    a.flag("--in-place", "with a .kra: add the layers to the document itself (atomically, the old file kept as .bak)");
    a.option("-o,--output", "OUT", "the labelled drawing (.json, .svg, .scap); with a .kra input a new .kra: one vector\n"
             "layer per label in a group named after the source layer (with --masks, area masks as paint layers)");
    a.option("--locality", "MODE", "global, local or speed (eq. 5.7, from the scribble's timing)", "global");
    a.flag("--no-time", "drop the time term from the smoothness (seed Fig. 5.16)");
    a.option("--preset", "NAME", "calibrated (the normalised energy fitted on bench families) or seed (Table 5.1 literally)", "calibrated");
    a.flag("--keep-unlabelled", "let the background label keep strokes far from every scribble (always so with local scribbles)");
    a.flag("--split", "split strokes where the label changes instead of taking the majority label");
    a.flag("--recolor", "colour each stroke like its label's scribbles");
    a.flag("--layers", "move each label to its own layer");
    a.option("--style", "LABEL=COLOR[:WIDTH]", "restyle a label's strokes: colour, and widths multiplied by WIDTH (repeatable)");
    a.option("--masks", "DIR", "write a LazyBrush area mask per label (mask-<label>.png) and opaquing.png");
    a.option("--preview", "OUT.png", "picture of the labelling with the scribbles on top");
    a.option("--param", "NAME=VALUE", "override an energy parameter (repeatable): " + [] {
        std::string names;
        for (const std::string& n : ScribbleParams::names()) names += (names.empty() ? "" : ", ") + n;
        return names;
    }());
    a.option("--stats", "FILE", "write counts and stage timings as JSON");
    if (!a.parse(argv)) return 0;
    const bool kra = isKra(a.inputs()[0]);
    if (kra && (!a.has("--layer") || !a.has("--scribbles-layer"))) throw UsageError{"a .kra input needs --layer NAME and --scribbles-layer NAME"};
    if (!kra && !a.has("--scribbles")) throw UsageError{"missing --scribbles FILE (see 'toonalgo segment --help')"};
    const bool inPlace = a.has("--in-place");
    if (inPlace && !kra) throw UsageError{"--in-place works on a .kra document"};
    const std::string out = inPlace ? a.inputs()[0] : a.required("--output");
    std::vector<std::string> inputs{a.inputs()[0], kra ? a.inputs()[0] : a.get("--scribbles")};
    if (!inPlace) refuseOverwrite(out, inputs);
    if (kra && !isKra(out)) throw UsageError{"a .kra input is written to a new .kra (-o OUT.kra)"};
    if (!kra) formatFromPath(out);
    if (a.has("--preview")) refuseOverwrite(a.get("--preview"), inputs);

    ScribbleParams params = ScribbleParams::preset(a.get("--preset"));
    if (a.has("--keep-unlabelled")) params.alwaysBackground = true;
    for (const std::string& kv : a.all("--param")) {
        const size_t eq = kv.find('=');
        if (eq == std::string::npos) throw UsageError{"--param expects NAME=VALUE, got '" + kv + "'"};
        char* end = nullptr;
        const std::string value = kv.substr(eq + 1);
        const double v = std::strtod(value.c_str(), &end);
        if (value.empty() || *end) throw UsageError{"--param " + kv.substr(0, eq) + ": '" + value + "' is not a number"};
        params.set(kv.substr(0, eq), v);
    }
    if (a.has("--no-time")) params.useTime = false;
    const std::string mode = a.get("--locality");
    Locality locality = Locality::Global;
    if (mode == "local") locality = Locality::Local;
    else if (mode == "speed") locality = Locality::Speed;
    else if (mode != "global") throw UsageError{"--locality must be global, local or speed"};

    Stats stats("segment");
    ProgressBar bar;
    stats.stage("read");
    std::optional<KraDocument> doc;
    if (kra) doc = KraDocument::read(a.inputs()[0]);
    StrokeGraph drawing = kra ? doc->vectorLayer(a.get("--layer")) : loadGraph(a.inputs()[0]);
    const StrokeGraph scribbles = kra ? doc->vectorLayer(a.get("--scribbles-layer")) : loadGraph(a.get("--scribbles"));
    stats.graphCounts("input", drawing);
    stats.count("scribbles", scribbles.strokeCount());

    stats.stage("precompute");
    SmartScribbles solver(drawing, params, bar.callback());
    stats.count("segments", static_cast<double>(solver.segments().size()));
    stats.count("neighbour_pairs", static_cast<double>(solver.neighbourPairs()));
    stats.stage("scribbles");
    bar.update(0, "scribbles");
    solver.addScribbles(scribbles, locality);
    stats.stage("solve");
    bar.update(0.5, "solving");
    const Labeling labeling = solver.solve();
    stats.count("labels", static_cast<double>(labeling.labels.size() - 1));
    stats.count("energy", labeling.energy);

    stats.stage("apply");
    applyLabels(drawing, solver, labeling, a.has("--split"));
    const std::map<std::string, Rgba> colours = labelColours(scribbles);
    for (int i = 0; i < drawing.strokeCount(); ++i) {
        Stroke& s = drawing.stroke(i);
        if (s.label.empty()) continue;
        if (a.has("--recolor")) s.color = formatColor(colours.at(s.label));
        if (a.has("--layers")) s.layer = s.label;
    }
    for (const std::string& spec : a.all("--style")) {
        const size_t eq = spec.find('=');
        if (eq == std::string::npos) throw UsageError{"--style expects LABEL=COLOR[:WIDTH], got '" + spec + "'"};
        const std::string label = spec.substr(0, eq), rest = spec.substr(eq + 1);
        const size_t colon = rest.find(':');
        const std::string colour = rest.substr(0, colon);
        const auto parsed = parseColor(colour);
        if (!parsed) throw UsageError{"--style " + label + ": '" + colour + "' is not a colour"};
        double widthFactor = 1.0;
        if (colon != std::string::npos) {
            char* end = nullptr;
            widthFactor = std::strtod(rest.c_str() + colon + 1, &end);
            if (*end || !(widthFactor > 0)) throw UsageError{"--style " + label + ": width factor must be a positive number"};
        }
        for (int i = 0; i < drawing.strokeCount(); ++i) {
            Stroke& s = drawing.stroke(i);
            if (s.label != label) continue;
            s.color = formatColor(*parsed);
            for (double& w : s.width) w *= widthFactor;
        }
    }
    stats.graphCounts("output", drawing);

    RenderOptions view;
    view.scale = std::max(1.0, 800.0 / std::max({drawing.canvasWidth, drawing.canvasHeight, 1.0}));
    auto labelled = [&](const StrokeGraph& g) {
        StrokeGraph c = g;
        for (int i = 0; i < c.strokeCount(); ++i) {
            Stroke& s = c.stroke(i);
            auto it = colours.find(s.label);
            s.color = s.label.empty() ? "#9a9a9a" : formatColor(it != colours.end() ? it->second : labelColor(s.label));
        }
        return c;
    };
    if (kra) {
        stats.stage("write");
        writeLabelLayers(*doc, drawing, labeling.labels, colours, a.get("--layer"), a.has("--masks"), bar.callback());
        if (inPlace) replaceFileKeepingBackup(out, doc->toBytes());  // the previous document stays as DOC.kra.bak
        else doc->write(out);
        bar.finish();
        stats.write(a.get("--stats"));
        return 0;
    }
    if (a.has("--masks")) {
        stats.stage("masks");
        const fs::path dir = a.get("--masks");
        fs::create_directories(dir);
        LazyBrushParams lp;
        lp.scale = view.scale;
        Raster opaquing(outputSize(drawing, view.scale).width, outputSize(drawing, view.scale).height, {1, 1, 1, 1});
        for (size_t l = 1; l < labeling.labels.size(); ++l) {
            const std::string& label = labeling.labels[l];
            bar.update(static_cast<double>(l) / labeling.labels.size(), "masks");
            const cv::Mat mask = lazyBrushMask(drawing, label, lp);
            writePng((dir / ("mask-" + fileSafe(label) + ".png")).string(), mask);
            cv::Mat cov;
            mask.convertTo(cov, CV_32F, 1.0 / 255.0);
            Rgba c = colours.count(label) ? colours.at(label) : labelColor(label);
            c.a = 0.45;
            opaquing.fillCoverage(cov, c);
        }
        drawGraph(opaquing, labelled(drawing), view);
        writePng((dir / "opaquing.png").string(), opaquing);
    }
    if (a.has("--preview")) {
        stats.stage("preview");
        Raster r = renderGraph(labelled(drawing), view);
        RenderOptions faint = view;
        faint.opacity = 0.35;
        faint.widthScale = 4;
        drawGraph(r, labelled(scribbles), faint);
        writePng(a.get("--preview"), r);
    }
    stats.stage("write");
    saveGraph(out, drawing);
    bar.finish();
    stats.write(a.get("--stats"));
    return 0;
}

}  // namespace toonalgo::cli
