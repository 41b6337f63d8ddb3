// BetweenIT on hard keys (issue 14): position-aware matching (twins, duplicated groups, symmetric
// drawings), split-versus-whole coverage, and the wild-inbetween guard.
#include "test_support.h"

#include "../bench/inbetween_cases.h"
#include "toonalgo/core/build_nodes.h"
#include "toonalgo/core/transform.h"
#include "toonalgo/inbetween/coverage.h"
#include "toonalgo/inbetween/global_motion.h"
#include "toonalgo/inbetween/session.h"
#include "toonalgo/inbetween/stroke_guard.h"

#include <QTest>

#include <cmath>
#include <complex>
#include <map>
#include <random>

using namespace toonalgo;
using toonalgo::bench::line;
using toonalgo::bench::polyStroke;
using C = std::complex<double>;

namespace {

// Key B = key A rotated by `deg` about the canvas centre, scaled, shifted; strokes in `order` (B's stroke
// i is A's order[i]), every other one reversed (loops too). ids: A's i → B's 100 + position.
struct Keys {
    StrokeGraph a, b;
    C z, c;
    std::map<int, int> truth;  // id in A → id in B
};

Keys moved(const StrokeGraph& a, double deg, double scale, Vec2 shift, std::vector<int> order)
{
    Keys k;
    k.a = a;
    const Vec2 centre(a.canvasWidth / 2, a.canvasHeight / 2);
    const Eigen::Affine2d xf = Eigen::Translation2d(centre + shift) * Eigen::Rotation2Dd(deg * M_PI / 180) * Eigen::Scaling(scale) * Eigen::Translation2d(-centre);
    StrokeGraph m = a;
    transformGraph(m, xf);
    std::vector<Stroke> strokes;
    for (size_t i = 0; i < order.size(); ++i) {
        Stroke s = m.stroke(order[i]);
        s.id = static_cast<int>(100 + i);
        k.truth[a.stroke(order[i]).id] = s.id;
        if (i % 2) {
            std::reverse(s.points.begin(), s.points.end());
            std::reverse(s.width.begin(), s.width.end());
        }
        strokes.push_back(s);
    }
    k.b = graphFromStrokes(strokes, a.canvasWidth, a.canvasHeight, 1e-6 * a.canvasDiagonal(), true);
    k.z = std::polar(scale, deg * M_PI / 180);
    k.c = C(xf.translation().x(), xf.translation().y());
    return k;
}

std::vector<int> shuffled(int n, unsigned seed)
{
    std::vector<int> o(n);
    for (int i = 0; i < n; ++i) o[i] = i;
    std::mt19937 rng(seed);
    std::shuffle(o.begin(), o.end(), rng);
    return o;
}

Vec2 spiralAt(C z, C c, const Vec2& p, double t)
{
    const C F = c / (1.0 - z);
    const C q = F + std::polar(std::pow(std::abs(z), t), std::arg(z) * t) * (C(p.x(), p.y()) - F);
    return {q.real(), q.imag()};
}

// Largest distance (px) of a session's inbetween at t from the true similarity inbetween.
double worstError(const InbetweenSession& s, C z, C c, double t)
{
    const StrokeGraph f0 = s.frame(0), ft = s.frame(t);
    double worst = 0;
    for (const Stroke& s0 : f0.strokes()) {
        const int j = ft.findStroke(s0.id);
        if (j < 0 || ft.stroke(j).size() != s0.size()) return 1e9;
        for (int v = 0; v < s0.size(); ++v) worst = std::max(worst, (ft.stroke(j).points[v] - spiralAt(z, c, s0.points[v], t)).norm());
    }
    return worst;
}

// Every stroke of A matched to its true partner in B, and nothing left over.
void verifyTruePartners(const InbetweenSession& s, const Keys& k)
{
    const Matching m = s.matching();
    QVERIFY(m.unmatchedA.empty() && m.unmatchedB.empty());
    QCOMPARE(static_cast<int>(m.pairs.size()), k.a.strokeCount());
    for (const StrokeMatch& p : m.pairs) QCOMPARE(s.key(Key::B).stroke(p.b).id, k.truth.at(s.key(Key::A).stroke(p.a).id));
}

}  // namespace

class TestInbetweenMatching : public QObject {
    Q_OBJECT
private Q_SLOTS:
    // Two identical bars, swapped in B's order, under a big similarity: the right twin each.
    void twinsSwapped()
    {
        std::vector<Stroke> s{line(Vec2(150, 200), Vec2(350, 200)), line(Vec2(150, 230), Vec2(350, 230)), bench::arc(Vec2(256, 330), 60, 0.3, 2.5)};
        const StrokeGraph a = bench::finish(s);
        const Keys k = moved(a, 35, 1.25, Vec2(40, -25), {1, 0, 2});
        // Position-blind seeds pair the twins wrongly here (the reason for issue 14).
        MatchParams plain;
        plain.globalMotion = false;
        const InbetweenSession blind(k.a, k.b, plain);
        QVERIFY(worstError(blind, k.z, k.c, 0.5) > 1.0);
        const InbetweenSession session(k.a, k.b);
        verifyTruePartners(session, k);
        for (double t : {0.25, 0.5, 0.75}) QVERIFY2(worstError(session, k.z, k.c, t) <= 0.05, qPrintable(QString::number(worstError(session, k.z, k.c, t))));
    }

    // Three copies of one house (21 strokes, every stroke has two exact twins): one to one.
    void duplicatedGroup()
    {
        std::vector<Stroke> s;
        for (int i = 0; i < 3; ++i) {
            const std::vector<Stroke> h = bench::house(Vec2(80 + 130 * i, 330), 70);
            s.insert(s.end(), h.begin(), h.end());
        }
        const StrokeGraph a = bench::finish(s);
        const Keys k = moved(a, -28, 0.85, Vec2(-30, 35), shuffled(a.strokeCount(), 4));
        const GlobalMotion g = estimateGlobalMotion(k.a, k.b);
        QVERIFY(std::abs(g.z - k.z) < 1e-9 && std::abs(g.c - k.c) < 1e-6);  // the similarity itself
        QCOMPARE(g.share, 1.0);
        const InbetweenSession session(k.a, k.b);
        verifyTruePartners(session, k);
        QVERIFY(worstError(session, k.z, k.c, 0.5) <= 0.05);
    }

    // A flower of 4 identical petals (symmetric under quarter turns) and a stem, turned by 60°: the petals'
    // symmetry alone would say −30°; the stem and the ring's other strokes decide.
    void symmetricDrawingUnderRotation()
    {
        std::vector<Stroke> s;
        const Vec2 c(256, 256);
        for (int k = 0; k < 4; ++k) {
            const double ang = M_PI / 2 * k;
            const Vec2 tip = c + 100 * Vec2(std::cos(ang), std::sin(ang)), side = 25 * Vec2(-std::sin(ang), std::cos(ang));
            std::vector<Vec2> pts;
            for (int j = 0; j <= 16; ++j) pts.push_back(c + (tip - c) * (j / 16.0) + side * std::sin(M_PI * j / 16.0));
            s.push_back(polyStroke(pts));
        }
        s.push_back(line(Vec2(256, 380), Vec2(256, 480)));  // the stem
        const StrokeGraph a = bench::finish(s);
        const Keys k = moved(a, 60, 1.1, Vec2(10, 5), shuffled(a.strokeCount(), 9));
        const InbetweenSession session(k.a, k.b);
        verifyTruePartners(session, k);
        for (double t : {0.25, 0.5, 0.75}) QVERIFY(worstError(session, k.z, k.c, t) <= 0.05);
    }

    // A curve drawn as two strokes in A (meeting at a valence-2 node) and as one in B: many-to-one, B's
    // stroke split at the corresponding point, nothing unmatched, the similarity exact.
    void splitVersusWhole()
    {
        std::vector<Vec2> curve;
        for (int j = 0; j <= 24; ++j) curve.push_back(Vec2(120 + 10 * j, 250 + 60 * std::sin(j / 6.0)));
        const std::vector<Vec2> first(curve.begin(), curve.begin() + 9), second(curve.begin() + 8, curve.end());
        const StrokeGraph a = bench::finish({polyStroke(first), polyStroke(second), bench::circle(Vec2(256, 120), 30)});
        StrokeGraph whole = bench::finish({polyStroke(curve), bench::circle(Vec2(256, 120), 30)});
        const Keys k = moved(whole, 20, 1.15, Vec2(15, -10), {1, 0});
        InbetweenSession session(a, k.b);
        const Matching m = session.matching();
        QVERIFY(m.unmatchedA.empty());
        QVERIFY(m.unmatchedB.empty());
        QCOMPARE(static_cast<int>(m.pairs.size()), 3);
        QCOMPARE(session.key(Key::B).strokeCount(), 3);  // B's curve split in two
        for (double t : {0.25, 0.5, 0.75}) QVERIFY2(worstError(session, k.z, k.c, t) <= 0.05, qPrintable(QString::number(worstError(session, k.z, k.c, t))));
        // Without the split, a piece would be matched to the whole curve, the other left over.
        Matching direct = matchStrokes(a, k.b);
        QVERIFY(!direct.unmatchedA.empty() || !direct.unmatchedB.empty());
    }

    // A constructed bad pair: an open circle with a gap and one that overlaps itself. Intrinsic
    // interpolation closes the curve near t = 0.5 and the curve fit then blows it up; the guard replaces
    // the stroke and says why.
    void guardFallsBackOnBadPair()
    {
        const Vec2 c(256, 256);
        const double R = 60, gap = 0.6;
        std::vector<Vec2> pa, pb;
        for (int j = 0; j <= 40; ++j) {
            pa.push_back(c + R * Vec2(std::cos((2 * M_PI - gap) * j / 40), std::sin((2 * M_PI - gap) * j / 40)));
            pb.push_back(c + R * Vec2(std::cos((2 * M_PI + gap) * j / 40), std::sin((2 * M_PI + gap) * j / 40)));
        }
        const StrokeGraph a = bench::finish({polyStroke(pa)}), b = bench::finish({polyStroke(pb)});
        Matching m;
        m.pairs.push_back({0, 0, false, 0, strokeError(a.stroke(0), b.stroke(0), false)});
        InterpolationParams off;
        off.guard = false;
        const InbetweenModel wild(a, b, m, off), guarded(a, b, m);
        int fired = 0;
        for (double t : {0.4, 0.45, 0.55, 0.6}) {
            const StrokeGraph raw = wild.frame(t);
            double far = 0;
            for (const Vec2& p : raw.stroke(0).points) far = std::max(far, (p - c).norm());
            std::vector<GuardedStroke> list;
            const StrokeGraph safe = guarded.frame(t, nullptr, &list);
            double near = 0;
            for (const Vec2& p : safe.stroke(0).points) near = std::max(near, (p - c).norm());
            QVERIFY2(near < R + 25, qPrintable(QString::number(near)));  // never far from the keys
            if (far > 2 * R) {  // the raw inbetween went wild: the guard must have replaced it
                QCOMPARE(static_cast<int>(list.size()), 1);
                QVERIFY(!list[0].reason.empty());
                QCOMPARE(list[0].strokeA, a.stroke(0).id);
                ++fired;
            }
        }
        QVERIFY(fired >= 1);
        // A correct inbetween passes: a similarity (here the key itself, moved) is no failure.
        const StrokeGuard g(pa, pa, false);
        QVERIFY(g.check(pa, false).ok());
    }
};

QTEST_APPLESS_MAIN(TestInbetweenMatching)
#include "test_inbetween_matching.moc"
