// Polylines with widths as chains of thick quadratics: greedy least-squares fitting, and recovering the
// chain a .pli stroke was flattened from.
#include "toonalgo/opentoonz/quadratic_fit.h"

#include <algorithm>
#include <cmath>

namespace toonalgo {
namespace {

struct Quad {
    Vec2 a, m, c;
    double ta, tm, tc;  // thicknesses
    Vec2 at(double t) const { return (1 - t) * (1 - t) * a + 2 * t * (1 - t) * m + t * t * c; }
    double thickAt(double t) const { return (1 - t) * (1 - t) * ta + 2 * t * (1 - t) * tm + t * t * tc; }
};

// The quadratic through P[i] and P[j] whose middle control point (and thickness) fit the vertices
// between at parameters t[k − i] best in the least-squares sense: B(t) = (1−t)²A + 2t(1−t)M + t²C is
// linear in M, so M = Σ b_k (P_k − (1−t_k)²A − t_k²C) / Σ b_k², b_k = 2t_k(1−t_k).
Quad leastSquares(const std::vector<Vec2>& P, const std::vector<double>& H, int i, int j, const std::vector<double>& t)
{
    Quad q{P[i], 0.5 * (P[i] + P[j]), P[j], H[i], 0.5 * (H[i] + H[j]), H[j]};
    Vec2 num(0, 0);
    double numT = 0, den = 0;
    for (int k = i + 1; k < j; ++k) {
        const double s = t[k - i], b = 2 * s * (1 - s), a0 = (1 - s) * (1 - s), c0 = s * s;
        num += b * (P[k] - a0 * P[i] - c0 * P[j]);
        numT += b * (H[k] - a0 * H[i] - c0 * H[j]);
        den += b * b;
    }
    if (den > 1e-12) {
        q.m = num / den;
        q.tm = std::max(0.0, numT / den);
    }
    return q;
}

// Chord-length parameters of the vertices i..j.
std::vector<double> chordParameters(const std::vector<Vec2>& P, int i, int j)
{
    std::vector<double> t(static_cast<size_t>(j - i + 1), 0.0);
    for (int k = i + 1; k <= j; ++k) t[k - i] = t[k - i - 1] + (P[k] - P[k - 1]).norm();
    const double total = t.back();
    for (size_t k = 0; k < t.size(); ++k) t[k] = total > 0 ? t[k] / total : static_cast<double>(k) / (t.size() - 1);
    return t;
}

bool fits(const Quad& q, const std::vector<Vec2>& P, const std::vector<double>& H, int i, int j, const std::vector<double>& t, double tol)
{
    for (int k = i; k <= j; ++k) {
        if ((q.at(t[k - i]) - P[k]).norm() > tol || std::abs(q.thickAt(t[k - i]) - H[k]) > tol) return false;
        if (k < j && (q.at(0.5 * (t[k - i] + t[k - i + 1])) - 0.5 * (P[k] + P[k + 1])).norm() > tol) return false;
    }
    return true;
}

void append(ThickQuadraticChain& out, const Quad& q)
{
    if (out.points.empty()) {
        out.points.push_back(q.a);
        out.thickness.push_back(q.ta);
    }
    out.points.insert(out.points.end(), {q.m, q.c});
    out.thickness.insert(out.thickness.end(), {q.tm, q.tc});
}

// The input as one sequence: closed polylines end at their first vertex again.
void openUp(const std::vector<Vec2>& points, const std::vector<double>& halfWidths, bool closed, std::vector<Vec2>& P, std::vector<double>& H)
{
    P = points;
    H = halfWidths;
    H.resize(P.size(), H.empty() ? 0.5 : H.back());
    if (closed && !P.empty()) {
        P.push_back(P.front());
        H.push_back(H.front());
    }
}

}  // namespace

ThickQuadraticChain fitThickQuadratics(const std::vector<Vec2>& points, const std::vector<double>& halfWidths, bool closed, double tolerance)
{
    std::vector<Vec2> P;
    std::vector<double> H;
    openUp(points, halfWidths, closed, P, H);
    ThickQuadraticChain out;
    const int n = static_cast<int>(P.size());
    if (n < 2) return out;
    constexpr int longestRun = 256;  // keeps the search linear in the vertices
    out.vertexParameter.assign(static_cast<size_t>(n), 0.0);
    int quads = 0;
    for (int i = 0; i < n - 1;) {
        int j = i + 1;
        std::vector<double> t = chordParameters(P, i, j);
        Quad best = leastSquares(P, H, i, j, t);
        std::vector<double> bestT = t;
        while (tolerance > 0 && j + 1 < n && j + 1 - i <= longestRun) {
            t = chordParameters(P, i, j + 1);
            const Quad q = leastSquares(P, H, i, j + 1, t);
            if (!fits(q, P, H, i, j + 1, t, tolerance)) break;
            best = q;
            bestT = t;
            ++j;
        }
        append(out, best);
        for (int k = i; k <= j; ++k) out.vertexParameter[k] = quads + bestT[k - i];
        ++quads;
        out.vertexParameter[j] = quads;
        i = j;
    }
    return out;
}

ThickQuadraticChain chainFromParameters(const std::vector<Vec2>& points, const std::vector<double>& halfWidths, bool closed,
                                        const std::vector<double>& g)
{
    std::vector<Vec2> P;
    std::vector<double> H;
    openUp(points, halfWidths, closed, P, H);
    ThickQuadraticChain out;
    const int n = static_cast<int>(P.size());
    if (n < 2 || g.size() != P.size()) return out;
    auto whole = [&](int k) { return std::abs(g[k] - std::round(g[k])) < 1e-7; };
    auto degenerate = [&](int k, long count) {  // quadratics the flattening merged into vertex k
        for (long d = 0; d < count; ++d) append(out, Quad{P[k], P[k], P[k], H[k], H[k], H[k]});
    };
    degenerate(0, std::lround(g[0]));
    for (int a = 0; a < n - 1;) {
        int b = a + 1;
        while (b < n - 1 && !whole(b)) ++b;
        const long qa = std::lround(std::floor(g[a] + 1e-7));
        std::vector<double> t(static_cast<size_t>(b - a + 1), 0.0);
        for (int k = a + 1; k < b; ++k) t[k - a] = std::clamp(g[k] - static_cast<double>(qa), 0.0, 1.0);
        t.back() = 1.0;
        append(out, leastSquares(P, H, a, b, t));
        degenerate(b, std::lround(g[b]) - qa - 1);
        a = b;
    }
    out.vertexParameter = g;
    return out;
}

}  // namespace toonalgo
