// Nearest-point queries: exact agreement with brute force, on 10^5 strokes.
#include "test_support.h"

#include "toonalgo/core/build_nodes.h"
#include "toonalgo/core/point_grid.h"
#include "toonalgo/core/point_kdtree.h"
#include "toonalgo/core/spatial_index.h"

#include <QTest>

#include <random>

using namespace toonalgo;
using toonalgo::test::makeStroke;

namespace {

double bruteForce(const StrokeGraph& g, const Vec2& p)
{
    double best = std::numeric_limits<double>::infinity();
    for (const Stroke& s : g.strokes())
        for (int i = 0; i + 1 < s.size(); ++i) {
            const Vec2 a = s.points[i], ab = s.points[i + 1] - a;
            const double t = std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
            best = std::min(best, (p - (a + t * ab)).norm());
        }
    return best;
}

}  // namespace

class TestSpatialIndex : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void agreesWithBruteForceOnAHundredThousandStrokes()
    {
        std::mt19937 rng(42);
        std::uniform_real_distribution<double> pos(0, 4000), step(-6, 6);
        std::vector<Stroke> strokes;
        for (int i = 0; i < 100000; ++i) {
            Vec2 p(pos(rng), pos(rng));
            Polyline pts{p};
            for (int k = 0; k < 3; ++k) pts.push_back(pts.back() + Vec2(step(rng), step(rng)));
            strokes.push_back(makeStroke(pts));
        }
        const StrokeGraph g = graphFromStrokes(strokes, 4000, 4000, 1e-9);
        const StrokeIndex index(g);
        QCOMPARE(index.segmentCount(), 300000);
        std::uniform_real_distribution<double> query(-100, 4100);
        for (int q = 0; q < 300; ++q) {
            const Vec2 p(query(rng), query(rng));
            const NearestHit hit = index.nearest(p);
            QVERIFY(hit.stroke >= 0);
            QCOMPARE(hit.distance, bruteForce(g, p));
            QCOMPARE((hit.point - p).norm(), hit.distance);
        }
    }

    void withinReturnsEachStrokeOnceNearestFirst()
    {
        const StrokeGraph g = graphFromStrokes({makeStroke({Vec2(0, 0), Vec2(10, 0), Vec2(20, 0)}),
                                                makeStroke({Vec2(0, 5), Vec2(20, 5)}), makeStroke({Vec2(0, 50), Vec2(20, 50)})},
                                               100, 100, 1e-6);
        const StrokeIndex index(g);
        const auto hits = index.within(Vec2(10, 1), 6);
        QCOMPARE(hits.size(), size_t(2));
        QCOMPARE(hits[0].stroke, 0);
        QCOMPARE(hits[0].distance, 1.0);
        QCOMPARE(hits[1].stroke, 1);
        QCOMPARE(hits[1].distance, 4.0);
        QCOMPARE(index.nearest(Vec2(10, 40), 5).stroke, -1);  // nothing within 5 px
        QCOMPARE(index.nearest(Vec2(10, 40)).stroke, 2);
    }

    // The grid's radius queries give exactly the k-d tree's answers (same points, same squared distances),
    // for dense points on lines, duplicates, a far outlier, queries outside the points' box and radii
    // from below a cell to the whole set; and nothing on an empty grid or a zero radius.
    void pointGridAnswersAsTheKdTree()
    {
        std::mt19937 rng(7);
        std::uniform_real_distribution<double> pos(0, 300), unit(0, 1), rad(0.2, 12);
        std::vector<Vec2> pts;
        for (int line = 0; line < 200; ++line) {
            const Vec2 a(pos(rng), pos(rng)), b(pos(rng), pos(rng));
            for (int k = 0; k < 100; ++k) pts.push_back(a + unit(rng) * (b - a));
        }
        for (int k = 0; k < 50; ++k) pts.emplace_back(10, 10);  // one spot many times
        pts.emplace_back(1e5, -3e4);
        const PointKdTree tree(pts);
        std::vector<std::pair<size_t, double>> a, b;
        size_t hits = 0;
        for (double cell : {0.5, 2.0, 7.0}) {
            const PointGrid grid(pts, cell);
            QCOMPARE(grid.size(), pts.size());
            for (int q = 0; q < 3000; ++q) {
                const Vec2 p(pos(rng) * 1.2 - 30, pos(rng) * 1.2 - 30);
                const double r = q % 500 == 0 ? 2e5 : rad(rng);
                tree.within(p, r, a);
                grid.within(p, r, b);
                std::sort(a.begin(), a.end());
                std::sort(b.begin(), b.end());
                QCOMPARE(b, a);
                hits += b.size();
            }
            grid.within(Vec2(10, 10), 0.0, b);
            QVERIFY(b.empty());
        }
        QVERIFY(hits > 100000);  // the queries did find points
        const PointGrid none({}, 1.0);
        none.within(Vec2(0, 0), 5, b);
        QVERIFY(b.empty());
        const PointGrid odd({Vec2(1, 1), Vec2(std::nan(""), 2), Vec2(2, 1)}, 1.0);  // no crash, no NaN answer
        odd.within(Vec2(1.5, 1), 2, b);
        QCOMPARE(b.size(), size_t(2));
        const PointGrid one(std::vector<Vec2>(3, Vec2(4, 4)), 1.0);
        one.within(Vec2(4.5, 4), 1, b);
        QCOMPARE(b.size(), size_t(3));
    }
};

QTEST_GUILESS_MAIN(TestSpatialIndex)
#include "test_spatial_index.moc"
