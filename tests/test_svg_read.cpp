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

#include <filesystem>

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

    void otherToolsConventions()
    {
        // Hand-written after each tool's documented export (the notes in the files say what each shows).
        const std::string dir = data + "/svg/tools/";
        const StrokeGraph ai = loadGraph(dir + "illustrator.svg");
        QCOMPARE(ai.strokeCount(), 4);  // the <switch> draws its second child; the symbol instance counts
        QCOMPARE(ai.stroke(0).color, std::string("#1d1d1b"));
        QCOMPARE(ai.stroke(0).width[0], 2.0);
        QVERIFY(ai.stroke(1).closed);  // the rect, class st1: red fill, black 0.5 stroke
        QCOMPARE(ai.stroke(1).color, std::string("#000000"));
        QCOMPARE(ai.stroke(1).width[0], 0.5);
        QCOMPARE(ai.stroke(1).properties.at("fill"), std::string("#e30613"));
        // The symbol's line (−5, 0)–(5, 0) in its viewBox, placed by matrix(2 0 0 2 50 80): 40–60 at y 80, width 8.
        QVERIFY(near(ai.stroke(2).points.front(), Vec2(40, 80)) && near(ai.stroke(2).points.back(), Vec2(60, 80)));
        QCOMPARE(ai.stroke(2).width[0], 8.0);
        QCOMPARE(ai.stroke(2).color, std::string("#0069b4"));
        QVERIFY(ai.stroke(0).properties.count("fill") == 0);  // fill:none

        const StrokeGraph ink = loadGraph(dir + "inkscape.svg");
        QCOMPARE(ink.strokeCount(), 3);  // the hidden layer's path is not drawn
        const double mm = 96 / 25.4;
        QVERIFY(near(ink.stroke(1).points.front(), Vec2(10, 30) * mm, 1e-9));  // the clone, 20 mm lower
        QCOMPARE(ink.stroke(1).width[0], ink.stroke(0).width[0]);
        QCOMPARE(ink.stroke(1).layer, std::string("Ink"));
        QCOMPARE(ink.stroke(2).color, std::string("#ff0000"));  // the kept <style>'s class rule
        QVERIFY(std::abs(ink.stroke(2).width[0] - 0.5 * mm) < 1e-9);

        const StrokeGraph af = loadGraph(dir + "affinity.svg");
        QCOMPARE(af.strokeCount(), 3);
        QVERIFY(near(af.stroke(0).points.front(), Vec2(20, 10)));  // matrix(1,0,0,1,-20,-30)
        QVERIFY(near(af.stroke(1).points[1], Vec2(40, 50)));       // the reused wave: (60, 60) − (20, 30) + (0, 20)
        QCOMPARE(af.stroke(1).color, std::string("#eb0000"));
        QCOMPARE(af.stroke(1).width[0], 3.0);

        const StrokeGraph fig = loadGraph(dir + "figma.svg");
        QCOMPARE(fig.strokeCount(), 2);
        QCOMPARE(fig.stroke(0).color, std::string("#0d99ff"));
        SvgReadOptions withFills;
        withFills.includeUnstroked = true;
        const StrokeGraph figFills = loadGraph(dir + "figma.svg", withFills);
        QCOMPARE(figFills.strokeCount(), 3);  // the clipPath's rect is still not drawn
        QCOMPARE(figFills.stroke(2).properties.at("fill"), std::string("#ff5c5c"));

        const StrokeGraph kr = loadGraph(dir + "krita.svg");
        QCOMPARE(kr.strokeCount(), 2);
        QVERIFY(near(kr.stroke(0).points.front(), Vec2(10 * 96 / 72.0, 20 * 96 / 72.0), 1e-9));
        QVERIFY(near(kr.stroke(1).points.back(), Vec2(50 * 96 / 72.0, 70 * 96 / 72.0), 1e-9));
    }

    void cssCascade()
    {
        const StrokeGraph g = loadGraph(data + "/svg/tools/cascade.svg");
        struct Expect { const char* colour; double width; };
        const Expect expect[] = {
            {"#000001", 1},  // type rule
            {"#0000aa", 2},  // class rules, both
            {"#00bb00", 2},  // id over class
            {"#cc0000", 3},  // two classes and a type over one class
            {"#dd0000", 1},  // child combinator
            {"#000001", 5},  // descendant combinator
            {"#000001", 1},  // "g.ink > line" does not reach a grandchild
            {"#ee0000", 1},  // attribute selector
            {"#ee0000", 1},  // grouped selector
            {"#00ff00", 1},  // !important over style=""
            {"#777777", 2},  // style="" over rules over presentation attributes
            {"#0a0a0a", 6},  // inherited from a group's class
            {"#000001", 1},  // visible inside a hidden group
            {"#000000", 1},  // the rect
        };
        QCOMPARE(g.strokeCount(), int(std::size(expect)));
        for (int i = 0; i < g.strokeCount(); ++i) {
            QVERIFY2(g.stroke(i).color == expect[i].colour, qPrintable(QString("stroke %1: %2").arg(i).arg(QString::fromStdString(g.stroke(i).color))));
            QVERIFY2(g.stroke(i).width[0] == expect[i].width, qPrintable(QString("stroke %1: width %2").arg(i).arg(g.stroke(i).width[0])));
        }
        QVERIFY(near(g.stroke(12).points.front(), Vec2(0, 14)));
        QCOMPARE(g.stroke(13).properties.at("fill"), std::string("#abcdef"));
    }

    void restyledIconsReadLikeTheirPlainVersions()
    {
        // Every Tabler icon of samples/, restyled as other tools write it: the root's paint moved into a
        // <style> (type, class and descendant selectors), the drawing into a <symbol> drawn by <use>.
        // It must read exactly like the plain file; moved by <use x y>, exactly moved.
        int icons = 0;
        for (const auto& e : std::filesystem::directory_iterator(std::string(TOONALGO_SAMPLES) + "/tabler")) {
            if (e.path().extension() != ".svg") continue;
            const std::string plain = readFile(e.path().string());
            const size_t open = plain.find('>', plain.find("<svg")) + 1, close = plain.rfind("</svg>");
            const std::string body = plain.substr(open, close - open);
            auto restyled = [&](const std::string& useXY) {
                return "<svg xmlns=\"http://www.w3.org/2000/svg\" xmlns:xlink=\"http://www.w3.org/1999/xlink\" width=\"24\" height=\"24\" viewBox=\"0 0 24 24\">\n"
                       "<style type=\"text/css\">\n  svg { color: #000000 }\n  .glyph path { fill: none; stroke-width: 2 }\n"
                       "  .ink, .unused { stroke: currentColor; stroke-linecap: round }\n  path:hover { stroke: #ff0000 }\n</style>\n"
                       "<defs><symbol id=\"glyph\" viewBox=\"0 0 24 24\"><g class=\"glyph\">" + body + "</g></symbol></defs>\n"
                       "<use xlink:href=\"#glyph\" class=\"ink\" " + useXY + " width=\"24\" height=\"24\"/>\n</svg>\n";
            };
            const StrokeGraph a = readSvg(plain), b = readSvg(restyled("x=\"0\" y=\"0\""));
            QVERIFY(a.strokeCount() > 0);
            QCOMPARE(test::graphDifference(b, a), std::string());
            const StrokeGraph moved = readSvg(restyled("x=\"3\" y=\"-2\""));
            QCOMPARE(moved.strokeCount(), a.strokeCount());
            for (int i = 0; i < a.strokeCount(); ++i)
                for (int k = 0; k < a.stroke(i).size(); ++k) QVERIFY(near(moved.stroke(i).points[k], a.stroke(i).points[k] + Vec2(3, -2), 1e-12));
            ++icons;
        }
        QCOMPARE(icons, 6);
    }

    void nestedViewportsAndSwitch()
    {
        // A nested <svg> at (10, 20) of 50 × 50 showing its viewBox 0 0 10 10: ×5; a <switch> whose first
        // child needs another language, second needs an extension, third holds.
        const std::string svg =
            "<svg xmlns='http://www.w3.org/2000/svg' width='100' height='100'>"
            "<svg x='10' y='20' width='50' height='50' viewBox='0 0 10 10'><line x1='0' y1='0' x2='10' y2='0' stroke='black'/></svg>"
            "<switch><line systemLanguage='fr' x1='0' y1='90' x2='1' y2='90' stroke='red'/>"
            "<line requiredExtensions='http://example.org/x' x1='0' y1='91' x2='1' y2='91' stroke='red'/>"
            "<line systemLanguage='en-GB, de' x1='0' y1='92' x2='1' y2='92' stroke='blue'/>"
            "<line x1='0' y1='93' x2='1' y2='93' stroke='green'/></switch></svg>";
        const StrokeGraph g = readSvg(svg);
        QCOMPARE(g.strokeCount(), 2);
        QVERIFY(near(g.stroke(0).points.back(), Vec2(60, 20)));
        QCOMPARE(g.stroke(0).width[0], 5.0);
        QCOMPARE(g.stroke(1).color, std::string("#0000ff"));
        // A <use> that refers to itself is an error, not a hang.
        QVERIFY_THROWS_EXCEPTION(Error, readSvg("<svg xmlns='http://www.w3.org/2000/svg' xmlns:xlink='http://www.w3.org/1999/xlink'>"
                                                "<g id='a'><use xlink:href='#a'/></g></svg>"));
    }

    void emptyResultsSayWhatWasSkipped()
    {
        SvgReadReport report;
        const StrokeGraph g = readSvg(readFile(data + "/svg/tools/nothing_drawn.svg"), {}, &report);
        QCOMPARE(g.strokeCount(), 0);
        const std::string w = report.emptyWarning();
        for (const char* part : {"1 <text>", "1 <image>", "1 filled shape without stroke", "1 <use> of a missing id", "1 hidden"})
            QVERIFY2(w.find(part) != std::string::npos, qPrintable(QString::fromStdString(w)));
        // The command line says so on stderr, in one line, and still succeeds.
        const auto r = test::run(TOONALGO_CLI, {"info", QString::fromStdString(data + "/svg/tools/nothing_drawn.svg")});
        QCOMPARE(r.exitCode, 0);
        QVERIFY2(r.err.startsWith("warning: ") && r.err.contains("no strokes read; skipped:") && r.err.count('\n') == 1, qPrintable(r.err));
        // A drawing with strokes says nothing.
        SvgReadReport fine;
        readSvg(readFile(std::string(TOONALGO_SAMPLES) + "/tabler/bike.svg"), {}, &fine);
        QCOMPARE(fine.emptyWarning(), std::string());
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
