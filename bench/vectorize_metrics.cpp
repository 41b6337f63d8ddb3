// The seed's vectorization metrics (4.5.1) and the thinning baseline (vectorize_metrics.h).
#include "vectorize_metrics.h"

#include "toonalgo/core/arc_length.h"
#include "toonalgo/core/build_nodes.h"
#include "toonalgo/core/resample.h"
#include "toonalgo/core/spatial_index.h"

#ifdef TOONALGO_HAVE_XIMGPROC
#include <opencv2/ximgproc.hpp>
#endif
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>

namespace toonalgo::bench {
namespace {

double nearestOf(const Vec2& p, const std::vector<Vec2>& set)
{
    double d = 1e9;
    for (const Vec2& q : set) d = std::min(d, (p - q).norm());
    return d;
}

}  // namespace

bool haveThinning()
{
#ifdef TOONALGO_HAVE_XIMGPROC
    return true;
#else
    return false;
#endif
}

std::vector<Vec2> salientPoints(const StrokeGraph& g)
{
    std::vector<Vec2> pts;
    for (const Node& n : g.nodes())
        if (n.valence() != 2) pts.push_back(n.pos);
    std::vector<std::pair<Vec2, Vec2>> segs;
    std::vector<int> owner;
    for (int s = 0; s < g.strokeCount(); ++s) {
        const Stroke& st = g.stroke(s);
        for (int i = 0; i + 1 < st.size(); ++i) {
            segs.emplace_back(st.points[i], st.points[i + 1]);
            owner.push_back(s);
        }
    }
    for (size_t i = 0; i < segs.size(); ++i)
        for (size_t j = i + 1; j < segs.size(); ++j) {  // i + 1 too: two one-segment strokes are neighbours in the list
            if (owner[i] == owner[j] && j == i + 1) continue;
            const Vec2 a = segs[i].first, r = segs[i].second - a, b = segs[j].first, q = segs[j].second - b;
            const double den = r.x() * q.y() - r.y() * q.x();
            if (std::abs(den) < 1e-12) continue;
            const double t = ((b - a).x() * q.y() - (b - a).y() * q.x()) / den, u = ((b - a).x() * r.y() - (b - a).y() * r.x()) / den;
            if (t <= 0 || t >= 1 || u <= 0 || u >= 1) continue;
            const Vec2 x = a + t * r;
            bool nearNode = false;
            for (const Node& n : g.nodes()) nearNode = nearNode || ((n.pos - x).norm() < 1.0 && n.valence() != 2);
            if (!nearNode) pts.push_back(x);
        }
    std::vector<Vec2> merged;
    for (const Vec2& p : pts)
        if (std::none_of(merged.begin(), merged.end(), [&](const Vec2& m) { return (m - p).norm() < 1.0; })) merged.push_back(p);
    return merged;
}

Score score(const StrokeGraph& out, const StrokeGraph& truth, double width)
{
    Score s;
    const StrokeIndex gt(truth), mine(out);
    std::vector<double> dOut, dTruth;
    for (const Stroke& st : out.strokes())
        for (const Vec2& p : resampleSpacing(st, 0.5).points) dOut.push_back(gt.nearest(p).distance);
    for (const Stroke& st : truth.strokes())
        for (const Vec2& p : resampleSpacing(st, 0.5).points) dTruth.push_back(out.strokeCount() ? mine.nearest(p).distance : 1e9);
    auto mean = [](const std::vector<double>& v) {
        double m = 0;
        for (double x : v) m += x;
        return v.empty() ? 1e9 : m / v.size();
    };
    s.ce = 100 * mean(dOut) / width;  // seed 4.5.1: % of the stroke thickness
    s.chamfer = 0.5 * (mean(dOut) + mean(dTruth));
    for (int d = 1; d <= 5; ++d) {
        const double p = dOut.empty() ? 0 : std::count_if(dOut.begin(), dOut.end(), [&](double x) { return x <= d; }) / double(dOut.size());
        const double r = std::count_if(dTruth.begin(), dTruth.end(), [&](double x) { return x <= d; }) / double(dTruth.size());
        s.f[d - 1] = p + r > 0 ? 2 * p * r / (p + r) : 0;
    }
    const std::vector<Vec2> so = salientPoints(out), st = salientPoints(truth);
    double sum = 0;
    for (const Vec2& p : so) sum += std::min(nearestOf(p, st), 4 * width);  // a spurious point costs at most 4 widths
    for (const Vec2& p : st) sum += std::min(nearestOf(p, so), 4 * width);
    s.spe = st.empty() ? 0 : 100 * sum / (2.0 * st.size()) / width;
    s.salient = static_cast<int>(so.size());
    s.salientTruth = static_cast<int>(st.size());
    return s;
}

void Tally::add(const Score& s, const std::string& name)
{
    ce += s.ce;
    spe += s.spe;
    chamfer += s.chamfer;
    for (int i = 0; i < 5; ++i) f[i] += s.f[i];
    countErr += std::abs(s.salient - s.salientTruth);
    worstCount = std::max<double>(worstCount, std::abs(s.salient - s.salientTruth));
    if (s.ce > worstCe) worstCe = s.ce, worstCeName = name;
    if (s.spe > worstSpe) worstSpe = s.spe, worstSpeName = name;
    ++n;
}

void Tally::print(const char* label) const
{
    std::printf("%-16s CE %5.2f%% (worst %6.2f%% %s)  SPE %6.2f%% (worst %6.1f%% %s)  |#salient−truth| %.2f  F@1..5 %.3f %.3f %.3f %.3f %.3f  chamfer %.3f px\n",
                label, ce / n, worstCe, worstCeName.c_str(), spe / n, worstSpe, worstSpeName.c_str(), countErr / n, f[0] / n, f[1] / n, f[2] / n, f[3] / n,
                f[4] / n, chamfer / n);
}

#ifdef TOONALGO_HAVE_XIMGPROC
// The thinning baseline: Zhang–Suen thinning (OpenCV ximgproc) of the ink (gray < 128), traced into
// polylines between skeleton pixels of 8-valence ≠ 2; widths from the distance transform.
StrokeGraph thinningBaseline(const cv::Mat& gray)
{
    cv::Mat ink, skel, dist;
    cv::threshold(gray, ink, 127, 255, cv::THRESH_BINARY_INV);
    cv::ximgproc::thinning(ink, skel, cv::ximgproc::THINNING_ZHANGSUEN);
    cv::distanceTransform(ink, dist, cv::DIST_L2, cv::DIST_MASK_PRECISE);
    const int w = gray.cols, h = gray.rows;
    auto on = [&](int x, int y) { return x >= 0 && y >= 0 && x < w && y < h && skel.at<uchar>(y, x) != 0; };
    auto neighbours = [&](int x, int y) {
        std::vector<int> out;
        for (int dy = -1; dy <= 1; ++dy)
            for (int dx = -1; dx <= 1; ++dx)
                if ((dx || dy) && on(x + dx, y + dy)) out.push_back((y + dy) * w + x + dx);
        return out;
    };
    // Rutovitz crossing number (0→1 transitions around the 8-neighbourhood): 1 an end, 2 a line, ≥ 3 a
    // junction; plain neighbour counts call every stair step of a skeleton a junction.
    auto crossings = [&](int x, int y) {
        static const int ox[8] = {1, 1, 0, -1, -1, -1, 0, 1}, oy[8] = {0, 1, 1, 1, 0, -1, -1, -1};
        int n = 0;
        for (int k = 0; k < 8; ++k) n += !on(x + ox[k], y + oy[k]) && on(x + ox[(k + 1) % 8], y + oy[(k + 1) % 8]);
        return n;
    };
    std::vector<char> isNode(static_cast<size_t>(w) * h, 0);
    std::vector<int> pixels;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            if (on(x, y)) {
                pixels.push_back(y * w + x);
                isNode[y * w + x] = crossings(x, y) != 2;
            }
    std::set<std::pair<int, int>> used;
    std::vector<Stroke> strokes;
    auto trace = [&](int from, int first) {
        Stroke s;
        int prev = from, cur = first;
        auto add = [&](int p) {
            s.points.emplace_back(p % w + 0.5, p / w + 0.5);
            s.width.push_back(2.0 * dist.at<float>(p / w, p % w));
        };
        add(from);
        used.insert({std::min(from, first), std::max(from, first)});
        while (true) {
            add(cur);
            if (isNode[cur] || cur == from) break;
            int next = -1;  // 4-neighbours first: a diagonal step past one would skip a pixel of the line
            for (int q : neighbours(cur % w, cur / w))
                if (q != prev && !used.count({std::min(cur, q), std::max(cur, q)}) && (next < 0 || (q % w == cur % w || q / w == cur / w))) next = q;
            if (next < 0) break;
            used.insert({std::min(cur, next), std::max(cur, next)});
            prev = cur;
            cur = next;
        }
        // Links of a pixel or two between junction pixels are the junction itself, not strokes.
        if (s.points.size() >= 2 && !(s.points.size() <= 3 && isNode[from] && isNode[cur])) strokes.push_back(std::move(s));
    };
    for (int p : pixels)
        if (isNode[p])
            for (int q : neighbours(p % w, p / w))
                if (!used.count({std::min(p, q), std::max(p, q)})) trace(p, q);
    for (int p : pixels)  // cycles without nodes
        for (int q : neighbours(p % w, p / w))
            if (!used.count({std::min(p, q), std::max(p, q)})) trace(p, q);
    StrokeGraph g = graphFromStrokes(std::move(strokes), w, h, 1.5);  // ends on neighbouring junction pixels meet
    // Spur pruning, as thinning pipelines do: a branch from a junction to a free end that is shorter
    // than the stroke is wide is boundary noise.
    std::vector<int> spurs;
    for (int i = 0; i < g.strokeCount(); ++i) {
        const Stroke& st = g.stroke(i);
        if (st.closed) continue;
        const int a = g.node(st.from).valence(), b = g.node(st.to).valence();
        const double wide = std::max(st.width.front(), st.width.back());
        if (((a == 1 && b >= 3) || (b == 1 && a >= 3)) && strokeLength(st) < wide) spurs.push_back(i);
    }
    g.removeStrokes(spurs);
    g.removeIsolatedNodes();
    return g;
}
#else
StrokeGraph thinningBaseline(const cv::Mat& gray)
{
    StrokeGraph g;
    g.canvasWidth = gray.cols;
    g.canvasHeight = gray.rows;
    return g;
}
#endif


}  // namespace toonalgo::bench
