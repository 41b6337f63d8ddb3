// Internal to the inbetween toolset: strokes sampled uniformly in arc length (complex coordinates), E of
// seed 6.3.2 and the displacement of corresponding samples, shared by matching and global motion.
#pragma once

#include "toonalgo/core/arc_length.h"
#include "toonalgo/core/resample.h"
#include "toonalgo/core/stroke_graph.h"
#include "toonalgo/inbetween/global_motion.h"

#include <complex>
#include <limits>
#include <vector>

namespace toonalgo::detail {

using C = std::complex<double>;
inline C cx(const Vec2& p) { return {p.x(), p.y()}; }

struct Sampled {
    std::vector<C> p;
    double length = 0;
    bool closed = false;
};

inline Sampled sample(const Stroke& s, int n)
{
    Sampled out;
    out.closed = s.closed;
    out.length = strokeLength(s);
    const Stroke r = resampleCount(s, n);
    for (const Vec2& q : r.points) out.p.push_back(cx(q));
    return out;
}

inline double triangleArea(C a, C b, C c) { return 0.5 * std::abs(std::imag(std::conj(b - a) * (c - a))); }

// The index into B's samples of the k-th sample in A's order: reversed, and for loops started `shift`
// samples later.
inline int orientedIndex(int k, int n, bool closed, bool reversed, int shift)
{
    int j = reversed ? (closed ? (n - k) % n : n - 1 - k) : k;
    if (closed) j = (j + shift) % n;
    return j;
}

// B's samples in the order that corresponds to A's.
inline std::vector<C> oriented(const Sampled& b, bool reversed, int shift)
{
    const int n = static_cast<int>(b.p.size());
    std::vector<C> q(n);
    for (int k = 0; k < n; ++k) q[k] = b.p[orientedIndex(k, n, b.closed, reversed, shift)];
    return q;
}

// The least-squares similarity to ≈ z·from + c of corresponding points (z stays 1 when the points of
// `from` spread less than minSpread, their summed squared distance to their centroid).
inline void leastSquaresSimilarity(const std::vector<C>& from, const std::vector<C>& to, double minSpread, C& z, C& c)
{
    const int n = static_cast<int>(from.size());
    C cf(0, 0), ct(0, 0);
    for (int k = 0; k < n; ++k) { ct += to[k]; cf += from[k]; }
    cf /= double(n);
    ct /= double(n);
    C num(0, 0);
    double den = 0;
    for (int k = 0; k < n; ++k) {
        num += (to[k] - ct) * std::conj(from[k] - cf);
        den += std::norm(from[k] - cf);
    }
    z = den > minSpread ? num / den : C(1, 0);
    c = ct - z * cf;
}

// E = (E_A + E_L²) / (L_A + L_B)², B taken reversed / shifted as asked. Matching calls it ~10⁵ times
// for 505-stroke keys: B's samples are read in place (no oriented copy), in the order and with the
// arithmetic of oriented() + leastSquaresSimilarity(), so the value is the same to the last bit.
inline double errorOf(const Sampled& a, const Sampled& b, bool reversed, int shift)
{
    const int n = static_cast<int>(a.p.size());
    if (n < 2 || static_cast<int>(b.p.size()) != n) return std::numeric_limits<double>::infinity();
    const auto q = [&](int k) -> const C& { return b.p[orientedIndex(k, n, b.closed, reversed, shift)]; };
    // Endpoint alignment: the similarity taking B's ends onto A's (loops: the least-squares similarity).
    C z(1, 0), t0(0, 0);
    if (!a.closed) {
        const C chordB = q(n - 1) - q(0), chordA = a.p[n - 1] - a.p[0];
        if (std::abs(chordB) > 1e-12 && std::abs(chordA) > 1e-12) z = chordA / chordB;
        t0 = a.p[0] - z * q(0);
    } else {
        C cf(0, 0), ct(0, 0);
        for (int k = 0; k < n; ++k) { ct += a.p[k]; cf += q(k); }
        cf /= double(n);
        ct /= double(n);
        C num(0, 0);
        double den = 0;
        for (int k = 0; k < n; ++k) {
            num += (a.p[k] - ct) * std::conj(q(k) - cf);
            den += std::norm(q(k) - cf);
        }
        z = den > 1e-12 ? num / den : C(1, 0);
        t0 = ct - z * cf;
    }
    double area = 0;
    const int quads = a.closed ? n : n - 1;
    const C q0 = z * q(0) + t0;
    C qk = q0;
    for (int k = 0; k < quads; ++k) {
        const int k1 = (k + 1) % n;
        const C qk1 = k1 == 0 ? q0 : z * q(k1) + t0;
        area += triangleArea(a.p[k], a.p[k1], qk1) + triangleArea(a.p[k], qk1, qk);
        qk = qk1;
    }
    const double el = a.length - b.length;
    const double sum = a.length + b.length;
    return sum > 0 ? (area + el * el) / (sum * sum) : std::numeric_limits<double>::infinity();
}

// Mean squared displacement of corresponding samples over diag²: E is blind to position (and a straight
// stroke matches its own reverse), so seeds and their orientation also prefer what moved least.
inline double displacement(const Sampled& a, const Sampled& b, bool reversed, int shift, double diag)
{
    const int n = static_cast<int>(a.p.size());
    double sum = 0;
    for (int k = 0; k < n; ++k) sum += std::norm(a.p[k] - b.p[orientedIndex(k, n, b.closed, reversed, shift)]);
    return sum / (n * diag * diag);
}

// The same once A is moved by the global motion z·p + c: the residual displacement, over diag².
inline double residual(const Sampled& a, const Sampled& b, bool reversed, int shift, C z, C c, double diag)
{
    const int n = static_cast<int>(a.p.size());
    double sum = 0;
    for (int k = 0; k < n; ++k) sum += std::norm(z * a.p[k] + c - b.p[orientedIndex(k, n, b.closed, reversed, shift)]);
    return sum / (n * diag * diag);
}

// A's samples moved by the global motion z·p + c (its length scaled by |z|): E of a moved stroke against
// its partner no longer counts the drawing's own scale change as dissimilarity.
inline Sampled moved(const Sampled& s, C z, C c)
{
    Sampled out = s;
    for (C& p : out.p) p = z * p + c;
    out.length *= std::abs(z);
    return out;
}

inline C centroidOf(const Sampled& s)
{
    C c(0, 0);
    for (const C& p : s.p) c += p;
    return s.p.empty() ? c : c / double(s.p.size());
}

// estimateGlobalMotion on strokes sampled already (all with the same count; diag: the canvas diagonal).
GlobalMotion globalMotionOf(const std::vector<Sampled>& a, const std::vector<Sampled>& b, double diag);

}  // namespace toonalgo::detail
