// Nearest-point queries: exact agreement with brute force, on 10^5 strokes.
#include "test_support.h"

#include "toonalgo/core/build_nodes.h"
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
};

QTEST_GUILESS_MAIN(TestSpatialIndex)
#include "test_spatial_index.moc"
