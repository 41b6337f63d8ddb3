// The inbetweens' pull onto their windows, smoothed over time (issue 15). See inbetween_pull.h.
#include "toonalgo/denoise/inbetween_pull.h"

#include <cmath>
#include <map>

namespace toonalgo {

void rejoinEnds(StrokeGraph& g)
{
    std::vector<Vec2> sum(g.nodeCount(), Vec2::Zero());
    std::vector<int> count(g.nodeCount(), 0);
    for (const Stroke& s : g.strokes())
        if (!s.points.empty()) {
            if (s.from >= 0) sum[s.from] += s.points.front(), ++count[s.from];
            if (s.to >= 0 && !s.closed) sum[s.to] += s.points.back(), ++count[s.to];
        }
    for (int k = 0; k < g.nodeCount(); ++k)
        if (count[k]) g.node(k).pos = sum[k] / count[k];
    for (int si = 0; si < g.strokeCount(); ++si) {
        Stroke& s = g.stroke(si);
        if (s.points.empty()) continue;
        if (s.from >= 0) s.points.front() = g.node(s.from).pos;
        if (s.to >= 0 && !s.closed) s.points.back() = g.node(s.to).pos;
    }
    g.sortAllEnds();
}

std::vector<StrokeGraph> pullOverTime(const std::vector<StrokeGraph>& frames, const std::vector<StrokeGraph>& pulled,
                                      const std::vector<std::vector<int>>& trackOf, const std::vector<int>& interval, double strength,
                                      double sigma)
{
    const int n = static_cast<int>(frames.size());
    std::vector<StrokeGraph> out(frames);
    // Each frame's own correction, per stroke and vertex (empty where the frames' strokes do not match).
    std::vector<std::vector<std::vector<Vec2>>> own(n);
    // Where track T is in frame j: its stroke index.
    std::vector<std::map<int, int>> strokeOfTrack(n);
    for (int c = 0; c < n; ++c) {
        if (interval[c] < 0 || pulled[c].strokeCount() != frames[c].strokeCount()) continue;
        own[c].resize(frames[c].strokeCount());
        for (int s = 0; s < frames[c].strokeCount(); ++s) {
            const Stroke &a = frames[c].stroke(s), &b = pulled[c].stroke(s);
            if (a.size() != b.size()) continue;
            for (int v = 0; v < a.size(); ++v) own[c][s].push_back(b.points[v] - a.points[v]);
        }
        if (c < static_cast<int>(trackOf.size()) && static_cast<int>(trackOf[c].size()) == frames[c].strokeCount())
            for (int s = 0; s < frames[c].strokeCount(); ++s) strokeOfTrack[c][trackOf[c][s]] = s;
    }
    const int reach = sigma > 0 ? static_cast<int>(std::ceil(3 * sigma)) : 0;
    for (int c = 0; c < n; ++c) {
        if (interval[c] < 0 || own[c].empty()) continue;
        const bool tracked = !strokeOfTrack[c].empty();
        for (int s = 0; s < out[c].strokeCount(); ++s) {
            Stroke& st = out[c].stroke(s);
            if (static_cast<int>(own[c][s].size()) != st.size()) continue;
            for (int v = 0; v < st.size(); ++v) {
                Vec2 sum = own[c][s][v];
                double total = 1;
                for (int dir : {-1, 1})
                    for (int step = 1; tracked && step <= reach; ++step) {
                        const int j = c + dir * step;
                        if (j < 0 || j >= n) break;
                        const double w = std::exp(-0.5 * step * step / (sigma * sigma));
                        if (interval[j] < 0) {  // the representative frame ending the interval: no correction
                            total += w;
                            break;
                        }
                        if (interval[j] != interval[c]) break;
                        const auto it = strokeOfTrack[j].find(trackOf[c][s]);
                        if (it == strokeOfTrack[j].end() || static_cast<int>(own[j][it->second].size()) != st.size()) continue;
                        sum += w * own[j][it->second][v];
                        total += w;
                    }
                st.points[v] += strength * sum / total;
            }
        }
        rejoinEnds(out[c]);
    }
    return out;
}

}  // namespace toonalgo
