#include "toonalgo/denoise/resketch.h"

#include "toonalgo/core/arc_length.h"
#include "toonalgo/core/build_nodes.h"
#include "toonalgo/core/resample.h"

#include <algorithm>
#include <random>

namespace toonalgo {

StrokeGraph resketch(const StrokeGraph& clean, const ResketchParams& p)
{
    std::mt19937 rng(p.seed);
    std::normal_distribution<double> offset(0, p.offset), jitter(0, p.jitter);
    std::vector<Stroke> out;
    for (const Stroke& s : clean.strokes()) {
        Stroke line = s;
        if (line.closed) {  // open the loop: sketches have no loops
            line.points.push_back(line.points.front());
            line.width.push_back(line.width.front());
            line.closed = false;
            line.time.clear();
            line.pressure.clear();
        }
        const Stroke r = resampleSpacing(line, p.spacing);
        const int n = r.size();
        const int pieces = std::max(1, std::min(p.piecesPerStroke, n / 3));
        for (int pass = 0; pass < p.passes; ++pass)
            for (int k = 0; k < pieces; ++k) {
                const int pad = static_cast<int>(p.overlap * n / pieces);
                const int a = std::max(0, k * n / pieces - pad), b = std::min(n, (k + 1) * n / pieces + pad + 1);
                if (b - a < 2) continue;
                Stroke piece;
                const Vec2 shift(offset(rng), offset(rng));
                for (int i = a; i < b; ++i) {
                    piece.points.push_back(r.points[i] + shift + Vec2(jitter(rng), jitter(rng)));
                    piece.width.push_back(r.width[i]);
                }
                piece.color = s.color;
                piece.label = s.label;
                out.push_back(std::move(piece));
            }
    }
    return graphFromStrokes(std::move(out), clean.canvasWidth, clean.canvasHeight, 1e-9);
}

}  // namespace toonalgo
