// Pixels → splats (seed 3.4.1): colour-to-alpha, ink mask and ring, compensated splat values.
#include "toonalgo/hybrid/splat_set.h"

#include "toonalgo/core/error.h"
#include "hybrid/huge_pages.h"

#include <Eigen/Core>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

namespace toonalgo {

double ewaProfile(double r2)
{
    return std::exp(-0.5 * r2);
}

cv::Mat inkRgba(const cv::Mat& image)
{
    if (image.empty()) throw Error("the image is empty");
    cv::Mat img = image;
    if (img.depth() != CV_8U) img.convertTo(img, CV_8U, img.depth() == CV_16U ? 1.0 / 257.0 : 255.0);
    const int channels = img.channels();
    if (channels != 1 && channels != 3 && channels != 4)
        throw Error("images of " + std::to_string(channels) + " channels are not supported");
    cv::Mat out(img.size(), CV_8UC4);
    for (int y = 0; y < img.rows; ++y) {
        const uchar* src = img.ptr<uchar>(y);  // gray, BGR or BGRA, read in place (no converted copy)
        cv::Vec4b* dst = out.ptr<cv::Vec4b>(y);
        for (int x = 0; x < img.cols; ++x, src += channels) {
            const cv::Vec4b p = channels == 1 ? cv::Vec4b(src[0], src[0], src[0], 255)
                                : channels == 3 ? cv::Vec4b(src[0], src[1], src[2], 255)
                                                : cv::Vec4b(src[0], src[1], src[2], src[3]);
            if (p[3] < 255) {  // already transparent: keep straight RGBA as it is
                dst[x] = cv::Vec4b(p[2], p[1], p[0], p[3]);
                continue;
            }
            // Colour-to-alpha against white: the least alpha whose ink over white gives the pixel.
            const int lowest = std::min({p[0], p[1], p[2]});
            const int a = 255 - lowest;
            if (a == 0) {
                dst[x] = cv::Vec4b(255, 255, 255, 0);
                continue;
            }
            // c = a·ink + (255 − a) → ink = (c − 255 + a) / a · 255, ≥ 0 since c ≥ lowest; rounded half up,
            // which for a non-negative value is what lround does (and no half-integer is off by an ulp:
            // the value is a fraction of denominator a ≤ 255).
            auto ink = [&](int c) { return static_cast<uchar>(std::min(static_cast<long>((c - 255.0 + a) * 255.0 / a + 0.5), 255L)); };
            dst[x] = cv::Vec4b(ink(p[2]), ink(p[1]), ink(p[0]), static_cast<uchar>(a));
        }
    }
    return out;
}

namespace {

// The identity resampling filter on the pixel grid: Gaussian of variance σ_r² + σ_h², truncated.
cv::Mat identityKernel(const SplatKernel& k)
{
    const double var = k.reconstructionSigma * k.reconstructionSigma + k.prefilterSigma * k.prefilterSigma;
    const int radius = static_cast<int>(std::floor(k.cutoff * std::sqrt(var)));
    cv::Mat kernel(2 * radius + 1, 2 * radius + 1, CV_32F);
    for (int dy = -radius; dy <= radius; ++dy)
        for (int dx = -radius; dx <= radius; ++dx) {
            const double r2 = (dx * dx + dy * dy) / var;
            kernel.at<float>(dy + radius, dx + radius) = r2 < k.cutoff * k.cutoff ? static_cast<float>(ewaProfile(r2)) : 0.0f;
        }
    return kernel;
}

// The Gaussian restricted to the splats, as a sparse symmetric matrix. The splats sit on pixels, so one
// table of offsets (≤ 13 for the default kernel) and a splat index per pixel of the bounding box (padded by
// the kernel radius) give every row: 4 bytes per pixel instead of 8 per entry, the same entries in the same
// order. A pixel without a splat holds n, the index of a zero value past the last splat, so a row is summed
// without a test per entry (adding the zero leaves every sum bit for bit as it was).
struct SplatNeighbourhoods {
    std::vector<int, HugePageAllocator<int>> at;  // splat index per pixel of the padded box, or n
    std::vector<int> pixel;    // n: each splat's position in `at`
    std::vector<int> delta;    // offset → step in `at`
    std::vector<float> weight; // offset → kernel value
};

SplatNeighbourhoods neighbourhoods(const SplatSet& s, const cv::Mat& kernel)
{
    const int n = s.size(), radius = kernel.rows / 2;
    int x0 = s.width, y0 = s.height, x1 = 0, y1 = 0;
    for (int i = 0; i < n; ++i) {
        x0 = std::min<int>(x0, s.px[i]), x1 = std::max<int>(x1, s.px[i]);
        y0 = std::min<int>(y0, s.py[i]), y1 = std::max<int>(y1, s.py[i]);
    }
    const int w = x1 - x0 + 1 + 2 * radius, h = y1 - y0 + 1 + 2 * radius;
    SplatNeighbourhoods g;
    g.at.assign(static_cast<size_t>(w) * h, n);
    g.pixel.resize(n);
    for (int i = 0; i < n; ++i) {
        g.pixel[i] = (s.py[i] - y0 + radius) * w + (s.px[i] - x0 + radius);
        g.at[g.pixel[i]] = i;
    }
    for (int dy = -radius; dy <= radius; ++dy)
        for (int dx = -radius; dx <= radius; ++dx) {
            const float k = kernel.at<float>(dy + radius, dx + radius);
            if (k == 0.0f) continue;
            g.delta.push_back(dy * w + dx);
            g.weight.push_back(k);
        }
    return g;
}

// Premultiplied RGBA of every splat, one SIMD packet each (Eigen), and a zero past the last (see above).
using Rgba = Eigen::Array4f;
using Values = std::vector<Rgba, HugePageAllocator<Rgba>>;  // 16-byte aligned, huge pages when large

// The previous step's updates of c and p (c += α p, then p = r + β p), made inside the next pass over G
// just ahead of the rows that read them: every splat up to the farthest one the current row's
// neighbourhood reaches. One pass over the vectors instead of three, bit for bit the same arithmetic.
struct PendingUpdate {
    std::vector<std::array<float, 4>>* c;
    const Values* r;
    Rgba alpha, beta;
};

// gp = G p, with G the restricted Gaussian; returns pᵀ G p per channel (the step's curvature, in the same
// pass). With `pending`, p (and c) are first brought up to date, row by row. `Offsets` > 0: the offset
// count known when compiling (the default kernel's 13), so the neighbour loop is unrolled.
template <int Offsets>
Eigen::Array4d applyKernel(const SplatNeighbourhoods& g, Values& p, Values& gp, const PendingUpdate* pending)
{
    const int n = static_cast<int>(p.size()) - 1, offsets = Offsets > 0 ? Offsets : static_cast<int>(g.delta.size());
    const int reach = *std::max_element(g.delta.begin(), g.delta.end());
    gp.resize(p.size());
    gp[n] = Rgba::Zero();
    Eigen::Array4d pgp = Eigen::Array4d::Zero();
    int ahead = pending ? 0 : n;  // splats [0, ahead) are up to date
    for (int i = 0; i < n; ++i) {
        for (const int last = g.pixel[i] + reach; ahead < n && g.pixel[ahead] <= last; ++ahead) {
            Eigen::Map<Rgba>((*pending->c)[ahead].data()) += pending->alpha * p[ahead];
            p[ahead] = (*pending->r)[ahead] + pending->beta * p[ahead];
        }
        Rgba sum = Rgba::Zero();
        const int* row = g.at.data() + g.pixel[i];
#pragma GCC unroll 16
        for (int o = 0; o < offsets; ++o) sum += g.weight[o] * p[row[g.delta[o]]];
        gp[i] = sum;
        pgp += p[i].cast<double>() * sum.cast<double>();
    }
    return pgp;
}

Eigen::Array4d applyKernel(const SplatNeighbourhoods& g, Values& p, Values& gp, const PendingUpdate* pending = nullptr)
{
    return g.delta.size() == 13 ? applyKernel<13>(g, p, gp, pending) : applyKernel<0>(g, p, gp, pending);
}

Eigen::Array4d dot4(const Values& u, const Values& v)
{
    Eigen::Array4d s = Eigen::Array4d::Zero();
    for (size_t i = 0; i < u.size(); ++i) s += u[i].cast<double>() * v[i].cast<double>();
    return s;
}

}  // namespace

void SplatSet::computeValues()
{
    const int n = size();
    value.assign(n, {0, 0, 0, 0});
    for (int i = 0; i < n; ++i) {
        const float a = rgba[i][3] / 255.0f;
        value[i] = {rgba[i][0] / 255.0f * a, rgba[i][1] / 255.0f * a, rgba[i][2] / 255.0f * a, a};
    }
    if (!kernel.compensate || n == 0) return;
    // Solve K c = D p / amp over the splats (K symmetric positive definite: a Gaussian restricted to a
    // point set; D = max(W, floor) the renderer's normaliser), so that the normalised accumulation
    // amp (K c) / D reproduces p. Conjugate gradients per channel, on the sparse K: the work is
    // proportional to the splats, not to their bounding box.
    const SplatNeighbourhoods g = neighbourhoods(*this, identityKernel(kernel));
    // The renderer's kernels are densities: amplitude 1 / (2π var) at identity (ewa_render.cpp).
    const double var = kernel.reconstructionSigma * kernel.reconstructionSigma + kernel.prefilterSigma * kernel.prefilterSigma;
    const double amp = 1.0 / (2.0 * 3.14159265358979323846 * var);
    // c is solved in place in `value`, starting from the pixel values. The vectors that G reads have n + 1
    // entries, the last one zero (the value of "no splat"); b lives in r until the first residual (4
    // vectors of 16 B per splat in all: fewer pages to fault in at 600 k splats).
    Values p(n + 1, Rgba::Zero()), r(n + 1, Rgba::Zero()), gp;
    for (int i = 0; i < n; ++i) p[i] = Rgba(value[i][0], value[i][1], value[i][2], value[i][3]);
    applyKernel(g, p, gp);
    Eigen::Array4d bb = Eigen::Array4d::Zero();
    for (int i = 0; i < n; ++i) {
        float w = 0;  // W_i = amp Σ_j ρ_ij over splats
        for (size_t o = 0; o < g.delta.size(); ++o)
            if (g.at[g.pixel[i] + g.delta[o]] < n) w += g.weight[o];
        const double d = std::max<double>(w * amp, kernel.coverageFloor);
        const Rgba bi = (p[i].cast<double>() * d / amp).cast<float>();
        bb += bi.cast<double>().square();
        r[i] = bi - gp[i];
    }
    std::copy(r.begin(), r.end(), p.begin());
    Eigen::Array4d rr = dot4(r, r);
    // After the first step, c's and p's updates wait for the next step's pass over G (PendingUpdate).
    Rgba alpha = Rgba::Zero(), beta = Rgba::Zero();
    bool pending = false;
    for (int it = 0; it < kernel.compensationIterations; ++it) {
        // |r| ≤ 3e-5 |b| in every channel: far below 8-bit steps.
        if ((rr <= 1e-9 * bb.max(1e-12)).all()) break;
        const PendingUpdate update{&value, &r, alpha, beta};
        const Eigen::Array4d pgp = applyKernel(g, p, gp, pending ? &update : nullptr);
        alpha = (pgp > 0).select(rr / pgp, 0.0).cast<float>();
        Eigen::Array4d rr2 = Eigen::Array4d::Zero();
        for (int i = 0; i < n; ++i) {
            r[i] -= alpha * gp[i];
            rr2 += r[i].cast<double>().square();
        }
        beta = (rr > 0).select(rr2 / rr, 0.0).cast<float>();
        rr = rr2;
        pending = true;
    }
    if (pending)
        for (int i = 0; i < n; ++i) Eigen::Map<Rgba>(value[i].data()) += alpha * p[i];
}

SplatSet buildSplats(const cv::Mat& image, const SplatBuildParams& params)
{
    if (image.empty()) throw Error("the image is empty");
    if (image.cols > 65535 || image.rows > 65535)
        throw Error("image " + std::to_string(image.cols) + "x" + std::to_string(image.rows) + " is larger than 65535 px on a side");
    const cv::Mat rgba = inkRgba(image);
    cv::Mat ink(rgba.size(), CV_8U);
    const int threshold = static_cast<int>(std::floor(params.inkThreshold * 255.0));
    for (int y = 0; y < rgba.rows; ++y) {
        const cv::Vec4b* src = rgba.ptr<cv::Vec4b>(y);
        uchar* dst = ink.ptr<uchar>(y);
        for (int x = 0; x < rgba.cols; ++x) dst[x] = src[x][3] > threshold ? 255 : 0;
    }
    cv::Mat keep = ink;
    if (params.ringPx > 0)
        cv::dilate(ink, keep, cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(2 * params.ringPx + 1, 2 * params.ringPx + 1)));
    SplatSet s;
    s.width = image.cols;
    s.height = image.rows;
    s.kernel = params.kernel;
    const int count = cv::countNonZero(keep);
    s.px.reserve(count), s.py.reserve(count), s.rgba.reserve(count);
    for (int y = 0; y < keep.rows; ++y)
        for (int x = 0; x < keep.cols; ++x) {
            if (!keep.at<uchar>(y, x)) continue;
            const cv::Vec4b p = rgba.at<cv::Vec4b>(y, x);
            s.px.push_back(static_cast<std::uint16_t>(x));
            s.py.push_back(static_cast<std::uint16_t>(y));
            s.rgba.push_back({p[0], p[1], p[2], p[3]});
        }
    s.computeValues();
    return s;
}

}  // namespace toonalgo
