// The vector–splats hybrid (seed 3.4.1) and the lines–areas hybrid's thickness flow (seed 3.4.2), on
// procedural pencil, charcoal and dry-brush drawings with known seeds.
#include "test_support.h"

#include "toonalgo/core/arc_length.h"
#include "toonalgo/core/atomic_file.h"
#include "toonalgo/core/error.h"
#include "toonalgo/core/spatial_index.h"
#include "toonalgo/core/transform.h"
#include "toonalgo/hybrid/centerline_frame.h"
#include "toonalgo/hybrid/ewa_render.h"
#include "toonalgo/hybrid/hybrid_inbetween.h"
#include "toonalgo/hybrid/image_metrics.h"
#include "toonalgo/hybrid/stroke_boundary.h"
#include "toonalgo/hybrid/textured_drawings.h"
#include "toonalgo/io/hybrid_file.h"
#include "toonalgo/io/json_graph.h"
#include "toonalgo/krita/kra.h"

#include <QTemporaryDir>
#include <QTest>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <cmath>
#include <cstring>

using namespace toonalgo;

namespace {

cv::Mat renderRest(const HybridDrawing& d, double scale = 1.0)
{
    return renderCanvas(placeSplats(d), d.splats.kernel, d.splats.width, d.splats.height, scale);
}

// Darkness (1 − gray) of a BGR image at p, bilinear.
double darknessAt(const cv::Mat& bgr, const Vec2& p)
{
    cv::Mat patch;
    cv::getRectSubPix(bgr, cv::Size(1, 1), cv::Point2f(static_cast<float>(p.x() - 0.5), static_cast<float>(p.y() - 0.5)), patch, CV_32F);
    const cv::Vec3f v = patch.at<cv::Vec3f>(0, 0);
    return 1.0 - (v[0] + v[1] + v[2]) / (3 * 255.0);
}

// The texture in the stroke's own coordinates: darkness at C(s) + n N(s) for s and n on a 0.5 px grid.
std::vector<double> textureAlong(const cv::Mat& bgr, const Stroke& stroke, double margin, double halfWidth)
{
    const CenterlineFrame f(stroke);
    std::vector<double> out;
    for (int k = 0; k < 240; ++k)  // the same fractions of arc length on a bent stroke as on the straight one
        for (double n = -halfWidth; n <= halfWidth; n += 0.5) {
            const double s = margin + (f.length() - 2 * margin) * k / 239.0;
            const CenterlineFrame::Sample c = f.at(s);
            out.push_back(darknessAt(bgr, c.point + n * c.normal()));
        }
    return out;
}

// A straight stroke bent into a circular arc of the same length turning `degrees` in total.
Stroke bent(const Stroke& straight, double degrees)
{
    Stroke s = straight;
    const double L = (straight.points.back() - straight.points.front()).norm();
    const double R = L / (degrees * M_PI / 180.0);
    s.points.clear();
    const int n = 49;
    for (int k = 0; k < n; ++k) {
        const double a = (L * k / (n - 1)) / R;
        s.points.emplace_back(straight.points.front().x() + R * std::sin(a), straight.points.front().y() + R * (1 - std::cos(a)));
    }
    s.width.assign(n, straight.width.front());
    return s;
}

StrokeGraph bendScene(double width) { return straightStrokeScene(width, 112, 20); }

}  // namespace

class TestHybrid : public QObject {
    Q_OBJECT
private Q_SLOTS:
    // A splat's local coordinates place it back where it was, inside and past the ends.
    void frameRoundTrip()
    {
        const Stroke s = bent(bendScene(8).stroke(0), 60);
        const CenterlineFrame f(s);
        const StrokeGraph g = [&] { StrokeGraph x; x.addStrokeWithNodes(s); return x; }();
        const StrokeIndex index(g);
        for (const Vec2& p : {Vec2(60, 30), Vec2(12, 18), Vec2(100, 50), Vec2(140, 80)}) {
            const NearestHit h = index.nearest(p);
            const std::vector<double> cum = cumulativeArcLength(s.points, false);
            const CenterlineFrame::Local l = f.local(p, arcLengthAt(cum, h.segment, h.t));
            QVERIFY((f.place(l) - p).norm() < 1e-9);
        }
        // Before the first vertex the offset is tangential (seed 3.4.1: τ ≠ 0 only past the ends).
        const Vec2 before = s.points.front() - 8 * f.at(0).tangent + 1.5 * f.at(0).normal();
        const CenterlineFrame::Local l = f.local(before, 0);
        QCOMPARE(l.s, 0.0);
        QVERIFY(std::abs(l.tau + 8) < 1e-9);
        QVERIFY(std::abs(l.n - 1.5) < 1e-9);
    }

    // Undeformed, the render gives the input back over the ink's box: ≥ 40 dB (the literal EWA preset blurs).
    void identity()
    {
        for (Medium m : {Medium::Pencil, Medium::Charcoal, Medium::DryBrush}) {
            const StrokeGraph g = m == Medium::Charcoal ? crossingScene() : straightStrokeScene(9);
            const cv::Mat scan = drawTextured(g, m, 7);
            const HybridDrawing d = buildHybrid(scan, g);
            QVERIFY(d.splats.size() > 500);
            const cv::Rect box = inkBox(scan, 2);
            const double db = psnr(renderRest(d), scan, box);
            qInfo("identity, medium %d: %.1f dB over %dx%d", static_cast<int>(m), db, box.width, box.height);
            QVERIFY(db >= 40.0);
            HybridBuildParams literal;
            literal.splats.kernel = SplatKernel::literalEwa();
            const double literalDb = psnr(renderRest(buildHybrid(scan, g, literal)), scan, box);
            QVERIFY(literalDb < db);
        }
    }

    // A rigid motion of the graph: within 35 dB of the input warped by the same motion with Lanczos.
    void rigidMotion()
    {
        const StrokeGraph g = crossingScene();
        const cv::Mat scan = drawTextured(g, Medium::Pencil, 3);
        const HybridDrawing d = buildHybrid(scan, g);
        Eigen::Affine2d xf = Eigen::Translation2d(64 + 3.3, 64 - 2.1) * Eigen::Rotation2Dd(17 * M_PI / 180) * Eigen::Translation2d(-64, -64);
        StrokeGraph moved = g;
        transformGraph(moved, xf, false);
        const cv::Mat ours = renderCanvas(placeSplats(d, moved), d.splats.kernel, d.splats.width, d.splats.height);
        // cv::warpAffine works on pixel indices (centres at integers); ours has centres at +0.5.
        const Eigen::Affine2d idx = Eigen::Translation2d(-0.5, -0.5) * xf * Eigen::Translation2d(0.5, 0.5);
        cv::Mat M(2, 3, CV_64F);
        for (int r = 0; r < 2; ++r)
            for (int c = 0; c < 3; ++c) M.at<double>(r, c) = idx.matrix()(r, c);
        cv::Mat reference;
        cv::warpAffine(scan, reference, M, scan.size(), cv::INTER_LANCZOS4, cv::BORDER_CONSTANT, cv::Scalar(255, 255, 255));
        const double db = psnr(ours, reference, inkBox(reference, 2));
        qInfo("rigid motion: %.1f dB vs Lanczos", db);
        QVERIFY(db >= 35.0);
    }

    // 4× zoom: no pixel blocks (nearest neighbour has them), and no holes (every pixel reached).
    void zoom()
    {
        const StrokeGraph g = straightStrokeScene(9);
        const cv::Mat scan = drawTextured(g, Medium::Charcoal, 5);
        const HybridDrawing d = buildHybrid(scan, g);
        const cv::Mat ours = renderRest(d, 4.0);
        QCOMPARE(ours.cols, scan.cols * 4);
        cv::Mat nearest, lanczos;
        cv::resize(scan, nearest, {}, 4, 4, cv::INTER_NEAREST);
        cv::resize(scan, lanczos, {}, 4, 4, cv::INTER_LANCZOS4);
        const double bOurs = blockiness(ours, 4), bNearest = blockiness(nearest, 4), bLanczos = blockiness(lanczos, 4);
        qInfo("blockiness (1 = none): ours %.2f, Lanczos %.2f, nearest %.2f", bOurs, bLanczos, bNearest);
        QVERIFY(bNearest > 3.0);
        QVERIFY(bOurs < 1.5);
        QVERIFY(psnr(ours, lanczos) > psnr(nearest, lanczos));
    }

    // A 45° bend keeps the texture along the stroke (NCC ≥ 0.8) and leaves no hole inside the stroke.
    void bend()
    {
        const StrokeGraph g = bendScene(10);
        const cv::Mat scan = drawTextured(g, Medium::DryBrush, 11);
        const HybridDrawing d = buildHybrid(scan, g);
        StrokeGraph edited = g;
        edited.stroke(0) = bent(g.stroke(0), 45);
        edited.stroke(0).id = g.stroke(0).id;
        const std::vector<PlacedSplat> placed = placeSplats(d, edited);
        EwaRenderParams p;
        p.size = scan.size();
        const EwaImage img = renderSplats(placed, d.splats.kernel, p);
        const cv::Mat after = overPaper(img);
        const double corr = ncc(textureAlong(scan, g.stroke(0), 3, 4), textureAlong(after, edited.stroke(0), 3, 4));
        qInfo("45° bend: NCC of the texture along the stroke %.3f", corr);
        QVERIFY(corr >= 0.8);
        // Holes: wherever the straight stroke was covered by splats (the dry brush's own gaps aside), the
        // bent one is too — the kernel weight at each pixel inside the bent stroke stays above half its median.
        EwaRenderParams restParams;
        restParams.size = scan.size();
        const EwaImage rest = renderSplats(placeSplats(d), d.splats.kernel, restParams);
        const StrokeIndex index(edited);
        const CenterlineFrame straight(g.stroke(0)), curved(edited.stroke(0));
        const std::vector<double> cum = cumulativeArcLength(edited.stroke(0).points, false);
        std::vector<float> inside;
        for (int y = 0; y < after.rows; ++y)
            for (int x = 0; x < after.cols; ++x) {
                const Vec2 p(x + 0.5, y + 0.5);
                const NearestHit h = index.nearest(p);
                if (h.distance >= 5 - 1) continue;
                const CenterlineFrame::Local l = curved.local(p, arcLengthAt(cum, h.segment, h.t));
                const Vec2 q = straight.place({l.s * straight.length() / curved.length(), l.n, l.tau});
                const cv::Point qi(static_cast<int>(q.x()), static_cast<int>(q.y()));
                if (!cv::Rect(0, 0, scan.cols, scan.rows).contains(qi) || rest.weight.at<float>(qi) < 0.9f) continue;
                inside.push_back(img.weight.at<float>(y, x));
            }
        QVERIFY(inside.size() > 500);
        std::vector<float> sorted = inside;
        std::nth_element(sorted.begin(), sorted.begin() + sorted.size() / 2, sorted.end());
        const float median = sorted[sorted.size() / 2];
        const float least = *std::min_element(inside.begin(), inside.end());
        qInfo("weight inside the bent stroke where the straight one was covered: least %.3f, median %.3f (%zu px)", least, median, inside.size());
        QVERIFY(least > 0.5f * median);
    }

    // At a junction each clone follows its own stroke: moving the stem leaves the bar's pixels as they were.
    // The per-tile mapping against the definition it replaces: for every splat, the nearest stroke and the
    // clone query (radius nearest + band) of the stroke index, one splat at a time. Dense clutter with
    // loops, a stroke folded back on itself (exact ties: the lower arc length wins) and a T junction.
    void tiledMappingEqualsPerSplatQueries()
    {
        StrokeGraph g = clutterScene(256, 40, 11);
        Stroke hairpin;
        for (int k = 0; k <= 20; ++k) hairpin.points.emplace_back(40 + 5 * k, 200);
        for (int k = 20; k >= 0; --k) hairpin.points.emplace_back(40 + 5 * k, 208);
        hairpin.width.assign(hairpin.points.size(), 4.0);
        g.addStrokeWithNodes(hairpin);
        const cv::Mat scan = drawTextured(g, Medium::Charcoal, 11);
        const SplatSet splats = buildSplats(scan);
        const std::vector<SplatAnchor> anchors = mapSplats(splats, g);
        const StrokeIndex index(g);
        std::vector<std::vector<int>> expected(splats.size());
        for (int i = 0; i < splats.size(); ++i) {
            const Vec2 p(splats.x(i), splats.y(i));
            const NearestHit best = index.nearest(p);
            expected[i].push_back(best.stroke);
            for (const NearestHit& h : index.within(p, best.distance + MappingParams().cloneBandPx)) {
                if (h.stroke == best.stroke) continue;
                const CenterlineFrame f(g.stroke(h.stroke));
                const double s = arcLengthAt(cumulativeArcLength(g.stroke(h.stroke).points, g.stroke(h.stroke).closed), h.segment, h.t);
                if (h.distance <= 0.5 * f.at(s).width + MappingParams().cloneMarginPx) expected[i].push_back(h.stroke);
            }
        }
        std::vector<std::vector<int>> got(splats.size());
        for (const SplatAnchor& a : anchors) got[a.splat].push_back(a.stroke);
        int differ = 0, clones = 0, ties = 0;
        for (int i = 0; i < splats.size(); ++i) {
            clones += static_cast<int>(got[i].size()) - 1;
            const int gotBest = got[i].front();
            std::sort(expected[i].begin(), expected[i].end());
            std::sort(got[i].begin(), got[i].end());
            if (expected[i] == got[i]) continue;
            // Two strokes exactly as near: the per-splat query keeps the first it visits, the tiles the lower
            // stroke index; anything else is a difference.
            const Vec2 p(splats.x(i), splats.y(i));
            const std::vector<NearestHit> nearest = index.within(p, index.nearest(p).distance);
            if (nearest.size() > 1 && gotBest == nearest.front().stroke) ++ties;
            else ++differ;
        }
        qInfo("%d splats, %d clones, %d exact ties between strokes, %d other differences from the per-splat queries", splats.size(), clones,
              ties, differ);
        QVERIFY(ties <= 5);
        QVERIFY(clones > 500);  // the scene does have junctions and crossings
        QCOMPARE(differ, 0);
        // The hairpin's two sides: splats above its middle go to the upper run (s < half its length).
        const CenterlineFrame pin(g.stroke(g.strokeCount() - 1));
        for (const SplatAnchor& a : anchors)
            if (a.stroke == g.strokeCount() - 1 && splats.y(a.splat) < 203 && splats.x(a.splat) > 45 && splats.x(a.splat) < 135)
                QVERIFY2(a.s < 0.5 * pin.length(), qPrintable(QString("splat at y %1 on s %2").arg(splats.y(a.splat)).arg(a.s)));
    }

    void junctionClones()
    {
        const StrokeGraph g = crossingScene();
        const cv::Mat scan = drawTextured(g, Medium::Charcoal, 2);
        const HybridDrawing d = buildHybrid(scan, g);
        QVERIFY(d.cloneCount() > 20);  // the stem's top lies on the bar
        StrokeGraph moved = g;
        for (Vec2& p : moved.stroke(1).points) p += Vec2(20, 14);
        const cv::Mat rest = renderRest(d);
        const cv::Mat after = renderCanvas(placeSplats(d, moved), d.splats.kernel, d.splats.width, d.splats.height);
        // The bar's ink away from the old stem: unchanged.
        const Stroke& stem = g.stroke(1);
        int checked = 0, changed = 0;
        for (int y = 0; y < scan.rows; ++y)
            for (int x = 0; x < scan.cols; ++x) {
                const Vec2 p(x + 0.5, y + 0.5);
                if (test::distanceToPolyline(p, g.stroke(0).points) > 6 || test::distanceToPolyline(p, stem.points) < 2.5 + 4) continue;
                ++checked;
                const cv::Vec3b a = rest.at<cv::Vec3b>(y, x), b = after.at<cv::Vec3b>(y, x);
                if (std::abs(a[0] - b[0]) > 1) ++changed;
            }
        qInfo("junction: %d of %d bar pixels changed", changed, checked);
        QVERIFY(checked > 500);
        QCOMPARE(changed, 0);
        // … and the stem went with its stroke: its texture is where the moved stem is.
        cv::Mat shifted;
        const cv::Mat M = (cv::Mat_<double>(2, 3) << 1, 0, 20, 0, 1, 14);
        cv::warpAffine(scan, shifted, M, scan.size(), cv::INTER_NEAREST, cv::BORDER_CONSTANT, cv::Scalar(255, 255, 255));
        const cv::Rect stemBox(64 + 20 - 5, 56 + 14, 11, 50);
        const double db = psnr(after, shifted, stemBox);
        qInfo("moved stem vs the shifted input: %.1f dB", db);
        QVERIFY(db > 35);
    }

    // Seed 3.4.2, boundary edit keeping the centerline: moving the boundary out by 1.5× widens the stroke's
    // thickness profile, and the splats follow (the rendered ink is 1.5× as thick, its texture stretched).
    void thicknessThroughBoundary()
    {
        const StrokeGraph g = straightStrokeScene(8);
        const cv::Mat scan = drawTextured(g, Medium::Charcoal, 4);
        const HybridDrawing d = buildHybrid(scan, g);
        auto boundary = mapBoundary(inkRgba(scan), g);
        QVERIFY(!boundary.empty());
        const StrokeGraph measured = thicknessFromBoundary(g, boundary);
        for (auto& ring : boundary)
            for (BoundaryPoint& b : ring) b.n *= 1.5;
        const StrokeGraph edited = thicknessFromBoundary(g, boundary);
        const double w0 = measured.stroke(0).width[6], w1 = edited.stroke(0).width[6];
        qInfo("boundary width at the middle: %.2f → %.2f px (drawn 8)", w0, w1);
        QVERIFY(std::abs(w0 - 8) < 2.0);
        QVERIFY(std::abs(w1 / w0 - 1.5) < 0.15);
        const cv::Mat after = renderCanvas(placeSplats(d, edited), d.splats.kernel, d.splats.width, d.splats.height);
        // Ink thickness: rows of the middle columns darker than half the stroke's mean darkness.
        auto thickness = [](const cv::Mat& bgr) {
            double total = 0;
            for (int x = 60; x < 100; ++x) {
                int rows = 0;
                for (int y = 0; y < bgr.rows; ++y) rows += darknessAt(bgr, Vec2(x + 0.5, y + 0.5)) > 0.2;
                total += rows;
            }
            return total / 40.0;
        };
        const double t0 = thickness(scan), t1 = thickness(after);
        qInfo("ink thickness %.2f → %.2f px", t0, t1);
        QVERIFY(std::abs(t1 / t0 - 1.5) < 0.2);
        // The boundary moves with a line edit too (flow 1): shifting the stroke shifts its contour.
        StrokeGraph shifted = edited;
        for (Vec2& p : shifted.stroke(0).points) p.y() += 5;
        const auto placed = placeBoundary(boundary, edited, shifted);
        QCOMPARE(placed.size(), boundary.size());
        QVERIFY(std::abs(placed[0][0].y() - boundary[0][0].point.y() - 5) < 3.5);
    }

    // Raster keys: the inbetween carries each key's splats along BetweenIT's strokes and cross-fades them —
    // t = 0 is key A's texture, t = 1 key B's, t = ½ sits halfway and is still textured (not flat ink).
    void rasterKeyInbetween()
    {
        const StrokeGraph ga = straightStrokeScene(8);
        StrokeGraph gb = ga;
        for (Vec2& p : gb.stroke(0).points) p.y() += 12;
        for (int k = 0; k < gb.nodeCount(); ++k) gb.node(k).pos.y() += 12;
        const cv::Mat sa = drawTextured(ga, Medium::Pencil, 21), sb = drawTextured(gb, Medium::Pencil, 22);
        const HybridDrawing a = buildHybrid(sa, ga), b = buildHybrid(sb, gb);
        const HybridInbetween ib(a, b);
        const cv::Rect boxA = inkBox(sa, 2), boxB = inkBox(sb, 2);
        const double at0 = psnr(ib.picture(0), sa, boxA), at1 = psnr(ib.picture(1), sb, boxB);
        qInfo("keys reproduced: t=0 %.1f dB, t=1 %.1f dB", at0, at1);
        QVERIFY(at0 >= 40 && at1 >= 40);
        // Halfway: the cross-fade of the two textures, each moved 6 px towards the other.
        const cv::Mat mid = ib.picture(0.5);
        cv::Mat downA, upB, expected;
        const cv::Mat down = (cv::Mat_<double>(2, 3) << 1, 0, 0, 0, 1, 6), up = (cv::Mat_<double>(2, 3) << 1, 0, 0, 0, 1, -6);
        cv::warpAffine(sa, downA, down, sa.size(), cv::INTER_NEAREST, cv::BORDER_CONSTANT, cv::Scalar::all(255));
        cv::warpAffine(sb, upB, up, sb.size(), cv::INTER_NEAREST, cv::BORDER_CONSTANT, cv::Scalar::all(255));
        cv::addWeighted(downA, 0.5, upB, 0.5, 0, expected);
        const double db = psnr(mid, expected, inkBox(expected, 2));
        qInfo("t = 0.5 vs the cross-faded, moved keys: %.1f dB", db);
        QVERIFY(db >= 35);
    }

    // write → read gives the same drawing bit for bit, and the same render.
    void fileRoundTrip()
    {
        const StrokeGraph g = crossingScene();
        const HybridDrawing d = buildHybrid(drawTextured(g, Medium::Pencil, 9), g);
        const std::string bytes = writeHybrid(d);
        const HybridDrawing e = readHybrid(bytes);
        QCOMPARE(e.splats.size(), d.splats.size());
        QCOMPARE(e.anchors.size(), d.anchors.size());
        QCOMPARE(writeJsonGraph(e.graph), writeJsonGraph(d.graph));
        QVERIFY(e.splats.value == d.splats.value);
        QVERIFY(e.splats.rgba == d.splats.rgba);
        for (size_t i = 0; i < d.anchors.size(); ++i) {
            QCOMPARE(e.anchors[i].splat, d.anchors[i].splat);
            QCOMPARE(e.anchors[i].stroke, d.anchors[i].stroke);
            QCOMPARE(e.anchors[i].n, d.anchors[i].n);
            QCOMPARE(e.anchors[i].weight, d.anchors[i].weight);
        }
        QCOMPARE(writeHybrid(e), bytes);
        QCOMPARE(cv::norm(renderRest(d), renderRest(e), cv::NORM_INF), 0.0);
    }

    // Bad files: one clear line, no crash.
    void badFilesRefused()
    {
        const StrokeGraph g = straightStrokeScene(6);
        const std::string good = writeHybrid(buildHybrid(drawTextured(g, Medium::Pencil, 1), g));
        auto refused = [](const std::string& bytes, const char* expect) {
            try {
                readHybrid(bytes);
            } catch (const Error& e) {
                const std::string m = e.what();
                if (m.find('\n') != std::string::npos || m.find(expect) == std::string::npos) {
                    qWarning("message: %s", m.c_str());
                    return false;
                }
                return true;
            }
            return false;
        };
        QVERIFY(refused("", "not a toonalgo-hybrid file"));
        QVERIFY(refused("\x89PNG\r\n", "not a toonalgo-hybrid file"));
        QVERIFY(refused("toonalgo-hybrid 2\n{}\n", "version"));
        QVERIFY(refused(good.substr(0, good.size() - 7), "truncated"));
        QVERIFY(refused(good + "x", "truncated"));
        std::string header = good;
        header.replace(header.find("\"splats\":"), 9, "\"splotz\":");
        QVERIFY(refused(header, "missing \"splats\""));
        // An anchor pointing at a stroke that does not exist (the last anchor's stroke field).
        std::string badStroke = good;
        const int nine = 9;
        std::memcpy(&badStroke[badStroke.size() - 16], &nine, 4);
        QVERIFY(refused(badStroke, "out of range"));
        std::string badGraph = good;
        badGraph.replace(badGraph.find("\"strokes\""), 9, "\"strokez\"");
        QVERIFY(refused(badGraph, "graph:"));
        // Through the command line: exit code 1, one line on stderr, the output not written.
        QTemporaryDir dir;
        const std::string bad = dir.filePath("bad.hybrid").toStdString(), out = dir.filePath("out.png").toStdString();
        writeFileAtomically(bad, good.substr(0, good.size() / 2));
        const test::ProcessResult r = test::run(TOONALGO_CLI, {"hybrid", "render", QString::fromStdString(bad), "-o", QString::fromStdString(out)});
        QCOMPARE(r.exitCode, 1);
        QVERIFY(r.err.startsWith("error: "));
        QCOMPARE(r.err.count('\n'), 1);
        QVERIFY(!QFile::exists(QString::fromStdString(out)));
    }

    // The command line end to end: texture → build (with the graph) → render at 2×, and a deformed render.
    void commandLine()
    {
        QTemporaryDir dir;
        auto path = [&](const char* name) { return dir.filePath(name); };
        const StrokeGraph g = crossingScene();
        writeFileAtomically(path("g.json").toStdString(), writeJsonGraph(g));
        const QString cli = TOONALGO_CLI;
        QCOMPARE(test::run(cli, {"hybrid", "texture", path("g.json"), "--medium", "charcoal", "--seed", "3", "-o", path("scan.png")}).exitCode, 0);
        QCOMPARE(test::run(cli, {"hybrid", "build", path("scan.png"), "--graph", path("g.json"), "-o", path("d.hybrid")}).exitCode, 0);
        QCOMPARE(test::run(cli, {"hybrid", "render", path("d.hybrid"), "-o", path("rest.png")}).exitCode, 0);
        QCOMPARE(test::run(cli, {"hybrid", "render", path("d.hybrid"), "--scale", "2", "-o", path("zoom.png")}).exitCode, 0);
        const cv::Mat scan = cv::imread(path("scan.png").toStdString()), rest = cv::imread(path("rest.png").toStdString());
        QVERIFY(psnr(scan, rest, inkBox(scan, 2)) >= 40);
        QCOMPARE(cv::imread(path("zoom.png").toStdString()).cols, 2 * scan.cols);
        StrokeGraph moved = g;
        for (Vec2& p : moved.stroke(1).points) p.x() += 10;
        moved.node(moved.stroke(1).from).pos.x() += 10;
        moved.node(moved.stroke(1).to).pos.x() += 10;
        writeFileAtomically(path("moved.json").toStdString(), writeJsonGraph(moved));
        const test::ProcessResult deformed = test::run(cli, {"hybrid", "render", path("d.hybrid"), "--deform", path("moved.json"), "-o", path("moved.png")});
        QVERIFY2(deformed.exitCode == 0, qPrintable(deformed.err));
        QVERIFY(psnr(scan, cv::imread(path("moved.png").toStdString())) < 30);  // it did move
        // Refusals: an input that is not an image; overwriting the input.
        const test::ProcessResult r = test::run(cli, {"hybrid", "build", path("g.json"), "-o", path("x.hybrid")});
        QCOMPARE(r.exitCode, 1);
        QVERIFY(r.err.contains("not an image"));
        QVERIFY(test::run(cli, {"hybrid", "render", path("d.hybrid"), "-o", path("d.hybrid")}).exitCode != 0);
    }

    // A Krita animated paint layer of two pencil keys, the second the first moved 40 px: the inbetween at
    // t = ½ drawn through the keys' splats is the pencil stroke moved 20 px, grain and all; as plain lines
    // (--texture lines) it is not.
    // `denoise DOC.kra`: re-sketched pencil frames (a curve and a bar moving 4 px a frame, every vertex
    // jittered by up to 1.5 px, each frame drawn in pencil) are denoised; each output frame is drawn with
    // its own pixels along its denoised strokes, and compared with the noise-free motion drawn in pencil.
    void rasterFramesDenoiseInTheirTexture()
    {
        QTemporaryDir dir;
        StrokeGraph base;
        base.canvasWidth = 220, base.canvasHeight = 120;
        Stroke curve, bar;
        for (int k = 0; k <= 12; ++k) curve.points.emplace_back(30 + 10 * k, 60 + 18 * std::sin(k / 12.0 * M_PI));
        curve.width.assign(curve.points.size(), 7.0);
        for (int k = 0; k <= 6; ++k) bar.points.emplace_back(40 + 10 * k, 25);
        bar.width.assign(bar.points.size(), 5.0);
        base.addStrokeWithNodes(curve), base.addStrokeWithNodes(bar);
        const int n = 5;
        auto moved = [&](int k, double jitter) {
            StrokeGraph g = base;
            for (int si = 0; si < g.strokeCount(); ++si)
                for (size_t v = 0; v < g.stroke(si).points.size(); ++v)
                    g.stroke(si).points[v] += Vec2(4.0 * k + jitter * (2 * valueNoise(v * 0.7, si * 5 + k * 11, 3) - 1),
                                                   jitter * (2 * valueNoise(v * 0.7 + 50, si * 5 + k * 11, 4) - 1));
            for (int si = 0; si < g.strokeCount(); ++si) {
                g.node(g.stroke(si).from).pos = g.stroke(si).points.front();
                g.node(g.stroke(si).to).pos = g.stroke(si).points.back();
            }
            return g;
        };
        KraDocument doc = KraDocument::blank(220, 120, 72, "frames");
        std::map<int, cv::Mat> keys;
        for (int k = 0; k < n; ++k) cv::cvtColor(drawTextured(moved(k, 1.5), Medium::Pencil, 7), keys[k], cv::COLOR_BGR2BGRA);
        doc.addAnimatedPaintLayer("Pencil", keys);
        const std::string in = dir.filePath("sketch.kra").toStdString();
        doc.write(in);
        auto denoise = [&](const char* texture) {
            const QString out = dir.filePath(QString("dn_%1.kra").arg(texture));
            const test::ProcessResult r = test::run(TOONALGO_CLI, {"denoise", QString::fromStdString(in), "--layer", "Pencil", "--texture", texture, "-o", out});
            if (r.exitCode != 0) qWarning("%s", qPrintable(r.err));
            return KraDocument::read(out.toStdString()).paintLayerFrames("Pencil denoised");
        };
        auto overWhite = [](const cv::Mat& bgra) {
            cv::Mat over(bgra.size(), CV_8UC3);
            for (int y = 0; y < bgra.rows; ++y)
                for (int x = 0; x < bgra.cols; ++x) {
                    const cv::Vec4b p = bgra.at<cv::Vec4b>(y, x);
                    for (int c = 0; c < 3; ++c) over.at<cv::Vec3b>(y, x)[c] = static_cast<uchar>(std::lround((p[c] * p[3] + 255.0 * (255 - p[3])) / 255.0));
                }
            return over;
        };
        const std::map<int, cv::Mat> splats = denoise("splats"), lines = denoise("lines");
        QCOMPARE(int(splats.size()), n);
        QCOMPARE(int(lines.size()), n);
        double worstGain = 1e9, worstSplats = 1e9, worstInk = 0, worstNccGain = 1e9, bestLinesInk = 1e9;
        double sumGain = 0, sumNccGain = 0, bestLines = 0;
        for (int k = 1; k < n - 1; ++k) {  // the rebuilt frames (0 and 4 are the representatives)
            const cv::Mat truth = drawTextured(moved(k, 0), Medium::Pencil, 7);
            const cv::Mat s = overWhite(splats.at(k)), l = overWhite(lines.at(k));
            const cv::Rect box = inkBox(truth, 2);
            const double ps = psnr(truth, s, box), pl = psnr(truth, l, box);
            // The grain survives: the mean darkness of the ink is the input frame's (lines are solid black).
            auto meanInk = [](const cv::Mat& bgr) {
                cv::Mat gray;
                cv::cvtColor(bgr, gray, cv::COLOR_BGR2GRAY);
                double sum = 0;
                int count = 0;
                for (int i = 0; i < gray.rows * gray.cols; ++i)
                    if (gray.data[i] < 200) sum += 1 - gray.data[i] / 255.0, ++count;
                return count ? sum / count : 0.0;
            };
            const double inkIn = meanInk(overWhite(keys.at(k))), inkOut = meanInk(s);
            // The grain itself: normalised cross-correlation with the truth over the ink's box (gray).
            auto grayIn = [&](const cv::Mat& bgr) {
                cv::Mat g;
                cv::cvtColor(bgr(box), g, cv::COLOR_BGR2GRAY);
                return std::vector<double>(g.begin<uchar>(), g.end<uchar>());
            };
            const double ns = ncc(grayIn(truth), grayIn(s)), nl = ncc(grayIn(truth), grayIn(l));
            qInfo("frame %d: %.1f dB through splats, %.1f dB as lines; NCC %.3f vs %.3f; ink darkness %.3f in, %.3f out, %.3f as lines", k, ps, pl,
                  ns, nl, inkIn, inkOut, meanInk(l));
            worstGain = std::min(worstGain, ps - pl), worstSplats = std::min(worstSplats, ps);
            worstNccGain = std::min(worstNccGain, ns - nl);
            sumGain += ps - pl, sumNccGain += ns - nl, bestLines = std::max(bestLines, pl);
            worstInk = std::max(worstInk, std::abs(inkOut - inkIn) / inkIn);
            bestLinesInk = std::min(bestLinesInk, std::abs(meanInk(l) - inkIn) / inkIn);
        }
        // Measured: 20.5–21.3 dB against 18.0–18.5 as lines, NCC 0.67–0.73 against 0.46–0.50, the ink 7–15 %
        // lighter than the input's (as lines 28–36 % darker). Both are held back by the denoised strokes'
        // own placement (the vectorizer's centerlines and the noise-free inbetween), the same for both.
        // With the vectorizer's sub-pixel centres (issue 16) frame 1 fell to 19.0 dB (NCC 0.55): a track far
        // shorter at t = 0 than at L took splats near it and spread them across the frame. Such tracks carry
        // no splats now (hybrid_denoise.cpp): frame 1 20.8 dB (NCC 0.69), frames 2–3 20.8 / 21.0 dB.
        QVERIFY2(sumGain / (n - 2) >= 1.5 && worstGain > 0, qPrintable(QString("%1, worst %2").arg(sumGain / (n - 2)).arg(worstGain)));
        QVERIFY2(worstSplats >= 20.0, qPrintable(QString("worst frame %1 dB").arg(worstSplats)));
        QVERIFY2(sumNccGain / (n - 2) >= 0.15 && worstNccGain > 0, qPrintable(QString("%1, worst %2").arg(sumNccGain / (n - 2)).arg(worstNccGain)));
        QVERIFY2(worstInk <= 0.2 && worstInk < bestLinesInk, qPrintable(QString("%1 vs %2").arg(worstInk).arg(bestLinesInk)));
        QVERIFY2(worstSplats > bestLines, qPrintable(QString("%1 vs %2").arg(worstSplats).arg(bestLines)));
    }

    void rasterKeysInbetweenInTheirTexture()
    {
        QTemporaryDir dir;
        StrokeGraph g = straightStrokeScene(8.0, 100, 50);
        g.canvasWidth = 200;
        const cv::Mat keyA = drawTextured(g, Medium::Pencil, 7);
        auto shifted = [](const cv::Mat& m, double dx) {
            cv::Mat out;
            const cv::Mat shift = (cv::Mat_<double>(2, 3) << 1, 0, dx, 0, 1, 0);
            cv::warpAffine(m, out, shift, m.size(), cv::INTER_NEAREST, cv::BORDER_CONSTANT, cv::Scalar::all(255));
            return out;
        };
        KraDocument doc = KraDocument::blank(200, 100, 72, "keys");
        std::map<int, cv::Mat> keys;
        cv::cvtColor(keyA, keys[0], cv::COLOR_BGR2BGRA);
        cv::cvtColor(shifted(keyA, 40), keys[2], cv::COLOR_BGR2BGRA);
        doc.addAnimatedPaintLayer("Pencil", keys);
        const std::string in = dir.filePath("keys.kra").toStdString();
        doc.write(in);
        const QString cli = TOONALGO_CLI;
        auto inbetween = [&](const char* texture) {
            const QString out = dir.filePath(QString("ib_%1.kra").arg(texture));
            const test::ProcessResult r = test::run(cli, {"inbetween", QString::fromStdString(in), "--layer", "Pencil", "--frames", "1",
                                                          "--texture", texture, "-o", out});
            if (r.exitCode != 0) qWarning("%s", qPrintable(r.err));
            const std::map<int, cv::Mat> frames = KraDocument::read(out.toStdString()).paintLayerFrames("Pencil inbetweens");
            if (!frames.count(1)) return cv::Mat();
            // Over white paper, as the keys were drawn.
            cv::Mat bgra = frames.at(1), over(bgra.size(), CV_8UC3);
            for (int y = 0; y < bgra.rows; ++y)
                for (int x = 0; x < bgra.cols; ++x) {
                    const cv::Vec4b p = bgra.at<cv::Vec4b>(y, x);
                    for (int c = 0; c < 3; ++c) over.at<cv::Vec3b>(y, x)[c] = static_cast<uchar>(std::lround((p[c] * p[3] + 255.0 * (255 - p[3])) / 255.0));
                }
            return over;
        };
        const cv::Mat expected = shifted(keyA, 20), splats = inbetween("splats"), lines = inbetween("lines");
        QVERIFY(!splats.empty() && !lines.empty());
        const cv::Rect box = inkBox(expected, 2);
        const double withSplats = psnr(expected, splats, box), withLines = psnr(expected, lines, box);
        qInfo("t = 1/2 against the pencil key moved 20 px: %.1f dB through splats, %.1f dB as lines", withSplats, withLines);
        // The keys' graphs come from the vectorizer, whose centerlines end short of the ink and wobble
        // by a fraction of a pixel: 24.5 dB where the exact graph gives 50 (rigidMotion), 12.6 as lines.
        QVERIFY2(withSplats >= 22, qPrintable(QString::number(withSplats)));
        QVERIFY2(withSplats >= withLines + 8, qPrintable(QString("%1 vs %2").arg(withSplats).arg(withLines)));
    }
};

QTEST_GUILESS_MAIN(TestHybrid)
#include "test_hybrid.moc"
