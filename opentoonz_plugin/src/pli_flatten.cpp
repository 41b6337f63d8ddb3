// .pli chains → polylines (the reader's last stage; see pli_chain.h).
#include "pli_chain.h"

#include <algorithm>
#include <cmath>

namespace toonalgo {
namespace {

// Stage units → camera pixels (§6): origin at the centre, y up.
Vec2 toPixels(const Vec2& u, const PliReadOptions& opt)
{
    const double k = opt.cameraWidth / (opt.cameraInches * opt.unitsPerInch);
    return Vec2(opt.cameraWidth / 2 + u.x() * k, opt.cameraHeight / 2 - u.y() * k);
}

}  // namespace

// Thick quadratics → polyline with widths, adaptively (a quad's flatness is half the distance of
// its middle control point from the chord midpoint).
// `vertexW` receives each vertex's stroke parameter w, as OpenToonz's TStroke has it: control
// point i of a chain of m quads sits at w = i / 2m, linear in t within a quad (tstroke.cpp).
Stroke flattenChain(const ChainTag& c, const PliReadOptions& opt, std::vector<double>& vertexW)
{
    const double k = opt.cameraWidth / (opt.cameraInches * opt.unitsPerInch);
    Stroke s;
    std::vector<double> w;
    auto push = [&](const Vec2& u, double thick, double param) {
        s.points.push_back(toPixels(u, opt));
        s.width.push_back(2 * std::max(thick, 0.0) * k);  // width = 2 × thickness (a negative one draws nothing)
        w.push_back(param);
    };
    const double m = static_cast<double>(c.quads.size());
    push(c.quads.front().p[0], c.quads.front().t[0], 0.0);
    for (size_t qi = 0; qi < c.quads.size(); ++qi) {
        const Quadratic& q = c.quads[qi];
        const double dev = 0.5 * ((q.p[1] - 0.5 * (q.p[0] + q.p[2])).norm()) * k;
        const int n = std::clamp(static_cast<int>(std::ceil(std::sqrt(dev / std::max(opt.tolerance, 1e-6)))), 1, 64);
        for (int i = 1; i <= n; ++i) {
            const double t = static_cast<double>(i) / n, a = (1 - t) * (1 - t), b = 2 * t * (1 - t), cc = t * t;
            push(a * q.p[0] + b * q.p[1] + cc * q.p[2], a * q.t[0] + b * q.t[1] + cc * q.t[2],
                 qi + 1 == c.quads.size() && i == n ? 1.0 : (static_cast<double>(qi) + t) / m);
        }
    }
    // Drop repeated points (degenerate quads), keeping the last.
    Stroke out = s;
    out.points.clear();
    out.width.clear();
    vertexW.clear();
    for (size_t i = 0; i < s.points.size(); ++i) {
        if (!out.points.empty() && (s.points[i] - out.points.back()).norm() < 1e-9) {
            out.width.back() = s.width[i];
            vertexW.back() = w[i];
            continue;
        }
        out.points.push_back(s.points[i]);
        out.width.push_back(s.width[i]);
        vertexW.push_back(w[i]);
    }
    if (out.points.size() == 1) {
        // A dot (every control point in one place): OpenToonz nudges such quads; we keep a
        // 0.01 px segment, which renders as a disc of the stroke's width.
        out.points.push_back(out.points.front() + Vec2(0.01, 0));
        out.width.push_back(out.width.front());
        vertexW = {0.0, 1.0};
    }
    if (c.loop && out.points.size() > 3 && (out.points.back() - out.points.front()).norm() < 1e-6) {
        out.points.pop_back();
        out.width.pop_back();
        vertexW.pop_back();  // the closing segment ends at w = 1
        out.closed = true;
    }
    return out;
}

}  // namespace toonalgo
