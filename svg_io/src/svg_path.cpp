#include "svg_path.h"

#include "toonalgo/core/error.h"
#include "toonalgo/core/limits.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <optional>
#include <string>

namespace toonalgo::detail {
namespace {

// Segments needed for an arc of radius r spanning `angle` so the sagitta r(1 − cos(θ/2)) ≤ tol.
int arcSegments(double r, double angle, double tol)
{
    if (r <= tol) return std::max(1, static_cast<int>(std::ceil(std::abs(angle) / (M_PI / 2))));
    const double step = 2.0 * std::acos(std::max(-1.0, 1.0 - tol / r));
    // Clamped as a double: a radius so large that 1 − tol/r rounds to 1 gives step 0 and an infinite
    // count, which cast to int is undefined (found by fuzz_svg).
    const double n = std::ceil(std::abs(angle) / step);
    return std::isfinite(n) ? static_cast<int>(std::clamp(n, 1.0, 100000.0)) : 100000;
}

void cubicRecursive(const Vec2& p0, const Vec2& p1, const Vec2& p2, const Vec2& p3, double tol, int depth, Polyline& out)
{
    // Flat enough when both control points lie within tol of the chord (the curve is inside their hull).
    const Vec2 chord = p3 - p0;
    const double len = chord.norm();
    auto dist = [&](const Vec2& p) {
        if (len < 1e-12) return (p - p0).norm();
        return std::abs(chord.x() * (p.y() - p0.y()) - chord.y() * (p.x() - p0.x())) / len;
    };
    if (depth >= 18 || std::max(dist(p1), dist(p2)) <= tol) {
        out.push_back(p3);
        return;
    }
    const Vec2 p01 = 0.5 * (p0 + p1), p12 = 0.5 * (p1 + p2), p23 = 0.5 * (p2 + p3);
    const Vec2 p012 = 0.5 * (p01 + p12), p123 = 0.5 * (p12 + p23);
    const Vec2 mid = 0.5 * (p012 + p123);
    cubicRecursive(p0, p01, p012, mid, tol, depth + 1, out);
    cubicRecursive(mid, p123, p23, p3, tol, depth + 1, out);
}

class PathParser {
public:
    PathParser(std::string_view d, double tol) : d_(d), tol_(tol) {}

    std::vector<FlatSubpath> run()
    {
        char cmd = 0;
        skipSeparators();
        while (pos_ < d_.size()) {
            const char c = d_[pos_];
            if (std::isalpha(static_cast<unsigned char>(c))) {
                if (!std::strchr("MmLlHhVvCcSsQqTtAaZz", c)) fail("unknown command '" + std::string(1, c) + "'");
                if (cmd == 0 && c != 'M' && c != 'm') fail("path data must start with M or m");
                cmd = c;
                ++pos_;
            } else if (cmd == 0) {
                fail("path data must start with a command");
            } else if (cmd == 'Z' || cmd == 'z') {
                fail("unexpected number after Z");
            }
            execute(cmd);
            checkLimit("vertices", flattened_ + static_cast<std::int64_t>(current_.points.size()), "path data", "vertices");
            // After a moveto, further coordinate pairs are implicit lineto commands.
            if (cmd == 'M') cmd = 'L';
            if (cmd == 'm') cmd = 'l';
            skipSeparators();
        }
        finishSubpath();
        return std::move(subpaths_);
    }

private:
    [[noreturn]] void fail(const std::string& what) const
    {
        throw Error("broken path data at character " + std::to_string(pos_ + 1) + ": " + what);
    }
    void skipSeparators()
    {
        while (pos_ < d_.size() && (std::isspace(static_cast<unsigned char>(d_[pos_])) || d_[pos_] == ',')) ++pos_;
    }
    double number()
    {
        skipSeparators();
        if (pos_ >= d_.size()) fail("expected a number, found the end");
        // Copy the SVG number grammar: sign, digits, '.', digits, exponent ("1.5.5" is 1.5 then .5).
        size_t p = pos_;
        if (d_[p] == '+' || d_[p] == '-') ++p;
        bool digits = false;
        while (p < d_.size() && std::isdigit(static_cast<unsigned char>(d_[p]))) { ++p; digits = true; }
        if (p < d_.size() && d_[p] == '.') {
            ++p;
            while (p < d_.size() && std::isdigit(static_cast<unsigned char>(d_[p]))) { ++p; digits = true; }
        }
        if (!digits) fail("expected a number");
        if (p < d_.size() && (d_[p] == 'e' || d_[p] == 'E')) {
            size_t q = p + 1;
            if (q < d_.size() && (d_[q] == '+' || d_[q] == '-')) ++q;
            if (q < d_.size() && std::isdigit(static_cast<unsigned char>(d_[q]))) {
                while (q < d_.size() && std::isdigit(static_cast<unsigned char>(d_[q]))) ++q;
                p = q;
            }
        }
        const std::string token(d_.substr(pos_, p - pos_));
        const double v = std::strtod(token.c_str(), nullptr);
        if (!std::isfinite(v)) fail("number out of range");
        pos_ = p;
        return v;
    }
    bool flag()
    {
        skipSeparators();
        if (pos_ < d_.size() && (d_[pos_] == '0' || d_[pos_] == '1')) return d_[pos_++] == '1';
        fail("expected an arc flag (0 or 1)");
    }
    Vec2 point(bool relative) { const double x = number(); const double y = number(); return relative ? cur_ + Vec2(x, y) : Vec2(x, y); }

    void finishSubpath()
    {
        if (!current_.points.empty() && (current_.points.size() > 1 || current_.closed)) {
            if (current_.closed && current_.points.size() > 1 && (current_.points.back() - current_.points.front()).norm() < 1e-12)
                current_.points.pop_back();
            flattened_ += static_cast<std::int64_t>(current_.points.size());
            subpaths_.push_back(std::move(current_));
        }
        current_ = FlatSubpath();
    }
    void lineTo(const Vec2& p)
    {
        if (current_.points.empty()) current_.points.push_back(cur_);
        current_.points.push_back(p);
        cur_ = p;
    }

    void execute(char cmd)
    {
        const bool rel = std::islower(static_cast<unsigned char>(cmd));
        const char up = static_cast<char>(std::toupper(static_cast<unsigned char>(cmd)));
        if (up != 'C' && up != 'S') lastCubicCtrl_.reset();
        if (up != 'Q' && up != 'T') lastQuadCtrl_.reset();
        switch (up) {
        case 'M': {
            const Vec2 p = point(rel && hasCurrent_);
            finishSubpath();
            cur_ = start_ = p;
            hasCurrent_ = true;
            current_.points.push_back(p);
            break;
        }
        case 'L': lineTo(point(rel)); break;
        case 'H': { const double x = number(); lineTo(Vec2(rel ? cur_.x() + x : x, cur_.y())); break; }
        case 'V': { const double y = number(); lineTo(Vec2(cur_.x(), rel ? cur_.y() + y : y)); break; }
        case 'C': case 'S': {
            Vec2 c1;
            if (up == 'C') c1 = point(rel);
            else c1 = lastCubicCtrl_ ? Vec2(2 * cur_ - *lastCubicCtrl_) : cur_;  // reflection of the previous control
            const Vec2 c2 = point(rel);
            const Vec2 p = point(rel);
            cubic(c1, c2, p);
            lastCubicCtrl_ = c2;
            break;
        }
        case 'Q': case 'T': {
            Vec2 c;
            if (up == 'Q') c = point(rel);
            else c = lastQuadCtrl_ ? Vec2(2 * cur_ - *lastQuadCtrl_) : cur_;
            const Vec2 p = point(rel);
            // Degree elevation: a quadratic is the cubic with controls at 2/3 towards c.
            cubic(cur_ + 2.0 / 3.0 * (c - cur_), p + 2.0 / 3.0 * (c - p), p);
            lastQuadCtrl_ = c;
            break;
        }
        case 'A': {
            const double rx = number(), ry = number(), rot = number();
            const bool large = flag(), sweep = flag();
            const Vec2 p = point(rel);
            if (current_.points.empty()) current_.points.push_back(cur_);
            flattenArc(cur_, rx, ry, rot, large, sweep, p, tol_, current_.points);
            cur_ = p;
            break;
        }
        case 'Z': {
            if (!current_.points.empty()) {
                current_.closed = true;
                finishSubpath();
            }
            cur_ = start_;
            // A command after Z without M starts a new subpath at the start point.
            current_.points.push_back(cur_);
            break;
        }
        default: fail("unknown command");
        }
    }
    void cubic(const Vec2& c1, const Vec2& c2, const Vec2& p)
    {
        if (current_.points.empty()) current_.points.push_back(cur_);
        flattenCubic(cur_, c1, c2, p, tol_, current_.points);
        cur_ = p;
    }

    std::string_view d_;
    double tol_;
    size_t pos_ = 0;
    bool hasCurrent_ = false;
    Vec2 cur_{0, 0}, start_{0, 0};
    std::optional<Vec2> lastCubicCtrl_, lastQuadCtrl_;
    FlatSubpath current_;
    std::vector<FlatSubpath> subpaths_;
    std::int64_t flattened_ = 0;  // vertices of the finished subpaths
};

}  // namespace

void flattenCubic(const Vec2& p0, const Vec2& p1, const Vec2& p2, const Vec2& p3, double tol, Polyline& out)
{
    cubicRecursive(p0, p1, p2, p3, std::max(tol, 1e-9), 0, out);
}

void flattenArc(const Vec2& from, double rx, double ry, double rotDeg, bool largeArc, bool sweep, const Vec2& to,
                double tol, Polyline& out)
{
    rx = std::abs(rx);
    ry = std::abs(ry);
    if ((to - from).norm() < 1e-12) return;       // F.6.2: identical endpoints draw nothing
    if (rx < 1e-12 || ry < 1e-12) { out.push_back(to); return; }  // zero radius: a straight line
    const double phi = rotDeg * M_PI / 180.0;
    const double c = std::cos(phi), s = std::sin(phi);
    // F.6.5 step 1: (x1', y1')
    const Vec2 h = 0.5 * (from - to);
    const Vec2 p1(c * h.x() + s * h.y(), -s * h.x() + c * h.y());
    // F.6.6: scale radii up when no ellipse fits.
    const double lambda = (p1.x() * p1.x()) / (rx * rx) + (p1.y() * p1.y()) / (ry * ry);
    if (lambda > 1) { rx *= std::sqrt(lambda); ry *= std::sqrt(lambda); }
    // Step 2: centre (cx', cy')
    const double num = rx * rx * ry * ry - rx * rx * p1.y() * p1.y() - ry * ry * p1.x() * p1.x();
    const double den = rx * rx * p1.y() * p1.y() + ry * ry * p1.x() * p1.x();
    double coef = den > 0 ? std::sqrt(std::max(0.0, num / den)) : 0.0;
    if (largeArc == sweep) coef = -coef;
    const Vec2 cp(coef * rx * p1.y() / ry, -coef * ry * p1.x() / rx);
    // Step 3: centre (cx, cy)
    const Vec2 mid = 0.5 * (from + to);
    const Vec2 centre(c * cp.x() - s * cp.y() + mid.x(), s * cp.x() + c * cp.y() + mid.y());
    // Step 4: θ1 and Δθ
    auto angle = [](const Vec2& u, const Vec2& v) {
        return std::atan2(u.x() * v.y() - u.y() * v.x(), u.dot(v));
    };
    const Vec2 u((p1.x() - cp.x()) / rx, (p1.y() - cp.y()) / ry);
    const Vec2 v((-p1.x() - cp.x()) / rx, (-p1.y() - cp.y()) / ry);
    const double theta1 = angle(Vec2(1, 0), u);
    double delta = angle(u, v);
    if (!sweep && delta > 0) delta -= 2 * M_PI;
    if (sweep && delta < 0) delta += 2 * M_PI;
    const int n = arcSegments(std::max(rx, ry), delta, tol);
    for (int k = 1; k < n; ++k) {
        const double t = theta1 + delta * k / n;
        const double ex = rx * std::cos(t), ey = ry * std::sin(t);
        out.emplace_back(c * ex - s * ey + centre.x(), s * ex + c * ey + centre.y());
    }
    out.push_back(to);
}

Polyline flattenEllipse(const Vec2& centre, double rx, double ry, double tol)
{
    const int n = std::max(8, arcSegments(std::max(rx, ry), 2 * M_PI, tol));
    Polyline out;
    out.reserve(n);
    for (int k = 0; k < n; ++k) {
        const double t = 2 * M_PI * k / n;
        out.emplace_back(centre.x() + rx * std::cos(t), centre.y() + ry * std::sin(t));
    }
    return out;
}

std::vector<FlatSubpath> flattenPathData(std::string_view d, double tolerance)
{
    return PathParser(d, tolerance).run();
}

}  // namespace toonalgo::detail
