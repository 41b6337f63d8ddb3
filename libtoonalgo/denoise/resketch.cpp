#include "toonalgo/denoise/resketch.h"

#include "toonalgo/core/arc_length.h"
#include "toonalgo/core/build_nodes.h"
#include "toonalgo/core/resample.h"

#include <algorithm>
#include <random>

namespace toonalgo {
namespace {

// The clean drawing's lines, each as an open polyline; a closed line repeats its first vertex at the
// end (a sketch has no loops). With mergeChance a line is joined to the next one starting at its end.
std::vector<std::pair<Stroke, bool>> lines(const StrokeGraph& clean, double mergeChance, std::mt19937& rng)
{
    std::vector<std::pair<Stroke, bool>> out;  // the line, and whether it was a closed outline
    std::uniform_real_distribution<double> coin(0, 1);
    for (const Stroke& s : clean.strokes()) {
        Stroke line = s;
        line.time.clear();
        line.pressure.clear();
        const bool closed = line.closed;
        if (closed) {
            line.points.push_back(line.points.front());
            line.width.push_back(line.width.front());
            line.closed = false;
        }
        if (!out.empty() && !closed && !out.back().second && mergeChance > 0 &&
            (out.back().first.points.back() - line.points.front()).norm() < 2.0 && coin(rng) < mergeChance) {
            Stroke& prev = out.back().first;
            prev.points.insert(prev.points.end(), line.points.begin() + 1, line.points.end());
            prev.width.insert(prev.width.end(), line.width.begin() + 1, line.width.end());
            continue;
        }
        out.emplace_back(std::move(line), closed);
    }
    return out;
}

}  // namespace

StrokeGraph resketch(const StrokeGraph& clean, const ResketchParams& p)
{
    std::mt19937 rng(p.seed);
    std::normal_distribution<double> offset(0, p.offset), jitter(0, p.jitter);
    std::uniform_real_distribution<double> unit(0, 1);
    auto between = [&](int lo, int hi) { return hi > lo ? std::uniform_int_distribution<int>(lo, hi)(rng) : lo; };
    std::vector<Stroke> out;
    double clock = 0;  // ms
    for (const auto& [line, closed] : lines(clean, p.mergeChance, rng)) {
        const Stroke r = resampleSpacing(line, p.spacing);
        const int n = r.size();
        const int passes = between(p.passes, p.maxPasses);
        for (int pass = 0; pass < passes; ++pass) {
            // A closed line's pass may start anywhere on the loop: rotate the samples (the last repeats the first).
            std::vector<int> order(n);
            const int start = closed && p.loopPhase ? between(0, n - 2) : 0;
            for (int i = 0; i < n; ++i) order[i] = closed ? (start + i) % (n - 1) : i;
            const int pieces = std::max(1, std::min(between(p.piecesPerStroke, p.maxPieces), n / 3));
            std::vector<int> cuts{0};
            for (int k = 1; k < pieces; ++k) {
                const double shift = p.randomCuts ? 0.8 * (unit(rng) - 0.5) : 0.0;
                cuts.push_back(std::clamp(static_cast<int>((k + shift) * n / pieces), cuts.back() + 1, n - 1));
            }
            cuts.push_back(n);
            for (int k = 0; k < pieces; ++k) {
                const int pad = static_cast<int>(p.overlap * n / pieces);
                const int a = std::max(0, cuts[k] - pad), b = std::min(n, cuts[k + 1] + pad + 1);
                if (b - a < 2) continue;
                Stroke piece;
                const Vec2 shift(offset(rng), offset(rng));
                for (int i = a; i < b; ++i) {
                    piece.points.push_back(r.points[order[i]] + shift + Vec2(jitter(rng), jitter(rng)));
                    piece.width.push_back(r.width[order[i]]);
                    if (p.msPerPx > 0) {
                        if (i > a) clock += p.msPerPx * (piece.points[piece.points.size() - 1] - piece.points[piece.points.size() - 2]).norm();
                        piece.time.push_back(clock);
                    }
                }
                clock += 150;  // the pen lifts between strokes
                piece.color = line.color;
                piece.label = line.label;
                out.push_back(std::move(piece));
            }
        }
    }
    return graphFromStrokes(std::move(out), clean.canvasWidth, clean.canvasHeight, 1e-9);
}

ResketchParams roughResketch(unsigned seed)
{
    ResketchParams p;
    p.seed = seed;
    p.passes = 2;
    p.maxPasses = 3;
    p.piecesPerStroke = 1;
    p.maxPieces = 3;
    p.randomCuts = true;
    p.loopPhase = true;
    p.mergeChance = 0.3;
    p.msPerPx = 4;
    return p;
}

}  // namespace toonalgo
