// The representative frames denoised by their window (issue 15). See window_mean.h.
#include "toonalgo/denoise/window_mean.h"

#include "toonalgo/denoise/inbetween_pull.h"

#include "toonalgo/core/spatial_index.h"

#include <algorithm>
#include <cmath>

namespace toonalgo {
namespace {

// Unit tangent at vertex i (central difference; one-sided at an open stroke's ends).
Vec2 tangentAt(const Stroke& s, int i)
{
    const int n = s.size();
    const int a = s.closed ? (i + n - 1) % n : std::max(0, i - 1);
    const int b = s.closed ? (i + 1) % n : std::min(n - 1, i + 1);
    const Vec2 d = s.points[b] - s.points[a];
    const double len = d.norm();
    return len > 1e-12 ? Vec2(d / len) : Vec2(1, 0);
}

// The mode of the ink's offsets along the normal at p: mean shift with a flat window of half-width h,
// started at p itself (offset 0). `weight` receives the number of offsets in the final window.
double modeOffset(const std::vector<double>& offsets, double h, int shifts, double& weight)
{
    double c = 0;
    weight = 0;
    for (int it = 0; it < shifts; ++it) {
        double sum = 0;
        int count = 0;
        for (double o : offsets)
            if (std::abs(o - c) <= h) {
                sum += o;
                ++count;
            }
        if (count == 0) break;
        const double next = sum / count;
        weight = count;
        if (std::abs(next - c) < 1e-3) {
            c = next;
            break;
        }
        c = next;
    }
    return c;
}

// The moves smoothed along the stroke: a Gaussian of arc length (σ = ell px), weighted by how many
// offsets each vertex's mode rests on; a loop wraps around.
std::vector<Vec2> smoothAlong(const Stroke& s, const std::vector<Vec2>& moves, const std::vector<double>& weights, double ell)
{
    const int n = s.size();
    if (ell <= 0 || n < 2) return moves;
    std::vector<Vec2> out(n, Vec2::Zero());
    const double reach = 3 * ell;
    for (int i = 0; i < n; ++i) {
        Vec2 sum = weights[i] * moves[i];
        double total = weights[i];
        for (int dir : {-1, 1}) {
            double arc = 0;
            for (int step = 1; step < n; ++step) {
                const int j = i + dir * step, prev = j - dir;
                if (!s.closed && (j < 0 || j >= n)) break;
                const int jj = (j % n + n) % n, pp = (prev % n + n) % n;
                arc += (s.points[jj] - s.points[pp]).norm();
                if (arc > reach) break;
                if (s.closed && 2 * step > n) break;  // each vertex of a loop once
                const double g = weights[jj] * std::exp(-0.5 * arc * arc / (ell * ell));
                sum += g * moves[jj];
                total += g;
            }
        }
        out[i] = total > 0 ? Vec2(sum / total) : moves[i];
    }
    return out;
}

}  // namespace

StrokeGraph windowMean(const StrokeGraph& frame, const std::vector<StrokeGraph>& neighbours, double jitter, const WindowMeanParams& p, bool ownInk)
{
    if (jitter <= 0 || frame.strokeCount() == 0) return frame;
    std::vector<const StrokeGraph*> graphs;
    if (ownInk) graphs.push_back(&frame);
    for (const StrokeGraph& g : neighbours)
        if (g.strokeCount() > 0) graphs.push_back(&g);
    if (graphs.empty()) return frame;
    std::vector<StrokeIndex> inks;
    inks.reserve(graphs.size());
    for (const StrokeGraph* g : graphs) inks.emplace_back(*g);
    const double h = p.radius * jitter;
    StrokeGraph out = frame;
    std::vector<NearestHit> hits;
    std::vector<double> offsets;
    for (int si = 0; si < frame.strokeCount(); ++si) {
        const Stroke& s = frame.stroke(si);
        const int n = s.size();
        std::vector<Vec2> moves(n, Vec2::Zero());
        std::vector<double> weights(n, 0.0);
        for (int i = 0; i < n; ++i) {
            const Vec2& q = s.points[i];
            const Vec2 t = tangentAt(s, i), normal(-t.y(), t.x());
            offsets.clear();
            for (size_t g = 0; g < graphs.size(); ++g) {
                // The nearest point of every stroke near q, taken where that stroke runs along this one.
                inks[g].within(q, 2 * h, hits);
                for (const NearestHit& hit : hits) {
                    const Stroke& other = graphs[g]->stroke(hit.stroke);
                    const int a = hit.segment, b = (hit.segment + 1) % other.size();
                    const Vec2 d = other.points[b] - other.points[a];
                    const double len = d.norm();
                    if (len > 1e-12 && std::abs(d.dot(t)) < p.minAlignment * len) continue;
                    offsets.push_back((hit.point - q).dot(normal));
                }
            }
            const double c = modeOffset(offsets, h, p.shifts, weights[i]);
            moves[i] = c * normal;
        }
        const std::vector<Vec2> smooth = smoothAlong(s, moves, weights, p.smoothing);
        Stroke& o = out.stroke(si);
        const bool endsMeet = !s.closed && n > 2 && (s.points.front() - s.points.back()).norm() < 1e-6;
        for (int i = 0; i < n; ++i) o.points[i] += p.strength * smooth[i];
        if (endsMeet) o.points.back() = o.points.front() = 0.5 * (o.points.front() + o.points.back());  // an outline stays shut
    }
    rejoinEnds(out);  // strokes that meet keep meeting (a drawing's joins and its fill regions' outlines stay closed)
    return out;
}

MotionField smoothMotion(const MotionField& m, double scale)
{
    if (scale <= 0 || m.displacement.empty()) return m;
    MotionField out = m;
    const int reach = static_cast<int>(std::ceil(2 * scale / m.spacing));
    const bool anyActive = std::find(m.active.begin(), m.active.end(), 1) != m.active.end();
    for (int j = 0; j < m.rows; ++j)
        for (int i = 0; i < m.cols; ++i) {
            // Weighted least-squares similarity of the control points near (i, j) onto their displaced
            // places (complex form: y − ȳ ≈ a·(x − x̄)).
            double W = 0;
            Vec2 xm(0, 0), ym(0, 0);
            auto visit = [&](auto&& f) {
                for (int jj = std::max(0, j - reach); jj <= std::min(m.rows - 1, j + reach); ++jj)
                    for (int ii = std::max(0, i - reach); ii <= std::min(m.cols - 1, i + reach); ++ii) {
                        const int k = jj * m.cols + ii;
                        if (anyActive && !m.active[k]) continue;
                        const double d2 = m.spacing * m.spacing * ((ii - i) * (ii - i) + (jj - j) * (jj - j));
                        const Vec2 x = m.controlPoint(ii, jj);
                        f(std::exp(-0.5 * d2 / (scale * scale)), x, Vec2(x + m.displacement[k]));
                    }
            };
            visit([&](double w, const Vec2& x, const Vec2& y) { W += w, xm += w * x, ym += w * y; });
            if (W <= 1e-9) continue;
            xm /= W;
            ym /= W;
            double re = 0, im = 0, xx = 0;
            visit([&](double w, const Vec2& x, const Vec2& y) {
                const Vec2 a = x - xm, b = y - ym;
                re += w * (b.x() * a.x() + b.y() * a.y());
                im += w * (b.y() * a.x() - b.x() * a.y());
                xx += w * a.squaredNorm();
            });
            if (xx <= 1e-9) {
                out.displacement[j * m.cols + i] = ym - xm;
                continue;
            }
            const double ar = re / xx, ai = im / xx;
            const Vec2 c = m.controlPoint(i, j) - xm;
            out.displacement[j * m.cols + i] = ym + Vec2(ar * c.x() - ai * c.y(), ai * c.x() + ar * c.y()) - m.controlPoint(i, j);
        }
    return out;
}

MotionField smoothMotionAcrossInk(const MotionField& m, double scale, const StrokeGraph& ink, double alongShare)
{
    if (scale <= 0 || m.displacement.empty()) return m;
    const int count = m.cols * m.rows;
    // Per control point: Σ length · n nᵀ of the ink's segments, shared bilinearly among the four control
    // points around each segment's middle.
    std::vector<Eigen::Matrix2d> tensor(count, Eigen::Matrix2d::Zero());
    std::vector<double> length(count, 0.0);
    for (const Stroke& s : ink.strokes()) {
        const int segments = s.closed ? s.size() : s.size() - 1;
        for (int k = 0; k < segments; ++k) {
            const Vec2 a = s.points[k], b = s.points[(k + 1) % s.size()], d = b - a;
            const double len = d.norm();
            if (len < 1e-9) continue;
            const Vec2 n(-d.y() / len, d.x() / len);
            const Vec2 g = (0.5 * (a + b) - m.origin) / m.spacing;
            const int i0 = static_cast<int>(std::floor(g.x())), j0 = static_cast<int>(std::floor(g.y()));
            const double fx = g.x() - i0, fy = g.y() - j0;
            for (int dj = 0; dj < 2; ++dj)
                for (int di = 0; di < 2; ++di) {
                    const int i = i0 + di, j = j0 + dj;
                    if (i < 0 || j < 0 || i >= m.cols || j >= m.rows) continue;
                    const double w = len * (di ? fx : 1 - fx) * (dj ? fy : 1 - fy);
                    tensor[j * m.cols + i] += w * n * n.transpose();
                    length[j * m.cols + i] += w;
                }
        }
    }
    for (int k = 0; k < count; ++k)
        // A control point with no ink around carries the registration's extrapolation, not a measure: it
        // counts as little as a residual along a line.
        tensor[k] = (length[k] > 1e-9 ? Eigen::Matrix2d(tensor[k] / length[k]) : Eigen::Matrix2d::Zero()) + alongShare * Eigen::Matrix2d::Identity();
    MotionField out = m;
    const int reach = static_cast<int>(std::ceil(2 * scale / m.spacing));
    const bool anyActive = std::find(m.active.begin(), m.active.end(), 1) != m.active.end();
    for (int j = 0; j < m.rows; ++j)
        for (int i = 0; i < m.cols; ++i) {
            // The similarity y ≈ A·(x − c) + t (A = [[p, −q], [q, p]], c this control point) minimising
            // Σ w (residual)ᵀ T (residual): normal equations in (p, q, tx, ty).
            Eigen::Matrix4d normal = Eigen::Matrix4d::Zero();
            Eigen::Vector4d rhs = Eigen::Vector4d::Zero();
            const Vec2 c = m.controlPoint(i, j);
            for (int jj = std::max(0, j - reach); jj <= std::min(m.rows - 1, j + reach); ++jj)
                for (int ii = std::max(0, i - reach); ii <= std::min(m.cols - 1, i + reach); ++ii) {
                    const int k = jj * m.cols + ii;
                    if (anyActive && !m.active[k]) continue;
                    const double d2 = m.spacing * m.spacing * ((ii - i) * (ii - i) + (jj - j) * (jj - j));
                    const double w = std::exp(-0.5 * d2 / (scale * scale));
                    const Vec2 x = m.controlPoint(ii, jj) - c, y = m.controlPoint(ii, jj) + m.displacement[k];
                    Eigen::Matrix<double, 2, 4> J;
                    J << x.x(), -x.y(), 1, 0, x.y(), x.x(), 0, 1;
                    const Eigen::Matrix<double, 4, 2> JtT = J.transpose() * tensor[k];
                    normal += w * JtT * J;
                    rhs += w * JtT * y;
                }
            if (normal(2, 2) + normal(3, 3) <= 1e-9) continue;
            const Eigen::Vector4d theta = normal.ldlt().solve(rhs);
            if (!theta.allFinite()) continue;
            out.displacement[j * m.cols + i] = Vec2(theta(2), theta(3)) - c;
        }
    return out;
}

StrokeGraph deformFrameBack(const MotionField& m, const StrokeGraph& frame)
{
    auto back = [&](const Vec2& q) {
        Vec2 p = q;
        for (int it = 0; it < 12; ++it) p = q - m.at(p);
        return p;
    };
    StrokeGraph out = frame;
    for (int i = 0; i < out.strokeCount(); ++i)
        for (Vec2& p : out.stroke(i).points) p = back(p);
    for (int k = 0; k < out.nodeCount(); ++k) out.node(k).pos = back(out.node(k).pos);
    out.sortAllEnds();
    return out;
}

}  // namespace toonalgo
