// libtoonalgo/inbetween/spiral_motion.h (internal) — the logarithmic spiral motion of seed 6.3.4 (eqs. 6.2,
// 6.3) in complex coordinates (px), shared by the model's construction and its frames.
#pragma once

#include "toonalgo/core/types.h"

#include <cmath>
#include <complex>

namespace toonalgo::inbetween_detail {

using C = std::complex<double>;
inline C cx(const Vec2& p) { return {p.x(), p.y()}; }
inline Vec2 vec(C z) { return {z.real(), z.imag()}; }
inline double wrapAngle(double a) { return std::remainder(a, 2 * M_PI); }  // (−π, π]

// A logarithmic spiral motion p ↦ F + ρ^t e^{iαt} (p − F) (eq. 6.3), or a translation.
struct Spiral {
    bool translation = true;
    C F{0, 0}, delta{0, 0};
    double alpha = 0, rho = 1;

    // The spiral taking p0 to p1 with rotation α and scale ρ: F solves F + ρe^{iα}(p0 − F) = p1 (eq. 6.2).
    static Spiral through(C p0, C p1, double alpha, double rho)
    {
        Spiral s;
        s.alpha = alpha;
        s.rho = rho;
        const C M = std::polar(rho, alpha);
        const C det = C(1, 0) - M;
        if (std::norm(det) < 1e-18) {  // pure translation: the fixed point is at infinity
            s.translation = true;
            s.delta = p1 - p0;
        } else {
            s.translation = false;
            s.F = (p1 - M * p0) / det;
        }
        return s;
    }
    C at(C p0, double t) const
    {
        if (translation) return p0 + t * delta;
        return F + std::polar(std::pow(rho, t), alpha * t) * (p0 - F);
    }
};

}  // namespace toonalgo::inbetween_detail
