// The lines–areas hybrid (seed 3.4.2): the space-deformation flow (deform all three, then re-map) and
// centerlines of areas drawn as knotty strokes (medial axis pruned by the scale axis, Giesen et al. 2009).
#include "test_support.h"

#include "toonalgo/core/arc_length.h"
#include "toonalgo/hybrid/centerline_frame.h"
#include "toonalgo/hybrid/ewa_render.h"
#include "toonalgo/hybrid/image_metrics.h"
#include "toonalgo/hybrid/medial_axis.h"
#include "toonalgo/hybrid/space_deformation.h"
#include "toonalgo/hybrid/textured_drawings.h"
#include "toonalgo/io/graph_file.h"

#include <QFile>
#include <QTemporaryDir>
#include <QTest>

#include <opencv2/imgcodecs.hpp>

#include <opencv2/imgproc.hpp>

#include <Eigen/Geometry>

#include <cmath>

using namespace toonalgo;

namespace {

// A stroke of solid ink, antialiased by coverage clamp(r + 0.5 − d) (the procedural media's edge).
cv::Mat solidInk(const StrokeGraph& g)
{
    cv::Mat out(static_cast<int>(g.canvasHeight), static_cast<int>(g.canvasWidth), CV_8UC3, cv::Scalar(255, 255, 255));
    for (int y = 0; y < out.rows; ++y)
        for (int x = 0; x < out.cols; ++x) {
            double clear = 1;
            for (const Stroke& s : g.strokes())
                clear *= 1 - std::clamp(0.5 * s.width.front() + 0.5 - test::distanceToPolyline(Vec2(x + 0.5, y + 0.5), s.points), 0.0, 1.0);
            out.at<cv::Vec3b>(y, x) = cv::Vec3b::all(static_cast<uchar>(std::lround(255 * clear)));
        }
    return out;
}

// The union of each stroke's discs (its vertices' widths, linear between them) as a mask.
cv::Mat strokeArea(const StrokeGraph& g, cv::Size size)
{
    cv::Mat m(size, CV_8U, cv::Scalar(0));
    for (const Stroke& s : g.strokes()) {
        const CenterlineFrame f(s);
        for (double t = 0; t <= f.length(); t += 0.5) {
            const CenterlineFrame::Sample c = f.at(t);
            cv::circle(m, cv::Point2d(c.point.x() - 0.5, c.point.y() - 0.5), static_cast<int>(std::lround(0.5 * c.width)), cv::Scalar(255), cv::FILLED);
        }
    }
    return m;
}

double iou(const cv::Mat& a, const cv::Mat& b)
{
    return static_cast<double>(cv::countNonZero(a & b)) / std::max(1, cv::countNonZero(a | b));
}

int longestStroke(const StrokeGraph& g)
{
    int best = -1;
    double len = -1;
    for (int k = 0; k < g.strokeCount(); ++k) {
        const double l = CenterlineFrame(g.stroke(k)).length();
        if (l > len) len = l, best = k;
    }
    return best;
}

}  // namespace

class TestHybridAreas : public QObject {
    Q_OBJECT
private Q_SLOTS:
    // Seed 3.4.2, flow 2: a bend-and-stretch field moves centerlines, splats and boundary, then both mappings
    // are made again. Texture kept (the re-mapped drawing renders what the deformed splats render), boundary
    // kept (it lies on the deformed ink's contour and gives the deformed widths), mapping consistent (each
    // splat on the stroke it came from, and the next line edit moves one stroke's texture and no other).
    void spaceDeformationRemaps()
    {
        const StrokeGraph g = crossingScene();
        const cv::Mat scan = drawTextured(g, Medium::Pencil, 6);
        const LinesAreasDrawing before = buildLinesAreas(scan, g);
        const PlaneMap phi = bendField(Vec2(64, 64), 0.35 / 64, 1.12, 0.9);  // turns more to the right, stretched along x
        const LinesAreasDrawing after = spaceDeformed(before, phi);
        const HybridDrawing& d = after.drawing;
        const cv::Mat direct = renderCanvas(placeSplats(before.drawing, phi), d.splats.kernel, d.splats.width, d.splats.height);
        const cv::Mat rest = renderCanvas(placeSplats(d), d.splats.kernel, d.splats.width, d.splats.height);
        const double texture = psnr(rest, direct, inkBox(direct, 2));
        // Mapping: every anchor places its splat back; the splats' strokes are the ones they came from.
        double worstPlace = 0;
        std::vector<CenterlineFrame> frames;
        for (const Stroke& s : d.graph.strokes()) frames.emplace_back(s);
        for (const SplatAnchor& a : d.anchors)
            worstPlace = std::max(worstPlace, (frames[a.stroke].place({a.s, a.n, a.tau}) - Vec2(d.splats.x(a.splat), d.splats.y(a.splat))).norm());
        cv::Mat strokeAt(d.splats.height, d.splats.width, CV_32S, cv::Scalar(-1));
        for (const SplatAnchor& a : d.anchors)
            if (a.weight == 1) strokeAt.at<int>(d.splats.py[a.splat], d.splats.px[a.splat]) = d.graph.stroke(a.stroke).id;
        int agree = 0, compared = 0;
        const HybridDrawing& b = before.drawing;
        for (const SplatAnchor& a : b.anchors) {
            if (a.weight != 1 || b.splats.rgba[a.splat][3] < 40) continue;
            const Vec2 q = phi(Vec2(b.splats.x(a.splat), b.splats.y(a.splat)));
            const int id = strokeAt.at<int>(static_cast<int>(q.y()), static_cast<int>(q.x()));
            if (id < 0) continue;
            ++compared;
            agree += id == b.graph.stroke(a.stroke).id;
        }
        // Boundary: on the contour of the re-mapped drawing's ink, and its normal extent is the deformed width.
        const auto contour = mapBoundary(inkRgba(rest), d.graph);
        std::vector<Vec2> onContour;
        for (const auto& ring : contour)
            for (const BoundaryPoint& p : ring) onContour.push_back(p.point);
        double meanOff = 0, worstOff = 0;
        int points = 0;
        for (const auto& ring : after.boundary)
            for (const BoundaryPoint& p : ring) {
                double nearest = 1e9;
                for (const Vec2& q : onContour) nearest = std::min(nearest, (q - p.point).norm());
                meanOff += nearest, worstOff = std::max(worstOff, nearest), ++points;
            }
        meanOff /= std::max(points, 1);
        // The stem's stretch across itself at its vertex 4, and the boundary's own width ratio there.
        const Vec2 v4 = g.stroke(1).points[4];
        const double stretch = (phi(v4 + Vec2(0.5, 0)) - phi(v4 - Vec2(0.5, 0))).norm();
        const double stemWidth = d.graph.stroke(1).width[4];
        const double stemMeasured = thicknessFromBoundary(d.graph, after.boundary).stroke(1).width[4] /
                                    thicknessFromBoundary(g, before.boundary).stroke(1).width[4] * 5;
        qInfo("space deformation: re-mapped render vs deformed splats %.1f dB; anchors place their splats within %.1e px; %d of %d splats on "
              "the stroke they came from; boundary %.2f px (worst %.2f) from the deformed ink's contour; stem width 5 → %.2f px "
              "(stretch %.3f; the boundary's width ratio says %.2f)",
              texture, worstPlace, agree, compared, meanOff, worstOff, stemWidth, stretch, stemMeasured);
        QVERIFY(texture >= 40);
        QVERIFY(worstPlace < 1e-3);
        QVERIFY(compared > 600);
        QVERIFY(agree >= 0.99 * compared);
        QVERIFY(meanOff < 0.75);
        QVERIFY(worstOff < 3.5);
        QVERIFY(std::abs(stemWidth - 5 * stretch) < 1e-6);
        QVERIFY(std::abs(stemMeasured - stemWidth) < 0.5);
        // The next edit, a line edit on the re-mapped drawing: the stem moves, the bar's pixels stay.
        StrokeGraph moved = d.graph;
        for (Vec2& p : moved.stroke(1).points) p += Vec2(12, 8);
        const cv::Mat edited = renderCanvas(placeSplats(d, moved), d.splats.kernel, d.splats.width, d.splats.height);
        int checked = 0, changed = 0;
        for (int y = 0; y < rest.rows; ++y)
            for (int x = 0; x < rest.cols; ++x) {
                const Vec2 p(x + 0.5, y + 0.5);
                if (test::distanceToPolyline(p, d.graph.stroke(0).points) > 6 || test::distanceToPolyline(p, d.graph.stroke(1).points) < 7 ||
                    test::distanceToPolyline(p, moved.stroke(1).points) < 7)
                    continue;
                ++checked;
                changed += std::abs(rest.at<cv::Vec3b>(y, x)[0] - edited.at<cv::Vec3b>(y, x)[0]) > 1;
            }
        cv::Mat shifted;
        const cv::Mat shift = (cv::Mat_<double>(2, 3) << 1, 0, 12, 0, 1, 8);
        cv::warpAffine(rest, shifted, shift, rest.size(), cv::INTER_NEAREST, cv::BORDER_CONSTANT, cv::Scalar::all(255));
        const Vec2 tip = d.graph.stroke(1).points.back() + Vec2(12, 8);
        const cv::Rect stemBox(static_cast<int>(tip.x()) - 6, static_cast<int>(tip.y()) - 40, 12, 38);
        const double stemDb = psnr(edited, shifted, stemBox);
        cv::Mat stemGray;
        cv::cvtColor(edited(stemBox), stemGray, cv::COLOR_BGR2GRAY);
        QVERIFY(cv::countNonZero(stemGray < 200) > 50);  // the box does hold the moved stem's ink
        qInfo("then a line edit: %d of %d bar pixels changed; the moved stem vs the shifted re-mapped render %.1f dB", changed, checked, stemDb);
        QVERIFY(checked > 400);
        QCOMPARE(changed, 0);
        QVERIFY(stemDb > 35);
    }

    // A strong stretch: placed through φ the splats keep their count and thin out (each covers more through
    // |J|); re-mapped they sit one per pixel again, and the render still matches the input stretched by Lanczos.
    // A rigid motion keeps every boundary point's (s, n).
    void spaceDeformationResamples()
    {
        const StrokeGraph g = straightStrokeScene(7, 64, 32);
        const cv::Mat scan = drawTextured(g, Medium::Charcoal, 8);
        const LinesAreasDrawing before = buildLinesAreas(scan, g);
        const Vec2 c(80, 32);
        const LinesAreasDrawing stretched = spaceDeformed(before, [c](const Vec2& p) { return Vec2(c + Vec2(1.0 * (p - c).x(), 1.6 * (p - c).y())); });
        const double ratio = static_cast<double>(stretched.drawing.splats.size()) / before.drawing.splats.size();
        cv::Mat lanczos;
        const cv::Mat stretch = (cv::Mat_<double>(2, 3) << 1, 0, 0, 0, 1.6, 32 - 1.6 * 32 + 0.3);
        cv::warpAffine(scan, lanczos, stretch, scan.size(), cv::INTER_LANCZOS4, cv::BORDER_CONSTANT, cv::Scalar::all(255));
        const HybridDrawing& d = stretched.drawing;
        const cv::Mat rest = renderCanvas(placeSplats(d), d.splats.kernel, d.splats.width, d.splats.height);
        const double db = psnr(rest, lanczos, inkBox(lanczos, 2));
        qInfo("stretch 1.6 across the stroke: %d → %d splats (× %.2f), width %.1f → %.2f px, re-mapped render vs Lanczos %.1f dB",
              before.drawing.splats.size(), d.splats.size(), ratio, g.stroke(0).width[6], d.graph.stroke(0).width[6], db);
        QVERIFY(ratio > 1.3 && ratio < 1.8);
        QVERIFY(std::abs(d.graph.stroke(0).width[6] - 7 * 1.6) < 1e-6);
        QVERIFY(db > 28);
        // Rigid: rotate 10° and translate; boundary anchors keep (s, n) on their stroke.
        const Eigen::Rotation2Dd R(10 * M_PI / 180);
        const LinesAreasDrawing rigid = spaceDeformed(before, [&](const Vec2& p) { return Vec2(c + R * (p - c) + Vec2(2.5, -1.5)); });
        double worst = 0;
        int points = 0;
        for (size_t r = 0; r < before.boundary.size() && r < rigid.boundary.size(); ++r)
            for (size_t k = 0; k < before.boundary[r].size() && k < rigid.boundary[r].size(); ++k) {
                const BoundaryPoint &p = before.boundary[r][k], &q = rigid.boundary[r][k];
                worst = std::max({worst, std::abs(p.s + p.tau - q.s - q.tau), std::abs(p.n - q.n)});
                ++points;
            }
        qInfo("rigid motion: %d boundary points, (s, n) kept within %.2e px", points, worst);
        QVERIFY(points > 200);
        QVERIFY(worst < 1e-6);
    }

    // The plain stroke: a thick straight bar's scale axis is one straight stroke along its middle, from
    // cap centre to cap centre, with the bar's width; the raw medial axis of the same ink has spurs.
    void scaleAxisOfAThickBar()
    {
        for (double width : {9.0, 12.0}) {
            const StrokeGraph g = straightStrokeScene(width, 64, 32);
            for (bool pencil : {false, true}) {
                const cv::Mat scan = pencil ? drawTextured(g, Medium::Pencil, 5) : solidInk(g);
                const StrokeGraph axis = centerlinesFromArea(inkRgba(scan));
                ScaleAxisParams raw;
                raw.scale = 1.0;
                const StrokeGraph rawAxis = centerlinesFromArea(inkRgba(scan), raw);
                QVERIFY(axis.strokeCount() >= 1);
                const Stroke& s = axis.stroke(longestStroke(axis));
                double offLine = 0, widthError = 0;
                int inner = 0;
                for (int v = 0; v < s.size(); ++v) offLine = std::max(offLine, std::abs(s.points[v].y() - 32));
                const CenterlineFrame f(s);
                for (double t = 0; t <= f.length(); t += 1)
                    if (f.at(t).point.x() > 40 && f.at(t).point.x() < 120) widthError = std::max(widthError, std::abs(f.at(t).width - width)), ++inner;
                const double x0 = std::min(s.points.front().x(), s.points.back().x()), x1 = std::max(s.points.front().x(), s.points.back().x());
                qInfo("bar %.0f px (%s): %d stroke(s) (raw medial axis %d), longest %zu vertices, x %.2f–%.2f, |y − 32| ≤ %.3f, |width − %.0f| ≤ %.2f "
                      "(%d samples)",
                      width, pencil ? "pencil" : "solid", axis.strokeCount(), rawAxis.strokeCount(), s.points.size(), x0, x1, offLine, width,
                      widthError, inner);
                QVERIFY(offLine < (pencil ? 1.5 : 0.3));  // pencil grain: the mask's edge is ragged by a pixel
                if (!pencil) {
                    QVERIFY(std::abs(x0 - 20) < 2.0 && std::abs(x1 - 140) < 2.0);
                    QCOMPARE(axis.strokeCount(), 1);
                    QVERIFY(widthError <= 1.25);  // the alpha ≥ 64 mask counts a half-covered edge row as ink
                    QVERIFY(rawAxis.strokeCount() >= 5);
                } else {
                    // Pencil: its pressure fades at the ends below the mask's alpha, and grain leaves a short fork there.
                    QVERIFY(x1 - x0 > 100);
                    QVERIFY(widthError <= 1.5);
                    QVERIFY(axis.strokeCount() <= 5 && 4 * axis.strokeCount() <= rawAxis.strokeCount());
                }
            }
        }
    }

    // The knotty area: the scale axis of a hatched band is its path, in a few strokes where the raw medial
    // axis sprouts a spur into every scallop; the strokes' discs give the area back.
    void scaleAxisOfAKnottyArea()
    {
        Polyline path;
        const StrokeGraph g = hatchedAreaScene(2, &path);
        const cv::Mat scan = drawTextured(g, Medium::Charcoal, 3);
        const cv::Mat rgba = inkRgba(scan);
        const StrokeGraph axis = centerlinesFromArea(rgba);
        ScaleAxisParams raw;
        raw.scale = 1.0;
        const StrokeGraph rawAxis = centerlinesFromArea(rgba, raw);
        const cv::Mat mask = inkMask(rgba, 64);
        const Stroke& main = axis.stroke(longestStroke(axis));
        double meanOff = 0;
        for (const Vec2& p : main.points) meanOff += test::distanceToPolyline(p, path);
        meanOff /= main.size();
        const double mainLength = CenterlineFrame(main).length();
        const double areaIou = iou(strokeArea(axis, mask.size()), mask), rawIou = iou(strokeArea(rawAxis, mask.size()), mask);
        qInfo("knotty band: scale axis %d strokes, raw medial axis %d; main stroke %.0f px long (path 150), mean %.2f px from the path; "
              "area IoU %.3f (raw %.3f)",
              axis.strokeCount(), rawAxis.strokeCount(), mainLength, meanOff, areaIou, rawIou);
        QVERIFY(axis.strokeCount() <= 7);
        QVERIFY(rawAxis.strokeCount() >= 3 * axis.strokeCount());
        QVERIFY(meanOff < 3.0);
        QVERIFY(mainLength > 100);
        QVERIFY(areaIou > 0.8);
        for (const Stroke& s : axis.strokes())
            for (const Vec2& p : s.points) QVERIFY(mask.at<uchar>(static_cast<int>(p.y()), static_cast<int>(p.x())) != 0);
    }

    // The command: `hybrid build --centerlines scale-axis` builds on the scale axis' strokes (one for a solid
    // bar); an --axis-scale out of range is refused in one line and writes nothing.
    void commandLineScaleAxis()
    {
        QTemporaryDir dir;
        const QString png = dir.filePath("bar.png"), out = dir.filePath("bar.hybrid"), graph = dir.filePath("bar.json");
        QVERIFY(cv::imwrite(png.toStdString(), solidInk(straightStrokeScene(12, 64, 32))));
        test::ProcessResult r = test::run(TOONALGO_CLI, {"hybrid", "build", png, "--centerlines", "scale-axis", "-o", out, "--graph-out", graph});
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        QCOMPARE(loadGraph(graph.toStdString()).strokeCount(), 1);
        QVERIFY(QFile::exists(out));
        r = test::run(TOONALGO_CLI, {"hybrid", "build", png, "--centerlines", "scale-axis", "--axis-scale", "0.5", "-o", dir.filePath("b.hybrid")});
        QVERIFY(r.exitCode != 0);
        QVERIFY2(r.err.trimmed().count('\n') == 0 && r.err.contains("--axis-scale"), qPrintable(r.err));
        QVERIFY(!QFile::exists(dir.filePath("b.hybrid")));
    }
};

QTEST_GUILESS_MAIN(TestHybridAreas)
#include "test_hybrid_areas.moc"
