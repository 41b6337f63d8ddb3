// Fill regions of OpenToonz levels: traced as OpenToonz traces them (fillRegions), kept when a frame is
// re-encoded from its graph, and carried onto inbetweens (transferFills) — exactly for the key's own
// strokes and for a similarity motion, refused with a reason where the strokes no longer meet.
#include "test_support.h"

#include "toonalgo/core/arc_length.h"
#include "toonalgo/core/atomic_file.h"
#include "toonalgo/core/bounds.h"
#include "toonalgo/core/build_nodes.h"
#include "toonalgo/core/error.h"
#include "toonalgo/core/polygon.h"
#include "toonalgo/core/transform.h"
#include "toonalgo/core/validate.h"
#include "toonalgo/inbetween/session.h"
#include "toonalgo/opentoonz/pli.h"
#include "toonalgo/opentoonz/pli_fills.h"
#include "toonalgo/opentoonz/pli_shape_fills.h"

#include <QTest>

#include <opencv2/imgproc.hpp>

#include <complex>
#include <functional>
#include <filesystem>
#include <set>
#include <tuple>

using namespace toonalgo;

namespace {

std::vector<std::string> stockLevels()
{
    std::vector<std::string> out;
    for (const auto& e : std::filesystem::recursive_directory_iterator(std::string(TOONALGO_TEST_DATA) + "/opentoonz/library"))
        if (e.path().extension() == ".pli") out.push_back(e.path().string());
    std::sort(out.begin(), out.end());
    return out;
}

PliLevel level(const std::string& name)
{
    for (const std::string& p : stockLevels())
        if (std::filesystem::path(p).filename() == name) return readPli(readFile(p));
    throw Error("no test level " + name);
}

Vec2 centroid(const std::vector<Vec2>& polygon)
{
    double a = 0;
    Vec2 c(0, 0);
    for (size_t i = 0; i < polygon.size(); ++i) {
        const Vec2 &p = polygon[i], &q = polygon[(i + 1) % polygon.size()];
        const double cr = p.x() * q.y() - q.x() * p.y();
        a += cr;
        c += cr * (p + q);
    }
    return c / (3 * a);
}

// The region of `in` with `r`'s style whose centroid lies nearest to `at` (regions of equal area can
// trade places in the largest-first order).
const PliRegion& counterpart(const PliRegion& r, const std::vector<PliRegion>& in, const Vec2& at)
{
    const PliRegion* best = &in.front();
    double d = 1e300;
    for (const PliRegion& x : in)
        if (x.style == r.style && (centroid(x.polygon) - at).norm() < d) {
            d = (centroid(x.polygon) - at).norm();
            best = &x;
        }
    return *best;
}

// The regions of `drawing` with `fills` as OpenToonz reads them: written as frame 2 after `level`'s
// first frame, read back, traced.
std::vector<PliRegion> regionsWritten(const PliLevel& level, const StrokeGraph& drawing, const std::vector<PliFillBranch>& fills)
{
    PliLevel out = level;
    out.frames.resize(1);
    PliFrame f;
    f.number = 2;
    f.drawing = drawing;
    f.fills = fills;
    out.frames.push_back(f);
    return fillRegions(readPli(writePli(out)).frames[1]);
}

// A point inside a polygon (a grid search over its box for the point deepest inside).
cv::Point2f insidePoint(const std::vector<cv::Point2f>& poly)
{
    const cv::Rect2f box = cv::boundingRect(poly);
    cv::Point2f best = poly.front();
    double depth = -1e9;
    for (int i = 1; i < 24; ++i)
        for (int j = 1; j < 24; ++j) {
            const cv::Point2f p(box.x + box.width * i / 24.f, box.y + box.height * j / 24.f);
            const double d = cv::pointPolygonTest(poly, p, true);
            if (d > depth) { depth = d; best = p; }
        }
    return best;
}

}  // namespace

class TestPliFills : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void regionsAreTheAreasTheLinesEnclose()
    {
        // Every stock frame with fill data traces regions; a filled region is, to within the lines' own
        // width, the area a flood fill of the drawn lines finds around a point inside it — an
        // independent reading of the same drawing (autoclose gaps and hairline lines aside).
        int frames = 0, traced = 0, filled = 0, checked = 0, agree = 0, inverted = 0;
        for (const std::string& path : stockLevels()) {
            const PliLevel l = readPli(readFile(path));
            for (const PliFrame& f : l.frames) {
                if (f.fills.empty()) continue;
                ++frames;
                const std::vector<PliRegion> regions = fillRegions(f);
                if (!regions.empty()) ++traced;
                for (const PliRegion& r : regions) {
                    QVERIFY(r.polygon.size() >= 3);
                    // OpenToonz judges a region by a coarse outline (isValidArea); one of stencil_flame's
                    // filled regions turns the other way once its curves are flattened (−1.96 px²).
                    if (r.area <= 0) ++inverted;
                    if (r.style == 0) continue;
                    ++filled;
                    if (r.area < 3000) continue;
                    std::vector<cv::Point2f> outline;
                    for (const Vec2& p : r.polygon) outline.emplace_back(static_cast<float>(p.x()), static_cast<float>(p.y()));
                    bool holes = false;  // regions inside it: the flood stops at their lines
                    for (const PliRegion& o : regions) {
                        const Vec2 c = centroid(o.polygon);
                        holes = holes || (&o != &r && o.area < r.area && cv::pointPolygonTest(outline, cv::Point2f(static_cast<float>(c.x()), static_cast<float>(c.y())), false) > 0);
                    }
                    if (holes) continue;
                    // Lines at their width, a 1 px rim outside the box, then a flood fill.
                    Box2 box;
                    for (const Vec2& p : r.polygon) box.add(p);
                    box.inflate(8);
                    cv::Mat ink = cv::Mat::zeros(static_cast<int>(box.size().y()) + 1, static_cast<int>(box.size().x()) + 1, CV_8U);
                    for (const Stroke& s : f.drawing.strokes())
                        for (int k = 0; k + 1 < s.size() + (s.closed ? 1 : 0); ++k) {
                            const Vec2 a = s.points[k] - box.min, b = s.points[(k + 1) % s.size()] - box.min;
                            cv::line(ink, cv::Point(static_cast<int>(a.x()), static_cast<int>(a.y())), cv::Point(static_cast<int>(b.x()), static_cast<int>(b.y())),
                                     cv::Scalar(255), std::max(1, static_cast<int>(std::lround(s.meanWidth()))));
                        }
                    std::vector<cv::Point2f> poly;
                    for (const Vec2& p : r.polygon) poly.emplace_back(static_cast<float>(p.x() - box.min.x()), static_cast<float>(p.y() - box.min.y()));
                    const cv::Point2f seed = insidePoint(poly);
                    if (ink.at<uchar>(static_cast<int>(seed.y), static_cast<int>(seed.x))) continue;  // on a line: a sliver
                    ++checked;
                    cv::Mat flooded = ink.clone();
                    const int area = cv::floodFill(flooded, cv::Point(static_cast<int>(seed.x), static_cast<int>(seed.y)), cv::Scalar(128));
                    // The region reaches the lines' centres; the flood stops at their edges.
                    double rim = 0;
                    for (const Stroke& s : f.drawing.strokes()) rim = std::max(rim, 0.5 * s.meanWidth());
                    double perimeter = 0;
                    for (size_t i = 0; i < r.polygon.size(); ++i) perimeter += (r.polygon[(i + 1) % r.polygon.size()] - r.polygon[i]).norm();
                    const double expected = r.area - (rim + 1) * perimeter;
                    if (area > 0.7 * expected && area < 1.05 * r.area) ++agree;
                }
            }
        }
        qInfo("%d frames with fill data, %d with regions, %d filled regions, %d large ones flood-checked, %d agree", frames, traced, filled, checked, agree);
        QVERIFY(frames >= 100);
        QVERIFY(traced >= 0.9 * frames);  // the rest hold only degenerate autoclose data (ball.pli: four gap closers between two points)
        QVERIFY(filled >= frames);
        QCOMPARE(inverted, 1);
        QVERIFY(checked >= 50);
        QVERIFY2(agree >= 0.9 * checked, qPrintable(QString("%1 of %2").arg(agree).arg(checked)));
    }

    // Holes that are no closed stroke (OpenToonz's sub-regions, addRegion in tcomputeregions.cpp): in
    // medium_brush1.pli, written by OpenToonz, the filled brush mark has unfilled areas whose outlines
    // run along two strokes each, and in buttonhole.pli the button's hole runs along a stroke that
    // crosses itself. The old rule (a hole is a closed stroke) missed both, and painted them over.
    // Across the stock levels every hole is the outline of another traced region, direct sub-regions
    // only (otlogo.pli nests three deep: a hole's own holes are not the outer region's).
    void holesMadeOfSeveralStrokes()
    {
        auto strokesAlong = [](const PliFrame& f, const std::vector<Vec2>& outline) {
            std::set<int> along;  // the strokes whose vertices the outline passes through
            for (const Vec2& p : outline)
                for (const Stroke& s : f.drawing.strokes())
                    for (const Vec2& q : s.points)
                        if ((p - q).norm() < 1e-9) along.insert(s.id);
            return along.size();
        };
        auto oneClosedStroke = [](const PliFrame& f, const std::vector<Vec2>& outline) {
            for (const Stroke& s : f.drawing.strokes())
                if (s.closed && std::vector<Vec2>(s.points.begin(), s.points.end()) == outline) return true;
            return false;
        };
        auto deepest = [](const std::vector<Vec2>& poly) {
            std::vector<cv::Point2f> v;
            for (const Vec2& p : poly) v.emplace_back(static_cast<float>(p.x()), static_cast<float>(p.y()));
            const cv::Point2f c = insidePoint(v);
            return Vec2(c.x, c.y);
        };
        for (const auto& [name, holesOfTwo, strokes] : {std::tuple<const char*, size_t, size_t>{"medium_brush1.pli", 2, 2}, {"buttonhole.pli", 1, 1}}) {
            const PliLevel l = level(name);
            const PliFrame& f = l.frames.at(0);
            const std::vector<PliRegion> regions = fillRegions(f);
            const PliRegion& mark = regions.front();
            QCOMPARE(mark.style, 1u);
            size_t found = 0;
            for (const std::vector<Vec2>& hole : mark.holes) {
                const auto sub = std::find_if(regions.begin(), regions.end(), [&](const PliRegion& r) { return r.polygon == hole; });
                QVERIFY(sub != regions.end());
                if (sub->style != 0 || oneClosedStroke(f, hole) || strokesAlong(f, hole) != strokes) continue;
                QVERIFY(insidePolygon(mark.polygon, deepest(hole)));  // without the hole, painted over
                ++found;
            }
            QVERIFY2(found == holesOfTwo, name);
        }

        int holes = 0, ofSeveral = 0;
        for (const std::string& path : stockLevels()) {
            const PliLevel lv = readPli(readFile(path));
            for (const PliFrame& fr : lv.frames) {
                const std::vector<PliRegion> rs = fillRegions(fr);
                for (const PliRegion& r : rs)
                    for (const std::vector<Vec2>& h : r.holes) {
                        ++holes;
                        QVERIFY(std::any_of(rs.begin(), rs.end(), [&](const PliRegion& x) { return x.polygon == h; }));
                        // Direct sub-regions only: no hole lies inside another of the same region.
                        for (const std::vector<Vec2>& g : r.holes)
                            if (&g != &h && h.size() >= 3 && insidePolygon(g, h.front()) && !insidePolygon(h, g.front()))
                                QVERIFY2(!insidePolygon(g, deepest(h)), qPrintable(QString::fromStdString(path)));
                        ofSeveral += !oneClosedStroke(fr, h) && strokesAlong(fr, h) >= 2;
                    }
            }
        }
        qInfo("stock levels: %d holes, %d of them along several strokes", holes, ofSeveral);
        QVERIFY(ofSeveral > 0);
    }

    void fillsSurviveReencodingFromTheGraph()
    {
        // A frame written from its graph (one quadratic per polyline segment) keeps its fill data,
        // its w moved onto the new quadratics vertex for vertex: the same regions, styles and shapes.
        int levels = 0, regionsCompared = 0;
        for (const std::string& path : stockLevels()) {
            const PliLevel a = readPli(readFile(path));
            PliLevel m = a;
            bool any = false;
            for (PliFrame& f : m.frames) {
                f.modified = true;
                any = any || !f.fills.empty();
            }
            if (!any) continue;
            ++levels;
            const PliLevel b = readPli(writePli(m));
            QCOMPARE(b.frames.size(), a.frames.size());
            for (size_t k = 0; k < a.frames.size(); ++k) {
                QCOMPARE(b.frames[k].fills.size(), a.frames[k].fills.size());
                const std::vector<PliRegion> ra = fillRegions(a.frames[k]), rb = fillRegions(b.frames[k]);
                QCOMPARE(rb.size(), ra.size());
                for (const PliRegion& r : ra) {
                    const PliRegion& c = counterpart(r, rb, centroid(r.polygon));
                    QVERIFY2(std::abs(c.area - r.area) <= 1e-3 * r.area + 0.05,
                             qPrintable(QString("%1 frame %2: %3 vs %4").arg(QString::fromStdString(path)).arg(k).arg(c.area).arg(r.area)));
                    QVERIFY((centroid(c.polygon) - centroid(r.polygon)).norm() < 0.01);
                    ++regionsCompared;
                }
            }
        }
        QVERIFY(levels >= 30);
        QVERIFY(regionsCompared >= 300);
        // A frame given a new drawing drops the old strokes' fills.
        PliLevel m = level("ant.pli");
        m.frames[0].replaceDrawing(m.frames[1].drawing);
        QVERIFY(m.frames[0].fills.empty());
        QVERIFY(readPli(writePli(m)).frames[0].fills.empty());
    }

    void similarityMotionCarriesFillsExactly()
    {
        // Key B is key A moved by a similarity S (scale 1.1, 6°, a shift). BetweenIT's spiral motion
        // reproduces S_t exactly, so the inbetween at t = 1/2 is S_½(A): its carried fills must trace
        // A's regions mapped by S_½ — areas × 1.1, centroids at S_½(centroid), styles in order.
        const PliLevel l = level("ant.pli");
        const PliFrame& A = l.frames[0];
        const std::complex<double> z = std::polar(1.1, 6 * M_PI / 180), T(15, -10);
        const Vec2 pivot(960, 540);  // the camera centre: S(p) = pivot + z (p − pivot) + T
        auto S = [&](const Vec2& p, double t) {
            const std::complex<double> zt = std::pow(z, t), c = T / (1.0 - z);  // fixed point of the motion (about pivot)
            const std::complex<double> q(p.x() - pivot.x(), p.y() - pivot.y());
            const std::complex<double> r = c + zt * (q - c);
            return Vec2(pivot.x() + r.real(), pivot.y() + r.imag());
        };
        PliFrame B = A;
        B.number = 2;
        Eigen::Affine2d motion = Eigen::Translation2d(pivot + Vec2(T.real(), T.imag())) * Eigen::Rotation2Dd(std::arg(z)) *
                                 Eigen::Scaling(std::abs(z)) * Eigen::Translation2d(-pivot);
        transformGraph(B.drawing, motion, false);
        QVERIFY((B.drawing.stroke(0).points[3] - S(A.drawing.stroke(0).points[3], 1)).norm() < 1e-9);
        InbetweenSession session(A.drawing, B.drawing);
        QCOMPARE(session.matching().pairs.size(), static_cast<size_t>(A.drawing.strokeCount()));
        for (const StrokeMatch& m : session.matching().pairs) QVERIFY2(m.a == m.b && !m.reversed, qPrintable(QString("%1 → %2 %3").arg(m.a).arg(m.b).arg(m.reversed)));
        std::vector<StrokeOrigin> origins;
        const StrokeGraph mid = session.frame(0.5, &origins);
        QCOMPARE(origins.size(), static_cast<size_t>(mid.strokeCount()));
        // The inbetween is S_½(A) (to the resampling of its strokes).
        for (int i = 0; i < mid.strokeCount(); ++i) {
            const Stroke& s = mid.stroke(i);
            const Stroke& a = A.drawing.stroke(A.drawing.findStroke(s.id));
            QVERIFY2((s.points.front() - S(a.points.front(), 0.5)).norm() < 1e-6,
                     qPrintable(QString("stroke %1: %2 px").arg(s.id).arg((s.points.front() - S(a.points.front(), 0.5)).norm())));
        }
        for (const bool fromA : {true, false}) {
            const std::vector<StrokeDescent> descent = descentFrom(origins, fromA);
            const FillTransfer t = transferFills(fromA ? A : B, mid, descent);
            QVERIFY2(t.problem.empty(), t.problem.c_str());
            QCOMPARE(t.fills.size(), A.fills.size());
            QVERIFY2(t.largestGap < 0.5, qPrintable(QString::number(t.largestGap)));
            // Written and read back, the inbetween's regions are A's, moved.
            const std::vector<PliRegion> ra = fillRegions(A), rm = regionsWritten(l, mid, t.fills);
            QCOMPARE(rm.size(), ra.size());
            int compared = 0;
            for (const PliRegion& r : ra) {
                if (r.area < 50) continue;  // slivers at crossings: their shape is the crossing's
                const PliRegion& c = counterpart(r, rm, S(centroid(r.polygon), 0.5));
                QVERIFY2(std::abs(c.area / r.area - 1.1) < 0.03, qPrintable(QString("area ratio %1").arg(c.area / r.area)));
                QVERIFY2((centroid(c.polygon) - S(centroid(r.polygon), 0.5)).norm() < 1.0, qPrintable(QString("%1 px").arg((centroid(c.polygon) - S(centroid(r.polygon), 0.5)).norm())));
                ++compared;
            }
            QVERIFY(compared >= 5);
        }
    }

    void keysDrawnFromCopiesMatchStrokeForStroke()
    {
        // ant.pli frames 1 and 3 were drawn from one another: stroke i is stroke i. matchInOrder takes
        // every such pair; the inbetween then carries the fills from either key.
        const PliLevel l = level("ant.pli");
        const PliFrame &A = l.frames[0], &B = l.frames[2];
        InbetweenSession session(A.drawing, B.drawing);
        QCOMPARE(session.matchInOrder(), A.drawing.strokeCount());
        for (const StrokeMatch& m : session.matching().pairs) QCOMPARE(m.a, m.b);
        std::vector<StrokeOrigin> origins;
        const StrokeGraph mid = session.frame(0.5, &origins);
        for (const bool fromA : {true, false}) {
            StrokeGraph drawing = mid;
            keepContacts(fromA ? A : B, drawing, descentFrom(origins, fromA));
            const FillTransfer t = transferFills(fromA ? A : B, drawing, descentFrom(origins, fromA));
            QVERIFY2(t.problem.empty(), t.problem.c_str());
        }
        // Stroke order that says nothing (key B's strokes in reverse order) is ignored: the automatic
        // matching stays, and finds each stroke's partner.
        std::vector<Stroke> reversed(B.drawing.strokes().rbegin(), B.drawing.strokes().rend());
        const StrokeGraph shuffled = graphFromStrokes(reversed, B.drawing.canvasWidth, B.drawing.canvasHeight, 1e-6, true);
        InbetweenSession other(A.drawing, shuffled);
        const int n = A.drawing.strokeCount();
        QCOMPARE(other.matchInOrder(), 0);  // 11 index pairs are "similar" by E, but far apart: ignored
        int right = 0;
        for (const StrokeMatch& m : other.matching().pairs) right += A.drawing.stroke(m.a).id == shuffled.stroke(m.b).id;
        QVERIFY2(right >= n - 3, qPrintable(QString("%1 of %2").arg(right).arg(n)));
    }

    void theKeysOwnStrokesMapExactly()
    {
        // Onto the key's own strokes every branch keeps its point (vertex for vertex, no search).
        const PliLevel l = level("ant.pli");
        const PliFrame& A = l.frames[0];
        const FillTransfer t = transferFills(A, A.drawing);
        QVERIFY(t.problem.empty());
        QCOMPARE(t.fills.size(), A.fills.size());
        for (size_t i = 0; i < A.fills.size(); ++i) {
            QCOMPARE(t.fills[i].intersection, A.fills[i].intersection);
            QCOMPARE(t.fills[i].style, A.fills[i].style);
            if (A.fills[i].stroke < 0) {
                QCOMPARE(t.fills[i], A.fills[i]);
                continue;
            }
            // The key stroke at w and the written polyline at w' = vertex parameter / segments.
            const int g = static_cast<int>(std::find(A.loadIndex.begin(), A.loadIndex.end(), A.fills[i].stroke) - A.loadIndex.begin());
            QCOMPARE(t.fills[i].stroke, static_cast<long>(g));
            const Stroke& s = A.drawing.stroke(g);
            const std::vector<double>& ws = A.vertexW[g];
            const double w = A.fills[i].w;
            size_t j = std::upper_bound(ws.begin(), ws.end(), w) - ws.begin();
            j = std::clamp<size_t>(j, 1, ws.size() - 1) - 1;
            const double u = ws[j + 1] > ws[j] ? (w - ws[j]) / (ws[j + 1] - ws[j]) : 0;
            const Vec2 expected = (1 - u) * s.points[j] + u * s.points[j + 1];
            const double v = t.fills[i].w * (s.closed ? s.size() : s.size() - 1);
            const int k = std::min(static_cast<int>(v), s.size() - 2);
            const Vec2 got = (1 - (v - k)) * s.points[k] + (v - k) * s.points[k + 1];
            QVERIFY2((got - expected).norm() < 1e-9, qPrintable(QString("branch %1").arg(i)));
        }
    }

    void nearMissesAreClosedAgain()
    {
        // leaf.pli: its veins cross the outline just past their ends. The inbetween of frames 1 and 2
        // pulls some ends back off the outline (to the stroke graph they are free ends), so neither
        // key's fill data fits. keepContacts moves those ends (a few px, fading along the stroke) until
        // the key's crossings lie on the outline again; then the fills carry, and trace the key's areas.
        const PliLevel l = level("leaf.pli");
        const PliFrame &A = l.frames[0], &B = l.frames[1];
        // The position-blind matching makes that inbetween (the position-aware default keeps the veins on
        // the outline here: see test_cli's inbetweenAnOpenToonzLevel).
        MatchParams blind;
        blind.globalMotion = false;
        blind.coverSplits = false;
        const InbetweenSession session(A.drawing, B.drawing, blind);
        std::vector<StrokeOrigin> origins;
        const StrokeGraph mid = session.frame(0.5, &origins);
        const std::vector<StrokeDescent> descent = descentFrom(origins, true);
        const FillTransfer before = transferFills(A, mid, descent);
        QVERIFY2(before.problem.find("came apart") != std::string::npos, before.problem.c_str());
        StrokeGraph repaired = mid;
        const ContactRepair repair = keepContacts(A, repaired, descent);
        QVERIFY(repair.moved >= 1);
        QVERIFY2(repair.largestMove > 1 && repair.largestMove <= 8, qPrintable(QString::number(repair.largestMove)));
        // Only those strokes changed, each by at most the largest move; all else is the inbetween's.
        int changed = 0;
        for (int i = 0; i < mid.strokeCount(); ++i) {
            double most = 0;
            for (int k = 0; k < mid.stroke(i).size(); ++k) most = std::max(most, (repaired.stroke(i).points[k] - mid.stroke(i).points[k]).norm());
            changed += most > 0;
            QVERIFY(most <= repair.largestMove + 1e-9);
        }
        QVERIFY(changed >= 1 && changed <= repair.moved);
        QVERIFY(findProblems(repaired).empty());  // ends still on their nodes
        const FillTransfer after = transferFills(A, repaired, descent);
        QVERIFY2(after.problem.empty(), after.problem.c_str());
        const std::vector<PliRegion> ra = fillRegions(A), rm = regionsWritten(l, repaired, after.fills);
        double keyFilled = 0, midFilled = 0;
        for (const PliRegion& r : ra) keyFilled += r.style ? r.area : 0;
        for (const PliRegion& r : rm) midFilled += r.style ? r.area : 0;
        // Frame 2 is smaller: the inbetween's filled area lies between the keys'.
        double bFilled = 0;
        for (const PliRegion& r : fillRegions(B)) bFilled += r.style ? r.area : 0;
        QVERIFY2(midFilled < std::max(keyFilled, bFilled) * 1.02 && midFilled > std::min(keyFilled, bFilled) * 0.98,
                 qPrintable(QString("%1 between %2 and %3").arg(midFilled).arg(keyFilled).arg(bFilled)));
        // A real separation (a stroke 40 px away) is not "repaired".
        StrokeGraph apart = A.drawing;
        for (Vec2& p : apart.stroke(0).points) p += Vec2(40, 0);
        for (Node& n : {std::ref(apart.node(apart.stroke(0).from)), std::ref(apart.node(apart.stroke(0).to))}) n.pos += Vec2(40, 0);
        QCOMPARE(keepContacts(A, apart, sameStrokes(A.drawing)).moved, 0);
    }

    void aRedrawnLoopKeepsItsFillInside()
    {
        // bubb2.pli frame 2: the bubble is one open stroke whose ends lie 5 px apart, closed by OpenToonz's
        // autoclose. Redrawn with its start running on past its end (as the denoiser's window mean drew
        // it), both ends lie nearest the source's end: judged by its ends it ran backwards, its branches
        // were flipped, and the bubble's style landed on the outer side of the loop (a filled area of 0).
        const PliLevel l = level("bubb2.pli");
        const PliFrame& A = l.frames[1];
        const Stroke& bubble = A.drawing.stroke(0);
        QVERIFY((bubble.points.front() - bubble.points.back()).norm() > 3);  // the case: a loop left open
        StrokeGraph redrawn = A.drawing;
        Stroke& s = redrawn.stroke(0);
        const size_t n = bubble.points.size();
        s.points.insert(s.points.begin(), bubble.points[n - 3]);
        s.points.push_back(bubble.points[2]);
        s.width.insert(s.width.begin(), bubble.width[n - 3]);
        s.width.push_back(bubble.width[2]);
        redrawn.node(s.from).pos = s.points.front();
        redrawn.node(s.to).pos = s.points.back();
        double keyFilled = 0;
        for (const PliRegion& r : fillRegions(A)) keyFilled += r.style ? r.area : 0;
        QVERIFY(keyFilled > 1e5);
        const RedrawnFills carried = fillsForRedrawn(A, redrawn);
        QVERIFY2(carried.carried, carried.problem.c_str());
        double filled = 0;
        for (const PliRegion& r : regionsWritten(l, redrawn, carried.fills)) filled += r.style ? r.area : 0;
        QVERIFY2(std::abs(filled - keyFilled) < 0.02 * keyFilled, qPrintable(QString("%1 vs %2").arg(filled).arg(keyFilled)));
    }

    void refusesWhereStrokesNoLongerMeet()
    {
        const PliLevel l = level("ant.pli");
        const PliFrame& A = l.frames[0];
        // A stroke the fills use is gone.
        StrokeGraph fewer;
        fewer.canvasWidth = A.drawing.canvasWidth;
        fewer.canvasHeight = A.drawing.canvasHeight;
        std::vector<Stroke> kept(A.drawing.strokes().begin() + 1, A.drawing.strokes().end());
        fewer = graphFromStrokes(kept, A.drawing.canvasWidth, A.drawing.canvasHeight, 1e-6, true);
        FillTransfer t = transferFills(A, fewer);
        QVERIFY2(t.problem.find("has no counterpart") != std::string::npos, t.problem.c_str());
        QVERIFY(t.fills.empty());
        // A stroke moved 40 px away from the strokes it crossed.
        StrokeGraph moved = A.drawing;
        const int used = static_cast<int>(std::find(A.loadIndex.begin(), A.loadIndex.end(), 0) - A.loadIndex.begin());
        for (Vec2& p : moved.stroke(used).points) p += Vec2(40, 0);
        std::vector<StrokeDescent> descent = sameStrokes(A.drawing);
        t = transferFills(A, moved, descent);
        QVERIFY2(t.problem.find("came apart") != std::string::npos, t.problem.c_str());
        // A frame not read from a level has no w to carry.
        PliFrame bare;
        bare.drawing = A.drawing;
        bare.fills = A.fills;
        QVERIFY(transferFills(bare, A.drawing).problem.find("not read from a level") != std::string::npos);
    }
};

QTEST_GUILESS_MAIN(TestPliFills)
#include "test_pli_fills.moc"
