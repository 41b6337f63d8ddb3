// Smart Scribbles (seed 5.3): energy terms, sparse neighbourhood, successive binary cuts.
#include "toonalgo/segment/smart_scribbles.h"

#include "toonalgo/core/arc_length.h"
#include "toonalgo/core/error.h"
#include "toonalgo/core/graph_edit.h"
#include "toonalgo/core/point_kdtree.h"
#include "toonalgo/segment/binary_cut.h"
#include "toonalgo/segment/multilabel_cut.h"
#include "containment_ties.h"


#include <algorithm>
#include <cmath>
#include <map>

namespace toonalgo {
namespace {

double falloff(double g, double sigma) { return std::exp(-(g * g) / (sigma * sigma)); }  // eq. 5.3

}  // namespace

struct SmartScribbles::Impl {
    ScribbleParams p;          // pixel values scaled to the artboard
    double scale = 1;          // artboard / reference artboard
    int strokeCount = 0;
    std::vector<double> strokeLength;
    std::vector<Segment> segments;
    std::unique_ptr<PointKdTree> tree;  // over segment midpoints
    std::vector<CutEdge> edges;  // i < j, unique
    std::unique_ptr<CutGraph> graph;  // the max-flow structure over `edges`, reused by every cut

    struct Scribble {
        std::string label;
        std::vector<double> affinity;  // max_r A(i, r) over the scribble's segments, per drawing segment
        std::vector<float> distance;   // px from each drawing segment to the nearest scribble segment (fallback)
        bool asksLocality = false;     // σ_prox data below the global one: the user wants a local selection
    };
    std::map<int, Scribble> scribbles;
    int nextHandle = 0;
    ContainmentUnits units;  // per segment: its part's outline unit and whether it is inner (containment_ties.h)

    // The tie between the end of a stroke and the start of the next one drawn: the pen's travel and pause.
    double orderTie(const Segment& a, const Segment& b) const
    {
        return falloff((a.p - b.p).norm(), p.sigmaOrderTie > 0 ? p.sigmaOrderTie : p.sigmaProxSmooth) * falloff(a.time - b.time, p.sigmaTimeSmooth);
    }
    // Smoothness weight V_ij (eq. 5.2) for φ_i ≠ φ_j.
    double smoothness(const Segment& a, const Segment& b) const
    {
        double w = falloff((a.p - b.p).norm(), p.sigmaProxSmooth);
        w *= falloff(1.0 - std::abs(a.d.dot(b.d)), p.sigmaDirSmooth);
        const double ra = std::max(a.radius, 1e-9), rb = std::max(b.radius, 1e-9);
        w *= falloff(1.0 - std::min(ra, rb) / std::max(ra, rb), p.sigmaCurvSmooth);
        if (p.useTime) w *= p.timeFloor + (1.0 - p.timeFloor) * falloff(a.time - b.time, p.sigmaTimeSmooth);
        return w;
    }
};

SmartScribbles::SmartScribbles(const StrokeGraph& drawing, ScribbleParams params, const ProgressFn& progress, double artboard)
    : d_(std::make_unique<Impl>())
{
    if (artboard <= 0) artboard = std::max({drawing.canvasWidth, drawing.canvasHeight, 1.0});
    d_->scale = artboard / params.referenceArtboard;
    for (double* px : {&params.sigmaProxSmooth, &params.sigmaProxLocal, &params.sigmaProxGlobal, &params.segmentLength, &params.sigmaCentroid, &params.sigmaOrderTie, &params.chainGap, &params.closeGap, &params.passGap})
        *px *= d_->scale;
    if (params.sigmaProxLocal > params.sigmaProxGlobal) std::swap(params.sigmaProxLocal, params.sigmaProxGlobal);
    d_->p = params;
    d_->strokeCount = drawing.strokeCount();
    for (const Stroke& s : drawing.strokes()) d_->strokeLength.push_back(strokeLength(s));

    reportProgress(progress, 0.0, "segments");
    SegmentOptions so;
    so.length = params.segmentLength;
    so.curvatureWindow = params.curvatureWindow;
    so.radiusCap = artboard;
    d_->segments = makeSegments(drawing, so);
    const std::vector<Segment>& seg = d_->segments;
    std::vector<Vec2> midpoints;
    for (const Segment& s : seg) midpoints.push_back(s.p);
    d_->tree = std::make_unique<PointKdTree>(std::move(midpoints));

    // Sparse neighbourhood: consecutive segments of a stroke, plus the nearest other segments whose
    // smoothness weight matters (≥ minWeight).
    reportProgress(progress, 0.2, "neighbourhood");
    const size_t n = seg.size();
    const size_t k = std::min(n, static_cast<size_t>(std::max(1, params.maxNeighbours)) + 1);
    std::vector<std::pair<int, int>> pairs;
    pairs.reserve(n * (k + 1));
    for (size_t i = 0; i < n; ++i) {
        if (i + 1 < n && seg[i + 1].stroke == seg[i].stroke) pairs.emplace_back(i, i + 1);
        for (const auto& [j, d2] : d_->tree->nearest(seg[i].p, k))
            if (j != i) pairs.emplace_back(std::min(i, j), std::max(i, j));
        if ((i & 4095) == 0) reportProgress(progress, 0.2 + 0.7 * static_cast<double>(i) / static_cast<double>(n), "neighbourhood");
    }
    // Loops: the last segment touches the first.
    for (size_t i = 0; i < n;) {
        size_t j = i;
        while (j + 1 < n && seg[j + 1].stroke == seg[i].stroke) ++j;
        if (drawing.stroke(seg[i].stroke).closed && j > i) pairs.emplace_back(i, j);
        i = j + 1;
    }
    // Drawing order: the pen goes from the end of one stroke to the start of the next. The k nearest
    // segments of a dense, overdrawn area lie within a few px, so without this tie hatching drawn right after
    // its outline would not be connected to it at all (the seed's graph is dense: every pair is a neighbour).
    std::vector<std::pair<int, int>> order;  // (first, last) segment of each stroke, by start time
    if (params.drawingOrderTies || params.strokeWindow > 0) {
        for (size_t i = 0; i < n;) {
            size_t j = i;
            while (j + 1 < n && seg[j + 1].stroke == seg[i].stroke) ++j;
            order.emplace_back(static_cast<int>(i), static_cast<int>(j));
            i = j + 1;
        }
        std::stable_sort(order.begin(), order.end(), [&](const auto& x, const auto& y) { return seg[x.first].time < seg[y.first].time; });
    }
    std::vector<std::pair<int, int>> orderPairs;
    for (size_t k = 0; params.drawingOrderTies && k + 1 < order.size(); ++k)
        orderPairs.emplace_back(std::min(order[k].second, order[k + 1].first), std::max(order[k].second, order[k + 1].first));
    std::sort(orderPairs.begin(), orderPairs.end());
    {
        // Sorted and unique by a counting sort on the first index (each row then holds a few dozen pairs).
        std::vector<size_t> start(n + 1, 0);
        for (const auto& pr : pairs) ++start[pr.first + 1];
        for (size_t i = 0; i < n; ++i) start[i + 1] += start[i];
        std::vector<std::pair<int, int>> sorted(pairs.size());
        std::vector<size_t> fill(start.begin(), start.end() - 1);
        for (const auto& pr : pairs) sorted[fill[pr.first]++] = pr;
        pairs.clear();
        for (size_t i = 0; i < n; ++i) {
            const auto first = sorted.begin() + static_cast<std::ptrdiff_t>(start[i]), last = sorted.begin() + static_cast<std::ptrdiff_t>(start[i + 1]);
            std::sort(first, last);
            pairs.insert(pairs.end(), first, std::unique(first, last));
        }
    }
    for (const auto& [a, b] : pairs) {
        const bool consecutive = seg[a].stroke == seg[b].stroke && (b == a + 1 || drawing.stroke(seg[a].stroke).closed);
        const double w = d_->smoothness(seg[a], seg[b]);
        if (consecutive || w >= params.minWeight) d_->edges.push_back({a, b, w});
    }
    if (params.normalised) {
        // V_ij / √(W_i·W_j): every segment's smoothness sums to about 1, so the data term's balance does not
        // depend on how many passes overdraw a line or how dense the neighbourhood is.
        std::vector<double> total(n, 0.0);
        for (const CutEdge& e : d_->edges) {
            total[e.a] += e.weight;
            total[e.b] += e.weight;
        }
        for (CutEdge& e : d_->edges) e.weight /= std::sqrt(std::max(total[e.a], 1e-12) * std::max(total[e.b], 1e-12));
    }
    // Order ties on the normalised scale (a segment's whole smoothness is ~1): density must not dilute them.
    for (const auto& [a, b] : orderPairs) {
        const double w = d_->orderTie(seg[a], seg[b]);
        if (w >= params.minWeight) d_->edges.push_back({a, b, w});
    }
    // Stroke window: each stroke tied to the next few strokes drawn when they were drawn around the same place
    // (centroids close): a part drawn completely before the next keeps its inner strokes with its outline.
    if (params.strokeWindow > 0 && !order.empty()) {
        struct Info { int first, last; Vec2 centroid; double start, end; };
        std::vector<Info> info;
        for (const auto& [a, b] : order) {
            Vec2 c(0, 0);
            for (int i = a; i <= b; ++i) c += seg[i].p;
            info.push_back({a, b, c / (b - a + 1), seg[a].time, seg[b].time});
        }
        const double windowTime = params.sigmaWindowTime > 0 ? params.sigmaWindowTime : params.sigmaTimeSmooth;
        for (size_t k = 0; k < info.size(); ++k)
            for (size_t m = k + 1; m < std::min(info.size(), k + 1 + static_cast<size_t>(params.strokeWindow)); ++m) {
                const Info &x = info[k], &y = info[m];
                const double w = params.windowWeight * falloff(std::max(0.0, y.start - x.end), windowTime) *
                                 falloff((x.centroid - y.centroid).norm(), params.sigmaCentroid) / 3;
                if (w < params.minWeight) continue;
                for (double f : {1.0 / 6, 0.5, 5.0 / 6})  // three ties along each stroke, so the whole stroke follows
                    d_->edges.push_back({x.first + static_cast<int>(f * (x.last - x.first)), y.first + static_cast<int>(f * (y.last - y.first)), w});
            }
    }
    if (params.containWeight > 0) d_->units = addContainmentTies(drawing, d_->segments, d_->p, d_->edges);
    d_->graph = std::make_unique<CutGraph>(static_cast<int>(n), d_->edges);
    reportProgress(progress, 1.0, "neighbourhood");
}

SmartScribbles::~SmartScribbles() = default;
SmartScribbles::SmartScribbles(SmartScribbles&&) noexcept = default;

const std::vector<Segment>& SmartScribbles::segments() const { return d_->segments; }
size_t SmartScribbles::neighbourPairs() const { return d_->edges.size(); }
const std::vector<CutEdge>& SmartScribbles::edges() const { return d_->edges; }
const ScribbleParams& SmartScribbles::params() const { return d_->p; }

double SmartScribbles::localitySigma(const Stroke& scribble, Locality locality) const
{
    const ScribbleParams& p = d_->p;
    if (locality == Locality::Local) return p.sigmaProxLocal;
    if (locality == Locality::Speed && scribble.hasTime()) {
        // Eq. 5.7 in reference-artboard units, then back to this drawing's pixels.
        const double lengthRef = strokeLength(scribble) / d_->scale;
        const double duration = scribble.time.back() - scribble.time.front();
        if (duration > p.speedAlpha) {
            const double w = p.speedBeta * lengthRef / (duration - p.speedAlpha) * d_->scale;
            return std::clamp(w, p.sigmaProxLocal, p.sigmaProxGlobal);
        }
        return p.sigmaProxGlobal;  // drawn faster than α: as wide as it gets
    }
    return p.sigmaProxGlobal;
}

int SmartScribbles::addScribble(const Stroke& scribble, const std::string& label, Locality locality)
{
    const ScribbleParams& p = d_->p;
    const double sigma = localitySigma(scribble, locality);
    const double sigmaRef = sigma / d_->scale;  // eq. 5.6's 1/σ in the seed's units, so B keeps its meaning
    SegmentOptions so;
    so.length = p.segmentLength;
    so.curvatureWindow = p.curvatureWindow;
    so.radiusCap = p.referenceArtboard * d_->scale;
    std::vector<Segment> rs = makeStrokeSegments(scribble, 0, so);
    if (p.scribbleDirectionWindow > 0) {
        // A rough scribble's direction is its chord over ±w segments: the hand's jitter is not its direction.
        const int w = p.scribbleDirectionWindow, m = static_cast<int>(rs.size());
        std::vector<Vec2> chord(rs.size());
        for (int k = 0; k < m; ++k) {
            const Vec2 v = rs[std::min(m - 1, k + w)].p - rs[std::max(0, k - w)].p;
            chord[k] = v.norm() > 1e-9 ? Vec2(v.normalized()) : rs[k].d;
        }
        for (int k = 0; k < m; ++k) rs[k].d = chord[k];
    }
    Impl::Scribble s;
    s.label = label;
    s.affinity.assign(d_->segments.size(), 0.0);
    s.asksLocality = sigma < 0.999 * p.sigmaProxGlobal;
    // Eq. 5.6's amplitude; normalised, a global scribble peaks at 1 and a local one keeps the ratio σ_g/σ.
    const double peak = p.normalised ? p.sigmaProxGlobal / sigma : 1.0 / sigmaRef;
    // Beyond this distance even a perfect match cannot matter: A < B (seed), A < 1e-3 (normalised).
    const double cutoff = p.normalised ? 1e-3 : p.background;
    const double reach = peak > cutoff ? sigma * std::sqrt(std::log(peak / cutoff)) : 0.0;
    // A scribble drawn beside its strokes (its median distance to the nearest stroke) claims them as if drawn
    // on them: proximity counts from that offset, so a local scribble a few px off still reaches its part.
    double offset = 0;
    if (p.scribbleOffset && !rs.empty() && !d_->segments.empty()) {
        std::vector<double> nearest;
        for (const Segment& r : rs) nearest.push_back(std::sqrt(d_->tree->nearest(r.p, 1).front().second));
        std::nth_element(nearest.begin(), nearest.begin() + static_cast<std::ptrdiff_t>(nearest.size() / 2), nearest.end());
        offset = nearest[nearest.size() / 2];
    }
    std::vector<std::pair<size_t, double>> found;
    std::vector<double> a;
    std::map<int, int> votes;  // per outline unit + 1: the scribble segments whose best match lies in it
    for (const Segment& r : rs) {
        d_->tree->within(r.p, reach + offset, found);
        a.resize(found.size());
        size_t bestMatch = 0;
        for (size_t k = 0; k < found.size(); ++k) {
            const Segment& i = d_->segments[found[k].first];
            const double d = std::max(0.0, std::sqrt(found[k].second) - offset);
            a[k] = peak * std::exp(-(d * d) / (sigma * sigma)) * falloff(1.0 - std::abs(i.d.dot(r.d)), p.sigmaDirData) *
                   falloff((i.curvature - r.curvature).norm(), p.sigmaCurvData);  // eq. 5.5, 5.6
            if (a[k] > a[bestMatch]) bestMatch = k;
        }
        // A scribble has no time of its own (5.3.1); it borrows the time of the stroke it matches best, so
        // that another part's strokes under it, drawn at another moment, get less of its affinity.
        const double t = found.empty() ? 0.0 : d_->segments[found[bestMatch].first].time;
        if (!found.empty() && !d_->units.unitOf.empty() && a[bestMatch] > 0) ++votes[d_->units.unitOf[found[bestMatch].first] + 1];
        for (size_t k = 0; k < found.size(); ++k) {
            double v = a[k];
            if (p.sigmaTimeData > 0) v *= falloff(d_->segments[found[k].first].time - t, p.sigmaTimeData);
            double& best = s.affinity[found[k].first];
            best = std::max(best, v);
        }
    }
    if (p.scribbleFocus < 1 && !votes.empty()) {
        // A scribble speaks for the part it was drawn over — the outline unit most of its segments match best. Where
        // it crosses the inner strokes of another part (another part's hatching lying under it, along its lines),
        // its affinity is scaled by scribbleFocus: that block follows its own outline, not a scribble passing over it.
        int main = -1, most = 0;
        for (const auto& [u, count] : votes)
            if (count > most) { most = count; main = u - 1; }
        for (size_t i = 0; i < d_->segments.size(); ++i)
            if (d_->units.inner[i] && d_->units.unitOf[i] != main) s.affinity[i] *= p.scribbleFocus;
    }
    if (p.coverageFull > 0) {
        // A scribble drawn along a stroke covers much of its length; one crossing it or passing by covers
        // little (another part's scribble over a hatching line): its affinity there is scaled by the share
        // of the stroke it covers, full from coverageFull on.
        std::vector<double> covered(d_->strokeCount, 0.0), length(d_->strokeCount, 0.0);
        for (size_t i = 0; i < d_->segments.size(); ++i) {
            const Segment& g = d_->segments[i];
            length[g.stroke] += g.s1 - g.s0;
            covered[g.stroke] += (g.s1 - g.s0) * std::min(1.0, s.affinity[i] / peak);
        }
        for (size_t i = 0; i < d_->segments.size(); ++i) {
            const int k = d_->segments[i].stroke;
            if (s.affinity[i] > 0) s.affinity[i] *= std::min(1.0, covered[k] / std::max(length[k], 1e-9) / p.coverageFull);
        }
    }
    if (p.fallback > 0 && !rs.empty()) {
        std::vector<Vec2> mids;
        for (const Segment& r : rs) mids.push_back(r.p);
        const PointKdTree near(std::move(mids));
        s.distance.resize(d_->segments.size());
        for (size_t i = 0; i < d_->segments.size(); ++i)
            s.distance[i] = static_cast<float>(std::sqrt(near.nearest(d_->segments[i].p, 1).front().second));
    }
    const int handle = d_->nextHandle++;
    d_->scribbles.emplace(handle, std::move(s));
    return handle;
}

void SmartScribbles::removeScribble(int handle) { d_->scribbles.erase(handle); }
void SmartScribbles::clearScribbles() { d_->scribbles.clear(); }

void SmartScribbles::addScribbles(const StrokeGraph& scribbles, Locality locality)
{
    for (const Stroke& s : scribbles.strokes()) {
        Locality l = locality;
        auto it = s.properties.find("locality");
        if (it != s.properties.end()) {
            if (it->second == "local") l = Locality::Local;
            else if (it->second == "global") l = Locality::Global;
            else if (it->second == "speed") l = Locality::Speed;
            else throw Error("scribble " + std::to_string(s.id) + ": locality must be local, global or speed, not '" + it->second + "'");
        }
        addScribble(s, s.label.empty() ? s.color : s.label, l);
    }
}

Labeling SmartScribbles::solve() const
{
    const ScribbleParams& p = d_->p;
    const size_t n = d_->segments.size();
    Labeling out;
    out.labels.push_back("");
    std::map<std::string, int> labelIndex{{"", 0}};
    for (const auto& [h, s] : d_->scribbles)
        if (!labelIndex.count(s.label)) {
            labelIndex[s.label] = static_cast<int>(out.labels.size());
            out.labels.push_back(s.label);
        }
    const int L = static_cast<int>(out.labels.size());
    // The background competes always (seed), or only where the user asked for locality; a scribble labelled
    // "" is a background scribble and always brings it in.
    out.backgroundActive = p.alwaysBackground || L == 1;
    for (const auto& [h, s] : d_->scribbles) out.backgroundActive = out.backgroundActive || s.asksLocality || s.label.empty();
    // A_l(i) = max over the label's scribble segments; the background is at least B (eq. 5.4 with b).
    std::vector<std::vector<double>> A(L, std::vector<double>(n, 0.0));
    if (out.backgroundActive) std::fill(A[0].begin(), A[0].end(), p.background);
    const double sg = p.sigmaProxGlobal;
    for (const auto& [h, s] : d_->scribbles) {
        std::vector<double>& a = A[labelIndex[s.label]];
        for (size_t i = 0; i < n; ++i) a[i] = std::max(a[i], s.affinity[i]);
        if (!s.distance.empty())  // the nearest scribble's label wins where no affinity reaches
            for (size_t i = 0; i < n; ++i) a[i] = std::max(a[i], p.fallback * sg / (sg + s.distance[i]));
    }

    // N − 1 successive binary cuts (5.3.2): user labels in order, the background last (when it takes part;
    // otherwise the last user label takes what is left). α-expansion starts from each segment's best label.
    std::vector<int> order;
    for (int l = 1; l < L; ++l) order.push_back(l);
    if (out.backgroundActive) order.push_back(0);
    if (p.expansionCycles > 0 && order.size() > 1) {
        std::vector<int> start(n, order.front());
        for (size_t i = 0; i < n; ++i)
            for (int l : order)
                if (A[l][i] > A[start[i]][i]) start[i] = l;
        out.segmentLabel = alphaExpansion(*d_->graph, d_->edges, A, p.lambda, order, std::move(start), p.expansionCycles);
    } else {
        out.segmentLabel = successiveCuts(*d_->graph, A, p.lambda, order);
    }

    // E(φ) (eq. 5.1) and the majority label of every stroke by arc length.
    out.energy = 0;
    for (const CutEdge& e : d_->edges)
        if (out.segmentLabel[e.a] != out.segmentLabel[e.b]) out.energy += e.weight;
    std::vector<std::vector<double>> votes(d_->strokeCount, std::vector<double>(L, 0.0));
    for (size_t i = 0; i < n; ++i) {
        const Segment& s = d_->segments[i];
        out.energy += p.lambda * (1.0 - A[out.segmentLabel[i]][i]);
        votes[s.stroke][out.segmentLabel[i]] += s.s1 - s.s0;
    }
    out.strokeLabel.assign(d_->strokeCount, 0);
    for (int s = 0; s < d_->strokeCount; ++s)
        out.strokeLabel[s] = static_cast<int>(std::max_element(votes[s].begin(), votes[s].end()) - votes[s].begin());
    out.affinity = std::move(A);
    return out;
}

void applyLabels(StrokeGraph& g, const SmartScribbles& solver, const Labeling& lab, bool split)
{
    if (lab.strokeLabel.size() != static_cast<size_t>(g.strokeCount())) throw Error("labelling does not belong to this drawing");
    if (!split) {
        for (int i = 0; i < g.strokeCount(); ++i) g.stroke(i).label = lab.labels[lab.strokeLabel[i]];
        return;
    }
    // Runs of equal labels along each stroke; split from the far end so earlier positions stay valid.
    const std::vector<Segment>& seg = solver.segments();
    const int original = g.strokeCount();
    std::vector<std::vector<std::pair<double, int>>> runs(original);  // (start arc length, label)
    for (size_t i = 0; i < seg.size(); ++i) {
        auto& r = runs[seg[i].stroke];
        const int label = lab.segmentLabel[i];
        if (r.empty() || r.back().second != label) r.emplace_back(seg[i].s0, label);
    }
    for (int si = 0; si < original; ++si) {
        auto& r = runs[si];
        if (r.empty()) continue;
        for (size_t k = r.size() - 1; k >= 1; --k) {
            splitStroke(g, si, r[k].first);
            g.stroke(g.strokeCount() - 1).label = lab.labels[r[k].second];
        }
        g.stroke(si).label = lab.labels[r[0].second];
    }
}

}  // namespace toonalgo
