// Centerline edits and space deformations → splat positions and covariances (seed 3.4.1, 3.4.2).
#include "toonalgo/hybrid/splat_deform.h"

#include "toonalgo/hybrid/centerline_frame.h"
#include "toonalgo/hybrid/parallel.h"

#include <Eigen/LU>

#include <cmath>
#include <optional>

namespace toonalgo {
namespace {

PlacedSplat restSplat(const SplatSet& s, int i, float weight)
{
    const float var = static_cast<float>(s.kernel.reconstructionSigma * s.kernel.reconstructionSigma);
    PlacedSplat p;
    p.x = s.x(i), p.y = s.y(i);
    p.vxx = var, p.vxy = 0, p.vyy = var;
    p.weight = weight;
    p.value = s.value[i];
    return p;
}

// Covariance σ_r² J Jᵀ and the |J| weight factor; identity when J is degenerate.
void applyJacobian(PlacedSplat& p, const Eigen::Matrix2d& J, double var)
{
    const double det = J.determinant();
    if (!std::isfinite(det) || std::abs(det) < 1e-6) return;
    const Eigen::Matrix2d V = var * J * J.transpose();
    p.vxx = static_cast<float>(V(0, 0)), p.vxy = static_cast<float>(V(0, 1)), p.vyy = static_cast<float>(V(1, 1));
    p.weight *= static_cast<float>(std::abs(det));
}

bool sameStroke(const Stroke& a, const Stroke& b)
{
    return a.closed == b.closed && a.points == b.points && a.width == b.width;
}

}  // namespace

std::vector<PlacedSplat> placeSplats(const HybridDrawing& d)
{
    std::vector<PlacedSplat> out(d.splats.size());
    for (int i = 0; i < d.splats.size(); ++i) out[i] = restSplat(d.splats, i, 1.0f);
    return out;
}

std::vector<PlacedSplat> placeSplats(const HybridDrawing& d, const StrokeGraph& edited, const LineEditParams& params)
{
    const StrokeGraph& g = d.graph;
    std::vector<std::optional<CenterlineFrame>> before(g.strokeCount()), after(g.strokeCount());
    std::vector<char> unchanged(g.strokeCount(), 0), present(g.strokeCount(), 0);
    for (int k = 0; k < g.strokeCount(); ++k) {
        const int e = edited.findStroke(g.stroke(k).id);
        if (e < 0 || edited.stroke(e).points.empty()) continue;
        present[k] = 1;
        unchanged[k] = sameStroke(g.stroke(k), edited.stroke(e));
        if (!unchanged[k]) {
            before[k].emplace(g.stroke(k));
            after[k].emplace(edited.stroke(e));
        }
    }
    const double var = d.splats.kernel.reconstructionSigma * d.splats.kernel.reconstructionSigma;
    const int n = static_cast<int>(d.anchors.size());
    std::vector<PlacedSplat> out(n);
    std::vector<char> keep(n, 0);
    parallelChunks(n, [&](int, int begin, int end) {
        for (int i = begin; i < end; ++i) {
            const SplatAnchor& a = d.anchors[i];
            if (!present[a.stroke]) continue;
            keep[i] = 1;
            out[i] = restSplat(d.splats, static_cast<int>(a.splat), a.weight);
            if (unchanged[a.stroke]) continue;
            const CenterlineFrame& f0 = *before[a.stroke];
            const CenterlineFrame& f1 = *after[a.stroke];
            const double k = f0.length() > 1e-9 ? f1.length() / f0.length() : 1.0;
            // (u, n) → new position, u = s + τ along the stroke (τ past the ends only).
            auto widthRatio = [&](double s) {
                if (!params.followWidth) return 1.0;
                const double w0 = f0.at(s).width, w1 = f1.at(s * k).width;
                return w0 > 0.05 && w1 > 0 ? w1 / w0 : 1.0;
            };
            auto mapped = [&](double u, double nn) {
                const double s = f0.closed() ? u : std::clamp(u, 0.0, f0.length());
                return f1.position(s * k + (u - s), nn, widthRatio(s));
            };
            const double u = a.s + (f0.closed() ? 0.0 : a.tau);
            const Vec2 p = f1.place({a.s * k, a.n * widthRatio(a.s), a.tau});
            out[i].x = static_cast<float>(p.x()), out[i].y = static_cast<float>(p.y());
            const double h = 0.5;
            Eigen::Matrix2d A0, A1;
            A0.col(0) = (f0.position(u + h, a.n) - f0.position(u - h, a.n)) / (2 * h);
            A0.col(1) = (f0.position(u, a.n + h) - f0.position(u, a.n - h)) / (2 * h);
            A1.col(0) = (mapped(u + h, a.n) - mapped(u - h, a.n)) / (2 * h);
            A1.col(1) = (mapped(u, a.n + h) - mapped(u, a.n - h)) / (2 * h);
            if (std::abs(A0.determinant()) > 1e-6) applyJacobian(out[i], A1 * A0.inverse(), var);
        }
    });
    std::vector<PlacedSplat> kept;
    kept.reserve(n);
    for (int i = 0; i < n; ++i)
        if (keep[i]) kept.push_back(out[i]);
    return kept;
}

std::vector<PlacedSplat> placeSplats(const HybridDrawing& d, const PlaneMap& phi)
{
    const double var = d.splats.kernel.reconstructionSigma * d.splats.kernel.reconstructionSigma;
    std::vector<PlacedSplat> out(d.splats.size());
    parallelChunks(d.splats.size(), [&](int, int begin, int end) {
        for (int i = begin; i < end; ++i) {
            out[i] = restSplat(d.splats, i, 1.0f);
            const Vec2 c(d.splats.x(i), d.splats.y(i));
            const Vec2 p = phi(c);
            out[i].x = static_cast<float>(p.x()), out[i].y = static_cast<float>(p.y());
            const double h = 0.5;
            Eigen::Matrix2d J;
            J.col(0) = (phi(c + Vec2(h, 0)) - phi(c - Vec2(h, 0))) / (2 * h);
            J.col(1) = (phi(c + Vec2(0, h)) - phi(c - Vec2(0, h))) / (2 * h);
            applyJacobian(out[i], J, var);
        }
    });
    return out;
}

StrokeGraph mapGraph(const StrokeGraph& graph, const PlaneMap& phi)
{
    StrokeGraph g = graph;
    for (int k = 0; k < g.strokeCount(); ++k)
        for (Vec2& p : g.stroke(k).points) p = phi(p);
    for (int k = 0; k < g.nodeCount(); ++k) g.node(k).pos = phi(g.node(k).pos);
    g.sortAllEnds();
    return g;
}

}  // namespace toonalgo
