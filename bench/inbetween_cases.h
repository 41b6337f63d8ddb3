// bench/inbetween_cases.h — hard drawings for the matching of BetweenIT (issue 14), made on purpose:
// repeated identical strokes, symmetric drawings, duplicated groups, crowded scenes. All px, canvases of
// 512 px (crowded: 1024 px). Each generator draws a new variant per rng state.
#pragma once

#include "toonalgo/core/build_nodes.h"

#include <cmath>
#include <functional>
#include <random>
#include <string>
#include <vector>

namespace toonalgo::bench {

inline Stroke polyStroke(std::vector<Vec2> pts, bool closed = false, double width = 2.0)
{
    Stroke s;
    s.points = std::move(pts);
    s.closed = closed;
    s.fillAttributes(width);
    return s;
}

// A straight stroke with `pieces` collinear vertices (so that resampling has something to keep).
inline Stroke line(const Vec2& a, const Vec2& b, int pieces = 8)
{
    std::vector<Vec2> pts;
    for (int k = 0; k <= pieces; ++k) pts.push_back(a + (b - a) * (static_cast<double>(k) / pieces));
    return polyStroke(pts);
}

inline Stroke circle(const Vec2& c, double r, int n = 24, double phase = 0)
{
    std::vector<Vec2> pts;
    for (int k = 0; k < n; ++k) pts.push_back(c + r * Vec2(std::cos(phase + 2 * M_PI * k / n), std::sin(phase + 2 * M_PI * k / n)));
    return polyStroke(pts, true);
}

inline Stroke arc(const Vec2& c, double r, double a0, double a1, int n = 16)
{
    std::vector<Vec2> pts;
    for (int k = 0; k <= n; ++k) {
        const double a = a0 + (a1 - a0) * k / n;
        pts.push_back(c + r * Vec2(std::cos(a), std::sin(a)));
    }
    return polyStroke(pts);
}

inline StrokeGraph finish(std::vector<Stroke> strokes, double size = 512)
{
    for (size_t i = 0; i < strokes.size(); ++i) strokes[i].id = static_cast<int>(i);
    return graphFromStrokes(std::move(strokes), size, size, 1e-6 * size * std::sqrt(2.0), true);
}

// A board of parallel, equal bars (the 99 px case).
inline StrokeGraph bars(std::mt19937& rng)
{
    std::uniform_int_distribution<int> count(5, 14);
    std::uniform_real_distribution<double> len(120, 300), gap(14, 30);
    const int n = count(rng);
    const double L = len(rng), g = gap(rng);
    std::vector<Stroke> s;
    const double y0 = 256 - g * (n - 1) / 2;
    for (int i = 0; i < n; ++i) s.push_back(line(Vec2(256 - L / 2, y0 + g * i), Vec2(256 + L / 2, y0 + g * i)));
    return finish(s);
}

// A stacked bar chart: columns of boxes whose edges are strokes between grid corners (shared nodes).
inline StrokeGraph barChart(std::mt19937& rng)
{
    std::uniform_int_distribution<int> columns(3, 6), boxes(1, 4);
    const int nc = columns(rng);
    const double w = 40, gap = 20, h = 36, x0 = 256 - (nc * w + (nc - 1) * gap) / 2, base = 400;
    std::vector<Stroke> s;
    s.push_back(line(Vec2(x0 - 20, base), Vec2(x0 - 20, base - 300)));  // the axis
    for (int c = 0; c < nc; ++c) {
        const double x = x0 + c * (w + gap);
        const int nb = boxes(rng);
        for (int b = 0; b < nb; ++b) {
            const double y = base - b * h;
            s.push_back(line(Vec2(x, y), Vec2(x, y - h), 4));
            s.push_back(line(Vec2(x + w, y), Vec2(x + w, y - h), 4));
            s.push_back(line(Vec2(x, y - h), Vec2(x + w, y - h), 4));
            if (b == 0) s.push_back(line(Vec2(x, y), Vec2(x + w, y), 4));
        }
    }
    return finish(s);
}

// A grid of identical loops (circles or squares).
inline StrokeGraph loops(std::mt19937& rng)
{
    std::uniform_int_distribution<int> rows(2, 4), cols(2, 5);
    const int nr = rows(rng), nc = cols(rng);
    const bool squares = rng() % 2;
    std::vector<Stroke> s;
    for (int r = 0; r < nr; ++r)
        for (int c = 0; c < nc; ++c) {
            const Vec2 centre(256 + (c - (nc - 1) / 2.0) * 60, 256 + (r - (nr - 1) / 2.0) * 60);
            if (squares) {
                const double a = 18;
                s.push_back(polyStroke({centre + Vec2(-a, -a), centre + Vec2(a, -a), centre + Vec2(a, a), centre + Vec2(-a, a)}, true));
            } else {
                s.push_back(circle(centre, 20));
            }
        }
    return finish(s);
}

// Rotational symmetry: n identical petals (arcs) from one centre node, a ring around them, a stem.
inline StrokeGraph flower(std::mt19937& rng)
{
    std::uniform_int_distribution<int> petals(3, 8);
    const int n = petals(rng);
    const Vec2 c(256, 256);
    std::vector<Stroke> s;
    for (int k = 0; k < n; ++k) {
        const double a = 2 * M_PI * k / n;
        const Vec2 tip = c + 110 * Vec2(std::cos(a), std::sin(a));
        const Vec2 side = 30 * Vec2(-std::sin(a), std::cos(a));
        std::vector<Vec2> pts;  // from the centre to the tip, bulging to one side
        for (int j = 0; j <= 16; ++j) pts.push_back(c + (tip - c) * (j / 16.0) + side * std::sin(M_PI * j / 16.0));
        s.push_back(polyStroke(pts));
    }
    s.push_back(circle(c, 150, 48));
    // A stem: the petals alone are symmetric under turns of 2π/n, and a turn by more than half of that
    // is then the same drawing as the smaller turn back (the matching takes the smaller, tight motion).
    s.push_back(line(c + Vec2(0, 150), c + Vec2(0, 240)));
    return finish(s);
}

// Mirror symmetry: a face (head, two identical eyes, two identical brows, a symmetric mouth).
inline StrokeGraph face(std::mt19937& rng)
{
    std::uniform_real_distribution<double> u(0, 1);
    const Vec2 c(256, 256);
    const double eye = 50 + 30 * u(rng), r = 14 + 8 * u(rng);
    std::vector<Stroke> s{circle(c, 160, 48), circle(c + Vec2(-eye, -40), r), circle(c + Vec2(eye, -40), r),
                          arc(c + Vec2(-eye, -40), r + 14, -2.4, -0.7), arc(c + Vec2(eye, -40), r + 14, -2.4, -0.7),
                          arc(c + Vec2(0, 10), 80, 0.5, M_PI - 0.5)};
    return finish(s);
}

// A motif (a house: walls, roof, door) and its exact copies.
inline std::vector<Stroke> house(const Vec2& o, double size)
{
    const double a = size;
    return {line(o, o + Vec2(a, 0)), line(o + Vec2(a, 0), o + Vec2(a, -a)), line(o + Vec2(a, -a), o + Vec2(0, -a)), line(o + Vec2(0, -a), o),
            line(o + Vec2(0, -a), o + Vec2(a / 2, -1.5 * a)), line(o + Vec2(a / 2, -1.5 * a), o + Vec2(a, -a)),
            polyStroke({o + Vec2(0.4 * a, 0), o + Vec2(0.4 * a, -0.45 * a), o + Vec2(0.6 * a, -0.45 * a), o + Vec2(0.6 * a, 0)})};
}

inline StrokeGraph duplicatedGroups(std::mt19937& rng)
{
    std::uniform_int_distribution<int> copies(2, 4);
    const int n = copies(rng);
    std::vector<Stroke> s;
    for (int k = 0; k < n; ++k) {
        std::vector<Stroke> h = house(Vec2(90 + k * (340.0 / n), 330), 60);
        s.insert(s.end(), h.begin(), h.end());
    }
    return finish(s);
}

// A crowded scene of repeated elements: motifs (a house of 7 strokes, a cross of 2 bars, a ring) on a
// grid of a 1024 px canvas until `strokes` strokes.
inline StrokeGraph crowded(std::mt19937& rng, int strokes = 505)
{
    std::vector<Stroke> s;
    const int perRow = 12;
    for (int cell = 0; static_cast<int>(s.size()) < strokes; ++cell) {
        const Vec2 o(60 + (cell % perRow) * 78.0, 90 + (cell / perRow) * 78.0);
        const int kind = static_cast<int>(rng() % 3);
        std::vector<Stroke> m;
        if (kind == 0) m = house(o, 36);
        else if (kind == 1) m = {line(o + Vec2(0, -40), o + Vec2(40, 0)), line(o + Vec2(0, 0), o + Vec2(40, -40))};
        else m = {circle(o + Vec2(20, -20), 18)};
        for (Stroke& x : m)
            if (static_cast<int>(s.size()) < strokes) s.push_back(x);
    }
    return finish(s, 1024);
}

struct CaseFamily {
    std::string name;
    std::function<StrokeGraph(std::mt19937&)> make;
};

inline std::vector<CaseFamily> hardFamilies()
{
    return {{"repeated bars", bars}, {"stacked bar charts", barChart}, {"grids of identical loops", loops},
            {"rotational symmetry (flowers)", flower}, {"mirror symmetry (faces)", face}, {"duplicated groups", duplicatedGroups}};
}

}  // namespace toonalgo::bench
