// SVG from three producers read to the right geometry; every number below is computed by hand.
#include "test_support.h"

#include "toonalgo/core/arc_length.h"
#include "toonalgo/core/atomic_file.h"
#include "toonalgo/core/bounds.h"
#include "toonalgo/core/error.h"
#include "toonalgo/core/validate.h"
#include "toonalgo/io/graph_file.h"
#include "toonalgo/io/svg_read.h"

#include <QTest>

#include <cmath>

using namespace toonalgo;

namespace {

const std::string data = TOONALGO_TEST_DATA;

double distanceToPolyline(const Polyline& pts, bool closed, const Vec2& p)
{
    double best = std::numeric_limits<double>::infinity();
    const size_t n = pts.size(), segs = closed ? n : n - 1;
    for (size_t i = 0; i < segs; ++i) {
        const Vec2 a = pts[i], ab = pts[(i + 1) % n] - a;
        const double t = ab.squaredNorm() > 0 ? std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0) : 0.0;
        best = std::min(best, (p - (a + t * ab)).norm());
    }
    return best;
}

bool near(const Vec2& a, const Vec2& b, double eps = 1e-9) { return (a - b).norm() <= eps; }

}  // namespace

class TestSvgRead : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void handWrittenEdgeCases()
    {
        const StrokeGraph g = loadGraph(data + "/svg/edge_cases.svg");
        QCOMPARE(g.canvasWidth, 200.0);
        QCOMPARE(g.canvasHeight, 100.0);
        QCOMPARE(g.strokeCount(), 14);  // defs, stroke="none", display="none" and <foo:bar> skipped
        QVERIFY(findProblems(g).empty());

        const Stroke& abs = g.stroke(0);
        QVERIFY(abs.closed);
        QCOMPARE(abs.points, (Polyline{Vec2(10, 10), Vec2(50, 10), Vec2(60, 10), Vec2(60, 30)}));
        QCOMPARE(abs.width[0], 2.0);
        QCOMPARE(abs.color, std::string("#ff0000"));

        const Stroke& rel = g.stroke(1);
        QCOMPARE(rel.points, (Polyline{Vec2(10, 50), Vec2(20, 50), Vec2(25, 50), Vec2(25, 55), Vec2(20, 60)}));
        QCOMPARE(rel.color, std::string("#0000ff"));
        QCOMPARE(rel.width[0], 1.0);

        const Stroke& line = g.stroke(2);  // translate(100 0) scale(2), stroke-width 3
        QVERIFY(near(line.points[0], Vec2(100, 0)) && near(line.points[1], Vec2(120, 10)));
        QCOMPARE(line.width[0], 6.0);

        const Stroke& styled = g.stroke(3);  // style="" wins over the stroke attribute
        QCOMPARE(styled.color, std::string("#00ff00"));
        QCOMPARE(styled.width[0], 4.0);

        const Stroke& quad = g.stroke(4);  // Q then T (reflected control (30, −10))
        QCOMPARE(quad.points.front(), Vec2(0, 0));
        QCOMPARE(quad.points.back(), Vec2(40, 0));
        QVERIFY(distanceToPolyline(quad.points, false, Vec2(10, 5)) <= 0.1);
        QVERIFY(distanceToPolyline(quad.points, false, Vec2(30, -5)) <= 0.1);

        const Stroke& cubic = g.stroke(5);  // C then S (reflected control (120, 40))
        QCOMPARE(cubic.points.back(), Vec2(140, 50));
        QVERIFY(distanceToPolyline(cubic.points, false, Vec2(110, 57.5)) <= 0.1);
        QVERIFY(distanceToPolyline(cubic.points, false, Vec2(130, 42.5)) <= 0.1);

        const Stroke& arc = g.stroke(6);  // half circle about (170, 80), r 20, sweep 1: over the top (y = 60)
        double minY = 1e9;
        for (const Vec2& p : arc.points) {
            QVERIFY(std::abs((p - Vec2(170, 80)).norm() - 20) <= 1e-9);
            minY = std::min(minY, p.y());
        }
        QVERIFY(minY < 60.1);
        QVERIFY(distanceToPolyline(arc.points, false, Vec2(170, 60)) <= 0.1);
        QCOMPARE(arc.points.back(), Vec2(190, 80));

        const Stroke& circle = g.stroke(7);
        QVERIFY(circle.closed);
        for (const Vec2& p : circle.points) QVERIFY(std::abs((p - Vec2(30, 30)).norm() - 5) <= 1e-9);
        // An inscribed polygon: a little shorter than the circle, never longer.
        QVERIFY(strokeLength(circle) < 2 * M_PI * 5 && strokeLength(circle) > 2 * M_PI * 5 - 0.5);

        const Box2 rect = strokeBounds(g.stroke(8), false);
        QVERIFY(g.stroke(8).closed);
        QVERIFY(near(rect.min, Vec2(60, 60)) && near(rect.max, Vec2(80, 70)));
        QVERIFY(distanceToPolyline(g.stroke(8).points, true, Vec2(60 + 2 - 2 / std::sqrt(2.0), 60 + 2 - 2 / std::sqrt(2.0))) <= 0.1);

        const Box2 ellipse = strokeBounds(g.stroke(9), false);  // rotated 90° about its centre
        QVERIFY(near(ellipse.min, Vec2(95, 70), 0.1) && near(ellipse.max, Vec2(105, 90), 0.1));

        QCOMPARE(g.stroke(10).points, (Polyline{Vec2(1.5, 0.5), Vec2(-1, -20)}));  // "M1.5.5L-1-2e1"
        QCOMPARE(g.stroke(11).points, (Polyline{Vec2(0, 0), Vec2(10, 0)}));
        QCOMPARE(g.stroke(12).points, (Polyline{Vec2(20, 0), Vec2(30, 0), Vec2(40, 0)}));
        QVERIFY(g.stroke(13).closed);
        QCOMPARE(g.stroke(13).size(), 3);
        // Ends shared by several elements became shared nodes: (0,0) joins strokes 4, 11 and 13.
        QCOMPARE(g.stroke(4).from, g.stroke(11).from);
        QCOMPARE(g.node(g.stroke(4).from).valence(), 4);  // 4, 11 and both ends of the closed 13
    }

    void inkscapeSavedMillimetreDocument()
    {
        const StrokeGraph g = loadGraph(data + "/svg/inkscape_saved.svg");
        const double mm = 96.0 / 25.4;
        QVERIFY(std::abs(g.canvasWidth - 210 * mm) < 1e-9);
        QVERIFY(std::abs(g.canvasHeight - 297 * mm) < 1e-9);
        QCOMPARE(g.strokeCount(), 2);  // the fill-only path is not a line
        const Stroke& p = g.stroke(0);  // m 30,40 h 50 v 20 in a layer translated by (−10, −20)
        QCOMPARE(p.size(), 3);
        QVERIFY(near(p.points[0], Vec2(20, 20) * mm) && near(p.points[1], Vec2(70, 20) * mm) && near(p.points[2], Vec2(70, 40) * mm));
        QVERIFY(std::abs(p.width[0] - 0.5 * mm) < 1e-12);
        QCOMPARE(p.layer, std::string("Layer 1"));
        QCOMPARE(p.color, std::string("#000000"));
        const Stroke& e = g.stroke(1);
        QVERIFY(e.closed);
        QCOMPARE(e.color, std::string("#ff0000"));
        const Box2 b = strokeBounds(e, false);
        QVERIFY(near(b.min, Vec2(80, 90) * mm, 0.1) && near(b.max, Vec2(120, 110) * mm, 0.1));  // within the tolerance

        SvgReadOptions withFills;
        withFills.includeUnstroked = true;
        const StrokeGraph f = readSvg(readFile(data + "/svg/inkscape_saved.svg"), withFills);
        QCOMPARE(f.strokeCount(), 3);
        QCOMPARE(f.stroke(2).layer, std::string("Colors"));
    }

    void kritaPointUnits()
    {
        // 96 dpi (CSS): 1 pt = 4/3 px.
        const StrokeGraph css = loadGraph(data + "/svg/krita_points.svg");
        QVERIFY(std::abs(css.canvasWidth - 480) < 1e-9 && std::abs(css.canvasHeight - 240) < 1e-9);
        QVERIFY(near(css.stroke(0).points[0], Vec2(48, 24)) && near(css.stroke(0).points[1], Vec2(144, 72)));
        QVERIFY(std::abs(css.stroke(0).width[0] - 3.2) < 1e-12);
        // A 300 dpi Krita document: 1 pt = 300/72 px, so x = 36 pt is pixel 150.
        SvgReadOptions krita;
        krita.dpi = 300;
        const StrokeGraph k = readSvg(readFile(data + "/svg/krita_points.svg"), krita);
        QVERIFY(std::abs(k.canvasWidth - 1500) < 1e-9 && std::abs(k.canvasHeight - 750) < 1e-9);
        QVERIFY(near(k.stroke(0).points[0], Vec2(150, 75)) && near(k.stroke(0).points[1], Vec2(450, 225)));
        QVERIFY(std::abs(k.stroke(0).width[0] - 10) < 1e-12);
        QVERIFY(near(k.stroke(1).points[2], Vec2(900, 525)));
        QCOMPARE(k.stroke(1).color, std::string("#0000ff"));
    }

    void tablerIconsReadAsCenterlines()
    {
        // bike.svg: two wheels (open arcs back to their start), the frame and the head.
        const StrokeGraph g = loadGraph(std::string(TOONALGO_SAMPLES) + "/tabler/bike.svg");
        QCOMPARE(g.strokeCount(), 4);  // the invisible bounding box path (stroke="none") is skipped
        QCOMPARE(g.stroke(0).width[0], 2.0);
        const double wheel = strokeLength(g.stroke(0));
        QVERIFY(wheel < 2 * M_PI * 3 && wheel > 2 * M_PI * 3 - 0.3);
        QCOMPARE(g.stroke(2).points, (Polyline{Vec2(12, 19), Vec2(12, 15), Vec2(9, 12), Vec2(14, 8), Vec2(16, 11), Vec2(19, 11)}));
    }

    void flatteningHonoursTolerance()
    {
        const std::string svg = "<svg xmlns='http://www.w3.org/2000/svg' width='100' height='100'>"
                                "<circle cx='50' cy='50' r='40' stroke='black'/></svg>";
        for (double tol : {1.0, 0.1, 0.01}) {
            SvgReadOptions o;
            o.tolerance = tol;
            const Stroke s = readSvg(svg, o).stroke(0);
            // Largest gap between the polygon and the circle: the sagitta at the middle of an edge.
            const double half = M_PI / s.size();
            const double sagitta = 40 * (1 - std::cos(half));
            QVERIFY(sagitta <= tol);
            QVERIFY(sagitta > tol / 4);  // not wastefully fine either
        }
    }

    void brokenInputsFailWithOneLine()
    {
        auto message = [](const std::string& svg) -> QString {
            try {
                readSvg(svg);
            } catch (const Error& e) {
                return QString::fromUtf8(e.what());
            }
            return QString();
        };
        QVERIFY(message("<svg xmlns='http://www.w3.org/2000/svg'><path stroke='black' d='M0 0 L 5'/></svg>").startsWith("broken path data at character"));
        QVERIFY(message("<svg xmlns='http://www.w3.org/2000/svg'><path stroke='black' d='L0 0'/></svg>").contains("must start with M"));
        QVERIFY(message("<svg xmlns='http://www.w3.org/2000/svg'><path").startsWith("malformed SVG"));
        QVERIFY(message("<html/>").contains("not an SVG document"));
        QVERIFY(message("<svg xmlns='http://www.w3.org/2000/svg'><g transform='rotate(1 2)'><path stroke='black' d='M0 0 L1 1'/></g></svg>").contains("malformed transform"));
    }
};

QTEST_GUILESS_MAIN(TestSvgRead)
#include "test_svg_read.moc"
