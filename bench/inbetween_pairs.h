// bench/inbetween_pairs.h — key pairs whose true inbetweens are known by construction (a similarity of
// key A, strokes shuffled and every other one reversed), the error of ours and of the linear baseline
// against them, and the modes of bench_inbetween (each in its own file). All px.
#pragma once

#include "toonalgo/core/stroke_graph.h"

#include <complex>
#include <filesystem>
#include <functional>
#include <random>
#include <string>
#include <vector>

namespace toonalgo::bench {

using C = std::complex<double>;

// The .svg files of `dir`, sorted, at most `max`.
std::vector<std::filesystem::path> icons(const std::string& dir, int max);

// The spiral similarity p ↦ z·p + c (about its fixed point) at t.
Vec2 spiral(C z, C c, const Vec2& p, double t);

struct KeyPair {
    StrokeGraph a, b;
    C z, c;
    std::vector<int> order;  // b's stroke i comes from a's stroke order[i]
};


// Key B = key A rotated by `angle` (rad) and scaled about the canvas centre, then shifted (px); strokes
// shuffled, every other one reversed (closed ones too when reverseClosed: their start moves).
KeyPair makePairWith(const StrokeGraph& a, double angle, double scale, const Vec2& shift, std::mt19937& rng, bool reverseClosed = false);
// The same with a random rotation of minAngle–maxAngle degrees (either sense), scale 1 − 0.75·maxScale to
// 1 + maxScale and a shift of up to 3 % of the canvas.
KeyPair makePair(const StrokeGraph& a, std::mt19937& rng, double minAngle = 10, double maxAngle = 30, double maxScale = 0.2);

// Ours and the linear stroke-i-with-stroke-i baseline against a known inbetween `truth(p0, t)` of key A's
// points, for a key B whose strokes are key A's (moved) in the order `order`, every other one reversed.
struct Errors {
    double ours[3] = {0, 0, 0}, oursMax[3] = {0, 0, 0}, lin[3] = {0, 0, 0}, linMax[3] = {0, 0, 0};
    long n = 0, nl = 0;
    int strokes = 0, matched = 0, cases = 0;
    void print(const char* title) const;
};
void evaluate(const StrokeGraph& a, const StrokeGraph& b, const std::function<Vec2(int stroke, const Vec2&, double)>& truth, Errors& err);

// Key B from key A's strokes moved by `move`, shuffled, every other one reversed.
StrokeGraph shuffledKey(const StrokeGraph& a, const std::function<Vec2(int, const Vec2&)>& move, std::mt19937& rng);

// The modes (see bench_inbetween.cpp's usage).
int articulated(int cases);                           // inbetween_motions.cpp
int bending(const std::string& dir, int max);         // inbetween_motions.cpp
int similarity(const std::string& dir, int max);      // inbetween_motions.cpp
int hard(const std::string& iconDir, int perFamily, unsigned seed, bool plain);                    // inbetween_hard.cpp
int crowdedScenes(int scenes, unsigned seed, int repeats, const std::string& writeKeys);           // inbetween_hard.cpp

}  // namespace toonalgo::bench
