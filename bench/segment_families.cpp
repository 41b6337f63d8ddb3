// Generated sketchy drawings with a known segmentation (see segment_families.h).
#include "segment_families.h"

#include "toonalgo/core/arc_length.h"
#include "toonalgo/core/build_nodes.h"
#include "toonalgo/core/point_kdtree.h"
#include "toonalgo/core/smooth.h"

#include <algorithm>
#include <cmath>
#include <random>

namespace toonalgo::bench {
namespace {

struct Path {
    std::vector<Vec2> points;  // dense (≈ 2 px apart)
    bool closed = false;
};

using Rng = std::mt19937;
double uniform(Rng& r, double a, double b) { return std::uniform_real_distribution<double>(a, b)(r); }
double normal(Rng& r, double s) { return std::normal_distribution<double>(0, s)(r); }
int between(Rng& r, int a, int b) { return std::uniform_int_distribution<int>(a, b)(r); }

// A blob: an ellipse with a few low harmonics of radial noise, rotated.
Path blob(Rng& r, Vec2 c, double radius)
{
    const double rx = radius * uniform(r, 0.7, 1.0), ry = radius * uniform(r, 0.55, 1.0), rot = uniform(r, 0, M_PI);
    double amp[3], ph[3];
    for (int k = 0; k < 3; ++k) { amp[k] = uniform(r, 0, 0.05); ph[k] = uniform(r, 0, 2 * M_PI); }
    const int n = std::max(24, static_cast<int>(2 * M_PI * radius / 2));
    Path p;
    p.closed = true;
    for (int i = 0; i < n; ++i) {
        const double a = 2 * M_PI * i / n;
        double f = 1;
        for (int k = 0; k < 3; ++k) f += amp[k] * std::sin((k + 2) * a + ph[k]);
        const Vec2 q(rx * f * std::cos(a), ry * f * std::sin(a));
        p.points.push_back(c + Vec2(std::cos(rot) * q.x() - std::sin(rot) * q.y(), std::sin(rot) * q.x() + std::cos(rot) * q.y()));
    }
    return p;
}

// A rounded rectangle of half sizes (hx, hy).
Path box(Vec2 c, double hx, double hy)
{
    Path p;
    p.closed = true;
    const Vec2 corners[4] = {{-hx, -hy}, {hx, -hy}, {hx, hy}, {-hx, hy}};
    for (int k = 0; k < 4; ++k) {
        const Vec2 a = corners[k], b = corners[(k + 1) % 4];
        const int n = std::max(4, static_cast<int>((b - a).norm() / 2));
        for (int i = 0; i < n; ++i) p.points.push_back(c + a + (b - a) * (double(i) / n));
    }
    return p;
}

Path line(Vec2 a, Vec2 b)
{
    Path p;
    const int n = std::max(2, static_cast<int>((b - a).norm() / 2));
    for (int i = 0; i <= n; ++i) p.points.push_back(a + (b - a) * (double(i) / n));
    return p;
}

Path arc(Vec2 c, double radius, double a0, double a1)
{
    Path p;
    const int n = std::max(8, static_cast<int>(std::abs(a1 - a0) * radius / 2));
    for (int i = 0; i <= n; ++i) {
        const double a = a0 + (a1 - a0) * i / n;
        p.points.push_back(c + radius * Vec2(std::cos(a), std::sin(a)));
    }
    return p;
}

// A part: an outline, inner details and maybe hatching.
struct Part {
    std::vector<Path> paths;  // paths[0] is the outline
    double width = 2;
};

Part makePart(Rng& r, Vec2 c, double radius, double scale, bool hatching, int details)
{
    Part part;
    part.width = uniform(r, 1.0, 6.0) * scale;
    part.paths.push_back(uniform(r, 0, 1) < 0.3 ? box(c, radius * uniform(r, 0.6, 0.95), radius * uniform(r, 0.5, 0.9)) : blob(r, c, radius));
    for (int k = 0; k < details; ++k) {
        const Vec2 o = c + Vec2(normal(r, 0.25 * radius), normal(r, 0.25 * radius));
        if (uniform(r, 0, 1) < 0.5) part.paths.push_back(blob(r, o, radius * uniform(r, 0.15, 0.35)));
        else {
            const double a = uniform(r, 0, 2 * M_PI);
            part.paths.push_back(arc(o, radius * uniform(r, 0.3, 0.6), a, a + uniform(r, 1.0, 2.5)));
        }
    }
    if (hatching) {
        const double angle = uniform(r, 0, M_PI), spacing = uniform(r, 8, 14) * scale, hr = 0.55 * radius;
        const Vec2 d(std::cos(angle), std::sin(angle)), nrm(-d.y(), d.x());
        const Vec2 hc = c + Vec2(normal(r, 0.2 * radius), normal(r, 0.2 * radius));
        for (double off = -hr * 0.8; off <= hr * 0.8; off += spacing) {
            const double half = std::sqrt(hr * hr - off * off);
            part.paths.push_back(line(hc + off * nrm - half * d, hc + off * nrm + half * d));
        }
    }
    return part;
}

// Draws paths as a sketch: passes with low-frequency jitter, broken into pieces, per-vertex time.
struct Sketcher {
    Rng& rng;
    double scale;
    double jitter = 1.2;  // px at 1024
    double t = 0;         // ms
    std::vector<Stroke> strokes;
    std::vector<std::string> truth;

    void draw(const Path& path, const std::string& label, int passes, double width)
    {
        const int n = static_cast<int>(path.points.size());
        if (n < 2) return;
        for (int pass = 0; pass < passes; ++pass) {
            // Lateral offset along the normal: a constant plus a slow wave; closed paths start anywhere
            // and overshoot a little; open ones start and end a little off.
            const double a0 = normal(rng, jitter * scale), a1 = uniform(rng, 0.3, 1.0) * jitter * scale;
            const double freq = uniform(rng, 1, 3), phase = uniform(rng, 0, 2 * M_PI);
            std::vector<Vec2> pts;
            const int start = path.closed ? between(rng, 0, n - 1) : between(rng, 0, std::max(0, n / 30));
            const int count = path.closed ? n + between(rng, 0, n / 12) : n - start - between(rng, 0, std::max(0, n / 30));
            for (int k = 0; k < count; ++k) {
                const int i = (start + k) % n, j = std::min(n - 1, i + 1), h = std::max(0, i - 1);
                Vec2 tan = path.points[path.closed ? (i + 1) % n : j] - path.points[path.closed ? (i + n - 1) % n : h];
                if (tan.norm() < 1e-9) tan = Vec2(1, 0);
                tan.normalize();
                const double off = a0 + a1 * std::sin(2 * M_PI * freq * k / std::max(1, count) + phase);
                pts.push_back(path.points[i] + off * Vec2(-tan.y(), tan.x()));
            }
            // Break into 1–3 pieces with small gaps.
            const int pieces = between(rng, 1, 3);
            std::vector<int> cuts{0};
            for (int k = 1; k < pieces; ++k) cuts.push_back(static_cast<int>(count * (k + uniform(rng, -0.3, 0.3)) / pieces));
            cuts.push_back(count);
            const double speed = uniform(rng, 0.4, 1.5) * scale;  // px/ms
            for (int k = 0; k + 1 < static_cast<int>(cuts.size()); ++k) {
                const int gap = k ? between(rng, 1, 4) : 0;  // vertices ≈ 2 px each
                Stroke s;
                for (int i = cuts[k] + gap; i < cuts[k + 1]; ++i) s.points.push_back(pts[i]);
                if (s.points.size() < 3) continue;
                s.fillAttributes(width);
                for (int i = 0; i < s.size(); ++i) {
                    if (i) t += (s.points[i] - s.points[i - 1]).norm() / speed;
                    s.time.push_back(t);
                }
                strokes.push_back(std::move(s));
                truth.push_back(label);
                t += uniform(rng, 80, 300);
            }
            t += uniform(rng, 150, 500);
        }
        t += uniform(rng, 300, 900);
    }
    void draw(const Part& part, const std::string& label, int passes, size_t from = 0, size_t to = 1000)
    {
        for (size_t k = from; k < std::min(to, part.paths.size()); ++k) draw(part.paths[k], label, passes, part.width);
    }
};

// A rough scribble along the part of `path` between fractions f0 and f1 of its vertices, `offset` px off
// to one side, jittered and smoothed, drawn fast after the sketch.
Stroke scribbleAlong(Rng& r, const Path& path, double f0, double f1, double offset, double scale, double& t)
{
    const int n = static_cast<int>(path.points.size());
    const int start = path.closed ? between(r, 0, n - 1) : 0;
    const int a = static_cast<int>(f0 * n), b = std::max(a + 3, static_cast<int>(f1 * n));
    Stroke s;
    const double side = uniform(r, 0, 1) < 0.5 ? -1 : 1;
    for (int k = a; k < b; ++k) {
        const int i = path.closed ? (start + k) % n : std::clamp(k, 0, n - 1);
        const int i1 = path.closed ? (i + 1) % n : std::min(n - 1, i + 1), i0 = path.closed ? (i + n - 1) % n : std::max(0, i - 1);
        Vec2 tan = path.points[i1] - path.points[i0];
        if (tan.norm() < 1e-9) tan = Vec2(1, 0);
        tan.normalize();
        s.points.push_back(path.points[i] + side * offset * Vec2(-tan.y(), tan.x()) + Vec2(normal(r, 2 * scale), normal(r, 2 * scale)));
    }
    s.fillAttributes(3 * scale);
    s = smoothTaubin(s, 3);
    t += 2000;
    for (double c : cumulativeArcLength(s.points, false)) s.time.push_back(t + c / (1.5 * scale));
    return s;
}

std::string partName(int k) { return "part" + std::to_string(k); }

}  // namespace

std::vector<Family> allFamilies()
{
    return {Family::Simple, Family::Clutter, Family::WaitersLegs, Family::Partial, Family::Several, Family::TwoMoments};
}

std::string familyName(Family f)
{
    switch (f) {
    case Family::Simple: return "simple";
    case Family::Clutter: return "clutter";
    case Family::WaitersLegs: return "waiters-legs";
    case Family::Partial: return "partial";
    case Family::Several: return "several";
    case Family::TwoMoments: return "two-moments";
    }
    return "?";
}

LabelledCase makeCase(Family family, double size, unsigned seed)
{
    Rng r(seed * 7919u + static_cast<unsigned>(family) * 104729u + static_cast<unsigned>(size));
    const double s = size / 1024.0;
    Sketcher sk{r, s, 1.2, 0, {}, {}};
    LabelledCase out;
    std::vector<Part> parts;
    double ts = 0;
    if (family == Family::WaitersLegs) {
        // Two waiters, each two legs: the same gentle curve, 2 px apart, one leg extending past the other at
        // each end; the second leg of a pair is drawn seconds after the first.
        sk.jitter = 0.5;
        for (int w = 0; w < 2; ++w) {
            const double x0 = (280 + 460 * w + uniform(r, -60, 60)) * s, bend = uniform(r, -40, 40) * s, lean = uniform(r, -0.15, 0.15);
            auto leg = [&](double y0, double y1, double dx) {
                Path p;
                for (double y = y0; y <= y1; y += 2 * s) {
                    const double u = (y - 150 * s) / (700 * s);
                    p.points.emplace_back(x0 + dx + bend * std::sin(M_PI * u) + lean * (y - 500 * s), y);
                }
                return p;
            };
            const double ext = uniform(r, 110, 160) * s;
            const Path a = leg(150 * s, 850 * s - ext, 0), b = leg(150 * s + ext, 850 * s, 2 * s);
            sk.draw(a, partName(2 * w), between(r, 2, 3), 2 * s);
            sk.t += uniform(r, 2000, 6000);
            sk.draw(b, partName(2 * w + 1), between(r, 2, 3), 2 * s);
            sk.t += uniform(r, 2000, 6000);
            ts = sk.t;
            // Each leg scribbled only over its own far end, where the other leg is not.
            const double fa = 0.8 * ext / (700 * s - ext);
            out.scribbles.emplace_back(scribbleAlong(r, a, 0.0, fa, 0, s, ts), partName(2 * w));
            out.scribbles.emplace_back(scribbleAlong(r, b, 1 - fa, 1.0, 0, s, ts), partName(2 * w + 1));
        }
    } else {
        const bool cluttered = family == Family::Clutter || family == Family::Several || family == Family::TwoMoments;
        const int n = cluttered ? between(r, 3, 5) : between(r, 3, 6);
        const int cols = static_cast<int>(std::ceil(std::sqrt(double(n))));
        const int rows = (n + cols - 1) / cols;
        const double cell = 900.0 * s / cols;
        for (int k = 0; k < n; ++k) {
            Vec2 c;
            double radius;
            if (cluttered) {
                c = Vec2(512 * s, 512 * s) + Vec2(normal(r, 110 * s), normal(r, 110 * s));
                radius = uniform(r, 150, 250) * s;
            } else {
                c = Vec2(62 * s + cell * (k % cols + 0.5), 512 * s + cell * (k / cols - 0.5 * (rows - 1))) + Vec2(normal(r, 8 * s), normal(r, 8 * s));
                radius = 0.5 * cell * uniform(r, 0.75, 1.05);
            }
            parts.push_back(makePart(r, c, radius, s, cluttered ? uniform(r, 0, 1) < 0.7 : uniform(r, 0, 1) < 0.3, between(r, cluttered ? 1 : 0, 2)));
        }
        // Drawing order: part by part; in two-moments the first part's details come after everything else.
        const int passesMax = cluttered ? 3 : 2;
        for (int k = 0; k < n; ++k) {
            if (family == Family::TwoMoments && k == 0) sk.draw(parts[0], partName(0), between(r, 2, passesMax), 0, 1);
            else sk.draw(parts[k], partName(k), between(r, 2, passesMax));
        }
        if (family == Family::TwoMoments) {
            sk.t += uniform(r, 5000, 15000);
            sk.draw(parts[0], partName(0), between(r, 2, passesMax), 1);
        }
        ts = sk.t;
        for (int k = 0; k < n; ++k) {
            const Part& p = parts[k];
            if (family == Family::Partial) {
                const double cover = uniform(r, 0.3, 0.5);
                out.scribbles.emplace_back(scribbleAlong(r, p.paths[0], 0, cover, uniform(r, 3, 6) * s, s, ts), partName(k));
            } else if (family == Family::Several) {
                const int count = between(r, 2, 3);
                for (int m = 0; m < count; ++m) {
                    const Path& target = p.paths[m == 0 ? 0 : between(r, 0, static_cast<int>(p.paths.size()) - 1)];
                    const double f0 = uniform(r, 0, 0.5);
                    out.scribbles.emplace_back(scribbleAlong(r, target, f0, f0 + uniform(r, 0.3, 0.5), 0, s, ts), partName(k));
                }
            } else {
                out.scribbles.emplace_back(scribbleAlong(r, p.paths[0], 0.2, 0.8, 0, s, ts), partName(k));
            }
        }
    }
    for (size_t k = 0; k < out.scribbles.size(); ++k) out.scribbles[k].first.label = out.scribbles[k].second;
    out.truth = sk.truth;
    out.drawing = graphFromStrokes(std::move(sk.strokes), size, size, 1e-6 * size);
    return out;
}

double lengthAccuracy(const StrokeGraph& g, const std::vector<std::string>& labels, const std::vector<std::string>& truth)
{
    double ok = 0, all = 0;
    for (int i = 0; i < g.strokeCount(); ++i) {
        const double len = strokeLength(g.stroke(i));
        all += len;
        if (labels[i] == truth[i]) ok += len;
    }
    return all > 0 ? ok / all : 1.0;
}

std::vector<std::string> nearestScribbleLabels(const StrokeGraph& g, const std::vector<std::pair<Stroke, std::string>>& scribbles)
{
    std::vector<Vec2> pts;
    std::vector<int> owner;
    for (size_t k = 0; k < scribbles.size(); ++k)
        for (const Vec2& p : scribbles[k].first.points) {
            pts.push_back(p);
            owner.push_back(static_cast<int>(k));
        }
    std::vector<std::string> out(g.strokeCount());
    if (pts.empty()) return out;
    const PointKdTree tree(pts);
    for (int i = 0; i < g.strokeCount(); ++i) {
        double best = 1e300;
        for (const Vec2& p : g.stroke(i).points) {
            const auto nn = tree.nearest(p, 1).front();
            if (nn.second < best) {
                best = nn.second;
                out[i] = scribbles[owner[nn.first]].second;
            }
        }
    }
    return out;
}

}  // namespace toonalgo::bench
