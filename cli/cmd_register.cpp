// toonalgo register — motion extraction alone (seed 7.3.3): the ARAP motion field between two frames.
#include "args.h"
#include "commands.h"
#include "stats.h"

#include "toonalgo/core/atomic_file.h"
#include "toonalgo/denoise/temporal_noise.h"
#include "toonalgo/io/graph_file.h"
#include "toonalgo/render/render.h"

#include <nlohmann/json.hpp>

namespace toonalgo::cli {

int runRegister(const Argv& argv)
{
    Args a("register", "F1 F2 -o MOTION.json [--preview OUT.png] [--pins PINS.json]",
           "As-rigid-as-possible registration of F1 onto F2 on distance fields, coarse to fine. Writes the motion field\n"
           "({\"format\": \"toonalgo-motion\", …}: a lattice of displacements, bilinear between control points).");
    a.positionals("F1 F2", 2, 2, "the two frames (.json, .svg, .scap)");
    a.option("-o,--output", "MOTION.json", "the motion field");
    a.option("--preview", "OUT.png", "F1 (red), F2 (green), F1 deformed (ink) and the deformed lattice (blue)");
    a.option("--pins", "PINS.json", "{\"pins\": [{\"from\": [x, y], \"to\": [x, y]}]}: points held where the user put them");
    a.option("--stats", "FILE", "write counts and stage timings as JSON");
    if (!a.parse(argv)) return 0;
    refuseOverwrite(a.required("--output"), a.inputs());
    Stats stats("register");
    stats.stage("read");
    const StrokeGraph f1 = loadGraph(a.inputs()[0]), f2 = loadGraph(a.inputs()[1]);
    std::vector<Pin> pins;
    if (a.has("--pins"))
        for (const auto& [frame, list] : readPins(a.get("--pins"))) pins.insert(pins.end(), list.begin(), list.end());
    stats.stage("register");
    const MotionField m = registerFrames(f1, f2, RegistrationParams{}, pins);
    stats.count("control_points", static_cast<double>(m.cols * m.rows));
    stats.stage("write");
    nlohmann::ordered_json j;
    j["format"] = "toonalgo-motion";
    j["version"] = 1;
    j["origin"] = {m.origin.x(), m.origin.y()};
    j["spacing"] = m.spacing;
    j["cols"] = m.cols;
    j["rows"] = m.rows;
    nlohmann::ordered_json disp = nlohmann::ordered_json::array(), active = nlohmann::ordered_json::array();
    for (size_t k = 0; k < m.displacement.size(); ++k) {
        disp.push_back({m.displacement[k].x(), m.displacement[k].y()});
        active.push_back(m.active[k] ? 1 : 0);
    }
    j["displacement"] = disp;
    j["active"] = active;
    writeFileAtomically(a.get("--output"), j.dump() + "\n");
    if (a.has("--preview")) {
        stats.stage("preview");
        RenderOptions opt;
        opt.scale = std::max(1.0, 700.0 / std::max({f1.canvasWidth, f1.canvasHeight, 1.0}));
        Raster r(outputSize(f1, opt.scale).width, outputSize(f1, opt.scale).height, {1, 1, 1, 1});
        const Rgba red{0.85, 0.2, 0.2, 0.4}, green{0.1, 0.55, 0.2, 0.4}, blue{0.2, 0.35, 0.9, 0.8};
        drawGraph(r, f1, opt, &red);
        drawGraph(r, f2, opt, &green);
        for (int jy = 0; jy < m.rows; ++jy)
            for (int ix = 0; ix < m.cols; ++ix) {
                const int k = jy * m.cols + ix;
                if (!m.active[k]) continue;
                const Vec2 p = (m.controlPoint(ix, jy) + m.displacement[k]) * opt.scale;
                for (auto [di, dj] : {std::pair{1, 0}, std::pair{0, 1}}) {
                    const int a2 = ix + di, b2 = jy + dj;
                    if (a2 >= m.cols || b2 >= m.rows || !m.active[b2 * m.cols + a2]) continue;
                    const Vec2 q = (m.controlPoint(a2, b2) + m.displacement[b2 * m.cols + a2]) * opt.scale;
                    r.drawStroke({p, q}, {0.6, 0.6}, false, blue);
                }
            }
        drawGraph(r, deformFrame(m, f1), opt);
        writePng(a.get("--preview"), r);
    }
    stats.write(a.get("--stats"));
    return 0;
}

}  // namespace toonalgo::cli
