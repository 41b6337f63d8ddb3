// toonalgo.Session: an inbetweening session with the artist's tools (seed 6.4) for Python — guide
// strokes by mode, the edits format of toonalgo/io/inbetween_edits.h (the one the CLI reads), breakdown
// and timing — so the Krita plugin and scripts drive the same operations as `toonalgo inbetween`.
// Points are [(x, y), …] in the keys' px; keys are "a" or "b"; stroke and node ids are the keys' ids.
#include "session_bindings.h"

#include "toonalgo/core/error.h"
#include "toonalgo/inbetween/guide_strokes.h"
#include "toonalgo/inbetween/session.h"
#include "toonalgo/io/inbetween_edits.h"
#include "toonalgo/render/render.h"

#include <opencv2/core.hpp>

#include <pybind11/stl.h>

#include <algorithm>
#include <atomic>
#include <thread>

namespace py = pybind11;

namespace toonalgo {
namespace {

using Points = std::vector<std::pair<double, double>>;

Polyline polylineOf(const Points& pts)
{
    Polyline out;
    for (const auto& [x, y] : pts) out.emplace_back(x, y);
    return out;
}

Key keyOf(const std::string& k)
{
    if (k == "a" || k == "A") return Key::A;
    if (k == "b" || k == "B") return Key::B;
    throw Error("key must be \"a\" or \"b\", got '" + k + "'");
}

// JSON across the boundary through Python's own json module: plain dicts and lists on the Python side.
py::object toPython(const nlohmann::ordered_json& j) { return py::module_::import("json").attr("loads")(j.dump()); }
nlohmann::json fromPython(const py::object& o) { return nlohmann::json::parse(py::str(py::module_::import("json").attr("dumps")(o)).cast<std::string>()); }

Ease easeOf(const std::string& name)
{
    if (name == "linear") return Ease::Linear;
    if (name == "in") return Ease::In;
    if (name == "out") return Ease::Out;
    if (name == "inout") return Ease::InOut;
    throw Error("ease must be linear, in, out or inout, got '" + name + "'");
}

}  // namespace

void bindSession(py::module_& m)
{
    py::class_<InbetweenSession>(m, "Session", "BetweenIT between two keys, with the artist's tools (seed 6.4)")
        .def(py::init([](const StrokeGraph& a, const StrokeGraph& b, double seedRadius) {
                 MatchParams mp;
                 mp.seedRadius = seedRadius;
                 py::gil_scoped_release release;
                 return std::make_unique<InbetweenSession>(a, b, mp);
             }),
             py::arg("key_a"), py::arg("key_b"), py::arg("seed_radius") = 0.25)
        .def(
            "apply_guide",
            [](InbetweenSession& s, const std::string& mode, const Points& points, double radius) {
                GuideParams p;
                p.radius = radius;
                return toPython(guideResultJson(applyGuide(s, guideModeFromName(mode), polylineOf(points), p)));
            },
            py::arg("mode"), py::arg("points"), py::arg("radius") = GuideParams{}.radius,
            "a guide stroke by mode (correspondence, salient, trajectory, occlusion): {'op', 'applied', 'detail', …, 'edit'}")
        .def(
            "apply_edits", [](InbetweenSession& s, const py::object& edits, const std::string& base, int interval) {
                return toPython(applyEdits(s, fromPython(edits), base, interval));
            },
            py::arg("edits"), py::arg("base") = "", py::arg("interval") = 0,
            "a list of edits (the --edits format, manuals/inbetweening.md) for this interval: one result dict each")
        .def("auto_match", &InbetweenSession::autoMatch)
        .def("add_seed", &InbetweenSession::addSeed, py::arg("a"), py::arg("b"))
        .def(
            "unmatch_along", [](InbetweenSession& s, const std::string& k, const Points& g, double r) { return s.unmatchAlong(keyOf(k), polylineOf(g), r); },
            py::arg("key"), py::arg("points"), py::arg("radius") = 4.0)
        .def(
            "split_along", [](InbetweenSession& s, const Points& g, double r) { return s.splitAlong(polylineOf(g), r); }, py::arg("points"),
            py::arg("radius") = 6.0)
        .def(
            "merge_along", [](InbetweenSession& s, const std::string& k, const Points& g, double r) { return s.mergeAlong(keyOf(k), polylineOf(g), r); },
            py::arg("key"), py::arg("points"), py::arg("radius") = 6.0)
        .def(
            "redraw_trajectory", [](InbetweenSession& s, const Points& g, double r) { return s.redrawTrajectory(polylineOf(g), r); }, py::arg("points"),
            py::arg("radius") = 6.0)
        .def(
            "extend_occluded", [](InbetweenSession& s, const std::string& k, const Points& g, double r) { return s.extendOccluded(keyOf(k), polylineOf(g), r); },
            py::arg("key"), py::arg("points"), py::arg("radius") = 6.0)
        .def(
            "set_piece_visible", [](InbetweenSession& s, const std::string& k, int stroke, int piece, bool visible) { s.setPieceVisible(keyOf(k), stroke, piece, visible); },
            py::arg("key"), py::arg("stroke"), py::arg("piece"), py::arg("visible"))
        .def("add_breakdown", &InbetweenSession::addBreakdown, py::arg("drawing"), py::arg("t"), "a drawn key at t in (0, 1) for the strokes it contains")
        .def("set_timing", &InbetweenSession::setTiming, py::arg("t"))
        .def_property_readonly("timing", &InbetweenSession::timing)
        .def(
            "frame", [](const InbetweenSession& s, double t) {
                py::gil_scoped_release release;
                return s.frame(t);
            },
            py::arg("t"))
        .def(
            "render_frames",
            [](const InbetweenSession& s, const std::vector<double>& ts, int width, int height) {
                if (width <= 0 || height <= 0) throw Error("render_frames: width and height must be positive");
                // The frames at ts rendered on both cores (frame() is read-only), as Graph.render does.
                std::vector<cv::Mat> out(ts.size());
                {
                    py::gil_scoped_release release;
                    std::atomic<size_t> next{0};
                    auto work = [&] {
                        RenderOptions o;
                        o.background = {0, 0, 0, 0};
                        o.colorMode = ColorMode::StrokeColor;
                        o.ink = {0, 0, 0, 1};
                        for (size_t i; (i = next++) < ts.size();) {
                            StrokeGraph f = s.frame(ts[i]);
                            f.canvasWidth = width;
                            f.canvasHeight = height;
                            out[i] = renderGraph(f, o).toBgra8();
                        }
                    };
                    std::thread helper(work);
                    work();
                    helper.join();
                }
                std::vector<py::bytes> bytes;
                for (const cv::Mat& m : out) bytes.emplace_back(reinterpret_cast<const char*>(m.data), m.total() * m.elemSize());
                return bytes;
            },
            py::arg("t"), py::arg("width"), py::arg("height"), "the frames at these t values as BGRA bytes (transparent paper), on two threads")
        .def("frames", [](const InbetweenSession& s) {
            py::gil_scoped_release release;
            return s.frames();
        })
        .def_property_readonly("key_a", [](const InbetweenSession& s) { return s.key(Key::A); })
        .def_property_readonly("key_b", [](const InbetweenSession& s) { return s.key(Key::B); })
        .def(
            "matching", [](const InbetweenSession& s) {
                std::vector<std::tuple<int, int, bool>> out;
                for (const StrokeMatch& p : s.matching().pairs) out.emplace_back(s.key(Key::A).stroke(p.a).id, s.key(Key::B).stroke(p.b).id, p.reversed);
                return out;
            },
            "[(stroke id in A, stroke id in B, reversed)]")
        .def(
            "unmatched", [](const InbetweenSession& s) {
                const Matching m = s.matching();
                std::vector<int> a, b;
                for (int i : m.unmatchedA) a.push_back(s.key(Key::A).stroke(i).id);
                for (int i : m.unmatchedB) b.push_back(s.key(Key::B).stroke(i).id);
                return std::make_pair(a, b);
            },
            "(stroke ids of A, stroke ids of B) without a partner")
        .def(
            "node_path", [](const InbetweenSession& s, int nodeId, int samples) {
                const int n = s.key(Key::A).findNode(nodeId);
                if (n < 0) throw Error("node_path: no node " + std::to_string(nodeId) + " in key A");
                Points out;
                for (int k = 0; k <= std::max(1, samples); ++k) {
                    const Vec2 p = s.model().nodeAt(n, static_cast<double>(k) / std::max(1, samples));
                    out.emplace_back(p.x(), p.y());
                }
                return out;
            },
            py::arg("node"), py::arg("samples") = 32, "key A's node at t = 0 … 1: its trajectory");
    m.def("ease", [](double t, const std::string& mode) { return applyEase(t, easeOf(mode)); }, py::arg("t"), py::arg("mode"),
          "a t value eased: linear, in, out or inout (the CLI's --ease)");
}

}  // namespace toonalgo
