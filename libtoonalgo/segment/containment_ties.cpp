// Containment ties (stroke_groups.h → Potts ties of the Smart Scribbles energy; containment_ties.h).
#include "containment_ties.h"

#include "toonalgo/segment/stroke_groups.h"

namespace toonalgo {

// Containment (stroke_groups.h): each stroke of a chain lying inside a closed outline — a hatching block, a
// detail — is tied to that outline, in proportion to its length and the share of it inside, so a block
// with no scribble of its own takes its outline's label rather than that of a scribble passing over it.
ContainmentUnits addContainmentTies(const StrokeGraph& drawing, const std::vector<Segment>& segments, const ScribbleParams& p, std::vector<CutEdge>& edges)
{
    const int strokeCount = drawing.strokeCount();
    ContainmentUnits units;
    std::vector<int> first(strokeCount, -1), last(strokeCount, -1);
    for (size_t i = 0; i < segments.size(); ++i) {
        const int s = segments[i].stroke;
        if (first[s] < 0) first[s] = static_cast<int>(i);
        last[s] = static_cast<int>(i);
    }
    std::vector<StrokeTiming> timing(strokeCount);
    for (int s = 0; s < strokeCount; ++s)
        if (first[s] >= 0) timing[s] = {segments[first[s]].time, segments[last[s]].time};
    GroupOptions go;
    go.chainGap = p.chainGap;
    go.closeGap = p.closeGap;
    go.jump = p.sessionJump;
    go.enclosedShare = p.containShare;
    go.passGap = p.passGap;
    go.preferEmpty = p.preferEmpty;
    const StrokeGroups groups = groupStrokes(drawing, timing, go);
    if (p.containApart < 1) {
        // Inner strokes of different outlines are different parts: their smoothness ties are weakened.
        auto outlineOf = [&](int segment) {
            const int chain = groups.chainOf[segments[segment].stroke];
            return chain < 0 || groups.containerOf[chain] < 0 ? -1 : groups.passesOf[groups.containerOf[chain]];
        };
        for (CutEdge& e : edges) {
            const int a = outlineOf(e.a), b = outlineOf(e.b);
            if (a >= 0 && b >= 0 && a != b) e.weight *= p.containApart;
        }
    }
    units.unitOf.assign(segments.size(), -1);
    units.inner.assign(segments.size(), 0);
    for (size_t i = 0; i < segments.size(); ++i) {
        const int chain = groups.chainOf[segments[i].stroke];
        if (chain < 0) continue;
        if (groups.passesOf[chain] >= 0) units.unitOf[i] = groups.passesOf[chain];
        else if (groups.containerOf[chain] >= 0) {
            units.unitOf[i] = groups.passesOf[groups.containerOf[chain]];
            units.inner[i] = 1;
        }
    }
    std::vector<double> tied(strokeCount, 0.0);  // per outline stroke: the weight of the ties to it
    for (size_t x = 0; x < groups.chains.size(); ++x) {
        const int c = groups.containerOf[x];
        if (c < 0) continue;
        // Tied to every stroke of every pass of the outline (one point each, the weight split between them): a
        // piece of one pass that goes to another label (an outline crossing it) cannot take the block with it.
        std::vector<int> outline;
        for (int chain : groups.passes[groups.passesOf[c]])
            for (int s : groups.chains[chain].strokes)
                if (first[s] >= 0) outline.push_back(s);
        if (outline.empty()) continue;
        // Three points on each outline stroke: a block pulled by another scribble cannot take the piece of the
        // outline next to it along either (the outline would be cut at each of them).
        const double ties = 3.0 * static_cast<double>(outline.size());
        for (int s : groups.chains[x].strokes) {
            if (first[s] < 0) continue;
            const double w = p.containWeight * (last[s] - first[s] + 1) * groups.insideShare[x] / ties;
            for (size_t k = 0; k < 3 * outline.size(); ++k) {
                const double f = (k + 0.5) / ties, g = (1.0 + 2.0 * static_cast<double>(k % 3)) / 6.0;
                const int o = outline[k / 3];
                edges.push_back({first[s] + static_cast<int>(f * (last[s] - first[s])), first[o] + static_cast<int>(g * (last[o] - first[o])), w});
                tied[o] += w;
            }
        }
    }
    // An outline stroke holds together with the weight of the ties to it: otherwise a block pulled by another
    // scribble flips just the few outline segments it is tied at (cutting their ~1 of smoothness) and keeps
    // every tie. Cutting the stroke anywhere now costs more than all its ties, so the block takes the whole
    // outline or stays with it.
    for (int o = 0; o < strokeCount; ++o)
        for (int i = first[o]; tied[o] > 0 && i < last[o]; ++i) edges.push_back({i, i + 1, tied[o]});
    return units;
}

}  // namespace toonalgo
