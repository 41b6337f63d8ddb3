// Splats → centerline coordinates, with clones at junctions (seed 3.4.1, "Mapping", Fig. 3.6).
#include "toonalgo/hybrid/hybrid_drawing.h"

#include "toonalgo/core/arc_length.h"
#include "toonalgo/core/error.h"
#include "toonalgo/core/spatial_index.h"
#include "toonalgo/hybrid/centerline_frame.h"
#include "toonalgo/hybrid/parallel.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace toonalgo {

namespace {

// Splats are mapped a tile of kTile × kTile pixels at a time: one candidate list of centerline segments per
// tile, sorted by distance to the tile's centre, replaces a nearest query and a clone query per splat.
constexpr int kTile = 8;

struct Candidate {
    int id;             // segment id in the StrokeIndex
    double fromCentre;  // its distance to the tile's centre, px
    // The segment itself, copied so that a splat's walk reads one list and nothing else.
    Vec2 a, ab;         // start and start → end, px
    double len2;        // |ab|², px²
    int stroke, segment;
};

// One stroke's closest segment to a splat.
struct StrokeHit {
    int stroke, segment;
    double t, distance;
};

// Candidates for every splat of the tile whose centre is c and whose splats lie within `reach` of c: if the
// nearest centerline is d(c) from c, a splat p has its nearest within d(c) + reach, and every stroke of its
// clone query (radius ≤ d(p) + band) within d(c) + 2·reach + band of c.
void tileCandidates(const StrokeIndex& index, const Vec2& c, double reach, double band, std::vector<int>& ids, std::vector<Candidate>& out)
{
    out.clear();
    const double dc = index.nearest(c).distance;
    if (!std::isfinite(dc)) return;
    const double radius = dc + 2 * reach + band;
    index.segmentsNear(c, radius, ids);
    for (int id : ids) {
        const Vec2& a = index.segmentStart(id);
        const Vec2 ab = index.segmentEnd(id) - a;
        const double len2 = ab.squaredNorm();
        const double t = len2 > 0 ? std::clamp((c - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
        const double d = (c - (a + t * ab)).norm();
        if (d <= radius * (1 + 1e-9)) out.push_back({id, d, a, ab, len2, index.segmentStroke(id), index.segmentInStroke(id)});
    }
    std::sort(out.begin(), out.end(), [](const Candidate& x, const Candidate& y) { return x.fromCentre != y.fromCentre ? x.fromCentre < y.fromCentre : x.id < y.id; });
}

// The closest point of every stroke near p among the tile's candidates, nearest first (equal distances by
// stroke): the strokes a nearest query and a clone query of radius (nearest + band) would return. A
// candidate is skipped once its distance to the tile's centre, less p's, exceeds the current nearest +
// band: no later one can come within the clone radius.
void strokesNear(const std::vector<Candidate>& candidates, const Vec2& p, double fromCentre, double band,
                 std::vector<StrokeHit>& hits)
{
    hits.clear();
    double best = std::numeric_limits<double>::infinity();
    for (const Candidate& cand : candidates) {
        if (cand.fromCentre - fromCentre > (best + band) * (1 + 1e-9) + 1e-9) break;
        const double t = cand.len2 > 0 ? std::clamp((p - cand.a).dot(cand.ab) / cand.len2, 0.0, 1.0) : 0.0;
        const double d2 = (p - (cand.a + t * cand.ab)).squaredNorm();
        // Farther than best + band (best only falls): it could not be kept, nor displace a hit that is.
        if (d2 > (best + band) * (best + band) * (1 + 1e-9)) continue;
        const double d = std::sqrt(d2);
        const int stroke = cand.stroke, segment = cand.segment;
        auto it = std::find_if(hits.begin(), hits.end(), [&](const StrokeHit& h) { return h.stroke == stroke; });
        // Two places of one stroke exactly as near (a stroke folding back): the lower arc length wins.
        if (it == hits.end()) hits.push_back({stroke, segment, t, d});
        else if (d < it->distance || (d == it->distance && segment < it->segment)) *it = {stroke, segment, t, d};
        best = std::min(best, d);
    }
    // Kept: within nearest + band (inclusive, as StrokeIndex::within).
    const double limit = best + band;
    hits.erase(std::remove_if(hits.begin(), hits.end(), [&](const StrokeHit& h) { return !(h.distance <= limit); }), hits.end());
    std::sort(hits.begin(), hits.end(), [](const StrokeHit& x, const StrokeHit& y) {
        return x.distance != y.distance ? x.distance < y.distance : x.stroke < y.stroke;
    });
}

}  // namespace

std::vector<SplatAnchor> mapSplats(const SplatSet& splats, const StrokeGraph& graph, const MappingParams& params)
{
    if (graph.strokeCount() == 0) throw Error("the stroke graph has no stroke to map the splats to");
    const StrokeIndex index(graph);
    std::vector<CenterlineFrame> frames;
    std::vector<std::vector<double>> cumulative;
    frames.reserve(graph.strokeCount());
    for (const Stroke& s : graph.strokes()) {
        frames.emplace_back(s);
        cumulative.push_back(cumulativeArcLength(s.points, s.closed && s.size() > 2));
    }
    const int n = splats.size();
    // Splats are in row order: a band of kTile rows is one contiguous range of them.
    std::vector<int> bandStart;
    for (int i = 0; i < n; ++i)
        if (bandStart.empty() || splats.py[i] / kTile != splats.py[i - 1] / kTile) bandStart.push_back(i);
    bandStart.push_back(n);
    const int bands = static_cast<int>(bandStart.size()) - 1;  // bandStart[bands] = n
    const int tilesX = (splats.width + kTile - 1) / kTile;
    const double reach = (kTile - 1) / std::sqrt(2.0);  // splat centres lie within this of their tile's centre
    std::vector<std::vector<SplatAnchor>> parts(hybridThreads());
    parallelChunks(n, [&](int part, int begin, int end) {
        // This part's bands: those that start in [begin, end).
        const int firstBand = static_cast<int>(std::lower_bound(bandStart.begin(), bandStart.end(), begin) - bandStart.begin());
        const int endBand = end >= n ? bands : static_cast<int>(std::lower_bound(bandStart.begin(), bandStart.end(), end) - bandStart.begin());
        std::vector<SplatAnchor>& out = parts[part];
        // Clutter has ~1.2 anchors per splat. The first part reserves room for all, so that the others are
        // appended to it without moving it (pages never written cost nothing).
        out.reserve(static_cast<size_t>((part == 0 ? n : bandStart[endBand] - bandStart[firstBand]) * 1.25));
        std::vector<std::vector<Candidate>> tiles(tilesX);
        std::vector<char> ready(tilesX);
        std::vector<int> ids;
        std::vector<StrokeHit> hits;
        for (int b = firstBand; b < endBand; ++b) {
            std::fill(ready.begin(), ready.end(), 0);
            const double cy = (splats.py[bandStart[b]] / kTile) * kTile + 0.5 * kTile;
            for (int i = bandStart[b]; i < bandStart[b + 1]; ++i) {
                const Vec2 p(splats.x(i), splats.y(i));
                const int tx = splats.px[i] / kTile;
                const Vec2 c(tx * kTile + 0.5 * kTile, cy);
                if (!ready[tx]) {
                    tileCandidates(index, c, reach, params.cloneBandPx, ids, tiles[tx]);
                    ready[tx] = 1;
                }
                strokesNear(tiles[tx], p, (p - c).norm(), params.cloneBandPx, hits);
                if (hits.empty()) continue;
                const StrokeHit& best = hits.front();
                const std::string& layer = graph.stroke(best.stroke).layer;
                const size_t first = out.size();
                auto anchor = [&](const StrokeHit& h) {
                    const CenterlineFrame& f = frames[h.stroke];
                    const CenterlineFrame::Local l = f.local(p, arcLengthAt(cumulative[h.stroke], h.segment, h.t), h.segment);
                    SplatAnchor a;
                    a.splat = static_cast<std::uint32_t>(i);
                    a.stroke = h.stroke;
                    a.s = static_cast<float>(l.s), a.n = static_cast<float>(l.n), a.tau = static_cast<float>(l.tau);
                    out.push_back(a);
                };
                anchor(best);
                for (size_t k = 1; k < hits.size(); ++k) {
                    const StrokeHit& h = hits[k];
                    if (params.perLayer && graph.stroke(h.stroke).layer != layer) continue;
                    const double s = arcLengthAt(cumulative[h.stroke], h.segment, h.t);
                    int segment = h.segment;
                    if (h.distance > 0.5 * frames[h.stroke].widthAt(s, segment) + params.cloneMarginPx) continue;
                    anchor(h);
                }
                const float w = 1.0f / static_cast<float>(out.size() - first);
                for (size_t k = first; k < out.size(); ++k) out[k].weight = w;
            }
        }
    });
    // The parts in order (the first moved, not copied: 17 MB at 600 k splats).
    std::vector<SplatAnchor> all = std::move(parts[0]);
    size_t total = 0;
    for (const auto& p : parts) total += p.size();
    all.reserve(total);
    for (size_t k = 1; k < parts.size(); ++k) all.insert(all.end(), parts[k].begin(), parts[k].end());
    return all;
}

HybridDrawing buildHybrid(const cv::Mat& image, const StrokeGraph& graph, const HybridBuildParams& params)
{
    HybridDrawing d;
    d.graph = graph;
    if (d.graph.canvasWidth <= 0 || d.graph.canvasHeight <= 0) {
        d.graph.canvasWidth = image.cols;
        d.graph.canvasHeight = image.rows;
    }
    d.splats = buildSplats(image, params.splats);
    d.mapping = params.mapping;
    d.anchors = mapSplats(d.splats, d.graph, params.mapping);
    return d;
}

}  // namespace toonalgo
