// The region grid OpenToonz puts a frame's chains on when it loads a frame without fill data (pli_chain.h).
#include "pli_chain.h"

#include <algorithm>
#include <cstdint>

namespace toonalgo {

ChainTag onRegionGrid(const ChainTag& c)
{
    std::vector<Vec2> p;
    std::vector<double> t;
    for (const Quadratic& q : c.quads)
        for (int j = p.empty() ? 0 : 1; j < 3; ++j) {
            p.push_back(q.p[j]);
            t.push_back(q.t[j]);
        }
    Vec2 lo = p.front(), hi = p.front();
    double thickest = 0;
    for (size_t i = 0; i < p.size(); ++i) {
        lo = lo.cwiseMin(p[i]);
        hi = hi.cwiseMax(p[i]);
        thickest = std::max(thickest, t[i]);
    }
    const Vec2 size = hi - lo + Vec2::Constant(2 * thickest);
    const double dot = 2.1 * t.front();
    if (size.x() <= dot && size.y() <= dot) return c;
    constexpr double grid = 128.0;
    for (Vec2& v : p)
        for (int a = 0; a < 2; ++a) v[a] = (1.0 / grid) * static_cast<double>(static_cast<std::int32_t>(v[a] * grid));
    const size_t n = p.size();
    auto same = [&](size_t i, size_t j) { return p[i] == p[j] && t[i] == t[j]; };
    if (n > 3) {
        if (same(0, 1) && same(0, 2)) {
            p[2] = p[1] = p[3];
            t[2] = t[1] = t[3];
        }
        if (same(n - 1, n - 2) && same(n - 1, n - 3)) {
            p[n - 2] = p[n - 3] = p[n - 4];
            t[n - 2] = t[n - 3] = t[n - 4];
        }
    }
    ChainTag out = c;
    for (size_t qi = 0; qi < out.quads.size(); ++qi)
        for (int j = 0; j < 3; ++j) {
            out.quads[qi].p[j] = p[2 * qi + static_cast<size_t>(j)];
            out.quads[qi].t[j] = t[2 * qi + static_cast<size_t>(j)];
        }
    return out;
}

}  // namespace toonalgo
