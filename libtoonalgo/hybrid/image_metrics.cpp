#include "toonalgo/hybrid/image_metrics.h"

#include "toonalgo/core/error.h"

#include <opencv2/imgproc.hpp>

#include <cmath>
#include <limits>

namespace toonalgo {

double psnr(const cv::Mat& a, const cv::Mat& b, cv::Rect roi)
{
    if (a.size() != b.size() || a.type() != b.type()) throw Error("psnr: the images differ in size or type");
    if (roi.empty()) roi = cv::Rect(0, 0, a.cols, a.rows);
    cv::Mat da, db;
    a(roi).convertTo(da, CV_64F);
    b(roi).convertTo(db, CV_64F);
    const cv::Mat diff = da - db;
    const cv::Scalar sq = cv::sum(diff.mul(diff));
    const double mse = sq[0] + sq[1] + sq[2] + sq[3];
    const double n = static_cast<double>(roi.area()) * a.channels();
    if (mse <= 0) return std::numeric_limits<double>::infinity();
    return 10.0 * std::log10(255.0 * 255.0 / (mse / n));
}

cv::Rect inkBox(const cv::Mat& image, int margin)
{
    cv::Mat gray;
    if (image.channels() == 3) cv::cvtColor(image, gray, cv::COLOR_BGR2GRAY);
    else if (image.channels() == 4) cv::cvtColor(image, gray, cv::COLOR_BGRA2GRAY);
    else gray = image;
    cv::Mat ink = gray < 250;
    const cv::Rect box = cv::boundingRect(ink);
    if (box.empty()) return {};
    cv::Rect grown(box.x - margin, box.y - margin, box.width + 2 * margin, box.height + 2 * margin);
    return grown & cv::Rect(0, 0, image.cols, image.rows);
}

double ncc(const std::vector<double>& a, const std::vector<double>& b)
{
    if (a.size() != b.size() || a.empty()) return 0;
    double ma = 0, mb = 0;
    for (size_t i = 0; i < a.size(); ++i) ma += a[i], mb += b[i];
    ma /= a.size(), mb /= b.size();
    double sab = 0, saa = 0, sbb = 0;
    for (size_t i = 0; i < a.size(); ++i) {
        sab += (a[i] - ma) * (b[i] - mb);
        saa += (a[i] - ma) * (a[i] - ma);
        sbb += (b[i] - mb) * (b[i] - mb);
    }
    return saa > 0 && sbb > 0 ? sab / std::sqrt(saa * sbb) : 0;
}

double blockiness(const cv::Mat& upscaled, int factor)
{
    cv::Mat gray;
    if (upscaled.channels() == 3) cv::cvtColor(upscaled, gray, cv::COLOR_BGR2GRAY);
    else if (upscaled.channels() == 4) cv::cvtColor(upscaled, gray, cv::COLOR_BGRA2GRAY);
    else gray = upscaled;
    double across = 0, inside = 0;
    long nAcross = 0, nInside = 0;
    for (int y = 0; y + 1 < gray.rows; ++y)
        for (int x = 0; x + 1 < gray.cols; ++x) {
            const int v = gray.at<uchar>(y, x);
            const double sx = std::abs(gray.at<uchar>(y, x + 1) - v), sy = std::abs(gray.at<uchar>(y + 1, x) - v);
            ((x + 1) % factor == 0 ? across : inside) += sx;
            ++((x + 1) % factor == 0 ? nAcross : nInside);
            ((y + 1) % factor == 0 ? across : inside) += sy;
            ++((y + 1) % factor == 0 ? nAcross : nInside);
        }
    const double mAcross = nAcross ? across / nAcross : 0, mInside = nInside ? inside / nInside : 0;
    return mInside > 0 ? mAcross / mInside : (mAcross > 0 ? std::numeric_limits<double>::infinity() : 1.0);
}

}  // namespace toonalgo
