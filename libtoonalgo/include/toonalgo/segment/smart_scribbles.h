// toonalgo/segment/smart_scribbles.h — scribble-guided stroke segmentation (seed chapter 5).
//
// Precompute/solve split (libigl style): the constructor cuts the drawing into segments and builds the
// sparse smoothness graph and its max-flow structure once (the expensive part); scribbles are then added
// or removed, each one's affinities computed once, and solve() runs the N−1 successive binary max-flow
// cuts (5.3.2) on that structure, setting only terminal capacities, so a re-solve after one more scribble
// is cheap (20,000 segments: ~36 ms CPU, bench_segment speed).
//
// Energy (eq. 5.1): E(φ) = Σ V_ij(φ_i, φ_j) + λ Σ D_i(φ_i), with
//   V_ij = Π_g δ(g(i, j), σ_g) over prox, dir, curv, time when φ_i ≠ φ_j   (eq. 5.2, δ = exp(−g²/σ²), 5.3)
//   D_i(l) = 1 − max_{r ∈ R(l)} A(i, r), A = δ'(prox)·δ(dir)·δ(curv_oriented)  (eq. 5.4, 5.5)
//   δ'(prox) = exp(−prox²/σ_prox²) / σ_prox (locality control, eq. 5.6), A(i, b) = B (background).
// ScribbleParams::seed() is that energy literally; the default normalises it (see ScribbleParams) and adds
// containment ties (stroke_groups.h): C_x·[φ_x ≠ φ_outline] from each inner stroke x to three points of every stroke of
// every pass of the outline it lies in, each outline stroke held together by the weight of its ties, and a scribble's
// affinity on another part's inner strokes × scribbleFocus (manuals/segmentation.md, fifth session).
#pragma once

#include "toonalgo/core/progress.h"
#include "toonalgo/core/stroke_graph.h"
#include "toonalgo/segment/binary_cut.h"
#include "toonalgo/segment/segments.h"

#include <map>
#include <memory>
#include <string>
#include <vector>

namespace toonalgo {

enum class Locality {
    Global,  // σ_prox data = sigmaProxGlobal (default)
    Local,   // σ_prox data = sigmaProxLocal (the binary toggle of the seed's study)
    Speed,   // σ_prox data = W = β·L/(T − α) from the scribble's timing (eq. 5.7), clamped to [local, global]
};

// The energy's parameters. Pixel values are for a 1200 px artboard and are scaled by artboard size / 1200.
// The default is the calibrated energy (ScribbleParams::calibrated(), manuals/segmentation.md); the
// literal Table 5.1 energy is ScribbleParams::seed() (`--preset seed`).
struct ScribbleParams {
    double lambda = 4.0;
    double sigmaProxSmooth = 100.0;  // px
    double sigmaDirSmooth = 0.5;
    double sigmaTimeSmooth = 1000.0;  // ms
    double sigmaCurvSmooth = 0.1;
    double sigmaProxLocal = 10.0;   // px: lower end of σ_prox data
    double sigmaProxGlobal = 90.0;  // px: upper end of σ_prox data
    double sigmaDirData = 0.1;
    double sigmaCurvData = 0.25;
    double background = 1e-4;  // B
    bool useTime = true;       // false drops the time term (seed Fig. 5.16)
    double segmentLength = 5.0;  // px
    int curvatureWindow = 2;
    double speedAlpha = 50.0;  // ms (eq. 5.7)
    double speedBeta = 30.0;   // ms: a scribble drawn at 3 px/ms gets W = 90 px, at 0.33 px/ms W = 10 px
    int maxNeighbours = 24;    // sparse neighbourhood: at most this many nearest other segments …
    double minWeight = 1e-4;   // … whose smoothness weight is at least this
    double referenceArtboard = 1200.0;

    // Normalisation (not in the seed; 0/false is the literal energy):
    bool normalised = false;  // V_ij / √(W_i·W_j) with W_i = Σ_j V_ij (each segment's smoothness sums to ~1
                              // whatever the density), and eq. 5.6 scaled by σ_global so a global scribble's
                              // affinity peaks at 1 (a local one at σ_global/σ_local, keeping eq. 5.6's ratio)
    double timeFloor = 0;     // V's time factor is τ + (1 − τ)·δ(time): time weakens ties, never cuts them
                              // (a part drawn at two far-apart moments, seed 5.5)
    bool alwaysBackground = true;  // the background label B competes everywhere (seed); false: only when a
                                   // scribble asks for locality (local, or speed slower than global)
    double sigmaTimeData = 0;  // ms; > 0: each scribble segment takes the time of its best-matching stroke
                               // segment, and its affinity falls off with δ(time − that time, σ) (0: off)
    bool drawingOrderTies = false;  // the end of each stroke tied to the start of the next one drawn (δ prox · δ time)
    double sigmaOrderTie = 0;  // px: the pen's travel's σ in the drawing-order tie (0: σ_prox smooth)
    int strokeWindow = 0;      // > 0: each stroke is also tied to the next strokeWindow strokes drawn, with weight
    double windowWeight = 1;   // windowWeight·δ(pause, σ_time smooth)·δ(|centroid_a − centroid_b|, sigmaCentroid):
    double sigmaCentroid = 150;  // px; strokes drawn one after the other around the same place are one part
    double sigmaWindowTime = 0;  // ms: the pause's σ in the window ties (0: σ_time smooth)
    bool scribbleOffset = false;  // proximity to a scribble counts from its median distance to the nearest stroke
    int scribbleDirectionWindow = 0;  // > 0: a scribble segment's direction is its chord over ± this many segments
    double coverageFull = 0;   // > 0: a scribble's affinity on a stroke scaled by min(1, covered share / this),
                               // the covered share = Σ len·A/peak over the stroke's segments / its length (0: off)
    int expansionCycles = 0;   // > 0: α-expansion (Boykov–Veksler–Zabih) for at most this many cycles over the
                               // labels instead of the seed's successive binary cuts (5.3.2, 0)
    double containWeight = 0;  // > 0: every stroke of a chain lying inside a closed outline (stroke_groups.h) is tied to
                               // that outline with containWeight × its segment count × the share inside (0: off)
    double containApart = 1;   // V_ij × this between inner strokes of different outlines (1: off): two parts' hatching
                               // blocks side by side stay apart however alike their lines are
    double chainGap = 12;      // px: pen chains (stroke_groups.h): a stroke continuing the previous one starts this close
    double closeGap = 20;      // px: a pen chain is closed when its end comes back this close to its first quarter
    double containShare = 0.6; // a chain lies inside an outline when at least this share of its samples do
    double scribbleFocus = 1;  // a scribble's affinity on the inner strokes of a part other than the one it was drawn
                               // over (the outline unit most of its segments match best) × this (1: off)
    bool preferEmpty = true;   // a chain of another session (a part finished later) goes back to an enclosing outline
                               // left empty in its own session before the nearest other one (stroke_groups.h)
    double passGap = 10;       // px: an outline drawn on average this close over the previous one is another pass of it
    double sessionJump = 3000; // ms: the shortest pause that starts a new drawing session (and ≥ 6 × the median pause)
    double fallback = 0;       // affinity floor f·σ_g/(σ_g + d) to each label's nearest scribble (d px):
                               // strokes no scribble reaches take the label of the nearest one

    // The literal Table 5.1 energy of the seed, and the calibrated default (manuals/segmentation.md).
    static ScribbleParams seed();
    static ScribbleParams calibrated();
    // "seed" or "calibrated"; throws Error otherwise.
    static ScribbleParams preset(const std::string& name);

    // Sets one parameter by name ("lambda", "sigma_prox_smooth", …); throws Error for unknown names.
    void set(const std::string& name, double value);
    static std::vector<std::string> names();
};

struct Labeling {
    std::vector<std::string> labels;  // index 0 is the background label ""
    std::vector<int> segmentLabel;    // per drawing segment
    std::vector<int> strokeLabel;     // per stroke: the label of the majority of its arc length
    double energy = 0;                // E(φ) of the result
    std::vector<std::vector<double>> affinity;  // A[label][segment] the cut used (E of any labelling: pottsEnergy)
    bool backgroundActive = false;    // whether the background label took part in the cut
};

class SmartScribbles {
public:
    // artboard: the size the pixel parameters refer to (0: the drawing's longer canvas side).
    SmartScribbles(const StrokeGraph& drawing, ScribbleParams params = ScribbleParams::calibrated(), const ProgressFn& progress = {},
                   double artboard = 0);
    ~SmartScribbles();
    SmartScribbles(SmartScribbles&&) noexcept;

    // Adds a scribble stroke with a label; returns its handle. Its affinities are computed now.
    int addScribble(const Stroke& scribble, const std::string& label, Locality locality = Locality::Global);
    void removeScribble(int handle);
    // Adds every stroke of a scribble drawing: label = stroke label, else its colour; the stroke property
    // "locality" ("local", "global", "speed") overrides `locality`.
    void addScribbles(const StrokeGraph& scribbles, Locality locality = Locality::Global);
    void clearScribbles();

    Labeling solve() const;

    const std::vector<Segment>& segments() const;
    size_t neighbourPairs() const;
    const std::vector<CutEdge>& edges() const;  // the smoothness graph's weighted pairs (segment indices)
    const ScribbleParams& params() const;  // as scaled to the artboard

    // The σ_prox data a scribble gets (eq. 5.7 for Locality::Speed).
    double localitySigma(const Stroke& scribble, Locality locality) const;

private:
    struct Impl;
    std::unique_ptr<Impl> d_;
};

// Writes the labels into the drawing: each stroke gets its majority label (strokes left to the
// background keep label ""). With `split`, strokes are instead split where the segment label changes.
void applyLabels(StrokeGraph& drawing, const SmartScribbles& solver, const Labeling& labeling, bool split);

}  // namespace toonalgo
