// No wild inbetweens: the checks of an interpolated stroke against its key strokes, and safe fallbacks.
#include "toonalgo/inbetween/stroke_guard.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <limits>

namespace toonalgo {
namespace {

using C = std::complex<double>;
C cx(const Vec2& p) { return {p.x(), p.y()}; }

double polylineLength(const Vec2* p, int n, bool closed)
{
    double L = 0;
    for (int k = 0; k + 1 < n; ++k) L += (p[k + 1] - p[k]).norm();
    if (closed && n > 2) L += (p[0] - p[n - 1]).norm();
    return L;
}

double cross(const Vec2& u, const Vec2& v) { return u.x() * v.y() - u.y() * v.x(); }

double segmentDistance2(const Vec2& p, const Vec2& a, const Vec2& b)
{
    const Vec2 ab = b - a;
    const double len2 = ab.squaredNorm();
    const double u = len2 > 0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
    return (p - (a + u * ab)).squaredNorm();
}

double segmentDistance(const Vec2& p, const Vec2& a, const Vec2& b) { return std::sqrt(segmentDistance2(p, a, b)); }

bool insideTriangle(const Vec2& p, const Vec2& a, const Vec2& b, const Vec2& c)
{
    const double d1 = cross(b - a, p - a), d2 = cross(c - b, p - b), d3 = cross(a - c, p - c);
    const bool neg = d1 < 0 || d2 < 0 || d3 < 0, pos = d1 > 0 || d2 > 0 || d3 > 0;
    return !(neg && pos);
}

// Distance from p to the union of the quads a_k a_{k+1} b_{k+1} b_k (each as two triangles).
double sweepDistance(const Vec2& p, const Polyline& a, const Polyline& b, bool closed)
{
    const int n = static_cast<int>(a.size());
    const int quads = closed ? n : n - 1;
    double best = std::numeric_limits<double>::infinity();
    for (int k = 0; k < quads; ++k) {
        const int k1 = (k + 1) % n;
        if (insideTriangle(p, a[k], a[k1], b[k1]) || insideTriangle(p, a[k], b[k1], b[k])) return 0;
        best = std::min({best, segmentDistance(p, a[k], a[k1]), segmentDistance(p, b[k], b[k1]), segmentDistance(p, a[k], b[k]),
                         segmentDistance(p, a[k1], b[k1])});
    }
    if (n == 1) best = segmentDistance(p, a[0], b[0]);
    return best;
}

void pinEnds(Polyline& out, const Vec2* start, const Vec2* end)
{
    const int n = static_cast<int>(out.size());
    if (n == 0 || (!start && !end)) return;
    const Vec2 d0 = start ? Vec2(*start - out.front()) : Vec2(0, 0), d1 = end ? Vec2(*end - out.back()) : Vec2(0, 0);
    for (int k = 0; k < n; ++k) {
        const double s = n > 1 ? static_cast<double>(k) / (n - 1) : 0.0;
        out[k] += (1 - s) * d0 + s * d1;
    }
}

// An upper bound of totalTurning: |θ| ≤ |tan θ| = |u × v| / (u · v) while the turn is under π/2, and
// |θ| ≤ π otherwise. Within 0.1 % of the exact sum for smooth strokes (θ of a few degrees a vertex).
double turningBound(const Vec2* p, int n, bool closed)
{
    double total = 0;
    Vec2 prev(0, 0), first(0, 0);
    bool havePrev = false;
    const int edges = closed ? n : n - 1;
    auto turn = [](const Vec2& u, const Vec2& v) {
        const double d = u.dot(v);
        return d > 0 ? std::min(M_PI, std::abs(cross(u, v)) / d) : M_PI;
    };
    for (int k = 0; k < edges; ++k) {
        const Vec2 e = p[(k + 1) % n] - p[k];
        if (e.squaredNorm() < 1e-18) continue;  // as totalTurning: a repeated vertex has no direction
        if (havePrev) total += turn(prev, e);
        else first = e;
        prev = e;
        havePrev = true;
    }
    if (closed && havePrev) total += turn(prev, first);
    return total;
}

}  // namespace

std::string GuardVerdict::reason() const
{
    char buf[160];
    switch (failed) {
    case GuardTest::None: return "";
    case GuardTest::Length: std::snprintf(buf, sizeof buf, "length %.1f px outside the keys' range (limit %.1f px)", value, limit); break;
    case GuardTest::Turning: std::snprintf(buf, sizeof buf, "turning %.2f rad > %.2f rad", value, limit); break;
    case GuardTest::Distance: std::snprintf(buf, sizeof buf, "distance %.1f px from the swept region > %.1f px", value, limit); break;
    }
    return buf;
}

double totalTurning(const Vec2* p, int n, bool closed)
{
    double total = 0;
    Vec2 prev(0, 0);
    bool havePrev = false;
    const int edges = closed ? n : n - 1;
    Vec2 first(0, 0);
    for (int k = 0; k < edges; ++k) {
        const Vec2 e = p[(k + 1) % n] - p[k];
        if (e.squaredNorm() < 1e-18) continue;  // repeated vertex: no direction
        if (havePrev) total += std::abs(std::atan2(cross(prev, e), prev.dot(e)));
        else first = e;
        prev = e;
        havePrev = true;
    }
    if (closed && havePrev) total += std::abs(std::atan2(cross(prev, first), prev.dot(first)));
    return total;
}

StrokeGuard::StrokeGuard(const Polyline& a, const Polyline& b, bool closed, StrokeGuardParams params) : a_(a), b_(b), closed_(closed), p_(params)
{
    const int n = static_cast<int>(std::min(a_.size(), b_.size()));
    a_.resize(n);
    b_.resize(n);
    const double la = polylineLength(a_.data(), n, closed), lb = polylineLength(b_.data(), n, closed);
    lenLo_ = std::max(0.0, std::min(la, lb) / p_.lengthRatio - p_.slack);
    lenHi_ = std::max(la, lb) * p_.lengthRatio + p_.slack;
    turnMax_ = std::max(totalTurning(a_.data(), n, closed), totalTurning(b_.data(), n, closed)) + p_.turningSlack;
    double D = 0;
    for (int k = 0; k < n; ++k) D = std::max(D, (b_[k] - a_[k]).norm());
    margin_ = p_.slack + p_.sweepShare * D;
}

GuardVerdict StrokeGuard::check(const Polyline& inbetween, bool closed) const
{
    return check(inbetween.data(), static_cast<int>(inbetween.size()), closed);
}

GuardVerdict StrokeGuard::check(const Vec2* q, int n, bool closed) const
{
    GuardVerdict v;
    if (a_.empty() || n < 1) return v;
    const double L = polylineLength(q, n, closed);
    if (!(L >= lenLo_ && L <= lenHi_)) {  // also catches NaN
        v.failed = GuardTest::Length;
        v.value = L;
        v.limit = L < lenLo_ ? lenLo_ : lenHi_;
        return v;
    }
    // Σ|tan θ| (π where an edge turns back) bounds the turning from above for a division a vertex; only
    // strokes it does not clear pay the exact atan2 sum.
    const double T = turningBound(q, n, closed) <= turnMax_ ? 0.0 : totalTurning(q, n, closed);
    if (T > turnMax_) {
        v.failed = GuardTest::Turning;
        v.value = T;
        v.limit = turnMax_;
        return v;
    }
    // Cheap first: a vertex near the straight blend of the key vertex at its arc-length share is in the
    // sweep's margin already; only the others are measured against every quad.
    const int m = static_cast<int>(a_.size());
    double worst = 0;
    for (int k = 0; k < n; ++k) {
        const int j = n == m ? k : n > 1 ? static_cast<int>(std::lround(static_cast<double>(k) * (m - 1) / (n - 1))) : 0;
        if (segmentDistance2(q[k], a_[j], b_[j]) <= margin_ * margin_) continue;
        worst = std::max(worst, sweepDistance(q[k], a_, b_, closed_));
        if (worst > margin_) break;
    }
    if (worst > margin_) {
        v.failed = GuardTest::Distance;
        v.value = worst;
        v.limit = margin_;
    }
    return v;
}

Polyline safeInbetween(const Polyline& a, const Polyline& b, double t, const Vec2* start, const Vec2* end)
{
    const int n = static_cast<int>(std::min(a.size(), b.size()));
    Polyline out(n);
    if (n == 0) return out;
    C ca(0, 0), cb(0, 0);
    for (int k = 0; k < n; ++k) { ca += cx(a[k]); cb += cx(b[k]); }
    ca /= double(n);
    cb /= double(n);
    C num(0, 0);
    double den = 0;
    for (int k = 0; k < n; ++k) {
        num += (cx(b[k]) - cb) * std::conj(cx(a[k]) - ca);
        den += std::norm(cx(a[k]) - ca);
    }
    const C z = den > 1e-18 && std::abs(num) > 1e-18 ? num / den : C(1, 0);
    // B mapped back into A's frame, blended, then moved by z^t about the centroid on its spiral.
    const C zt = std::polar(std::pow(std::abs(z), t), std::arg(z) * t);
    // The centroid moves on the spiral through ca and cb (eq. 6.2–6.3), a line for a pure translation.
    const C det = C(1, 0) - z;
    const C ct = std::norm(det) < 1e-18 ? (1 - t) * ca + t * cb : (cb - z * ca) / det + zt * (ca - (cb - z * ca) / det);
    for (int k = 0; k < n; ++k) {
        const C back = (cx(b[k]) - cb) / z + ca;
        const C blend = (1 - t) * cx(a[k]) + t * back;
        const C q = ct + zt * (blend - ca);
        out[k] = Vec2(q.real(), q.imag());
    }
    pinEnds(out, start, end);
    return out;
}

Polyline linearInbetween(const Polyline& a, const Polyline& b, double t, const Vec2* start, const Vec2* end)
{
    const int n = static_cast<int>(std::min(a.size(), b.size()));
    Polyline out(n);
    for (int k = 0; k < n; ++k) out[k] = (1 - t) * a[k] + t * b[k];
    pinEnds(out, start, end);
    return out;
}

}  // namespace toonalgo
