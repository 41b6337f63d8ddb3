// The `toonalgo` Python module (pybind11): the core's stroke graph, SVG/JSON exchange and each toolset,
// for the Krita plugin (Krita 5.1.5: Python 3.11, Qt5 — the core has no Qt, so it loads there). Pixels
// travel as bytes (BGRA, row-major), so the plugin needs neither numpy nor a copy of any algorithm.
// Long calls release the GIL; progress callbacks take it back and may return False to cancel.
#include "toonalgo/core/color.h"
#include "toonalgo/core/error.h"
#include "toonalgo/core/progress.h"
#include "toonalgo/denoise/temporal_noise.h"
#include "toonalgo/hybrid/hybrid_drawing.h"
#include "toonalgo/hybrid/hybrid_denoise.h"
#include "toonalgo/hybrid/hybrid_inbetween.h"
#include "toonalgo/inbetween/session.h"
#include "toonalgo/io/json_graph.h"
#include "toonalgo/io/svg_read.h"
#include "toonalgo/io/svg_write.h"
#include "toonalgo/krita/kra.h"
#include "toonalgo/render/render.h"
#include "toonalgo/segment/lazybrush.h"
#include "toonalgo/segment/smart_scribbles.h"
#include "toonalgo/vectorize/junction_guides.h"
#include "toonalgo/vectorize/vectorize.h"

#include "session_bindings.h"

#include <pybind11/functional.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <cstring>

namespace py = pybind11;
using namespace toonalgo;

namespace {

// A Python progress callable as a ProgressFn: called with the GIL held; False (not None) cancels.
ProgressFn progressOf(const py::object& callback)
{
    if (callback.is_none()) return {};
    return [callback](double fraction, std::string_view stage) {
        py::gil_scoped_acquire gil;
        const py::object r = callback(fraction, std::string(stage));
        return !(r.is(py::bool_(false)));
    };
}

cv::Mat bgraOf(const py::bytes& data, int width, int height)
{
    const std::string_view v(data);
    if (width <= 0 || height <= 0 || v.size() != static_cast<size_t>(width) * height * 4)
        throw Error("pixels: expected " + std::to_string(width) + "×" + std::to_string(height) + "×4 bytes (BGRA), got " + std::to_string(v.size()));
    cv::Mat m(height, width, CV_8UC4);
    std::memcpy(m.data, v.data(), v.size());
    return m;
}

py::bytes bytesOf(const cv::Mat& m)
{
    const cv::Mat c = m.isContinuous() ? m : m.clone();
    return py::bytes(reinterpret_cast<const char*>(c.data), c.total() * c.elemSize());
}

std::vector<std::pair<double, double>> pointsOf(const Stroke& s)
{
    std::vector<std::pair<double, double>> out;
    for (const Vec2& p : s.points) out.emplace_back(p.x(), p.y());
    return out;
}

VectorizeResult vectorizeBytes(const py::bytes& bgra, int width, int height, bool base, double turnThreshold, int supersample, double epsilon, const py::object& progress)
{
    const cv::Mat gray = lineArtOnWhite(bgraOf(bgra, width, height));
    if (!(epsilon > 0 && epsilon < 1)) throw Error("vectorize: epsilon must be in (0, 1)");
    if (supersample != 0 && supersample != 1 && supersample != 2 && supersample != 4) throw Error("vectorize: supersample must be 0 (auto), 1, 2 or 4");
    VectorizeParams p;
    p.clustering.gradientThreshold = epsilon;
    p.reverseDrawing = !base;
    p.reverse.turnThreshold = turnThreshold;
    p.supersample = supersample;
    const ProgressFn fn = progressOf(progress);
    py::gil_scoped_release release;
    return vectorizeImage(gray, p, fn);
}

py::tuple xyOf(const Vec2& p) { return py::make_tuple(p.x(), p.y()); }

py::list junctionsOf(const VectorizeResult& r)
{
    py::list out;
    for (size_t j = 0; j < r.junctions.regions.size(); ++j) {
        const AmbiguousRegion& reg = r.junctions.regions[j];
        py::list entries, pairs;
        for (size_t k = 0; k < reg.entries.size(); ++k)
            entries.append(py::dict(py::arg("point") = xyOf(reg.entries[k].point), py::arg("inward") = xyOf(reg.entries[k].inward),
                                    py::arg("width") = 2 * reg.entries[k].radius,
                                    py::arg("prolonged") = std::count(reg.chosen.extended.begin(), reg.chosen.extended.end(), static_cast<int>(k)) > 0));
        for (int c : reg.chosen.centerlines) pairs.append(py::make_tuple(reg.candidates[c].a, reg.candidates[c].b));
        out.append(py::dict(py::arg("index") = j, py::arg("centre") = xyOf(reg.centre), py::arg("radius") = reg.radius,
                            py::arg("edited") = !(reg.chosen == reg.automatic), py::arg("entries") = entries, py::arg("pairs") = pairs));
    }
    return out;
}

// A scribble's label as SmartScribbles::addScribbles reads it: its label, else its colour; its "locality"
// property overrides the default.
Locality localityOf(const std::string& name)
{
    if (name == "local") return Locality::Local;
    if (name == "speed") return Locality::Speed;
    if (name != "global") throw Error("locality must be 'global', 'local' or 'speed'");
    return Locality::Global;
}

ScribbleParams scribbleParamsOf(const std::string& preset, const std::map<std::string, double>& parameters, bool keepUnlabelled)
{
    ScribbleParams params = ScribbleParams::preset(preset);
    if (keepUnlabelled) params.alwaysBackground = true;
    for (const auto& [name, value] : parameters) params.set(name, value);  // Error for unknown names
    return params;
}

py::tuple labelledOf(const StrokeGraph& drawing, const SmartScribbles& solver, bool split)
{
    StrokeGraph out = drawing;
    std::vector<std::string> labels;
    {
        py::gil_scoped_release release;
        const Labeling l = solver.solve();
        applyLabels(out, solver, l, split);
        labels.assign(l.labels.begin() + 1, l.labels.end());
    }
    return py::make_tuple(out, labels);
}

// Smart Scribbles kept across solves (the live docker): the drawing's segments and smoothness graph are
// built once; scribbles come and go by handle.
struct Scribbler {
    StrokeGraph drawing;
    SmartScribbles solver;
    Scribbler(const StrokeGraph& d, const ScribbleParams& p) : drawing(d), solver(drawing, p) {}
};

}  // namespace

PYBIND11_MODULE(toonalgo, m)
{
    m.doc() = "ToonAlgo: vectorization, Smart Scribbles, BetweenIT inbetweening and temporal noise control on stroke graphs";
    static py::exception<Error> error(m, "Error");
    static py::exception<Cancelled> cancelled(m, "Cancelled", error.ptr());
    py::register_exception_translator([](std::exception_ptr p) {
        try {
            if (p) std::rethrow_exception(p);
        } catch (const Cancelled& e) {
            cancelled(e.what());
        } catch (const Error& e) {
            error(e.what());
        }
    });

    py::class_<Stroke>(m, "Stroke")
        .def_property_readonly("points", &pointsOf, "[(x, y), …] in px")
        .def_readonly("width", &Stroke::width, "full width per point (px)")
        .def_readonly("time", &Stroke::time)
        .def_readonly("closed", &Stroke::closed)
        .def_readwrite("color", &Stroke::color)
        .def_readwrite("label", &Stroke::label)
        .def_readwrite("layer", &Stroke::layer)
        .def_readonly("id", &Stroke::id);

    py::class_<StrokeGraph>(m, "Graph")
        .def(py::init([](double w, double h) {
                 StrokeGraph g;
                 g.canvasWidth = w;
                 g.canvasHeight = h;
                 return g;
             }),
             py::arg("width"), py::arg("height"))
        .def_readwrite("width", &StrokeGraph::canvasWidth)
        .def_readwrite("height", &StrokeGraph::canvasHeight)
        .def_property_readonly("strokes", [](const StrokeGraph& g) { return g.strokes(); })
        .def("__len__", &StrokeGraph::strokeCount)
        .def_property_readonly("node_count", &StrokeGraph::nodeCount)
        .def("valences", [](const StrokeGraph& g) {
            std::vector<int> v;
            for (const Node& n : g.nodes()) v.push_back(n.valence());
            return v;
        })
        .def(
            "add_stroke",
            [](StrokeGraph& g, const std::vector<std::pair<double, double>>& pts, double width, const std::string& color, const std::string& label, bool closed) {
                if (pts.size() < 2) throw Error("add_stroke: a stroke needs at least 2 points");
                Stroke s;
                for (const auto& [x, y] : pts) s.points.emplace_back(x, y);
                s.width.assign(s.points.size(), width);
                s.color = color;
                s.label = label;
                s.closed = closed;
                if (closed) return g.addStroke(std::move(s)), g.strokeCount() - 1;
                return g.addStrokeWithNodes(std::move(s));
            },
            py::arg("points"), py::arg("width") = 1.0, py::arg("color") = "", py::arg("label") = "", py::arg("closed") = false)
        .def_static(
            "from_svg", [](const std::string& text, double dpi) {
                SvgReadOptions o;
                o.dpi = dpi;
                return readSvg(text, o);
            },
            py::arg("text"), py::arg("dpi") = 96.0, "an SVG document (Krita's vector layers: dpi = the document's resolution)")
        .def_static("from_json", [](const std::string& text) { return readJsonGraph(text); }, py::arg("text"))
        .def("to_json", [](const StrokeGraph& g) { return writeJsonGraph(g); })
        .def(
            "to_svg", [](const StrokeGraph& g, bool outlines) {
                SvgWriteOptions o;
                o.outlines = outlines;
                return writeSvg(g, o);
            },
            py::arg("outlines") = false)
        .def(
            "to_krita_svg", [](const StrokeGraph& g, int w, int h, double dpi) { return kritaShapesSvg(g, w, h, dpi); }, py::arg("width"),
            py::arg("height"), py::arg("dpi"), "SVG in points for VectorLayer.addShapesFromSvg")
        .def(
            "to_krita_label_svg",
            [](const StrokeGraph& g, const std::vector<int>& strokes, const std::string& colour, int w, int h, double dpi, const std::string& prefix) {
                py::gil_scoped_release release;
                return kritaLabelShapesSvg(g, strokes, colour, w, h, dpi, prefix);
            },
            py::arg("strokes"), py::arg("colour"), py::arg("width"), py::arg("height"), py::arg("dpi"), py::arg("name_prefix") = "toonalgo-part-",
            "the strokes at these indices in one colour as few shapes (one path per width class, each stroke a subpath), for a label layer")
        .def_property_readonly(
            "labels", [](const StrokeGraph& g) {
                std::vector<std::string> out;
                out.reserve(g.strokeCount());
                for (const Stroke& s : g.strokes()) out.push_back(s.label);
                return out;
            },
            "every stroke's label in stroke order, without copying the strokes out")
        .def(
            "render", [](const StrokeGraph& g, int w, int h) {
                RenderOptions o;
                o.background = {0, 0, 0, 0};
                o.colorMode = ColorMode::StrokeColor;
                o.ink = {0, 0, 0, 1};
                StrokeGraph c = g;
                c.canvasWidth = w;
                c.canvasHeight = h;
                return bytesOf(renderGraph(c, o).toBgra8());
            },
            py::arg("width"), py::arg("height"), "BGRA bytes, transparent paper");

    m.def(
        "vectorize",
        [](const py::bytes& bgra, int width, int height, bool base, double turnThreshold, int supersample, double epsilon, const py::object& progress) {
            return vectorizeBytes(bgra, width, height, base, turnThreshold, supersample, epsilon, progress).graph;
        },
        py::arg("pixels"), py::arg("width"), py::arg("height"), py::arg("base") = false, py::arg("turn_threshold") = ReverseDrawingParams{}.turnThreshold, py::arg("supersample") = 0,
        py::arg("epsilon") = 0.1, py::arg("progress") = py::none(), "line art (BGRA bytes; dark on light, transparency is paper) → centerline graph (seed ch. 4)");

    // The vectorization kept with its junctions, for junction choices by guide stroke (Fig. 4.20).
    py::class_<VectorizeResult>(m, "Vectorization")
        .def_readonly("graph", &VectorizeResult::graph, "the centerlines (px), as re-assembled after the last guide")
        .def("junctions", &junctionsOf, "ambiguous junctions: [{index, centre, radius, edited, entries: [{point, inward, width, prolonged}], pairs: [(a, b)]}] (px)")
        .def(
            "apply_guide",
            [](VectorizeResult& r, const std::vector<std::pair<double, double>>& points, double margin) {
                Polyline guide;
                for (const auto& [x, y] : points) guide.emplace_back(x, y);
                JunctionGuideParams p;
                p.margin = margin;
                JunctionGuideResult g;
                {
                    py::gil_scoped_release release;
                    g = applyJunctionGuide(r, guide, p);
                }
                py::list choices;
                for (const JunctionGuideChoice& c : g.choices)
                    choices.append(py::dict(py::arg("junction") = c.junction, py::arg("from") = c.from, py::arg("to") = c.to, py::arg("candidate") = c.candidate,
                                            py::arg("stroke_curvature") = c.strokeCurvature, py::arg("sharp") = c.sharp, py::arg("changed") = c.changed));
                return py::dict(py::arg("choices") = choices, py::arg("reason") = g.reason);
            },
            py::arg("points"), py::arg("margin") = JunctionGuideParams{}.margin,
            "a guide stroke [(x, y), …] px through junctions: the entries it enters and leaves by continue each other; it stopping inside one\n"
            "ends that line. Returns {choices: [{junction, from, to, candidate, stroke_curvature, sharp, changed}], reason}; `graph` is re-assembled")
        .def("reset", [](VectorizeResult& r) {
            for (AmbiguousRegion& reg : r.junctions.regions) reg.chosen = reg.automatic;
            reassembleCenterlines(r);
        }, "every junction back to Algorithm 1's choice");
    m.def(
        "vectorize_editable",
        [](const py::bytes& bgra, int width, int height, double turnThreshold, int supersample, double epsilon, const py::object& progress) {
            return vectorizeBytes(bgra, width, height, false, turnThreshold, supersample, epsilon, progress);
        },
        py::arg("pixels"), py::arg("width"), py::arg("height"), py::arg("turn_threshold") = ReverseDrawingParams{}.turnThreshold, py::arg("supersample") = 0,
        py::arg("epsilon") = 0.1, py::arg("progress") = py::none(), "as vectorize (with reverse drawing), kept as a Vectorization whose junctions guides can re-configure");

    m.def(
        "segment",
        [](const StrokeGraph& drawing, const StrokeGraph& scribbles, const std::string& locality, bool split, const py::object& progress,
           const std::map<std::string, double>& parameters, const std::string& preset, bool keepUnlabelled) {
            const ScribbleParams params = scribbleParamsOf(preset, parameters, keepUnlabelled);
            const Locality loc = localityOf(locality);
            const ProgressFn fn = progressOf(progress);
            std::unique_ptr<SmartScribbles> solver;
            {
                py::gil_scoped_release release;
                solver = std::make_unique<SmartScribbles>(drawing, params, fn);
                solver->addScribbles(scribbles, loc);
            }
            return labelledOf(drawing, *solver, split);
        },
        py::arg("drawing"), py::arg("scribbles"), py::arg("locality") = "global", py::arg("split") = false, py::arg("progress") = py::none(),
        py::arg("parameters") = std::map<std::string, double>{}, py::arg("preset") = "calibrated", py::arg("keep_unlabelled") = false,
        "Smart Scribbles (seed ch. 5): (labelled drawing, labels); a scribble's label is its label, else its colour.\n"
        "preset: 'calibrated' (default) or 'seed' (Table 5.1 literally); parameters: energy parameters by name\n"
        "(lambda, sigma_prox_smooth, …, background) on top of the preset; keep_unlabelled: the background may keep far strokes");
    py::class_<Scribbler>(m, "Scribbler", "Smart Scribbles with the precompute kept: segments and smoothness graph built once, scribbles added and\n"
                                          "removed by handle, each solve only the cuts (the live docker re-solves this way)")
        .def(py::init([](const StrokeGraph& drawing, const std::string& preset, const std::map<std::string, double>& parameters, bool keepUnlabelled) {
                 const ScribbleParams p = scribbleParamsOf(preset, parameters, keepUnlabelled);
                 py::gil_scoped_release release;
                 return std::make_unique<Scribbler>(drawing, p);
             }),
             py::arg("drawing"), py::arg("preset") = "calibrated", py::arg("parameters") = std::map<std::string, double>{}, py::arg("keep_unlabelled") = false)
        .def(
            "add_scribble",
            [](Scribbler& s, const Stroke& scribble, const std::string& locality) {
                const auto it = scribble.properties.find("locality");
                const Locality loc = localityOf(it != scribble.properties.end() ? it->second : locality);
                py::gil_scoped_release release;
                return s.solver.addScribble(scribble, scribble.label.empty() ? scribble.color : scribble.label, loc);
            },
            py::arg("scribble"), py::arg("locality") = "global", "a scribble stroke (label: its label, else its colour) → its handle")
        .def("remove_scribble", [](Scribbler& s, int handle) { s.solver.removeScribble(handle); }, py::arg("handle"))
        .def("clear", [](Scribbler& s) { s.solver.clearScribbles(); })
        .def("solve", [](const Scribbler& s, bool split) { return labelledOf(s.drawing, s.solver, split); }, py::arg("split") = false,
             "(labelled drawing, labels), as segment()")
        .def_property_readonly("segment_count", [](const Scribbler& s) { return s.solver.segments().size(); });
    m.def("scribble_parameters", &ScribbleParams::names, "the names `segment(parameters=…)` accepts");
    m.def("readable_labels", &readableLabels, py::arg("labels"),
          "labels as layer names: hex colours become their common names ('#e6194b' → 'red'), made unique");

    m.def(
        "colour_layers",
        [](const py::bytes& bgra, int width, int height, int minPixels) {
            const cv::Mat m = bgraOf(bgra, width, height);
            // Opaque pixels grouped by colour (5 bits per channel, so antialiasing shades stay together).
            std::map<int, std::vector<int>> groups;
            for (int i = 0; i < width * height; ++i) {
                const uchar* p = m.data + 4 * static_cast<size_t>(i);
                if (p[3] < 128) continue;
                groups[(p[0] >> 3) << 10 | (p[1] >> 3) << 5 | (p[2] >> 3)].push_back(i);
            }
            std::vector<std::pair<size_t, int>> bySize;
            for (const auto& [key, px] : groups)
                if (static_cast<int>(px.size()) >= minPixels) bySize.emplace_back(px.size(), key);
            std::sort(bySize.rbegin(), bySize.rend());
            py::list out;
            for (const auto& [n, key] : bySize) {
                long sum[3] = {0, 0, 0};
                std::string art(static_cast<size_t>(width) * height * 4, '\xff');
                for (int i : groups[key]) {
                    const uchar* p = m.data + 4 * static_cast<size_t>(i);
                    for (int c = 0; c < 3; ++c) {
                        sum[c] += p[c];
                        art[4 * static_cast<size_t>(i) + c] = 0;
                    }
                }
                char hex[8];
                std::snprintf(hex, sizeof hex, "#%02x%02x%02x", static_cast<int>(sum[2] / static_cast<long>(n)), static_cast<int>(sum[1] / static_cast<long>(n)),
                              static_cast<int>(sum[0] / static_cast<long>(n)));
                out.append(py::make_tuple(std::string(hex), py::bytes(art)));
            }
            return out;
        },
        py::arg("pixels"), py::arg("width"), py::arg("height"), py::arg("min_pixels") = 12,
        "painted colours → [(\"#rrggbb\", that colour's pixels as black line art on white, BGRA)], largest first");

    m.def(
        "area_mask",
        [](const StrokeGraph& drawing, const std::string& label, int width, int height) {
            LazyBrushParams p;
            p.scale = drawing.canvasWidth > 0 ? width / drawing.canvasWidth : 1.0;
            cv::Mat mask;
            {
                py::gil_scoped_release release;
                mask = lazyBrushMask(drawing, label, p);
            }
            cv::Mat out(height, width, CV_8U, cv::Scalar(0));
            mask(cv::Rect(0, 0, std::min(width, mask.cols), std::min(height, mask.rows))).copyTo(out(cv::Rect(0, 0, std::min(width, mask.cols), std::min(height, mask.rows))));
            return bytesOf(out);
        },
        py::arg("drawing"), py::arg("label"), py::arg("width"), py::arg("height"), "LazyBrush area of a label: width×height bytes, 255 inside");

    m.def(
        "inbetween",
        [](const StrokeGraph& a, const StrokeGraph& b, int count, double seedRadius) {
            if (count < 0) throw Error("inbetween: count must be ≥ 0");
            std::vector<StrokeGraph> out;
            py::gil_scoped_release release;
            MatchParams mp;
            mp.seedRadius = seedRadius;
            InbetweenSession s(a, b, mp);
            for (int k = 1; k <= count; ++k) out.push_back(s.frame(static_cast<double>(k) / (count + 1)));
            return out;
        },
        py::arg("key_a"), py::arg("key_b"), py::arg("count"), py::arg("seed_radius") = 0.25,
        "BetweenIT (seed ch. 6): `count` evenly timed inbetweens; seed_radius: how far (share of the diagonal) a stroke may move");

    m.def(
        "inbetween_textured",
        [](const py::bytes& pixelsA, const py::bytes& pixelsB, int width, int height, const StrokeGraph& a, const StrokeGraph& b, int count,
           double seedRadius) {
            if (count < 0) throw Error("inbetween_textured: count must be ≥ 0");
            const cv::Mat imageA = bgraOf(pixelsA, width, height), imageB = bgraOf(pixelsB, width, height);
            std::vector<cv::Mat> frames;
            {
                py::gil_scoped_release release;
                MatchParams mp;
                mp.seedRadius = seedRadius;
                const InbetweenSession s(a, b, mp);
                // The keys' pixels as splats on the session's keys (seed 3.4.1), as `inbetween DOC.kra` does.
                const HybridDrawing ha = buildHybrid(imageA, s.key(Key::A)), hb = buildHybrid(imageB, s.key(Key::B));
                for (int k = 1; k <= count; ++k) frames.push_back(texturedLayerFrame(s, ha, hb, static_cast<double>(k) / (count + 1)));
            }
            std::vector<py::bytes> out;
            for (const cv::Mat& f : frames) out.push_back(bytesOf(f));
            return out;
        },
        py::arg("pixels_a"), py::arg("pixels_b"), py::arg("width"), py::arg("height"), py::arg("key_a"), py::arg("key_b"), py::arg("count"),
        py::arg("seed_radius") = 0.25,
        "BetweenIT inbetweens of two painted keys (BGRA bytes and their vectorized graphs) drawn with the keys' own pixels: "
        "`count` BGRA frames, each key's splats carried along the inbetween strokes and cross-faded");

    m.def(
        "add_animated_layer",
        [](const std::string& source, const std::string& output, const std::string& name, const std::map<int, py::bytes>& frames) {
            if (frames.empty()) throw Error("add_animated_layer: no frames");
            KraDocument doc = KraDocument::read(source);
            std::map<int, cv::Mat> images;
            for (const auto& [t, data] : frames) images[t] = bgraOf(data, doc.width(), doc.height());
            py::gil_scoped_release release;
            doc.addAnimatedPaintLayer(name, images);
            doc.write(output);
        },
        py::arg("source"), py::arg("output"), py::arg("name"), py::arg("frames"),
        "a copy of the .kra `source` with a new animated paint layer on top: one keyframe per {time: BGRA bytes}, written to `output`");

    m.def(
        "denoise",
        [](const std::vector<StrokeGraph>& frames, double level, int window, const py::object& progress) {
            if (frames.size() < 2) throw Error("denoise: needs at least 2 frames");
            NoiseParams p;
            p.window = window;
            const ProgressFn fn = progressOf(progress);
            py::gil_scoped_release release;
            const std::vector<StrokeGraph> clean = noiseFree(frames, p, fn);
            return reduceNoise(frames, clean, std::vector<double>(frames.size(), level), p.registration, fn);
        },
        py::arg("frames"), py::arg("level") = 1.0, py::arg("window") = 7, py::arg("progress") = py::none(),
        "temporal noise control (seed ch. 7): frames at noise-reduction level 0..1");
    m.def(
        "denoise_textured",
        [](const std::vector<py::bytes>& pixels, int width, int height, const std::vector<StrokeGraph>& frames, double level, int window,
           const py::object& progress) {
            if (frames.size() < 2) throw Error("denoise_textured: needs at least 2 frames");
            if (pixels.size() != frames.size()) throw Error("denoise_textured: one picture per frame");
            std::vector<cv::Mat> images;
            for (const py::bytes& p : pixels) images.push_back(bgraOf(p, width, height));
            NoiseParams p;
            p.window = window;
            const ProgressFn fn = progressOf(progress);
            std::vector<cv::Mat> made;
            {
                py::gil_scoped_release release;
                LevelParams lp;
                const std::vector<StrokeGraph> clean = noiseFree(frames, p, fn, &lp.jitter);
                lp.registration = p.registration;
                LevelReport report;
                const std::vector<StrokeGraph> out = reduceNoise(frames, clean, std::vector<double>(frames.size(), level), lp, &report);
                // Each frame's own pixels along its denoised strokes (seed 3.4.1), as `denoise DOC.kra` does.
                for (size_t k = 0; k < frames.size(); ++k)
                    made.push_back(denoisedFrameTextured(images[k], frames[k], clean[k], out[k], report.levelUsed[k], lp));
            }
            std::vector<py::bytes> result;
            for (const cv::Mat& f : made) result.push_back(bytesOf(f));
            return result;
        },
        py::arg("pixels"), py::arg("width"), py::arg("height"), py::arg("frames"), py::arg("level") = 1.0, py::arg("window") = 7,
        py::arg("progress") = py::none(),
        "temporal noise control (seed ch. 7) of painted frames (BGRA bytes and their vectorized graphs), each frame drawn with its own "
        "pixels carried along its denoised strokes: BGRA frames");
    bindSession(m);  // toonalgo.Session: guides, edits, breakdown, timing
}
