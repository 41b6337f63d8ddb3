#include "toonalgo/core/resample.h"

#include "toonalgo/core/arc_length.h"
#include "toonalgo/core/error.h"

#include <algorithm>
#include <cmath>

namespace toonalgo {

Stroke resampleCount(const Stroke& stroke, int count)
{
    if (stroke.points.empty()) throw Error("cannot resample stroke " + std::to_string(stroke.id) + ": no points");
    const int minCount = stroke.closed ? 3 : 2;
    count = std::max(count, minCount);
    const std::vector<double> cum = cumulativeArcLength(stroke.points, stroke.closed);
    const double total = cum.back();

    Stroke out = stroke;
    out.points.clear();
    out.width.clear();
    out.time.clear();
    out.pressure.clear();
    const int divisions = stroke.closed ? count : count - 1;
    for (int k = 0; k < count; ++k) {
        StrokeSample smp;
        if (!stroke.closed && k == count - 1) {
            // The last vertex exactly, not up to rounding of k·L/(count−1).
            smp = sampleStroke(stroke, cum, total);
            smp.point = stroke.points.back();
        } else {
            smp = sampleStroke(stroke, cum, total * k / divisions);
        }
        if (k == 0) smp.point = stroke.points.front();
        out.points.push_back(smp.point);
        out.width.push_back(smp.width);
        if (stroke.hasTime()) out.time.push_back(smp.time);
        if (stroke.hasPressure()) out.pressure.push_back(smp.pressure);
    }
    return out;
}

Stroke resampleSpacing(const Stroke& stroke, double spacing)
{
    if (!(spacing > 0)) throw Error("resampling spacing must be positive");
    const double total = strokeLength(stroke.points, stroke.closed);
    const double pieces = std::max(1.0, std::round(total / spacing));
    if (pieces > 1e8) throw Error("resampling spacing too small for stroke " + std::to_string(stroke.id));
    return resampleCount(stroke, static_cast<int>(pieces) + (stroke.closed ? 0 : 1));
}

}  // namespace toonalgo
