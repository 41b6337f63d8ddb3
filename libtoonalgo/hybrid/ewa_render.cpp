// EWA splatting with normalised accumulation (Zwicker et al. 2002, eq. 19 with V_h = σ_h² I).
#include "toonalgo/hybrid/ewa_render.h"

#include "toonalgo/core/error.h"
#include "toonalgo/hybrid/parallel.h"

#include <algorithm>
#include <cmath>
#include <thread>
#include <vector>

namespace toonalgo {
namespace {

// exp(−r²/2) on [0, cutoff²], linear between 4096 samples (≤ 1e-6 from ewaProfile).
class ProfileTable {
public:
    explicit ProfileTable(double cutoff) : limit_(static_cast<float>(cutoff * cutoff))
    {
        step_ = limit_ / (kSize - 1);
        for (int i = 0; i < kSize + 1; ++i) table_[i] = static_cast<float>(ewaProfile(std::min(i * step_, limit_)));
        inv_ = 1.0f / step_;
    }
    float operator()(float r2) const
    {
        const float f = r2 * inv_;
        const int i = static_cast<int>(f);
        const float u = f - static_cast<float>(i);
        return table_[i] + u * (table_[i + 1] - table_[i]);
    }
    float limit() const { return limit_; }

private:
    static constexpr int kSize = 4096;
    float table_[kSize + 1];
    float limit_, step_, inv_;
};

void renderBand(const std::vector<PlacedSplat>& splats, const SplatKernel& kernel, const EwaRenderParams& p,
                const ProfileTable& profile, int rowBegin, int rowEnd, cv::Mat& acc, cv::Mat& wsum)
{
    const float S = static_cast<float>(p.scale), S2 = S * S;
    const float h2 = static_cast<float>(kernel.prefilterSigma * kernel.prefilterSigma);
    const float c2 = profile.limit();
    const float ox = static_cast<float>(p.origin.x()), oy = static_cast<float>(p.origin.y());
    const int W = acc.cols;
    for (const PlacedSplat& s : splats) {
        const float vxx = S2 * s.vxx + h2, vxy = S2 * s.vxy, vyy = S2 * s.vyy + h2;
        const float cy = (s.y - oy) * S;
        const float ry = std::sqrt(c2 * vyy);
        const int y0 = std::max(rowBegin, static_cast<int>(std::ceil(cy - ry - 0.5f)));
        const int y1 = std::min(rowEnd - 1, static_cast<int>(std::floor(cy + ry - 0.5f)));
        if (y0 > y1) continue;
        const float cx = (s.x - ox) * S;
        const float rx = std::sqrt(c2 * vxx);
        const int x0 = std::max(0, static_cast<int>(std::ceil(cx - rx - 0.5f)));
        const int x1 = std::min(W - 1, static_cast<int>(std::floor(cx + rx - 0.5f)));
        if (x0 > x1) continue;
        const float det = vxx * vyy - vxy * vxy;
        if (!(det > 0)) continue;
        const float qa = vyy / det, qb = -vxy / det, qc = vxx / det;  // conic V⁻¹
        // The EWA resampling kernel as a density: |J| S² / (2π √det V) (s.weight carries |J| and the clone share).
        const float amp = s.weight * S2 / (6.2831853f * std::sqrt(det));
        const float v0 = s.value[0] * amp, v1 = s.value[1] * amp, v2 = s.value[2] * amp, v3 = s.value[3] * amp;
        for (int y = y0; y <= y1; ++y) {
            const float dy = y + 0.5f - cy;
            cv::Vec4f* a = acc.ptr<cv::Vec4f>(y - rowBegin);
            float* w = wsum.ptr<float>(y - rowBegin);
            const float cdy = qc * dy * dy, bdy = 2 * qb * dy;
            for (int x = x0; x <= x1; ++x) {
                const float dx = x + 0.5f - cx;
                const float r2 = qa * dx * dx + bdy * dx + cdy;
                if (r2 >= c2) continue;
                const float g = profile(r2);
                a[x][0] += g * v0, a[x][1] += g * v1, a[x][2] += g * v2, a[x][3] += g * v3;
                w[x] += g * amp;
            }
        }
    }
}

}  // namespace

EwaImage renderSplats(const std::vector<PlacedSplat>& splats, const SplatKernel& kernel, const EwaRenderParams& p)
{
    if (p.size.width <= 0 || p.size.height <= 0 || static_cast<double>(p.size.width) * p.size.height > 4e8)
        throw Error("render size " + std::to_string(p.size.width) + "x" + std::to_string(p.size.height) + " is out of range");
    if (!(p.scale > 0) || !std::isfinite(p.scale)) throw Error("render scale must be a positive number");
    const ProfileTable profile(kernel.cutoff);
    EwaImage out;
    out.premultiplied = cv::Mat::zeros(p.size, CV_32FC4);
    out.weight = cv::Mat::zeros(p.size, CV_32F);
    const int threads = std::max(1, std::min(p.threads > 0 ? p.threads : hybridThreads(), p.size.height / 16 + 1));
    auto band = [&](int t) {
        const int r0 = p.size.height * t / threads, r1 = p.size.height * (t + 1) / threads;
        cv::Mat acc = out.premultiplied.rowRange(r0, r1), w = out.weight.rowRange(r0, r1);
        renderBand(splats, kernel, p, profile, r0, r1, acc, w);
    };
    if (threads == 1) band(0);
    else {
        std::vector<std::thread> pool;
        for (int t = 0; t < threads; ++t) pool.emplace_back(band, t);
        for (auto& th : pool) th.join();
    }
    // Normalise: the colour is the kernel-weighted mean of the splats reaching the pixel; where they
    // cover less than the floor (past the ink's ring) the rest is transparent paper.
    const float floor = static_cast<float>(std::max(kernel.coverageFloor, 1e-6));
    for (int y = 0; y < p.size.height; ++y) {
        cv::Vec4f* a = out.premultiplied.ptr<cv::Vec4f>(y);
        const float* w = out.weight.ptr<float>(y);
        for (int x = 0; x < p.size.width; ++x) {
            const float inv = 1.0f / std::max(w[x], floor);
            const float al = std::clamp(a[x][3] * inv, 0.0f, 1.0f);
            a[x] = cv::Vec4f(std::clamp(a[x][0] * inv, 0.0f, al), std::clamp(a[x][1] * inv, 0.0f, al),
                             std::clamp(a[x][2] * inv, 0.0f, al), al);
        }
    }
    return out;
}

cv::Mat overPaper(const EwaImage& image, const Rgba& paper)
{
    const cv::Mat& src = image.premultiplied;
    const bool opaque = paper.a >= 1.0;
    cv::Mat out(src.size(), opaque ? CV_8UC3 : CV_8UC4);
    const float pr = static_cast<float>(paper.r * paper.a), pg = static_cast<float>(paper.g * paper.a),
                pb = static_cast<float>(paper.b * paper.a), pa = static_cast<float>(paper.a);
    auto byte = [](float v) { return static_cast<uchar>(std::clamp(std::lround(v * 255.0f), 0L, 255L)); };
    for (int y = 0; y < src.rows; ++y) {
        const cv::Vec4f* s = src.ptr<cv::Vec4f>(y);
        for (int x = 0; x < src.cols; ++x) {
            const float keep = 1.0f - s[x][3];
            const float r = s[x][0] + keep * pr, g = s[x][1] + keep * pg, b = s[x][2] + keep * pb, a = s[x][3] + keep * pa;
            if (opaque) out.at<cv::Vec3b>(y, x) = cv::Vec3b(byte(b), byte(g), byte(r));
            else if (a <= 0) out.at<cv::Vec4b>(y, x) = cv::Vec4b(0, 0, 0, 0);
            else out.at<cv::Vec4b>(y, x) = cv::Vec4b(byte(b / a), byte(g / a), byte(r / a), byte(a));
        }
    }
    return out;
}

cv::Mat renderCanvas(const std::vector<PlacedSplat>& splats, const SplatKernel& kernel, int width, int height, double scale, const Rgba& paper)
{
    EwaRenderParams p;
    p.scale = scale;
    p.size = cv::Size(std::max(1, static_cast<int>(std::ceil(width * scale - 1e-9))), std::max(1, static_cast<int>(std::ceil(height * scale - 1e-9))));
    return overPaper(renderSplats(splats, kernel, p), paper);
}

}  // namespace toonalgo
