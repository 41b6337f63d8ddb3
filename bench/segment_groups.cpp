// bench_segment groups: how often the containment cue (stroke_groups.h) names the right outline on the
// generated families — the share of inner stroke length whose container chain has the stroke's own part.
#include "segment_sweep.h"

#include "toonalgo/core/arc_length.h"
#include "toonalgo/segment/segments.h"
#include "toonalgo/segment/stroke_groups.h"

#include <cstdio>
#include <map>

namespace toonalgo::bench {

namespace {

// The grouping the solver builds for a case (stroke times from its segments, pixel options scaled).
StrokeGroups groupsOf(const LabelledCase& c, double size, const ScribbleParams& params)
{
    const double scale = size / params.referenceArtboard;
    std::vector<StrokeTiming> timing;
    for (const Stroke& s : c.drawing.strokes()) {
        SegmentOptions so;
        const std::vector<Segment> seg = makeStrokeSegments(s, static_cast<int>(timing.size()), so);
        timing.push_back(seg.empty() ? StrokeTiming{} : StrokeTiming{seg.front().time, seg.back().time});
    }
    GroupOptions go;
    go.chainGap = params.chainGap * scale;
    go.closeGap = params.closeGap * scale;
    go.jump = params.sessionJump;
    go.enclosedShare = params.containShare;
    go.passGap = params.passGap * scale;
    go.preferEmpty = params.preferEmpty;
    return groupStrokes(c.drawing, timing, go);
}

}  // namespace

int causes(const std::vector<double>& sizes, int drawings, const std::string& half, const ScribbleParams& params, const std::string& only)
{
    // Per wrong stroke: an outline (a closed chain inside none), inside its own part's outline, inside another's,
    // or inside none — then by the part of the last outline drawn before it in its session (its time run).
    const char* kinds[] = {"outline", "inside own", "inside other", "loose, run own", "loose, run other", "loose, no run"};
    std::printf("family          size | wrong share of length by cause: ");
    for (const char* k : kinds) std::printf("%s | ", k);
    std::printf("\n");
    for (Family f : allFamilies()) {
        if (!only.empty() && only.find(familyName(f)) == std::string::npos) continue;
        for (double size : sizes) {
            double all = 0, wrong[6] = {0, 0, 0, 0, 0, 0};
            for (int k = 0; k < drawings; ++k) {
                const unsigned seed = static_cast<unsigned>(half == "test" ? 2 * k + 1 : half == "dev" ? 2 * k : k);
                const LabelledCase c = makeCase(f, size, seed);
                const StrokeGroups g = groupsOf(c, size, params);
                const std::vector<std::string> got = solveLabels(c, params);
                int run = -1;  // the last outline chain drawn so far in the current session
                for (size_t x = 0; x < g.chains.size(); ++x) {
                    const PenChain& X = g.chains[x];
                    if (x && X.session != g.chains[x - 1].session) run = -1;
                    const bool outline = X.closed && g.containerOf[x] < 0;
                    if (outline) run = static_cast<int>(x);
                    for (int s : X.strokes) {
                        const double len = strokeLength(c.drawing.stroke(s));
                        all += len;
                        if (got[s] == c.truth[s]) continue;
                        const int box = g.containerOf[x];
                        int kind = outline ? 0 : box >= 0 ? (c.truth[g.chains[box].strokes.front()] == c.truth[s] ? 1 : 2)
                                   : run < 0 ? 5 : (c.truth[g.chains[run].strokes.front()] == c.truth[s] ? 3 : 4);
                        wrong[kind] += len;
                    }
                }
            }
            std::printf("%-15s %4.0f |", familyName(f).c_str(), size);
            for (double w : wrong) std::printf(" %.3f", all > 0 ? w / all : 0.0);
            std::printf("\n");
        }
    }
    return 0;
}

int groups(const std::vector<double>& sizes, int drawings, const std::string& half, const ScribbleParams& params, int verboseSeed)
{
    std::printf("family          size | inner share | container right | chains closed\n");
    for (Family f : allFamilies())
        for (double size : sizes) {
            double all = 0, inner = 0, right = 0;
            int chains = 0, closed = 0;
            for (int k = 0; k < drawings; ++k) {
                const unsigned seed = static_cast<unsigned>(half == "test" ? 2 * k + 1 : half == "dev" ? 2 * k : k);
                const LabelledCase c = makeCase(f, size, seed);
                const StrokeGroups g = groupsOf(c, size, params);
                for (size_t x = 0; x < g.chains.size(); ++x) {
                    if (static_cast<int>(seed) == verboseSeed)
                        std::printf("  seed %u: chain %zu (%s, %zu strokes, %s, area %.0f, session %d) container %d\n", seed, x,
                                    c.truth[g.chains[x].strokes.front()].c_str(), g.chains[x].strokes.size(), g.chains[x].closed ? "closed" : "open",
                                    g.chains[x].area, g.chains[x].session, g.containerOf[x]);
                    ++chains;
                    closed += g.chains[x].closed;
                    const int box = g.containerOf[x];
                    for (int s : g.chains[x].strokes) {
                        const double len = strokeLength(c.drawing.stroke(s));
                        all += len;
                        if (box < 0) continue;
                        inner += len;
                        const bool ok = c.truth[s] == c.truth[g.chains[box].strokes.front()];
                        right += ok ? len : 0;
                        if (static_cast<int>(seed) == verboseSeed && !ok)
                            std::printf("  seed %u: stroke %d (%s, chain %zu, session %d) inside chain %d (%s, session %d, share %.2f)\n", seed, s,
                                        c.truth[s].c_str(), x, g.chains[x].session, box, c.truth[g.chains[box].strokes.front()].c_str(),
                                        g.chains[box].session, g.insideShare[x]);
                    }
                }
            }
            std::printf("%-15s %4.0f | %11.3f | %15.3f | %d / %d\n", familyName(f).c_str(), size, all > 0 ? inner / all : 0.0,
                        inner > 0 ? right / inner : 1.0, closed, chains);
        }
    return 0;
}

}  // namespace toonalgo::bench
