// toonalgo/core/spatial_index.h — nearest-point queries on the strokes of a graph.
//
// A uniform grid over stroke segments (stored compactly, cell lists in one array). Built in
// O(segments); a nearest query visits rings of cells around the query until no closer segment can
// exist, so it is O(1) expected for drawings of even density (10^5 strokes and more).
#pragma once

#include "toonalgo/core/stroke_graph.h"

#include <limits>
#include <vector>

namespace toonalgo {

struct NearestHit {
    int stroke = -1;   // stroke index, −1 when nothing was found
    int segment = -1;  // segment index inside the stroke (the closing segment of a loop is n−1)
    double t = 0;      // position on the segment, [0, 1]
    Vec2 point{0, 0};  // closest point on the centerline
    double distance = std::numeric_limits<double>::infinity();  // px, to the centerline
};

class StrokeIndex {
public:
    // cellSize <= 0 picks one from the mean segment length and the drawing's extent.
    explicit StrokeIndex(const StrokeGraph& graph, double cellSize = 0);

    // Closest point on any stroke within maxDistance (a hit with stroke == −1 when there is none).
    NearestHit nearest(const Vec2& p, double maxDistance = std::numeric_limits<double>::infinity()) const;
    // The closest point of every stroke that comes within `radius` px of p, nearest first.
    std::vector<NearestHit> within(const Vec2& p, double radius) const;
    // The same into `out` (cleared first), so a loop over many points reuses one buffer.
    void within(const Vec2& p, double radius, std::vector<NearestHit>& out) const;

    // Ids of every segment that may come within `radius` px of p (each once, ascending; a superset: the
    // segments of the cells the disc's box meets), for callers that share one candidate list among many
    // nearby queries (the hybrid's per-tile mapping).
    void segmentsNear(const Vec2& p, double radius, std::vector<int>& ids) const;
    // Segment `id` (0 … segmentCount()): its ends, px, and which stroke and segment of the graph it is.
    const Vec2& segmentStart(int id) const { return segA_[id]; }
    const Vec2& segmentEnd(int id) const { return segB_[id]; }
    int segmentStroke(int id) const { return refs_[id].stroke; }
    int segmentInStroke(int id) const { return refs_[id].segment; }

    double cellSize() const { return cell_; }
    int segmentCount() const { return static_cast<int>(segA_.size()); }

private:
    struct SegmentRef { int stroke; int segment; };
    void visitCell(int cx, int cy, const Vec2& p, NearestHit& best) const;
    // The cells (inclusive, clipped to the grid) of the box around the disc of `radius` about p.
    void cellsOfDisc(const Vec2& p, double radius, int& x0, int& y0, int& x1, int& y1) const;
    // Writes segment seg's closest point to p into `hit` when it is closer than `limit` px.
    bool closerOnSegment(int seg, const Vec2& p, double limit, NearestHit& hit) const;

    std::vector<Vec2> segA_, segB_;
    std::vector<SegmentRef> refs_;
    std::vector<int> cellStart_;  // CSR: cells (cols_*rows_ + 1)
    std::vector<int> cellItems_;  // segment indices
    Vec2 origin_{0, 0};
    double cell_ = 1;
    int cols_ = 0, rows_ = 0;
};

}  // namespace toonalgo
