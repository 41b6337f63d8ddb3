#include "toonalgo/core/spatial_index.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace toonalgo {

StrokeIndex::StrokeIndex(const StrokeGraph& graph, double cellSize)
{
    Box2 box;
    double totalLength = 0;
    for (int si = 0; si < graph.strokeCount(); ++si) {
        const Stroke& s = graph.stroke(si);
        const int n = s.size();
        if (n == 0) continue;
        if (n == 1) {  // a dot: a zero-length segment
            segA_.push_back(s.points[0]);
            segB_.push_back(s.points[0]);
            refs_.push_back({si, 0});
        }
        const int segments = s.closed ? n : n - 1;
        for (int k = 0; k < segments; ++k) {
            segA_.push_back(s.points[k]);
            segB_.push_back(s.points[(k + 1) % n]);
            refs_.push_back({si, k});
            totalLength += (segB_.back() - segA_.back()).norm();
        }
        for (const Vec2& p : s.points) box.add(p);
    }
    if (segA_.empty()) return;
    const Vec2 extent = box.size();
    if (cellSize <= 0) {
        // About one segment per cell along a stroke, but never more cells than ~4 per segment.
        const double meanSeg = totalLength / static_cast<double>(segA_.size());
        const double area = std::max(extent.x(), 1.0) * std::max(extent.y(), 1.0);
        cellSize = std::max({meanSeg, std::sqrt(area / (4.0 * static_cast<double>(segA_.size()))), 1e-6});
    }
    cell_ = cellSize;
    origin_ = box.min;
    cols_ = std::max(1, static_cast<int>(std::floor(extent.x() / cell_)) + 1);
    rows_ = std::max(1, static_cast<int>(std::floor(extent.y() / cell_)) + 1);

    // Two passes (count, fill) into one compact array: cache-friendly and allocation-free queries.
    auto cellRange = [&](int seg, int& x0, int& y0, int& x1, int& y1) {
        const Vec2 lo = segA_[seg].cwiseMin(segB_[seg]) - origin_;
        const Vec2 hi = segA_[seg].cwiseMax(segB_[seg]) - origin_;
        x0 = std::clamp(static_cast<int>(std::floor(lo.x() / cell_)), 0, cols_ - 1);
        y0 = std::clamp(static_cast<int>(std::floor(lo.y() / cell_)), 0, rows_ - 1);
        x1 = std::clamp(static_cast<int>(std::floor(hi.x() / cell_)), 0, cols_ - 1);
        y1 = std::clamp(static_cast<int>(std::floor(hi.y() / cell_)), 0, rows_ - 1);
    };
    cellStart_.assign(static_cast<size_t>(cols_) * rows_ + 1, 0);
    for (int seg = 0; seg < segmentCount(); ++seg) {
        int x0, y0, x1, y1;
        cellRange(seg, x0, y0, x1, y1);
        for (int y = y0; y <= y1; ++y)
            for (int x = x0; x <= x1; ++x) ++cellStart_[static_cast<size_t>(y) * cols_ + x + 1];
    }
    for (size_t c = 1; c < cellStart_.size(); ++c) cellStart_[c] += cellStart_[c - 1];
    cellItems_.resize(cellStart_.back());
    std::vector<int> fill(cellStart_.begin(), cellStart_.end() - 1);
    for (int seg = 0; seg < segmentCount(); ++seg) {
        int x0, y0, x1, y1;
        cellRange(seg, x0, y0, x1, y1);
        for (int y = y0; y <= y1; ++y)
            for (int x = x0; x <= x1; ++x) cellItems_[fill[static_cast<size_t>(y) * cols_ + x]++] = seg;
    }
}

bool StrokeIndex::closerOnSegment(int seg, const Vec2& p, double limit, NearestHit& hit) const
{
    const Vec2& a = segA_[seg];
    const Vec2 ab = segB_[seg] - a;
    const double len2 = ab.squaredNorm();
    const double t = len2 > 0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
    const Vec2 point = a + t * ab;
    const double d2 = (p - point).squaredNorm();
    // Squared distances reject most segments without a sqrt (with slack for the rounding of limit²); the
    // kept ones compare by the same norm as before, so results are unchanged.
    if (d2 > limit * limit * (1 + 1e-9)) return false;
    const double distance = std::sqrt(d2);
    if (!(distance < limit)) return false;
    hit.stroke = refs_[seg].stroke;
    hit.segment = refs_[seg].segment;
    hit.t = t;
    hit.point = point;
    hit.distance = distance;
    return true;
}

void StrokeIndex::visitCell(int cx, int cy, const Vec2& p, NearestHit& best) const
{
    if (cx < 0 || cy < 0 || cx >= cols_ || cy >= rows_) return;
    const size_t c = static_cast<size_t>(cy) * cols_ + cx;
    for (int i = cellStart_[c]; i < cellStart_[c + 1]; ++i) closerOnSegment(cellItems_[i], p, best.distance, best);
}

NearestHit StrokeIndex::nearest(const Vec2& p, double maxDistance) const
{
    NearestHit best;
    best.distance = maxDistance;
    if (segA_.empty()) { best.distance = std::numeric_limits<double>::infinity(); return best; }
    const Vec2 q = (p - origin_) / cell_;
    const int cx = std::clamp(static_cast<int>(std::floor(q.x())), 0, cols_ - 1);
    const int cy = std::clamp(static_cast<int>(std::floor(q.y())), 0, rows_ - 1);
    const int maxRing = std::max(cols_, rows_);
    // p's distance to the centre cell's border (0 when p lies beyond the grid), less a little for rounding.
    const double border = std::max(0.0, std::min({q.x() - cx, cx + 1 - q.x(), q.y() - cy, cy + 1 - q.y()}) * cell_ - 1e-9 * cell_);
    for (int ring = 0; ring <= maxRing; ++ring) {
        // Any cell of ring r ≥ 1 is at least (r − 1) cells plus p's distance to its cell's border away, and a
        // segment found there also lies in every nearer cell it crosses: nothing closer is left.
        if (ring > 0 && best.distance <= (ring - 1) * cell_ + border) break;
        if (ring == 0) {
            visitCell(cx, cy, p, best);
            continue;
        }
        for (int x = cx - ring; x <= cx + ring; ++x) {
            visitCell(x, cy - ring, p, best);
            visitCell(x, cy + ring, p, best);
        }
        for (int y = cy - ring + 1; y <= cy + ring - 1; ++y) {
            visitCell(cx - ring, y, p, best);
            visitCell(cx + ring, y, p, best);
        }
    }
    if (best.stroke < 0) best.distance = std::numeric_limits<double>::infinity();
    return best;
}

std::vector<NearestHit> StrokeIndex::within(const Vec2& p, double radius) const
{
    std::vector<NearestHit> out;
    within(p, radius, out);
    return out;
}

void StrokeIndex::cellsOfDisc(const Vec2& p, double radius, int& x0, int& y0, int& x1, int& y1) const
{
    const Vec2 lo = (p - origin_).array() - radius;
    const Vec2 hi = (p - origin_).array() + radius;
    x0 = std::max(0, static_cast<int>(std::floor(lo.x() / cell_)));
    y0 = std::max(0, static_cast<int>(std::floor(lo.y() / cell_)));
    x1 = std::min(cols_ - 1, static_cast<int>(std::floor(hi.x() / cell_)));
    y1 = std::min(rows_ - 1, static_cast<int>(std::floor(hi.y() / cell_)));
}

void StrokeIndex::segmentsNear(const Vec2& p, double radius, std::vector<int>& ids) const
{
    ids.clear();
    if (segA_.empty()) return;
    int x0, y0, x1, y1;
    cellsOfDisc(p, radius, x0, y0, x1, y1);
    for (int y = y0; y <= y1; ++y)
        for (int x = x0; x <= x1; ++x) {
            const size_t c = static_cast<size_t>(y) * cols_ + x;
            ids.insert(ids.end(), cellItems_.begin() + cellStart_[c], cellItems_.begin() + cellStart_[c + 1]);
        }
    std::sort(ids.begin(), ids.end());
    ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
}

void StrokeIndex::within(const Vec2& p, double radius, std::vector<NearestHit>& out) const
{
    // Few strokes come near one point: a flat list searched linearly beats a map (no allocation per hit).
    out.clear();
    if (segA_.empty()) return;
    int x0, y0, x1, y1;
    cellsOfDisc(p, radius, x0, y0, x1, y1);
    // Kept: distance ≤ radius, i.e. < the next double above it.
    const double limit = std::nextafter(radius, std::numeric_limits<double>::infinity());
    NearestHit h;
    for (int y = y0; y <= y1; ++y)
        for (int x = x0; x <= x1; ++x) {
            const size_t c = static_cast<size_t>(y) * cols_ + x;
            for (int i = cellStart_[c]; i < cellStart_[c + 1]; ++i) {
                if (!closerOnSegment(cellItems_[i], p, limit, h)) continue;
                auto it = std::find_if(out.begin(), out.end(), [&](const NearestHit& o) { return o.stroke == h.stroke; });
                if (it == out.end()) out.push_back(h);
                else if (h.distance < it->distance) *it = h;
            }
        }
    // Nearest first; equal distances by stroke, as the ordered map gave them.
    std::sort(out.begin(), out.end(), [](const NearestHit& a, const NearestHit& b) {
        return a.distance != b.distance ? a.distance < b.distance : a.stroke < b.stroke;
    });
}

}  // namespace toonalgo
