// Pixels → splats (seed 3.4.1): colour-to-alpha, ink mask and ring, compensated splat values.
#include "toonalgo/hybrid/splat_set.h"

#include "toonalgo/core/error.h"

#include <opencv2/imgproc.hpp>

#include <cmath>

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
    cv::Mat bgra;
    if (img.channels() == 1) cv::cvtColor(img, bgra, cv::COLOR_GRAY2BGRA);
    else if (img.channels() == 3) cv::cvtColor(img, bgra, cv::COLOR_BGR2BGRA);
    else if (img.channels() == 4) bgra = img;
    else throw Error("images of " + std::to_string(img.channels()) + " channels are not supported");
    cv::Mat out(bgra.size(), CV_8UC4);
    for (int y = 0; y < bgra.rows; ++y) {
        const cv::Vec4b* src = bgra.ptr<cv::Vec4b>(y);
        cv::Vec4b* dst = out.ptr<cv::Vec4b>(y);
        for (int x = 0; x < bgra.cols; ++x) {
            const cv::Vec4b p = src[x];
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
            auto ink = [&](int c) {  // c = a·ink + (255 − a) → ink = (c − 255 + a) / a · 255
                return static_cast<uchar>(std::clamp(std::lround((c - 255.0 + a) * 255.0 / a), 0L, 255L));
            };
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

// G c with G the kernel restricted to the mask: mask ⊙ (K ∗ (mask ⊙ c)); mask is CV_32F 0/1.
cv::Mat applyMasked(const cv::Mat& c, const cv::Mat& mask4, const cv::Mat& kernel)
{
    cv::Mat masked = c.mul(mask4), out;
    cv::filter2D(masked, out, CV_32F, kernel, cv::Point(-1, -1), 0, cv::BORDER_CONSTANT);
    return out.mul(mask4);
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
    // Solve K c = D p / amp on the splats' bounding rectangle (K symmetric positive definite: a Gaussian
    // restricted to a point set; D = max(W, floor) the renderer's normaliser), so that the normalised
    // accumulation amp (K c) / D reproduces p.
    int x0 = width, y0 = height, x1 = 0, y1 = 0;
    for (int i = 0; i < n; ++i) {
        x0 = std::min<int>(x0, px[i]), x1 = std::max<int>(x1, px[i]);
        y0 = std::min<int>(y0, py[i]), y1 = std::max<int>(y1, py[i]);
    }
    const cv::Mat kernelMat = identityKernel(kernel);
    const int pad = kernelMat.rows / 2;
    const int ox = x0 - pad, oy = y0 - pad;
    const cv::Size size(x1 - x0 + 1 + 2 * pad, y1 - y0 + 1 + 2 * pad);
    cv::Mat mask4 = cv::Mat::zeros(size, CV_32FC4), target = cv::Mat::zeros(size, CV_32FC4);
    for (int i = 0; i < n; ++i) {
        mask4.at<cv::Vec4f>(py[i] - oy, px[i] - ox) = cv::Vec4f(1, 1, 1, 1);
        target.at<cv::Vec4f>(py[i] - oy, px[i] - ox) = cv::Vec4f(value[i][0], value[i][1], value[i][2], value[i][3]);
    }
    // The renderer's kernels are densities: amplitude 1 / (2π var) at identity (ewa_render.cpp).
    const double var = kernel.reconstructionSigma * kernel.reconstructionSigma + kernel.prefilterSigma * kernel.prefilterSigma;
    const double amp = 1.0 / (2.0 * 3.14159265358979323846 * var);
    cv::Mat weights = applyMasked(mask4, mask4, kernelMat) * amp;  // W_i = Σ_j ρ_ij over splats
    cv::max(weights, cv::Scalar::all(kernel.coverageFloor), weights);
    const cv::Mat b = target.mul(weights) / amp;  // K c = max(W, floor) ⊙ p / amp
    cv::Mat c = target.clone();  // start from the pixel values
    cv::Mat r = b - applyMasked(c, mask4, kernelMat);
    cv::Mat p = r.clone();
    auto dot4 = [](const cv::Mat& u, const cv::Mat& v) {
        const cv::Scalar s = cv::sum(u.mul(v));
        return cv::Vec4d(s[0], s[1], s[2], s[3]);
    };
    cv::Vec4d rr = dot4(r, r);
    const cv::Vec4d bb = dot4(b, b);
    for (int it = 0; it < kernel.compensationIterations; ++it) {
        bool done = true;
        for (int k = 0; k < 4; ++k) done = done && rr[k] <= 1e-9 * std::max(bb[k], 1e-12);  // |r| ≤ 3e-5 |b|: far below 8-bit steps
        if (done) break;
        const cv::Mat gp = applyMasked(p, mask4, kernelMat);
        const cv::Vec4d pgp = dot4(p, gp);
        cv::Vec4d alpha, beta;
        for (int k = 0; k < 4; ++k) alpha[k] = pgp[k] > 0 ? rr[k] / pgp[k] : 0;
        const cv::Scalar sa(alpha[0], alpha[1], alpha[2], alpha[3]);
        cv::Mat step, gstep;
        cv::multiply(p, sa, step);
        cv::multiply(gp, sa, gstep);
        c += step;
        r -= gstep;
        const cv::Vec4d rr2 = dot4(r, r);
        for (int k = 0; k < 4; ++k) beta[k] = rr[k] > 0 ? rr2[k] / rr[k] : 0;
        cv::multiply(p, cv::Scalar(beta[0], beta[1], beta[2], beta[3]), p);
        p += r;
        rr = rr2;
    }
    for (int i = 0; i < n; ++i) {
        const cv::Vec4f v = c.at<cv::Vec4f>(py[i] - oy, px[i] - ox);
        value[i] = {v[0], v[1], v[2], v[3]};
    }
}

SplatSet buildSplats(const cv::Mat& image, const SplatBuildParams& params)
{
    if (image.empty()) throw Error("the image is empty");
    if (image.cols > 65535 || image.rows > 65535)
        throw Error("image " + std::to_string(image.cols) + "x" + std::to_string(image.rows) + " is larger than 65535 px on a side");
    const cv::Mat rgba = inkRgba(image);
    cv::Mat ink(rgba.size(), CV_8U);
    const int threshold = static_cast<int>(std::floor(params.inkThreshold * 255.0));
    for (int y = 0; y < rgba.rows; ++y)
        for (int x = 0; x < rgba.cols; ++x) ink.at<uchar>(y, x) = rgba.at<cv::Vec4b>(y, x)[3] > threshold ? 255 : 0;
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
