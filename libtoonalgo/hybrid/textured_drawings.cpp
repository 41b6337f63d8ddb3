// Procedural textured drawings (pencil, charcoal, dry brush) with a known seed.
#include "toonalgo/hybrid/textured_drawings.h"

#include "toonalgo/core/arc_length.h"
#include "toonalgo/core/error.h"
#include "toonalgo/core/spatial_index.h"
#include "toonalgo/hybrid/centerline_frame.h"

#include <algorithm>
#include <cmath>
#include <random>

namespace toonalgo {
namespace {

double hashUnit(std::int64_t x, std::int64_t y, std::uint32_t seed)
{
    std::uint64_t h = static_cast<std::uint64_t>(x) * 0x9E3779B97F4A7C15ull ^ static_cast<std::uint64_t>(y) * 0xC2B2AE3D27D4EB4Full ^
                      (static_cast<std::uint64_t>(seed) + 0x165667B19E3779F9ull);
    h ^= h >> 31, h *= 0xBF58476D1CE4E5B9ull, h ^= h >> 29, h *= 0x94D049BB133111EBull, h ^= h >> 32;
    return static_cast<double>(h >> 11) / static_cast<double>(1ull << 53);
}

}  // namespace

double valueNoise(double x, double y, std::uint32_t seed)
{
    const double fx = std::floor(x), fy = std::floor(y);
    const double u = x - fx, v = y - fy;
    const double su = u * u * (3 - 2 * u), sv = v * v * (3 - 2 * v);
    const auto ix = static_cast<std::int64_t>(fx), iy = static_cast<std::int64_t>(fy);
    const double a = hashUnit(ix, iy, seed), b = hashUnit(ix + 1, iy, seed), c = hashUnit(ix, iy + 1, seed),
                 d = hashUnit(ix + 1, iy + 1, seed);
    return (a + (b - a) * su) + ((c + (d - c) * su) - (a + (b - a) * su)) * sv;
}

Medium mediumFromName(const std::string& name)
{
    if (name == "pencil") return Medium::Pencil;
    if (name == "charcoal") return Medium::Charcoal;
    if (name == "brush") return Medium::DryBrush;
    throw Error("unknown medium '" + name + "' (pencil, charcoal, brush)");
}

cv::Mat drawTextured(const StrokeGraph& graph, Medium medium, std::uint32_t seed)
{
    const int W = static_cast<int>(std::ceil(graph.canvasWidth)), H = static_cast<int>(std::ceil(graph.canvasHeight));
    if (W <= 0 || H <= 0) throw Error("the drawing has no canvas size");
    cv::Mat out(H, W, CV_8UC3, cv::Scalar(255, 255, 255));
    if (graph.strokeCount() == 0) return out;
    const StrokeIndex index(graph);
    std::vector<CenterlineFrame> frames;
    std::vector<std::vector<double>> cumulative;
    double maxWidth = 0;
    for (const Stroke& s : graph.strokes()) {
        frames.emplace_back(s);
        cumulative.push_back(cumulativeArcLength(s.points, s.closed && s.size() > 2));
        for (double w : s.width) maxWidth = std::max(maxWidth, w);
    }
    const double reach = 0.5 * maxWidth * 1.35 + 1.5;
    const cv::Vec3d ink = medium == Medium::Pencil ? cv::Vec3d(0.24, 0.23, 0.22) : medium == Medium::Charcoal ? cv::Vec3d(0.08, 0.07, 0.07)
                                                                                                          : cv::Vec3d(0.12, 0.07, 0.04);
    for (int y = 0; y < H; ++y)
        for (int x = 0; x < W; ++x) {
            const Vec2 p(x + 0.5, y + 0.5);
            double clear = 1.0;  // Π(1 − alpha) over the strokes reaching p
            for (const NearestHit& h : index.within(p, reach)) {
                const CenterlineFrame& f = frames[h.stroke];
                const double s = arcLengthAt(cumulative[h.stroke], h.segment, h.t);
                const double r = 0.5 * f.at(s).width;
                const double L = std::max(f.length(), 1.0);
                const std::uint32_t sd = seed * 7919u + static_cast<std::uint32_t>(graph.stroke(h.stroke).id) * 104729u;
                double radius = r, body = 0;
                const double along = s / L;
                const CenterlineFrame::Local l = f.local(p, s);
                switch (medium) {
                case Medium::Pencil: {
                    const double grain = 0.6 * valueNoise(x / 1.3, y / 1.3, seed) + 0.4 * valueNoise(x / 3.1, y / 3.1, seed + 1);
                    const double pressure = 0.55 + 0.45 * std::sin(3.14159 * std::clamp(along * 1.1, 0.0, 1.0)) *
                                                       (0.8 + 0.2 * valueNoise(s / 25.0, 0.5, sd));
                    body = pressure * std::clamp(1.4 * grain - 0.15, 0.0, 1.0);
                    break;
                }
                case Medium::Charcoal: {
                    radius = r * (0.85 + 0.35 * valueNoise(s / 4.0, l.n > 0 ? 3.0 : 9.0, sd));
                    const double grain = valueNoise(x / 2.6, y / 2.6, seed) * 0.7 + 0.3 * valueNoise(x / 0.9, y / 0.9, seed + 2);
                    body = std::clamp(1.7 * grain - 0.2, 0.0, 1.0) * 0.95;
                    break;
                }
                case Medium::DryBrush: {
                    // Bristles: streaks in the stroke's own coordinates, more gaps as the brush dries.
                    const double bristle = valueNoise(s / 14.0, (l.n / std::max(r, 0.5)) * 5.0 + 11.0, sd);
                    const double dry = 0.25 + 0.55 * along;
                    body = std::clamp((bristle - dry * 0.8) * 3.0 + 0.35, 0.0, 1.0) * (0.85 + 0.15 * valueNoise(x / 1.1, y / 1.1, seed));
                    radius = r * (0.9 + 0.2 * valueNoise(s / 6.0, l.n > 0 ? 5.0 : 21.0, sd));
                    break;
                }
                }
                const double coverage = std::clamp(radius + 0.5 - h.distance, 0.0, 1.0);
                clear *= 1.0 - std::clamp(coverage * body, 0.0, 1.0);
            }
            const double a = 1.0 - clear;
            if (a <= 0) continue;
            cv::Vec3b& px = out.at<cv::Vec3b>(y, x);
            for (int k = 0; k < 3; ++k) px[2 - k] = static_cast<uchar>(std::lround(255.0 * (1.0 - a * (1.0 - ink[k]))));
        }
    return out;
}

StrokeGraph straightStrokeScene(double width, double height, double y)
{
    StrokeGraph g;
    g.canvasWidth = 160, g.canvasHeight = height;
    Stroke s;
    for (int k = 0; k <= 12; ++k) s.points.emplace_back(20 + 10.0 * k, y);
    s.width.assign(s.points.size(), width);
    g.addStrokeWithNodes(s);
    return g;
}

StrokeGraph crossingScene()
{
    StrokeGraph g;
    g.canvasWidth = 128, g.canvasHeight = 128;
    Stroke bar, stem;
    for (int k = 0; k <= 10; ++k) bar.points.emplace_back(14 + 10.0 * k, 40);
    bar.width.assign(bar.points.size(), 7.0);
    for (int k = 0; k <= 7; ++k) stem.points.emplace_back(64, 40 + 10.0 * k);
    stem.width.assign(stem.points.size(), 5.0);
    g.addStrokeWithNodes(bar);
    g.addStrokeWithNodes(stem);
    return g;
}

StrokeGraph clutterScene(int canvas, int strokes, std::uint32_t seed)
{
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> U(0, 1);
    StrokeGraph g;
    g.canvasWidth = g.canvasHeight = canvas;
    for (int k = 0; k < strokes; ++k) {
        Stroke s;
        const Vec2 c(canvas * (0.08 + 0.84 * U(rng)), canvas * (0.08 + 0.84 * U(rng)));
        const double size = canvas * (0.04 + 0.12 * U(rng));
        const double width = k % 5 == 0 ? 1.5 + U(rng) : 3 + 9 * U(rng);
        const bool loop = k % 7 == 3;
        const int n = 24;
        const double a0 = 6.2832 * U(rng), turn = (U(rng) - 0.5) * 4.0;
        Vec2 p = c, dir(std::cos(a0), std::sin(a0));
        for (int i = 0; i < n; ++i) {
            if (loop) {
                const double t = 6.2832 * i / n;
                s.points.emplace_back(c.x() + size * 0.5 * std::cos(t), c.y() + size * 0.35 * std::sin(t));
            } else {
                s.points.push_back(p);
                const double a = std::atan2(dir.y(), dir.x()) + turn / n + 0.15 * (U(rng) - 0.5);
                dir = Vec2(std::cos(a), std::sin(a));
                p += dir * (size / n * 2.0);
                p = p.cwiseMax(Vec2(4, 4)).cwiseMin(Vec2(canvas - 4, canvas - 4));
            }
        }
        s.width.assign(s.points.size(), width);
        if (loop) {
            s.closed = true;
            const int node = g.addNode(s.points.front());
            s.from = s.to = node;
            g.addStroke(s);
        } else {
            g.addStrokeWithNodes(s);
        }
    }
    return g;
}

StrokeGraph handScene()
{
    StrokeGraph g;
    g.canvasWidth = 240, g.canvasHeight = 260;
    auto loop = [&](Vec2 base, double angle, double length, double halfWidth) {
        Stroke s;
        const Vec2 dir(std::sin(angle), -std::cos(angle)), side(std::cos(angle), std::sin(angle));
        for (int k = 0; k < 40; ++k) {
            const double a = 2 * M_PI * k / 40;
            const double along = 0.5 * length * (1 - std::cos(a)), across = halfWidth * std::sin(a);
            s.points.push_back(base + along * dir + across * side);
        }
        s.width.assign(s.points.size(), 4.0);
        s.closed = true;
        s.from = s.to = g.addNode(s.points.front());
        g.addStroke(s);
    };
    loop({70, 140}, -0.35, 80, 13);   // little finger … thumb
    loop({100, 125}, -0.12, 105, 14);  // ring
    loop({132, 122}, 0.05, 112, 14);   // middle
    loop({162, 130}, 0.22, 100, 14);   // index (stroke 3)
    loop({180, 175}, 0.95, 75, 16);    // thumb
    Stroke palm;
    for (int k = 0; k <= 30; ++k) {
        const double a = M_PI * (0.1 + 0.8 * k / 30.0);
        palm.points.emplace_back(120 - 70 * std::cos(a), 150 + 95 * std::sin(a) * 0.9);
    }
    palm.width.assign(palm.points.size(), 6.0);
    g.addStrokeWithNodes(palm);
    return g;
}

StrokeGraph hatchedAreaScene(std::uint32_t seed, Polyline* path)
{
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> U(0, 1);
    const double pen = 4 + 4 * U(rng), swing = 7 + 6 * U(rng), step = pen * (0.3 + 0.2 * U(rng));  // the legs overlap: an area
    const double bendA = 8 + 12 * U(rng), bendB = 20 + 20 * U(rng), phase = 6.28 * U(rng);
    auto middle = [&](double u) { return Vec2(30 + u, 64 + bendA * std::sin(u / bendB + phase) - bendA * std::sin(phase)); };
    StrokeGraph g;
    g.canvasWidth = 200, g.canvasHeight = 128;
    Stroke s;
    for (int k = 0; step * k <= 140; ++k) {
        const double u = step * k;
        const Vec2 t = (middle(u + 0.5) - middle(u - 0.5)).normalized();
        const double side = (k % 2 ? 1.0 : -1.0) * swing * (0.85 + 0.3 * U(rng));
        s.points.push_back(middle(u) + side * Vec2(-t.y(), t.x()) + Vec2(U(rng) - 0.5, U(rng) - 0.5));
    }
    s.width.assign(s.points.size(), pen);
    g.addStrokeWithNodes(s);
    if (path) {
        path->clear();
        for (double u = 0; u <= 140; u += 1) path->push_back(middle(u));
    }
    return g;
}

}  // namespace toonalgo
