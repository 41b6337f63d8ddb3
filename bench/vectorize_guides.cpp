// bench_vectorize guides — junction choices by guide stroke (issue 20, junction_guides.h): how often a
// hand-drawn-like guide is read as the artist meant. Tabler icons at 240 px with 6 px lines (or
// --width), vectorized with reverse drawing; for every ambiguous junction and every ordered pair of its
// entries (a, b), a guide comes in along a's base centerline from 25 px out, passes the junction and
// leaves along b's, drawn the way a hand would: the whole guide off by up to half a line width, every
// point jittered by 1 px. A guide is right when its choice at that junction is exactly (a, b). The margin
// is swept on the even icons (--half fit) and reported on the odd ones (--half test); mean and worst icon.
#include "toonalgo/core/arc_length.h"
#include "toonalgo/vectorize/junction_guides.h"
#include "vectorize_icons.h"

#include <algorithm>
#include <array>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <random>
#include <string>
#include <vector>

namespace toonalgo {
namespace {

// Entry k's base centerline from the entry point outwards, up to `length` px (fewer when it ends).
Polyline outward(const ReverseDrawing& d, const JunctionEntry& e, double length)
{
    const Stroke& s = d.base.stroke(e.end.stroke);
    const std::vector<double> cum = cumulativeArcLength(s.points, s.closed);
    const double total = cum.back();
    Polyline out;
    for (double u = e.cut; u <= std::min(total, e.cut + length); u += 1.0)
        out.push_back(sampleStroke(s, cum, e.end.last ? total - u : u).point);
    return out;
}

struct IconScore {
    std::string name;
    int right = 0, guides = 0;
};

}  // namespace

int guidesMode(const std::string& dir, int max, const std::string& half, double width, double offsetShare, double jitterPx)
{
    using namespace toonalgo::bench;
    std::vector<std::filesystem::path> files;
    const std::vector<std::filesystem::path> all = icons(dir, 2 * max);
    for (size_t i = 0; i < all.size(); ++i)
        if (half == "all" || (half == "fit" && i % 2 == 0) || (half == "test" && i % 2 == 1)) files.push_back(all[i]);
    std::vector<std::pair<double, double>> settings;  // (margin px, width factor)
    for (double m : {4.0, 8.0, 16.0})
        for (double k : {0.0, 1.0, 2.0, 3.0}) settings.emplace_back(m, k);
    std::printf("guides: %zu icons (%s half), 240 px, %g px lines, guides off by up to %g × the width, %g px jitter\n", files.size(), half.c_str(), width,
                offsetShare, jitterPx);
    const auto& margins = settings;
    std::vector<std::vector<IconScore>> scores(margins.size());
    for (const auto& f : files) {
        StrokeGraph truth;
        try {
            truth = iconAt(f, 10.0, width);
        } catch (const std::exception&) {
            continue;
        }
        const VectorizeResult r = vectorizeImage(grayOf(truth));
        if (r.junctions.regions.empty()) continue;
        std::mt19937 rng(static_cast<unsigned>(std::hash<std::string>{}(f.stem().string())));
        std::normal_distribution<double> jitter(0.0, jitterPx);
        std::uniform_real_distribution<double> offset(-offsetShare * width, offsetShare * width);
        std::vector<Polyline> guides;
        std::vector<std::array<int, 3>> meant;  // junction, from, to
        for (int j = 0; j < static_cast<int>(r.junctions.regions.size()); ++j) {
            const AmbiguousRegion& reg = r.junctions.regions[j];
            for (int a = 0; a < static_cast<int>(reg.entries.size()); ++a)
                for (int b = 0; b < static_cast<int>(reg.entries.size()); ++b) {
                    if (a == b || reg.entries[a].tip || reg.entries[b].tip) continue;
                    Polyline in = outward(r.junctions, reg.entries[a], 25), out = outward(r.junctions, reg.entries[b], 25);
                    if (in.size() < 5 || out.size() < 5) continue;  // a branch too short to draw along
                    std::reverse(in.begin(), in.end());
                    Polyline g = in;
                    g.push_back(reg.centre);
                    g.insert(g.end(), out.begin(), out.end());
                    const Vec2 shift(offset(rng), offset(rng));
                    for (Vec2& p : g) p += shift + Vec2(jitter(rng), jitter(rng));
                    guides.push_back(std::move(g));
                    meant.push_back({j, a, b});
                }
        }
        if (guides.empty()) continue;
        for (size_t m = 0; m < margins.size(); ++m) {
            IconScore sc{f.stem().string(), 0, static_cast<int>(guides.size())};
            JunctionGuideParams p;
            p.margin = margins[m].first;
            p.widthFactor = margins[m].second;
            for (size_t g = 0; g < guides.size(); ++g) {
                ReverseDrawing d = r.junctions;  // each guide on the automatic configuration
                const JunctionGuideResult res = applyJunctionGuide(d, guides[g], p);
                const auto& [j, a, b] = meant[g];
                bool ok = false, wrong = false;
                for (const JunctionGuideChoice& c : res.choices)
                    if (c.junction == j) (c.from == a && c.to == b ? ok : wrong) = true;
                sc.right += ok && !wrong;
                if (!(ok && !wrong) && std::getenv("TOONALGO_BENCH_VERBOSE")) {
                    std::printf("  %s margin %g/%g: junction %d (r %.1f, %zu entries) %d→%d:", sc.name.c_str(), margins[m].first, margins[m].second, j, r.junctions.regions[j].radius,
                                r.junctions.regions[j].entries.size(), a, b);
                    for (const JunctionGuideChoice& c : res.choices) std::printf(" [%d: %d→%d]", c.junction, c.from, c.to);
                    std::printf(" %s\n", res.reason.c_str());
                }
            }
            scores[m].push_back(sc);
        }
    }
    for (size_t m = 0; m < margins.size(); ++m) {
        int right = 0, total = 0;
        const IconScore* worst = nullptr;
        for (const IconScore& s : scores[m]) {
            right += s.right;
            total += s.guides;
            if (!worst || s.right * worst->guides < worst->right * s.guides) worst = &s;
        }
        if (!worst) continue;
        std::printf("margin max(%4.1f px, %.0f × width): %d of %d guides read as meant (%.1f %%) on %zu icons; worst icon %s %d/%d\n", margins[m].first,
                    margins[m].second, right, total,
                    100.0 * right / std::max(1, total), scores[m].size(), worst->name.c_str(), worst->right, worst->guides);
    }
    return 0;
}

}  // namespace toonalgo
