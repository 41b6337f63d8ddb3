// bench_vectorize selection — how well Algorithm 1 (seed 4.4.3) tells continuations from sharp turns,
// the seed's "Selection Scheme Accuracy" and Fig. 4.13 (misclassified candidates against t).
//
// The seed labelled 2000 candidates by hand. Here the exact centerlines of Tabler icons label them: a
// continuous candidate between entries a and b is a *continuation* when one ground-truth stroke passes
// within tol = w/2 + 1 px of both entry points and runs between them without a corner (its direction
// turns less than 35° over any w/2 of arc) and without a detour (its length there is under π·R + 2·tol,
// R the region's radius). Everything else — a right angle, two different strokes — is a *sharp turn*.
#include "toonalgo/core/resample.h"
#include "toonalgo/vectorize/vectorize.h"
#include "vectorize_icons.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

namespace toonalgo {
namespace {

struct Labelled {
    double alpha = 0;      // stroke-curvature (degrees)
    double turn = 0;       // angle between the two entry tangents (0: straight through), degrees
    bool continuation = false;
};

// Nearest sample of `q` on the samples `s`: index and distance.
std::pair<size_t, double> nearestSample(const Polyline& s, const Vec2& q)
{
    size_t best = 0;
    double d = 1e300;
    for (size_t i = 0; i < s.size(); ++i)
        if (const double e = (s[i] - q).norm(); e < d) d = e, best = i;
    return {best, d};
}

// Largest turn (degrees) of the 0.5 px samples `s` between indices lo..hi, over windows of m samples.
double largestTurn(const Polyline& s, size_t lo, size_t hi, size_t m, bool closed)
{
    const long n = static_cast<long>(s.size());
    auto at = [&](long i) { return closed ? s[((i % n) + n) % n] : s[std::clamp(i, 0L, n - 1)]; };
    double worst = 0;
    for (long i = static_cast<long>(lo); i <= static_cast<long>(hi); ++i) {
        const Vec2 u = at(i) - at(i - static_cast<long>(m)), v = at(i + static_cast<long>(m)) - at(i);
        if (u.norm() < 1e-9 || v.norm() < 1e-9) continue;
        worst = std::max(worst, std::acos(std::clamp(u.normalized().dot(v.normalized()), -1.0, 1.0)) * 180 / M_PI);
    }
    return worst;
}

bool isContinuation(const StrokeGraph& truth, const std::vector<Polyline>& samples, const Vec2& a, const Vec2& b, double radius, double width)
{
    const double tol = 0.5 * width + 1, spacing = 0.5;
    const size_t m = std::max<size_t>(1, static_cast<size_t>(0.5 * width / spacing));
    for (int k = 0; k < truth.strokeCount(); ++k) {
        const Polyline& s = samples[k];
        const auto [ia, da] = nearestSample(s, a);
        const auto [ib, db] = nearestSample(s, b);
        if (da > tol || db > tol || ia == ib) continue;
        const bool closed = truth.stroke(k).closed;
        size_t lo = std::min(ia, ib), hi = std::max(ia, ib);
        double length = (hi - lo) * spacing;
        if (closed && (s.size() - (hi - lo)) * spacing < length) {  // the way round through the seam
            length = (s.size() - (hi - lo)) * spacing;
            std::swap(lo, hi);
            hi += s.size();
        }
        if (length > M_PI * radius + 2 * tol) continue;
        // Corners at the very ends belong to the strokes beyond the region, not to this continuation.
        if (largestTurn(s, lo + m, hi >= 2 * m + lo ? hi - m : lo + m, m, closed) < 35) return true;
    }
    return false;
}

}  // namespace

int selectionMode(const std::string& dir, int max)
{
    std::vector<Labelled> all;
    struct RegionCase {
        AmbiguousRegion region;
        std::vector<bool> continuation;
        int fold = 0;  // cross-validation half: alternate icons
    };
    std::vector<RegionCase> regions;
    int iconIndex = -1;
    for (const auto& f : bench::icons(dir, max))
        for (double scale : {8.0, 12.0, 16.0})
            for (double width : {4.0, 8.0}) {
                StrokeGraph truth;
                try {
                    truth = bench::iconAt(f, scale, width);
                } catch (const std::exception&) {
                    continue;
                }
                if (truth.strokeCount() == 0) continue;
                if (scale == 8.0 && width == 4.0) ++iconIndex;
                std::vector<Polyline> samples;
                for (const Stroke& s : truth.strokes()) samples.push_back(resampleSpacing(s, 0.5).points);
                const VectorizeResult r = vectorizeImage(bench::grayOf(truth));
                for (const AmbiguousRegion& reg : r.junctions.regions) {
                    RegionCase rc{reg, {}, iconIndex % 2};
                    for (const ContinuousCenterline& cc : reg.candidates) {
                        const JunctionEntry &ea = reg.entries[cc.a], &eb = reg.entries[cc.b];
                        Labelled l;
                        l.alpha = cc.strokeCurvature;
                        l.turn = std::acos(std::clamp(ea.inward.dot(-eb.inward), -1.0, 1.0)) * 180 / M_PI;
                        l.continuation = isContinuation(truth, samples, ea.point, eb.point, reg.radius, width);
                        rc.continuation.push_back(l.continuation);
                        all.push_back(l);
                        if (const char* dump = std::getenv("BENCH_DUMP")) {
                            static FILE* out = std::fopen(dump, "w");
                            std::fprintf(out, "%g %g %g %g %g %g %g %g %g %g %g %d %g\n", ea.point.x(), ea.point.y(), ea.inward.x(), ea.inward.y(), ea.radius,
                                         eb.point.x(), eb.point.y(), eb.inward.x(), eb.inward.y(), eb.radius, reg.radius, int(l.continuation), l.alpha);
                            std::fflush(out);
                        }
                        if (std::getenv("BENCH_VERBOSE"))
                            std::printf("%s@%d/%d (%.0f, %.0f) turn %5.1f° α %5.1f° %s\n", f.stem().c_str(), int(scale), int(width), reg.centre.x(),
                                        reg.centre.y(), l.turn, l.alpha, l.continuation ? "continuation" : "sharp");
                    }
                    regions.push_back(std::move(rc));
                }
            }
    const size_t n = all.size();
    const size_t cont = std::count_if(all.begin(), all.end(), [](const Labelled& l) { return l.continuation; });
    std::printf("%zu candidates in %zu regions: %zu continuations, %zu sharp turns (labelled from the exact centerlines)\n", n, regions.size(), cont, n - cont);
    if (n == 0) return 0;
    // α by turn angle: where the two classes overlap.
    std::printf("\n  turn between the entry tangents | n cont / sharp | mean α cont / sharp\n");
    for (int lo = 0; lo < 180; lo += 20) {
        int nc = 0, ns = 0;
        double ac = 0, as = 0;
        for (const Labelled& l : all)
            if (l.turn >= lo && l.turn < lo + 20) (l.continuation ? (++nc, ac += l.alpha) : (++ns, as += l.alpha));
        std::printf("  %3d–%3d° | %4d / %4d | %5.1f° / %5.1f°\n", lo, lo + 20, nc, ns, nc ? ac / nc : 0.0, ns ? as / ns : 0.0);
    }
    // Fig. 4.13: misclassified candidates against t, by the threshold alone and by Algorithm 1's choice;
    // per cross-validation half, so that t can be chosen on one half and assessed on the other.
    auto algorithm1Errors = [&](double t, int fold, size_t* dropped, size_t* accepted) {
        size_t wrong = 0, count = 0;
        for (const RegionCase& rc : regions) {
            if (fold >= 0 && rc.fold != fold) continue;
            const JunctionConfiguration c = selectCenterlines(rc.region, t);
            for (size_t i = 0; i < rc.continuation.size(); ++i, ++count) {
                const bool taken = std::find(c.centerlines.begin(), c.centerlines.end(), static_cast<int>(i)) != c.centerlines.end();
                if (taken == rc.continuation[i]) continue;
                ++wrong;
                if (dropped && !taken) ++*dropped;
                if (accepted && taken) ++*accepted;
            }
        }
        return count ? 100.0 * wrong / count : 0.0;
    };
    std::printf("\n  t    | threshold alone: misclassified | Algorithm 1: misclassified (continuations dropped, sharp turns accepted)\n");
    double bestT[2] = {0, 0}, bestE[2] = {1e9, 1e9};
    for (double t = 10; t <= 90; t += 2.5) {
        size_t thr = 0, dropped = 0, accepted = 0;
        for (const Labelled& l : all) thr += (l.alpha <= t) != l.continuation;
        const double e = algorithm1Errors(t, -1, &dropped, &accepted);
        for (int fold : {0, 1})
            if (const double ef = algorithm1Errors(t, fold, nullptr, nullptr); ef < bestE[fold] - 1e-9) bestE[fold] = ef, bestT[fold] = t;
        if (std::fmod(t, 5) == 0)
            std::printf("  %4.0f | %6.2f %% | %6.2f %% (%zu, %zu)%s\n", t, 100.0 * thr / n, e, dropped, accepted, t == 50 ? "   ← the seed's t" : "");
    }
    for (int fold : {0, 1})
        std::printf("cross-validation: t chosen on half %d = %.1f° (%.2f %% there); on the other half %.2f %% at that t, %.2f %% at the seed's 50°\n", fold,
                    bestT[fold], bestE[fold], algorithm1Errors(bestT[fold], 1 - fold, nullptr, nullptr), algorithm1Errors(50, 1 - fold, nullptr, nullptr));
    return 0;
}

}  // namespace toonalgo
