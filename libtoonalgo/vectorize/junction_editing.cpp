// Junction re-configuration (seed Fig. 4.20).
#include "toonalgo/vectorize/junction_editing.h"

#include "toonalgo/core/error.h"

#include <algorithm>
#include <cmath>

namespace toonalgo {
namespace {

int otherEntry(const ContinuousCenterline& c, int entry) { return c.a == entry ? c.b : c.a; }

bool connected(const JunctionConfiguration& c, const AmbiguousRegion& r, int entry)
{
    if (std::find(c.extended.begin(), c.extended.end(), entry) != c.extended.end()) return true;
    return std::any_of(c.centerlines.begin(), c.centerlines.end(), [&](int i) { return r.candidates[i].a == entry || r.candidates[i].b == entry; });
}

}  // namespace

std::string EntryOption::describe(const AmbiguousRegion& r, int entry) const
{
    if (extend) return "prolong";
    std::string s;
    for (int c : centerlines) {
        if (!s.empty()) s += " + ";
        s += "to entry " + std::to_string(otherEntry(r.candidates[c], entry)) + " (α " +
             std::to_string(static_cast<int>(std::lround(r.candidates[c].strokeCurvature))) + "°)";
    }
    return s + (sharp ? " [sharp]" : "");
}

std::vector<EntryOption> entryOptions(const AmbiguousRegion& r, int entry, double t)
{
    if (entry < 0 || entry >= static_cast<int>(r.entries.size())) throw Error("junction entry " + std::to_string(entry) + " does not exist");
    std::vector<int> mine;
    for (int i = 0; i < static_cast<int>(r.candidates.size()); ++i)
        if (r.candidates[i].a == entry || r.candidates[i].b == entry) mine.push_back(i);
    auto alpha = [&](int i) { return r.candidates[i].strokeCurvature; };
    std::stable_sort(mine.begin(), mine.end(), [&](int x, int y) { return alpha(x) < alpha(y); });
    std::vector<EntryOption> out;
    // One connection: smooth candidates, the prolongation, sharp candidates.
    for (int i : mine)
        if (alpha(i) <= t) out.push_back({{i}, false, false});
    out.push_back({{}, true, false});
    for (int i : mine)
        if (alpha(i) > t) out.push_back({{i}, false, true});
    // Two, then three connections (Fig. 4.6 e–h move the junction to the entry): smooth sets first, each
    // count ordered by the sum of α.
    for (size_t k = 2; k <= std::min<size_t>(3, mine.size()); ++k) {
        std::vector<EntryOption> sets;
        std::vector<bool> pick(mine.size(), false);
        std::fill(pick.begin(), pick.begin() + k, true);
        do {
            EntryOption o;
            for (size_t i = 0; i < mine.size(); ++i)
                if (pick[i]) o.centerlines.push_back(mine[i]);
            o.sharp = std::any_of(o.centerlines.begin(), o.centerlines.end(), [&](int i) { return alpha(i) > t; });
            sets.push_back(std::move(o));
        } while (std::prev_permutation(pick.begin(), pick.end()));
        auto sum = [&](const EntryOption& o) {
            double s = 0;
            for (int i : o.centerlines) s += alpha(i);
            return s;
        };
        std::stable_sort(sets.begin(), sets.end(), [&](const EntryOption& x, const EntryOption& y) {
            if (x.sharp != y.sharp) return !x.sharp;
            return sum(x) < sum(y);
        });
        for (EntryOption& o : sets) {
            std::sort(o.centerlines.begin(), o.centerlines.end());
            out.push_back(std::move(o));
        }
    }
    return out;
}

std::vector<int> applyEntryOption(AmbiguousRegion& r, int entry, const EntryOption& option)
{
    if (entry < 0 || entry >= static_cast<int>(r.entries.size())) throw Error("junction entry " + std::to_string(entry) + " does not exist");
    for (int c : option.centerlines)
        if (c < 0 || c >= static_cast<int>(r.candidates.size()) || (r.candidates[c].a != entry && r.candidates[c].b != entry))
            throw Error("candidate " + std::to_string(c) + " does not touch entry " + std::to_string(entry));
    JunctionConfiguration& cfg = r.chosen;
    std::vector<int> touched;  // entries that were joined to `entry` before or are now
    std::vector<int> kept;
    for (int c : cfg.centerlines) {
        const ContinuousCenterline& cc = r.candidates[c];
        if (cc.a == entry || cc.b == entry) touched.push_back(otherEntry(cc, entry));
        else kept.push_back(c);
    }
    for (int c : option.centerlines) {
        kept.push_back(c);
        touched.push_back(otherEntry(r.candidates[c], entry));
    }
    std::sort(kept.begin(), kept.end());
    kept.erase(std::unique(kept.begin(), kept.end()), kept.end());
    cfg.centerlines = kept;
    cfg.extended.erase(std::remove(cfg.extended.begin(), cfg.extended.end(), entry), cfg.extended.end());
    if (option.extend) cfg.extended.push_back(entry);
    std::vector<int> changed;
    std::sort(touched.begin(), touched.end());
    touched.erase(std::unique(touched.begin(), touched.end()), touched.end());
    for (int e : touched) {
        if (e == entry) continue;
        const bool wasExtended = std::find(cfg.extended.begin(), cfg.extended.end(), e) != cfg.extended.end();
        const bool hasCandidate = std::any_of(cfg.centerlines.begin(), cfg.centerlines.end(), [&](int i) { return r.candidates[i].a == e || r.candidates[i].b == e; });
        if (hasCandidate && wasExtended) cfg.extended.erase(std::remove(cfg.extended.begin(), cfg.extended.end(), e), cfg.extended.end());
        if (!connected(cfg, r, e)) cfg.extended.push_back(e);
        changed.push_back(e);
    }
    std::sort(cfg.extended.begin(), cfg.extended.end());
    return changed;
}

int findRegion(const ReverseDrawing& d, const Vec2& p, double tol)
{
    int best = -1;
    double bestD = tol;
    for (int i = 0; i < static_cast<int>(d.regions.size()); ++i) {
        const double dd = std::max(0.0, (d.regions[i].centre - p).norm() - d.regions[i].radius);
        if (dd <= bestD && (best < 0 || (d.regions[i].centre - p).norm() < (d.regions[best].centre - p).norm())) {
            best = i;
            bestD = dd;
        }
    }
    return best;
}

int findEntry(const AmbiguousRegion& r, const Vec2& p, double tol)
{
    int best = -1;
    double bestD = tol;
    for (int i = 0; i < static_cast<int>(r.entries.size()); ++i) {
        const double dd = (r.entries[i].point - p).norm();
        if (dd <= bestD) {
            best = i;
            bestD = dd;
        }
    }
    return best;
}

}  // namespace toonalgo
