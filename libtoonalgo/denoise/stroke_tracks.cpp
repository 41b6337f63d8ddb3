// Stroke tracks between two frames: one-to-one pairs whose inbetween stays on the ink, held strokes
// for the rest (seed 7.3.3 and 7.5.2; issue 15).
#include "toonalgo/denoise/stroke_tracks.h"

#include "toonalgo/core/arc_length.h"
#include "toonalgo/core/build_nodes.h"
#include "toonalgo/core/point_kdtree.h"
#include "toonalgo/core/resample.h"
#include "toonalgo/core/spatial_index.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>
#include <map>

namespace toonalgo {
namespace {

using Complex = std::complex<double>;
Complex toComplex(const Vec2& p) { return {p.x(), p.y()}; }
Vec2 toVec(const Complex& z) { return {z.real(), z.imag()}; }

// h(A, B) = max_a min_b |a − b| over vertices (the seed's Hausdorff component, 7.3.3).
double directedHausdorff(const Polyline& a, const Polyline& b)
{
    double worst = 0;
    for (const Vec2& p : a) {
        double best = std::numeric_limits<double>::infinity();
        for (const Vec2& q : b) best = std::min(best, (p - q).squaredNorm());
        worst = std::max(worst, best);
    }
    return std::sqrt(worst);
}

Polyline measureSamples(const Stroke& s)
{
    return resampleCount(s, std::clamp(static_cast<int>(strokeLength(s) / 2.0) + 1, 3, 48)).points;
}

Vec2 centroid(const Polyline& p)
{
    Vec2 c(0, 0);
    for (const Vec2& q : p) c += q;
    return c / std::max<size_t>(1, p.size());
}

double signedArea(const Polyline& p)
{
    double a = 0;
    for (size_t k = 0; k < p.size(); ++k) {
        const Vec2 &u = p[k], &v = p[(k + 1) % p.size()];
        a += u.x() * v.y() - u.y() * v.x();
    }
    return 0.5 * a;
}

double sumDistance(const Polyline& a, const Polyline& b, bool reversed, int shift)
{
    const int n = static_cast<int>(a.size());
    double d = 0;
    for (int k = 0; k < n; ++k) {
        const int j = ((reversed ? n - 1 - k : k) + shift) % n;
        d += (a[k] - b[j]).norm();
    }
    return d;
}

// The index of b's sample that corresponds to a[k], for every k: the orientation (and a loop's start)
// that brings the deformed stroke closest, read while the frames overlap (7.5.2).
std::vector<int> correspondence(const Polyline& deformedA, const Polyline& b, bool closed, bool& rev)
{
    const int n = static_cast<int>(b.size());
    rev = false;
    int shift = 0;
    if (closed) {
        rev = (signedArea(deformedA) > 0) != (signedArea(b) > 0);
        double best = std::numeric_limits<double>::infinity();
        for (int s = 0; s < n; ++s) {
            const double d = sumDistance(deformedA, b, rev, s);
            if (d < best) { best = d; shift = s; }
        }
    } else {
        rev = sumDistance(deformedA, b, true, 0) < sumDistance(deformedA, b, false, 0);
    }
    std::vector<int> index(n);
    for (int k = 0; k < n; ++k) index[k] = ((rev ? n - 1 - k : k) + shift) % n;
    return index;
}

// Per-vertex pull of a polyline onto some ink (within `radius`), averaged over ±4 neighbours so that a
// stroke slides as a whole instead of kinking where its vertices find different strokes (Fig. 7.8).
std::vector<Vec2> inkPull(const Polyline& pts, const StrokeIndex& ink, double radius)
{
    const int n = static_cast<int>(pts.size());
    std::vector<Vec2> raw(n, Vec2(0, 0));
    std::vector<char> hit(n, 0);
    for (int k = 0; k < n; ++k) {
        const NearestHit h = ink.nearest(pts[k], radius);
        if (h.stroke >= 0) { raw[k] = h.point - pts[k]; hit[k] = 1; }
    }
    std::vector<Vec2> out(n, Vec2(0, 0));
    for (int k = 0; k < n; ++k) {
        Vec2 sum(0, 0);
        int count = 0;
        for (int j = std::max(0, k - 4); j <= std::min(n - 1, k + 4); ++j)
            if (hit[j]) { sum += raw[j]; ++count; }
        if (count) out[k] = sum / count;
    }
    return out;
}

// p with p + M(p) = x (fixed point; the field is smooth and small against the lattice).
Vec2 inverseMotion(const MotionField& m, const Vec2& x)
{
    Vec2 p = x - m.at(x);
    for (int k = 0; k < 8; ++k) p = x - m.at(p);
    return p;
}

bool onInk(const StrokeIndex& ink, int stroke, const Vec2& p, double tol)
{
    for (const NearestHit& h : ink.within(p, tol))
        if (h.stroke == stroke) return true;
    return false;
}

// The least-squares similarity z·p + c of a onto q (same count); a translation for a point-like a.
void similarityOnto(const Polyline& a, const Polyline& q, Complex& z, Complex& c)
{
    const int n = static_cast<int>(a.size());
    Complex ca(0, 0), cq(0, 0);
    for (int k = 0; k < n; ++k) { ca += toComplex(a[k]); cq += toComplex(q[k]); }
    ca /= n;
    cq /= n;
    Complex num(0, 0);
    double den = 0;
    for (int k = 0; k < n; ++k) {
        const Complex A = toComplex(a[k]) - ca;
        num += std::conj(A) * (toComplex(q[k]) - cq);
        den += std::norm(A);
    }
    z = den > 1e-12 ? num / den : Complex(1, 0);
    c = cq - z * ca;
}

}  // namespace

Polyline spiralBlend(const Polyline& a, const Polyline& b, double t)
{
    if (t <= 0 || a.empty()) return a;
    if (t >= 1) return b;
    return spiralBlend(a, b, std::vector<double>(a.size(), t));
}

Polyline spiralBlend(const Polyline& a, const Polyline& b, const std::vector<double>& t)
{
    if (a.empty()) return a;
    const int n = static_cast<int>(a.size());
    Complex alpha, beta;  // S(z) = αz + β, α the scale·rotation of a onto b
    similarityOnto(a, b, alpha, beta);
    const bool translation = std::abs(Complex(1, 0) - alpha) < 1e-9;
    const Complex fixed = translation ? Complex(0, 0) : beta / (Complex(1, 0) - alpha);
    Polyline out(n);
    for (int k = 0; k < n; ++k) {
        const double tk = t[k];
        if (tk <= 0) { out[k] = a[k]; continue; }
        if (tk >= 1) { out[k] = b[k]; continue; }
        const Complex alphaT = std::polar(std::pow(std::abs(alpha), tk), tk * std::arg(alpha));
        const Complex z = toComplex(a[k]);
        const Complex moved = translation ? z + tk * beta : fixed + alphaT * (z - fixed);  // S_t (eq. 6.3's spiral)
        const Complex residual = toComplex(b[k]) - (alpha * z + beta);
        out[k] = toVec(moved + tk * residual);
    }
    return out;
}


Polyline pathBlend(const Polyline& a, const Polyline& b, double t, const MotionField* steps, int count, int at)
{
    if (!steps || at <= 0 || at >= count || a.empty()) return spiralBlend(a, b, t);
    const int n = static_cast<int>(a.size());
    Polyline q = a, atFrame;
    for (int s = 0; s < count; ++s) {
        for (Vec2& p : q) p += steps[s].at(p);
        if (s + 1 == at) atFrame = q;
    }
    Complex z, c, z1, c1;
    similarityOnto(a, atFrame, z, c);
    similarityOnto(a, q, z1, c1);
    Polyline out(n);
    for (int k = 0; k < n; ++k) {
        const Complex p = toComplex(a[k]);
        out[k] = toVec(z * p + c + t * (toComplex(b[k]) - (z1 * p + c1)));
    }
    return out;
}

std::vector<Vec2> pathBulges(const StrokeTracks& tracks, const MotionField* steps, int count, const std::vector<double>& t)
{
    std::vector<Vec2> out(tracks.tracks.size(), Vec2(0, 0));
    if (!steps || count < 2 || static_cast<int>(t.size()) < count - 1) return out;
    for (size_t i = 0; i < tracks.tracks.size(); ++i) {
        const StrokeTrack& tr = tracks.tracks[i];
        if (tr.start.size() < 2) continue;
        Vec2 num(0, 0);
        double den = 0;
        for (int k = 1; k < count; ++k) {
            const double tk = std::clamp(t[k - 1], 0.0, 1.0), w = tk * (1 - tk);
            const Polyline path = pathBlend(tr.start, tr.end, tk, steps, count, k), spiral = spiralBlend(tr.start, tr.end, tk);
            Vec2 offset(0, 0);
            for (size_t v = 0; v < path.size(); ++v) offset += path[v] - spiral[v];
            num += w * offset / static_cast<double>(path.size());
            den += w * w;
        }
        if (den > 1e-12) out[i] = num / den;
    }
    return out;
}

StrokeTracks buildTracks(const StrokeGraph& f1, const StrokeGraph& f2, const MotionField& motion, const TrackParams& params)
{
    StrokeTracks out;
    const StrokeGraph d1 = deformFrame(motion, f1);
    const StrokeIndex ink2(f2), ink1(d1);
    // The sketches' noise: how far the deformed F1 lies from F2's ink, typically.
    std::vector<double> dist;
    for (const Stroke& s : d1.strokes())
        for (const Vec2& p : s.points) dist.push_back(ink2.nearest(p).distance);
    if (!dist.empty()) {
        std::nth_element(dist.begin(), dist.begin() + dist.size() / 2, dist.end());
        out.noise = std::isfinite(dist[dist.size() / 2]) ? dist[dist.size() / 2] : 0.0;
    }
    const double tol = out.tolerance = std::max(params.minTolerance, params.pairTolerance * out.noise);
    const double reach = std::max(params.minPullRadius, params.pullRadius * out.noise);

    // Candidates: each stroke of D(M, F1) with the 12 strokes of F2 whose centroids are nearest, ranked
    // by the seed's measure h(s1, s2)·h(s2, s1).
    const int n1 = d1.strokeCount(), n2 = f2.strokeCount();
    std::vector<Polyline> s1(n1), s2(n2);
    std::vector<Vec2> c2(n2);
    for (int i = 0; i < n1; ++i) s1[i] = measureSamples(d1.stroke(i));
    for (int j = 0; j < n2; ++j) { s2[j] = measureSamples(f2.stroke(j)); c2[j] = centroid(s2[j]); }
    struct Candidate { double measure; int i, j; };
    std::vector<Candidate> candidates;
    if (n2 > 0) {
        const PointKdTree tree(c2);
        for (int i = 0; i < n1; ++i)
            for (const auto& [j, d2] : tree.nearest(centroid(s1[i]), 12)) {
                const int jj = static_cast<int>(j);
                candidates.push_back({directedHausdorff(s1[i], s2[jj]) * directedHausdorff(s2[jj], s1[i]), i, jj});
            }
    }
    std::sort(candidates.begin(), candidates.end(), [](const Candidate& a, const Candidate& b) {
        return a.measure < b.measure || (a.measure == b.measure && (a.i < b.i || (a.i == b.i && a.j < b.j)));
    });
    // One to one, best measure first, where the halfway stroke stays on the pair's ink.
    std::vector<char> used1(n1, 0), used2(n2, 0);
    for (const Candidate& c : candidates) {
        if (used1[c.i] || used2[c.j]) continue;
        const Stroke &a = f1.stroke(c.i), &ad = d1.stroke(c.i), &b = f2.stroke(c.j);
        if (a.closed != b.closed) continue;
        const int count = std::clamp(static_cast<int>(std::max(strokeLength(ad), strokeLength(b)) / 2.0) + 1, 8, 400);
        const Stroke ra = resampleCount(a, count), rad = resampleCount(ad, count), rb = resampleCount(b, count);
        bool reversed = false;
        const std::vector<int> index = correspondence(rad.points, rb.points, b.closed, reversed);
        Polyline bb(count);
        for (int k = 0; k < count; ++k) bb[k] = rb.points[index[k]];
        bool ok = true;
        for (int k = 0; k < count && ok; ++k) {
            const Vec2 half = 0.5 * (rad.points[k] + bb[k]);
            ok = onInk(ink1, c.i, half, tol) || onInk(ink2, c.j, half, tol);
        }
        if (!ok) continue;
        used1[c.i] = used2[c.j] = 1;
        StrokeTrack tr;
        tr.first = c.i;
        tr.second = c.j;
        tr.closed = a.closed;
        tr.reversed = reversed;
        tr.start = ra.points;
        tr.end = bb;
        tr.widthStart = ra.width;
        for (int k = 0; k < count; ++k) tr.widthEnd.push_back(rb.width[index[k]]);
        tr.color = a.color;
        tr.label = a.label;
        out.tracks.push_back(std::move(tr));
        ++out.paired;
    }
    // Held strokes of F1: along M, sliding onto F2's ink; shown in the first half.
    for (int i = 0; i < n1; ++i) {
        if (used1[i]) continue;
        const Stroke& a = f1.stroke(i);
        StrokeTrack tr;
        tr.first = i;
        tr.closed = a.closed;
        tr.start = a.points;
        tr.end = d1.stroke(i).points;
        const std::vector<Vec2> pull = inkPull(tr.end, ink2, reach);
        for (size_t k = 0; k < tr.end.size(); ++k) tr.end[k] += pull[k];
        tr.widthStart = tr.widthEnd = a.width;
        tr.shownTo = params.switchTime;
        tr.color = a.color;
        tr.label = a.label;
        out.tracks.push_back(std::move(tr));
        ++out.heldFirst;
    }
    // Held strokes of F2: back along M, sliding onto F1's ink; shown in the second half.
    for (int j = 0; j < n2; ++j) {
        if (used2[j]) continue;
        const Stroke& b = f2.stroke(j);
        StrokeTrack tr;
        tr.second = j;
        tr.closed = b.closed;
        tr.end = b.points;
        const std::vector<Vec2> pull = inkPull(b.points, ink1, reach);
        tr.start.resize(b.points.size());
        for (size_t k = 0; k < b.points.size(); ++k) tr.start[k] = inverseMotion(motion, b.points[k] + pull[k]);
        tr.widthStart = tr.widthEnd = b.width;
        tr.shownFrom = params.switchTime;
        tr.color = b.color;
        tr.label = b.label;
        out.tracks.push_back(std::move(tr));
        ++out.heldSecond;
    }
    return out;
}

Stroke trackStrokeAt(const StrokeTrack& tr, double t, Vec2 bulge)
{
    Stroke s;
    s.points = spiralBlend(tr.start, tr.end, t);
    if (bulge != Vec2::Zero())
        for (Vec2& p : s.points) p += t * (1 - t) * bulge;
    s.width.resize(s.points.size());
    for (size_t k = 0; k < s.points.size(); ++k) s.width[k] = (1 - t) * tr.widthStart[k] + t * tr.widthEnd[k];
    s.closed = tr.closed;
    s.color = tr.color;
    s.label = tr.label;
    return s;
}

std::vector<int> shownTracks(const StrokeTracks& tracks, double t)
{
    std::vector<int> shown;
    for (size_t i = 0; i < tracks.tracks.size(); ++i) {
        const StrokeTrack& tr = tracks.tracks[i];
        if (t >= tr.shownFrom && (t < tr.shownTo || (tr.shownTo >= 1 && t >= 1)) && tr.start.size() >= 2) shown.push_back(static_cast<int>(i));
    }
    return shown;
}

StrokeGraph trackFrame(const StrokeTracks& tracks, double t, double canvasWidth, double canvasHeight, const std::vector<Vec2>* bulges)
{
    std::vector<Stroke> strokes;
    for (const int i : shownTracks(tracks, t))
        strokes.push_back(trackStrokeAt(tracks.tracks[i], t, bulges && i < static_cast<int>(bulges->size()) ? (*bulges)[i] : Vec2(Vec2::Zero())));
    return graphFromStrokes(std::move(strokes), canvasWidth, canvasHeight, 1e-9);
}

std::vector<StrokeCorrespondence> pairEveryStroke(const StrokeGraph& d1, const StrokeGraph& f2)
{
    std::vector<Polyline> s1, s2;
    std::vector<Vec2> c2;
    for (const Stroke& s : d1.strokes()) s1.push_back(measureSamples(s));
    for (const Stroke& s : f2.strokes()) {
        s2.push_back(measureSamples(s));
        c2.push_back(centroid(s2.back()));
    }
    std::vector<Vec2> c1;
    for (const Polyline& p : s1) c1.push_back(centroid(p));
    auto measure = [&](int i, int j) { return directedHausdorff(s1[i], s2[j]) * directedHausdorff(s2[j], s1[i]); };
    auto orient = [&](int i, int j) {
        const Polyline &a = s1[i], &b = s2[j];
        const double same = (a.front() - b.front()).norm() + (a.back() - b.back()).norm();
        const double flipped = (a.front() - b.back()).norm() + (a.back() - b.front()).norm();
        return flipped < same;  // relative orientation, read while the frames overlap (7.5.2)
    };
    std::map<std::pair<int, int>, double> chosen;
    // Best partner of every stroke, in both directions (no stroke of either frame is lost). Candidates:
    // the strokes with the nearest centroids — the frames overlap after deformation.
    auto bestPartners = [&](const std::vector<Vec2>& from, const std::vector<Vec2>& to, bool forward) {
        if (to.empty()) return;
        const PointKdTree tree(to);
        for (size_t i = 0; i < from.size(); ++i) {
            int best = -1;
            double bestM = std::numeric_limits<double>::infinity();
            for (const auto& [j, d2] : tree.nearest(from[i], 12)) {
                const int a = forward ? static_cast<int>(i) : static_cast<int>(j);
                const int b = forward ? static_cast<int>(j) : static_cast<int>(i);
                const double m = measure(a, b);
                if (m < bestM) { bestM = m; best = static_cast<int>(j); }
            }
            if (best < 0) continue;
            const std::pair<int, int> key = forward ? std::pair{static_cast<int>(i), best} : std::pair{best, static_cast<int>(i)};
            chosen[key] = bestM;
        }
    };
    bestPartners(c1, c2, true);
    bestPartners(c2, c1, false);
    std::vector<StrokeCorrespondence> out;
    for (const auto& [ij, m] : chosen) out.push_back({ij.first, ij.second, orient(ij.first, ij.second), m});
    return out;
}

std::vector<StrokeCorrespondence> pairStrokes(const StrokeGraph& d1, const StrokeGraph& f2, const TrackParams& params)
{
    std::vector<StrokeCorrespondence> out;
    for (const StrokeTrack& tr : buildTracks(d1, f2, MotionField{}, params).tracks)
        if (tr.first >= 0 && tr.second >= 0) out.push_back({tr.first, tr.second, tr.reversed, 0.0});
    return out;
}

}  // namespace toonalgo
