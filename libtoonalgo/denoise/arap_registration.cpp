// ARAP image registration on distance fields, coarse to fine (seed 7.3.3; Sýkora et al. 2009).
#include "toonalgo/denoise/arap_registration.h"

#include "toonalgo/core/error.h"
#include "toonalgo/render/raster.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>

namespace toonalgo {
namespace {

// Distance field of a frame's ink at `scale` (shifted by `margin` px): I = max(0, 1 − d/R), mask d ≤ R.
void distanceField(const StrokeGraph& g, double scale, double margin, cv::Size size, double R, cv::Mat& field, cv::Mat& mask)
{
    Raster r(size.width, size.height, {1, 1, 1, 0});
    std::vector<Vec2> pts;
    std::vector<double> radii;
    for (const Stroke& s : g.strokes()) {
        pts.clear();
        radii.clear();
        for (int k = 0; k < s.size(); ++k) {
            pts.push_back(s.points[k] * scale + Vec2(margin, margin));
            radii.push_back(std::max(0.75, 0.5 * s.width[k] * scale));
        }
        r.drawStroke(pts, radii, s.closed, {0, 0, 0, 1});
    }
    std::vector<cv::Mat> ch;
    cv::split(r.premultiplied(), ch);
    cv::Mat paper = ch[3] < 0.5f;  // 255 off the ink
    cv::Mat d;
    cv::distanceTransform(paper, d, cv::DIST_L2, cv::DIST_MASK_5);
    field = cv::max(0.0, 1.0 - d / R);
    mask = d <= R;
}

struct Level {
    cv::Mat I1, I2, mask;  // CV_32F fields, CV_8U mask (of frame 1)
    double scale = 1;      // level px per canvas px
    double margin = 0;     // level px of paper around the canvas
};

double blockCost(const cv::Mat& I1, const cv::Mat& I2, const Vec2& p, const Vec2& q, int half)
{
    double cost = 0;
    for (int dy = -half; dy <= half; dy += 2)
        for (int dx = -half; dx <= half; dx += 2) {
            const int x1 = static_cast<int>(std::lround(p.x())) + dx, y1 = static_cast<int>(std::lround(p.y())) + dy;
            const int x2 = static_cast<int>(std::lround(q.x())) + dx, y2 = static_cast<int>(std::lround(q.y())) + dy;
            const float a = (x1 >= 0 && y1 >= 0 && x1 < I1.cols && y1 < I1.rows) ? I1.at<float>(y1, x1) : 0.f;
            const float b = (x2 >= 0 && y2 >= 0 && x2 < I2.cols && y2 < I2.rows) ? I2.at<float>(y2, x2) : 0.f;
            cost += (a - b) * (a - b);
        }
    return cost;
}

}  // namespace

Vec2 MotionField::at(const Vec2& p) const
{
    if (cols == 0 || rows == 0) return Vec2(0, 0);
    const double gx = std::clamp((p.x() - origin.x()) / spacing, 0.0, cols - 1.0), gy = std::clamp((p.y() - origin.y()) / spacing, 0.0, rows - 1.0);
    const int i = std::min(static_cast<int>(gx), cols - 2 < 0 ? 0 : cols - 2), j = std::min(static_cast<int>(gy), rows - 2 < 0 ? 0 : rows - 2);
    const double fx = cols > 1 ? gx - i : 0, fy = rows > 1 ? gy - j : 0;
    auto d = [&](int a, int b) { return displacement[std::min(b, rows - 1) * cols + std::min(a, cols - 1)]; };
    return (1 - fx) * (1 - fy) * d(i, j) + fx * (1 - fy) * d(i + 1, j) + (1 - fx) * fy * d(i, j + 1) + fx * fy * d(i + 1, j + 1);
}

MotionField registerFrames(const StrokeGraph& f1, const StrokeGraph& f2, const RegistrationParams& p, const std::vector<Pin>& pins,
                           const ProgressFn& progress)
{
    const double W = std::max({f1.canvasWidth, f2.canvasWidth, 1.0}), H = std::max({f1.canvasHeight, f2.canvasHeight, 1.0});
    const double scale0 = std::min(1.0, p.maxResolution / std::max(W, H));
    // The pyramid, finest first.
    std::vector<Level> levels;
    for (double s = scale0;; s /= 2) {
        Level L;
        L.scale = s;
        const double margin = p.margin * s / scale0;
        const cv::Size size(std::max(1, static_cast<int>(std::ceil(W * s + 2 * margin))), std::max(1, static_cast<int>(std::ceil(H * s + 2 * margin))));
        cv::Mat m2;
        distanceField(f1, s, margin, size, p.fieldRadius, L.I1, L.mask);
        distanceField(f2, s, margin, size, p.fieldRadius, L.I2, m2);
        L.margin = margin;
        levels.push_back(L);
        if (std::max(size.width, size.height) / 2 < p.minLevelSize) break;
    }

    std::vector<Vec2> prevDisp;  // displacement of the coarser level, in its pixels
    int prevCols = 0, prevRows = 0;
    double prevSpacing = 0;
    MotionField out;
    const int nLevels = static_cast<int>(levels.size());
    for (int li = nLevels - 1; li >= 0; --li) {
        const Level& L = levels[li];
        const double c = p.cellSize;
        const int cols = static_cast<int>(std::ceil(L.I1.cols / c)) + 1, rows = static_cast<int>(std::ceil(L.I1.rows / c)) + 1;
        std::vector<Vec2> rest(cols * rows), disp(cols * rows, Vec2(0, 0));
        for (int j = 0; j < rows; ++j)
            for (int i = 0; i < cols; ++i) rest[j * cols + i] = Vec2(i * c, j * c);
        // Active cells: the mask of frame 1 reaches into them.
        std::vector<char> cellActive((cols - 1) * (rows - 1), 0), pointActive(cols * rows, 0);
        for (int j = 0; j + 1 < rows; ++j)
            for (int i = 0; i + 1 < cols; ++i) {
                const cv::Rect cell = cv::Rect(static_cast<int>(i * c), static_cast<int>(j * c), static_cast<int>(c), static_cast<int>(c)) &
                                      cv::Rect(0, 0, L.mask.cols, L.mask.rows);
                if (cell.empty() || cv::countNonZero(L.mask(cell)) == 0) continue;
                cellActive[j * (cols - 1) + i] = 1;
                for (int dj = 0; dj <= 1; ++dj)
                    for (int di = 0; di <= 1; ++di) pointActive[(j + dj) * cols + i + di] = 1;
            }
        // Initialise from the coarser level (×2).
        if (!prevDisp.empty()) {
            // Coarser level coordinates: (x − margin)/2 + margin/2 = x/2.
            MotionField coarse;
            coarse.spacing = prevSpacing;
            coarse.cols = prevCols;
            coarse.rows = prevRows;
            coarse.displacement = prevDisp;
            for (int k = 0; k < cols * rows; ++k) disp[k] = 2.0 * coarse.at(rest[k] / 2.0);
        }
        // Pins, in this level's pixels: they pull the control points of the cell they fall in.
        std::vector<Vec2> pinTarget(cols * rows, Vec2(0, 0));
        std::vector<double> pinW(cols * rows, 0.0);
        for (const Pin& pin : pins) {
            const Vec2 a = pin.from * L.scale + Vec2(L.margin, L.margin), b = pin.to * L.scale + Vec2(L.margin, L.margin);
            const int i = std::clamp(static_cast<int>(std::lround(a.x() / c)), 0, cols - 1), j = std::clamp(static_cast<int>(std::lround(a.y() / c)), 0, rows - 1);
            pinTarget[j * cols + i] += b - a;
            pinW[j * cols + i] += p.pinWeight;
            pointActive[j * cols + i] = 1;
        }
        for (int k = 0; k < cols * rows; ++k)
            if (pinW[k] > 0) pinTarget[k] /= pinW[k] / p.pinWeight;

        const int half = static_cast<int>(c / 2);
        for (int it = 0; it < p.iterations; ++it) {
            // 1. Block matching: each active point looks around for a better match of its block.
            for (int k = 0; k < cols * rows; ++k) {
                if (!pointActive[k]) continue;
                const Vec2 q = rest[k] + disp[k];
                double best = blockCost(L.I1, L.I2, rest[k], q, half);
                Vec2 bestD(0, 0);
                for (int dy = -p.searchRadius; dy <= p.searchRadius; ++dy)
                    for (int dx = -p.searchRadius; dx <= p.searchRadius; ++dx) {
                        if (!dx && !dy) continue;
                        const double cost = blockCost(L.I1, L.I2, rest[k], q + Vec2(dx, dy), half);
                        if (cost < best - 1e-9) { best = cost; bestD = Vec2(dx, dy); }
                    }
                disp[k] += bestD;
            }
            // 2. As rigid as possible: each cell to its best rigid motion, points take the mean.
            std::vector<Vec2> sum(cols * rows, Vec2(0, 0));
            std::vector<double> weight(cols * rows, 0.0);
            for (int j = 0; j + 1 < rows; ++j)
                for (int i = 0; i + 1 < cols; ++i) {
                    if (!cellActive[j * (cols - 1) + i]) continue;
                    const int idx[4] = {j * cols + i, j * cols + i + 1, (j + 1) * cols + i + 1, (j + 1) * cols + i};
                    Vec2 pc(0, 0), qc(0, 0);
                    for (int k : idx) { pc += rest[k]; qc += rest[k] + disp[k]; }
                    pc /= 4;
                    qc /= 4;
                    double sdot = 0, scross = 0;
                    for (int k : idx) {
                        const Vec2 a = rest[k] - pc, b = rest[k] + disp[k] - qc;
                        sdot += a.dot(b);
                        scross += a.x() * b.y() - a.y() * b.x();
                    }
                    const double th = std::atan2(scross, sdot);
                    const Eigen::Rotation2Dd R(th);
                    for (int k : idx) {
                        sum[k] += qc + R * (rest[k] - pc) - rest[k];
                        weight[k] += 1;
                    }
                }
            for (int k = 0; k < cols * rows; ++k) {
                if (pinW[k] > 0) {
                    disp[k] = (sum[k] + pinW[k] * pinTarget[k]) / (weight[k] + pinW[k]);
                } else if (weight[k] > 0) {
                    disp[k] = sum[k] / weight[k];
                }
            }
        }
        // Inactive points: the field is extended smoothly from the active ones (Jacobi diffusion).
        std::vector<char> known = pointActive;
        for (int k = 0; k < cols * rows; ++k)
            if (!known[k]) disp[k] = Vec2(0, 0);
        for (int sweep = 0; sweep < cols + rows; ++sweep) {
            std::vector<Vec2> next = disp;
            for (int j = 0; j < rows; ++j)
                for (int i = 0; i < cols; ++i) {
                    const int k = j * cols + i;
                    if (known[k]) continue;
                    Vec2 acc(0, 0);
                    int n = 0;
                    for (auto [di, dj] : {std::pair{1, 0}, {-1, 0}, {0, 1}, {0, -1}}) {
                        const int a = i + di, b = j + dj;
                        if (a < 0 || b < 0 || a >= cols || b >= rows) continue;
                        acc += disp[b * cols + a];
                        ++n;
                    }
                    if (n) next[k] = acc / n;
                }
            disp.swap(next);
        }
        prevDisp = disp;
        prevCols = cols;
        prevRows = rows;
        prevSpacing = c;
        if (li == 0) {
            out.origin = Vec2(-L.margin, -L.margin) / L.scale;
            out.spacing = c / L.scale;
            out.cols = cols;
            out.rows = rows;
            out.displacement.resize(disp.size());
            for (size_t k = 0; k < disp.size(); ++k) out.displacement[k] = disp[k] / L.scale;
            out.active = pointActive;
        }
        reportProgress(progress, static_cast<double>(nLevels - li) / nLevels, "registration");
    }
    out.canvasWidth = W;
    out.canvasHeight = H;
    return out;
}

MotionField composeMotions(const std::vector<MotionField>& chain)
{
    if (chain.empty()) return {};
    MotionField out = chain.front();
    for (int j = 0; j < out.rows; ++j)
        for (int i = 0; i < out.cols; ++i) {
            const Vec2 p = out.controlPoint(i, j);
            Vec2 q = p;
            for (const MotionField& m : chain) q += m.at(q);
            out.displacement[j * out.cols + i] = q - p;
        }
    return out;
}

StrokeGraph deformFrame(const MotionField& m, const StrokeGraph& frame)
{
    StrokeGraph out = frame;
    for (int i = 0; i < out.strokeCount(); ++i)
        for (Vec2& p : out.stroke(i).points) p += m.at(p);
    for (int n = 0; n < out.nodeCount(); ++n) out.node(n).pos += m.at(out.node(n).pos);
    out.sortAllEnds();
    return out;
}

}  // namespace toonalgo
