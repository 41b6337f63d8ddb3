// Internal: OpenToonz's stroke parameter w on a flattened .pli stroke.
#pragma once

#include <algorithm>
#include <cstddef>
#include <vector>

namespace toonalgo {

// Where w falls among a flattened stroke's vertices, given their w (`ws`, increasing; for a closed
// stroke with the closing vertex's w = 1 appended): the segment j and the position t ∈ [0, 1] in it.
// w is linear in t inside a quadratic, and so nearly linear between flattened vertices.
inline void segmentAtW(const std::vector<double>& ws, double w, size_t& j, double& t)
{
    j = static_cast<size_t>(std::upper_bound(ws.begin(), ws.end(), w) - ws.begin());
    j = std::clamp<size_t>(j, 1, ws.size() - 1) - 1;
    const double span = ws[j + 1] - ws[j];
    t = span > 0 ? std::clamp((w - ws[j]) / span, 0.0, 1.0) : 0.0;
}

}  // namespace toonalgo
