// Smart Scribbles parameters: names for --param, the literal seed energy and the calibrated default.
#include "toonalgo/core/error.h"
#include "toonalgo/segment/smart_scribbles.h"

#include <cmath>
#include <map>

namespace toonalgo {

ScribbleParams ScribbleParams::seed() { return ScribbleParams{}; }  // Table 5.1, eq. 5.1–5.6 as written

ScribbleParams ScribbleParams::calibrated()
{
    // Fitted on the dev half of bench_segment's families (bench_segment sweep; manuals/segmentation.md).
    ScribbleParams p;
    p.normalised = true;
    p.alwaysBackground = false;
    p.drawingOrderTies = true;
    p.fallback = 1e-6;
    p.lambda = 0.075;
    p.sigmaProxSmooth = 400;
    p.sigmaDirSmooth = 0.707;
    p.sigmaTimeSmooth = 1414;
    p.sigmaCurvSmooth = 0.4;
    p.sigmaProxGlobal = 20;
    p.sigmaDirData = 0.05;
    p.sigmaCurvData = 0.0625;
    p.timeFloor = 0;
    // B: 1e-4 … 1e-3 let a local scribble spread over the parallel strokes beside it (Fig. 5.3, the locality
    // tests); 0.05 keeps it local. A local scribble drawn beside its strokes reaches them through its offset.
    p.background = 0.05;
    p.scribbleOffset = true;
    // Stroke window ties (dev half, 1024 + 2048 px: simple 0.967 → 0.983, partial 0.969 → 1.000, several
    // 0.851 → 0.882; StrokeStrip within 0.01 of no window). Weight 3 or σ 150 px gain clutter but lose 0.02–0.06
    // on StrokeStrip's real sketches.
    p.strokeWindow = 4;
    p.windowWeight = 1;
    p.sigmaCentroid = 80;
    // Rough scribbles' directions over ±2 segments (dev half, 1024 + 2048 px: partial 0.964 → 1.000).
    p.scribbleDirectionWindow = 2;
    // Containment (issue 13, fourth session; stroke_groups.h): an inner chain is tied to the outline it lies in.
    // Dev half, 6 drawings a family and size: clutter 0.582 → 0.797, several 0.900 → 0.947, two-moments
    // 0.604 → 0.784, simple 0.988 → 1.000 (the hatching drawn last no longer follows the next part); the weight
    // saturates (0.1 … 1 measure the same), pen chains joined over 20 px gaps (12: fewer outlines closed at 512 px).
    p.containWeight = 0.1;
    p.chainGap = 20;
    // Smoothness × 0.05 between inner strokes of different outlines (dev half: several 0.947 → 0.956, two-moments
    // 0.784 → 0.824 — two parts' hatching blocks side by side, alike in direction, no longer merge; 0.3: 0.806).
    p.containApart = 0.05;
    // Fifth session (issue 13): a scribble's affinity on another part's inner strokes × 0.1 (dev half, with the ties to
    // every pass: clutter 0.961 → 0.997, several 0.964 → 0.986; 0.3: 0.997 / 0.975; 0: as 0.1).
    p.scribbleFocus = 0.1;
    // Not in the default (issue 13, third session; manuals/segmentation.md): coverage_full 0.15 and
    // sigma_order_tie 250 gain dev clutter (0.600 → 0.625) but on the held-out half put simple at 2048 px
    // below the nearest scribble (0.973 vs 1.000) and waiter's legs at 1024 px to 0.959; α-expansion
    // (expansion_cycles) measures the same as the successive cuts here.
    return p;
}

ScribbleParams ScribbleParams::preset(const std::string& name)
{
    if (name == "seed") return seed();
    if (name == "calibrated") return calibrated();
    throw Error("unknown segmentation preset '" + name + "' (seed or calibrated)");
}

void ScribbleParams::set(const std::string& name, double v)
{
    std::map<std::string, double*> table = {
        {"lambda", &lambda}, {"sigma_prox_smooth", &sigmaProxSmooth}, {"sigma_dir_smooth", &sigmaDirSmooth},
        {"sigma_time_smooth", &sigmaTimeSmooth}, {"sigma_curv_smooth", &sigmaCurvSmooth},
        {"sigma_prox_local", &sigmaProxLocal}, {"sigma_prox_global", &sigmaProxGlobal},
        {"sigma_dir_data", &sigmaDirData}, {"sigma_curv_data", &sigmaCurvData}, {"background", &background},
        {"segment_length", &segmentLength}, {"speed_alpha", &speedAlpha}, {"speed_beta", &speedBeta},
        {"min_weight", &minWeight}, {"reference_artboard", &referenceArtboard}, {"time_floor", &timeFloor},
        {"fallback", &fallback}, {"sigma_time_data", &sigmaTimeData}, {"window_weight", &windowWeight},
        {"sigma_centroid", &sigmaCentroid}, {"coverage_full", &coverageFull}, {"sigma_order_tie", &sigmaOrderTie}, {"sigma_window_time", &sigmaWindowTime},
        {"contain_weight", &containWeight}, {"chain_gap", &chainGap}, {"close_gap", &closeGap}, {"session_jump", &sessionJump}, {"contain_share", &containShare}, {"contain_apart", &containApart}, {"pass_gap", &passGap}, {"scribble_focus", &scribbleFocus},
    };
    if (!(v >= 0) || !std::isfinite(v)) throw Error("segmentation parameter '" + name + "' must be a non-negative number");
    if (name == "max_neighbours") { maxNeighbours = static_cast<int>(v); }
    else if (name == "stroke_window") { strokeWindow = static_cast<int>(v); }
    else if (name == "scribble_offset") { scribbleOffset = v != 0; }
    else if (name == "expansion_cycles") { expansionCycles = static_cast<int>(v); }
    else if (name == "scribble_direction_window") { scribbleDirectionWindow = static_cast<int>(v); }
    else if (name == "curvature_window") { curvatureWindow = static_cast<int>(v); }
    else if (name == "use_time") { useTime = v != 0; }
    else if (name == "normalised") { normalised = v != 0; }
    else if (name == "always_background") { alwaysBackground = v != 0; }
    else if (name == "drawing_order_ties") { drawingOrderTies = v != 0; }
    else if (name == "prefer_empty") { preferEmpty = v != 0; }
    else {
        auto it = table.find(name);
        if (it == table.end()) throw Error("unknown segmentation parameter '" + name + "'");
        if (name == "time_floor" && v > 1) throw Error("segmentation parameter 'time_floor' must be in [0, 1]");
        *it->second = v;
    }
}

std::vector<std::string> ScribbleParams::names()
{
    return {"lambda", "sigma_prox_smooth", "sigma_dir_smooth", "sigma_time_smooth", "sigma_curv_smooth", "sigma_prox_local",
            "sigma_prox_global", "sigma_dir_data", "sigma_curv_data", "background", "segment_length", "curvature_window",
            "speed_alpha", "speed_beta", "max_neighbours", "min_weight", "use_time", "reference_artboard", "normalised",
            "time_floor", "always_background", "drawing_order_ties", "fallback", "sigma_time_data", "stroke_window", "window_weight",
            "sigma_centroid", "sigma_window_time", "scribble_direction_window", "scribble_offset", "expansion_cycles", "coverage_full", "sigma_order_tie",
            "contain_weight", "chain_gap", "close_gap", "session_jump", "contain_share", "contain_apart", "pass_gap", "scribble_focus", "prefer_empty"};
}

}  // namespace toonalgo
