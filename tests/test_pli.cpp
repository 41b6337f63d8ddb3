// OpenToonz .pli levels read as stroke graphs: every version in tests/data/opentoonz (5.5, 6.6, 71.0,
// 120.0), dots, loops, styles, several frames.
#include "test_support.h"

#include "toonalgo/core/arc_length.h"
#include "toonalgo/core/atomic_file.h"
#include "toonalgo/core/bounds.h"
#include "toonalgo/core/resample.h"
#include "toonalgo/core/error.h"
#include "toonalgo/core/validate.h"
#include "toonalgo/core/build_nodes.h"
#include "toonalgo/core/color.h"
#include "toonalgo/opentoonz/pli.h"
#include "toonalgo/opentoonz/pli_fills.h"
#include "toonalgo/opentoonz/pli_regions.h"
#include "toonalgo/opentoonz/pli_shape_fills.h"
#include "toonalgo/opentoonz/quadratic_fit.h"
#include "toonalgo/opentoonz/tnz.h"
#include "toonalgo/opentoonz/tpl.h"

#include <QJsonDocument>
#include <QJsonObject>
#include <QTest>

#include <cstring>
#include <filesystem>
#include <random>

using namespace toonalgo;

namespace {

// A stock level by file name, wherever it sits under tests/data/opentoonz/library.
std::string levelPath(const std::string& name)
{
    for (const auto& e : std::filesystem::recursive_directory_iterator(std::string(TOONALGO_TEST_DATA) + "/opentoonz/library"))
        if (e.path().filename() == name) return e.path().string();
    throw Error("no test level " + name);
}

PliLevel level(const char* name) { return readPli(readFile(levelPath(name))); }

// A level written byte by byte, in either byte order (the hand-built test levels).
struct HandLevel {
    bool be = false;
    std::string b;
    void u8(unsigned v) { b += static_cast<char>(v); }
    void p16(std::string& p, unsigned v) const
    {
        if (be) { p += static_cast<char>(v >> 8); p += static_cast<char>(v & 0xff); }
        else { p += static_cast<char>(v & 0xff); p += static_cast<char>(v >> 8); }
    }
    // A tag with a one-byte length (§2); returns its offset.
    size_t tag(unsigned type, const std::string& payload)
    {
        const size_t at = b.size();
        u8((1u << 6) | type);
        u8(static_cast<unsigned>(payload.size()));
        b += payload;
        return at;
    }
};

// A one-frame level of `g` with `fills`, its styles 1, 2, … in these colours.
PliLevel oneFrameLevel(const StrokeGraph& g, const std::vector<PliFillBranch>& fills, std::initializer_list<const char*> colors)
{
    PliLevel level;
    PliFrame f;
    f.number = 1;
    f.drawing = g;
    f.fills = fills;
    level.frames.push_back(f);
    for (const char* c : colors) {
        PliStyle st;
        st.id = static_cast<int>(level.styles.size()) + 1;
        st.color = *parseColor(c);
        st.hasColor = true;
        level.styles.push_back(st);
    }
    return level;
}

}  // namespace

class TestPli : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void readsEveryVersion_data()
    {
        QTest::addColumn<QString>("file");
        QTest::addColumn<int>("major");
        QTest::addColumn<int>("frames");
        QTest::addColumn<int>("strokes");  // THICK_QUADRATIC_CHAIN/LOOP tags counted in the file
        QTest::newRow("arrow 71.0") << "arrow.pli" << 71 << 1 << 1;
        QTest::newRow("circle 120.0") << "circle.pli" << 120 << 1 << 1;
        QTest::newRow("otlogo 120.0") << "otlogo.pli" << 120 << 1 << 14;
        QTest::newRow("branch 6.6") << "branch.pli" << 6 << 1 << 103;
        QTest::newRow("ink 5.5 (dots)") << "ink.pli" << 5 << 5 << 48;
        QTest::newRow("ant 5.5") << "ant.pli" << 5 << 7 << 105;
    }
    void readsEveryVersion()
    {
        QFETCH(QString, file);
        QFETCH(int, major);
        QFETCH(int, frames);
        QFETCH(int, strokes);
        const PliLevel l = level(file.toUtf8().constData());
        QCOMPARE(l.versionMajor, major);
        QCOMPARE(static_cast<int>(l.frames.size()), frames);
        int total = 0;
        for (const PliFrame& f : l.frames) {
            total += f.drawing.strokeCount();
            QVERIFY(findProblems(f.drawing).empty());
            QCOMPARE(f.drawing.canvasWidth, 1920.0);
            for (const Stroke& s : f.drawing.strokes()) {
                QVERIFY(s.size() >= 2);
                for (double w : s.width) QVERIFY(w >= 0 && std::isfinite(w));
            }
        }
        QCOMPARE(total, strokes);
        for (int k = 1; k < frames; ++k) QVERIFY(l.frames[k - 1].number < l.frames[k].number);  // sorted by frame id
    }

    void everyStockLevelMatchesTheIndependentCount()
    {
        // counts.json: frames and chain/loop tags per level, from make_counts.py (a separate scanner).
        const QJsonObject counts = QJsonDocument::fromJson(QByteArray::fromStdString(readFile(std::string(TOONALGO_TEST_DATA) + "/opentoonz/counts.json"))).object();
        QCOMPARE(counts.size(), 84);
        int frames = 0, strokes = 0;
        for (auto it = counts.begin(); it != counts.end(); ++it) {
            const std::string path = std::string(TOONALGO_TEST_DATA) + "/opentoonz/" + it.key().toStdString();
            const PliLevel l = readPli(readFile(path));
            int n = 0;
            for (const PliFrame& f : l.frames) {
                n += f.drawing.strokeCount();
                QVERIFY2(findProblems(f.drawing).empty(), qPrintable(it.key()));
            }
            QCOMPARE(static_cast<int>(l.frames.size()), it.value().toObject()["frames"].toInt());
            QCOMPARE(n, it.value().toObject()["strokes"].toInt());
            frames += n ? 1 : 0;
            strokes += n;
            // Round trip of every level: written, read back, same frames and strokes.
            const PliLevel back = readPli(writePli(l));
            QCOMPARE(back.frames.size(), l.frames.size());
            for (size_t f = 0; f < l.frames.size(); ++f) QCOMPARE(back.frames[f].drawing.strokeCount(), l.frames[f].drawing.strokeCount());
        }
        QCOMPARE(strokes, 6079);
    }

    void handBuiltBigEndianLevel()
    {
        // The minimal level of the notes (§7) — one style, one frame, one straight stroke — written by
        // hand in both byte orders. Both must read to the same stroke.
        auto build = [](bool be) {
            HandLevel h{be, {}};
            std::string& b = h.b;
            auto u8 = [&](unsigned v) { h.u8(v); };
            auto u16 = [&](unsigned v) { if (be) { u8(v >> 8); u8(v & 0xff); } else { u8(v & 0xff); u8(v >> 8); } };
            auto u32 = [&](unsigned long v) { for (int k = 0; k < 4; ++k) u8(static_cast<unsigned>((v >> (8 * (be ? 3 - k : k))) & 0xff)); };
            auto tag = [&](unsigned type, const std::string& payload) { return h.tag(type, payload); };
            auto p16 = [&](std::string& p, unsigned v) { h.p16(p, v); };
            b += be ? "MILP" : "PLIM";
            u8(71); u8(0);
            u16(0);             // empty creator
            u32(0);             // file length
            u16(1);             // one frame
            u8(2); u8(1); u8(15);  // autoclose 1.15
            std::string pages; p16(pages, 0); p16(pages, 0); pages += '\x06'; p16(pages, 6); pages += "colors";
            const size_t s0 = tag(20, pages);
            std::string st; p16(st, 1); p16(st, 0); st += '\x06'; p16(st, 7); st += "color_1";
            st += '\x02'; p16(st, 3); p16(st, 0);  // INT tag id 3 (integer part, fraction)
            for (int c : {0, 0, 0, 255}) { st += '\x01'; st += static_cast<char>(c); }
            const size_t s1 = tag(20, st);
            std::string grp; grp += '\x05'; p16(grp, static_cast<unsigned>(s0)); p16(grp, static_cast<unsigned>(s1));
            tag(14, grp);
            std::string ib; p16(ib, 1); ib += '\0';
            tag(22, ib);
            u8(2);  // SET_DATA_16, skipped by OpenToonz's loadInfo
            std::string prec; p16(prec, 128);
            const size_t o1 = tag(25, prec);
            std::string col; col += '\x01'; col += '\x03'; p16(col, 1);
            const size_t o2 = tag(17, col);
            // One quadratic from (0, 0) to (200, 0) stage units·128… in units: (0,0) → (1.5625, 0).
            std::string ch; ch += static_cast<char>(2);  // M = 2
            p16(ch, 0); p16(ch, 0); ch += static_cast<char>(255);
            p16(ch, 100); p16(ch, 0); ch += static_cast<char>(255);
            p16(ch, 100); p16(ch, 0); ch += static_cast<char>(255);
            const size_t o3 = tag(10, ch);
            // Fill data (§4): one intersection with two branches on stroke 0, at w = 0.25 (8 bytes: the
            // high word big-endian, the low word in the file's order) and w = 1 (one byte).
            std::string fd;
            auto p32 = [&](std::string& p, unsigned long v) { for (int k = 0; k < 4; ++k) p += static_cast<char>((v >> (8 * (be ? 3 - k : k))) & 0xff); };
            p32(fd, 2);
            uint64_t bits;
            const double quarter = 0.25;
            std::memcpy(&bits, &quarter, sizeof bits);
            for (int branch = 0; branch < 2; ++branch) {
                p16(fd, 0);                          // stroke 0
                p16(fd, branch == 0 ? 1 : 0x8001);   // +1 (getting out) / −1 (sign bit, magnitude 1)
                p16(fd, 1 - branch);                 // next branch
                p16(fd, 1);                          // fill style 1
                if (branch == 1) fd += static_cast<char>(0x81);
                else {
                    for (int k = 3; k >= 0; --k) fd += static_cast<char>((bits >> (32 + 8 * k)) & 0xff);
                    p32(fd, static_cast<unsigned long>(bits & 0xffffffffu));
                }
            }
            const size_t o4 = tag(21, fd);
            std::string img; p16(img, 1); img += '\0'; p16(img, static_cast<unsigned>(o1)); p16(img, static_cast<unsigned>(o2)); p16(img, static_cast<unsigned>(o3));
            p16(img, static_cast<unsigned>(o4));
            tag(16, img);
            u8(0);
            return b;
        };
        const PliLevel le = readPli(build(false)), be = readPli(build(true));
        QVERIFY(!le.bigEndian && be.bigEndian);
        QCOMPARE(be.frames.size(), size_t(1));
        QCOMPARE(be.styles.size(), size_t(1));
        QCOMPARE(be.styles[0].name, std::string("color_1"));
        QCOMPARE(be.styles[0].params, le.styles[0].params);  // re-encoded little-endian
        QCOMPARE(test::graphDifference(be.frames[0].drawing, le.frames[0].drawing), std::string());
        const Stroke& s = be.frames[0].drawing.stroke(0);
        // 200/128 = 1.5625 units to the right of the centre, 2.25 px per unit; thickness 2 → width 9 px.
        const double k = 1920 / (16 * 53.33333);  // px per stage unit (≈ 2.25)
        QVERIFY((s.points.back() - Vec2(960 + 1.5625 * k, 540)).norm() < 1e-9);
        QVERIFY(std::abs(s.width[0] - 2 * 2 * k) < 1e-9);
        QCOMPARE(s.color, std::string("#000000"));
        // The fill data reads alike in both byte orders, and a big-endian level (re-encoded from its
        // graph, as its frames cannot be copied) keeps it.
        QCOMPARE(be.frames[0].fills.size(), size_t(2));
        QVERIFY(be.frames[0].fills == le.frames[0].fills);
        QCOMPARE(be.frames[0].fills[0].w, 0.25);
        QCOMPARE(be.frames[0].fills[1].w, 1.0);
        QCOMPARE(be.frames[0].fills[1].intersection, -1L);
        const PliLevel again = readPli(writePli(be));
        QCOMPARE(again.frames[0].fills.size(), size_t(2));
        QCOMPARE(again.frames[0].fills[0].w, 0.25);  // one straight quadratic: w is the same on its polyline
    }

    void arrowStyleAndPlacement()
    {
        // arrow.pli: style 1 "color_1" solid black (notes §4), one stroke near the camera centre.
        const PliLevel l = level("arrow.pli");
        QCOMPARE(l.styles.size(), size_t(2));
        QCOMPARE(l.styles[0].id, 1);
        QCOMPARE(l.styles[0].name, std::string("color_1"));
        QCOMPARE(l.styles[0].tagId, 3);
        QVERIFY(l.styles[0].hasColor && l.styles[0].color.r == 0 && l.styles[0].color.a == 1);
        const Stroke& s = l.frames[0].drawing.stroke(0);
        QCOMPARE(s.color, std::string("#000000"));
        const Box2 b = strokeBounds(s, false);
        QVERIFY(b.max.x() > 700 && b.min.x() < 1220 && b.max.y() > 300 && b.min.y() < 780);  // within the camera
        QVERIFY(strokeLength(s) > 10);
    }

    void axesAreNotSwapped()
    {
        // The ant walks left to right: its drawing is wider than tall, legs below the body (y down).
        const PliLevel ant = level("ant.pli");
        const StrokeGraph& g = ant.frames[0].drawing;
        const Box2 b = graphBounds(g, false);
        QVERIFY2(b.size().x() > 1.2 * b.size().y(), qPrintable(QString("%1 x %2").arg(b.size().x()).arg(b.size().y())));
    }

    void oldThicknessEncoding()
    {
        // Before 5.7 a quadratic's middle thickness takes two bytes: a 16-bit sign-magnitude integer in
        // the file's byte order, times the header's ratio (pli_io.cpp, complement2), like the one-byte
        // ends. The raw bytes of pare.pli's first chain (frame 1, byte 66, header thickness 40) and of
        // ink.pli's first dot, and what they must decode to.
        const std::string pare = readFile(levelPath("pare.pli")), ink = readFile(levelPath("ink.pli"));
        QCOMPARE(static_cast<unsigned char>(pare[12]), static_cast<unsigned char>(40));  // header max thickness
        auto raw = [](const std::string& b, size_t at) { return static_cast<unsigned>(static_cast<unsigned char>(b[at])); };
        // Chain payload at 68: x y (2 + 2) t0, then per quad dx1 dy1 t1(2 bytes) dx2 dy2 t2.
        QCOMPARE(raw(pare, 72), 0x14u);                                // t0 = 20
        QCOMPARE(raw(pare, 77) | raw(pare, 78) << 8, 0x001eu);         // t1 = 30 (little-endian)
        QCOMPARE(raw(pare, 83), 0x28u);                                // t2 = 40
        QCOMPARE(raw(pare, 88) | raw(pare, 89) << 8, 0x0032u);         // t3 = 50
        QCOMPARE(raw(pare, 99) | raw(pare, 100) << 8, 0x0042u);        // t5 = 66
        const double ratio = 40 / 255.0;
        const PliLevel l = readPli(pare);
        QCOMPARE(l.frames[0].number, 1);
        const std::vector<PliControlPoint>& cp = l.frames[0].controlPoints[0];
        QCOMPARE(cp.size(), size_t(2 * 8 + 1));  // (93 − 2·2 − 1) / (4·2 + 3) = 8 quadratics
        const double expect[] = {20, 30, 40, 50};
        for (int i = 0; i < 4; ++i) QVERIFY2(std::abs(cp[i].thickness - expect[i] * ratio) < 1e-12, qPrintable(QString("cp %1: %2").arg(i).arg(cp[i].thickness)));
        QVERIFY(std::abs(cp[5].thickness - 66 * ratio) < 1e-12);
        // No stroke of pare.pli is pinched: every middle thickness within ±25 % of its neighbours' mean
        // (read as 8.8 fixed point they were 0.1 % of it: beads).
        for (const PliFrame& f : l.frames)
            for (const std::vector<PliControlPoint>& c : f.controlPoints)
                for (size_t i = 1; i + 1 < c.size(); i += 2) {
                    const double mean = 0.5 * (c[i - 1].thickness + c[i + 1].thickness);
                    QVERIFY2(std::abs(c[i].thickness - mean) <= 0.25 * mean, qPrintable(QString("cp %1: %2 for %3").arg(i).arg(c[i].thickness).arg(mean)));
                }
        // ink.pli: a dot whose three thicknesses are 0x82, 0x0082, 0x82.
        QCOMPARE(raw(ink, 126), 0x82u);
        QCOMPARE(raw(ink, 131) | raw(ink, 132) << 8, 0x0082u);
        QCOMPARE(raw(ink, 137), 0x82u);
        const PliLevel li = readPli(ink);
        for (const PliControlPoint& c : li.frames[0].controlPoints[0]) QVERIFY(std::abs(c.thickness - 130 * ratio) < 1e-12);
    }

    void oldThicknessInBothByteOrders()
    {
        // A 5.5 level by hand in both byte orders: one frame, one chain of two quadratics whose middle
        // thicknesses are 0x001e (30) and 0x8005 (sign bit: −5), in the file's byte order.
        auto build = [](bool be) {
            HandLevel h{be, {}};
            std::string& b = h.b;
            auto u8 = [&](unsigned v) { h.u8(v); };
            auto p16 = [&](std::string& p, unsigned v) { h.p16(p, v); };
            auto tag = [&](unsigned type, const std::string& payload) { return h.tag(type, payload); };
            b += be ? "MILP" : "PLIM";
            u8(5); u8(5);
            for (int k = 0; k < 4; ++k) u8(0);  // file length
            std::string count; p16(count, 1); b += count;  // one frame
            u8(51);                              // header max thickness
            u8(1); u8(15);                       // autoclose
            std::string ib; p16(ib, 1);
            tag(22, ib);
            std::string ch;
            p16(ch, 0); p16(ch, 0); ch += static_cast<char>(10);               // p0, t0 = 10
            p16(ch, 64); p16(ch, 0); p16(ch, 0x001e); p16(ch, 64); p16(ch, 0); ch += static_cast<char>(40);
            p16(ch, 64); p16(ch, 64); p16(ch, 0x8005); p16(ch, 64); p16(ch, 64); ch += static_cast<char>(20);
            const size_t o = tag(10, ch);
            std::string img; p16(img, 1); p16(img, static_cast<unsigned>(o));
            tag(16, img);
            u8(0);
            return b;
        };
        const PliLevel le = readPli(build(false)), be = readPli(build(true));
        QVERIFY(be.bigEndian && !le.bigEndian);
        const double ratio = 51 / 255.0;
        const double expect[] = {10, 30, 40, -5, 20};
        for (const PliLevel* l : {&le, &be}) {
            const std::vector<PliControlPoint>& cp = l->frames[0].controlPoints[0];
            QCOMPARE(cp.size(), size_t(5));
            for (int i = 0; i < 5; ++i) QVERIFY2(std::abs(cp[i].thickness - expect[i] * ratio) < 1e-12, qPrintable(QString("cp %1: %2").arg(i).arg(cp[i].thickness)));
            QVERIFY(std::abs(cp[4].x - 256 / 128.0) < 1e-12 && std::abs(cp[4].y - 128 / 128.0) < 1e-12);
        }
        QCOMPARE(test::graphDifference(be.frames[0].drawing, le.frames[0].drawing), std::string());
    }

    void everyStockLevelRoundTripsControlPointForControlPoint()
    {
        // Done means: every stock level re-saved (convert X.pli -o Y.pli is writePli of readPli) keeps its
        // frames, strokes, every control point within the format's quantisation (1/16384 stage unit;
        // old levels' points are exact) and every thickness within 1/255 of its stroke's largest, and
        // its fills. Both ways of writing a frame read from a level: as read (copied or transcoded tag
        // by tag), which is what convert does, and re-encoded from its strokes (a modified frame: chains
        // back from the vertices' w), measured.
        int levels = 0;
        size_t points = 0;
        double worstPoint = 0, worstThick = 0, worstPointRedone = 0, worstThickRedone = 0;
        QString worstName, worstNameRedone, worstPointName;
        for (const auto& e : std::filesystem::recursive_directory_iterator(std::string(TOONALGO_TEST_DATA) + "/opentoonz/library")) {
            if (e.path().extension() != ".pli") continue;
            ++levels;
            const QString name = QString::fromStdString(e.path().filename().string());
            const PliLevel a = readPli(readFile(e.path().string()));
            PliLevel modified = a;
            for (PliFrame& f : modified.frames) f.modified = true;
            for (int pass = 0; pass < 2; ++pass) {
                const PliLevel b = readPli(writePli(pass == 0 ? a : modified));
                QCOMPARE(b.frames.size(), a.frames.size());
                for (size_t f = 0; f < a.frames.size(); ++f) {
                    const PliFrame &fa = a.frames[f], &fb = b.frames[f];
                    QCOMPARE(fb.number, fa.number);
                    QCOMPARE(fb.suffix, fa.suffix);
                    QCOMPARE(fb.controlPoints.size(), fa.controlPoints.size());
                    QVERIFY2(fb.fills == fa.fills, qPrintable(name + " frame " + QString::number(fa.number) + ": fills"));
                    for (size_t i = 0; i < fa.controlPoints.size(); ++i) {
                        const auto &ca = fa.controlPoints[i], &cb = fb.controlPoints[i];
                        QVERIFY2(cb.size() == ca.size(), qPrintable(name + QString(": stroke %1: %2 → %3 control points").arg(i).arg(ca.size()).arg(cb.size())));
                        double maxT = 0;
                        for (const PliControlPoint& c : ca) maxT = std::max(maxT, c.thickness);
                        for (size_t k = 0; k < ca.size(); ++k) {
                            const double dp = std::hypot(ca[k].x - cb[k].x, ca[k].y - cb[k].y);
                            const double dt = std::abs(ca[k].thickness - cb[k].thickness) / std::max(maxT, 1e-12);
                            double& wp = pass == 0 ? worstPoint : worstPointRedone;
                            double& wt = pass == 0 ? worstThick : worstThickRedone;
                            if (dt > wt) (pass == 0 ? worstName : worstNameRedone) = name + QString(" frame %1 stroke %2 cp %3 of %4: %5 → %6").arg(fa.number).arg(i).arg(k).arg(ca.size()).arg(ca[k].thickness).arg(cb[k].thickness);
                            if (pass == 1 && dp > worstPointRedone) worstPointName = name + QString(" frame %1 stroke %2 cp %3 of %4").arg(fa.number).arg(i).arg(k).arg(ca.size());
                            wp = std::max(wp, dp);
                            wt = std::max(wt, dt);
                        }
                        points += ca.size();
                    }
                }
            }
        }
        qInfo("%d levels, %zu control points: as read %.3g units, thickness %.3g of the largest (%s); re-encoded %.3g units (%s), %.3g (%s)",
              levels, points / 2, worstPoint, worstThick, qPrintable(worstName), worstPointRedone, qPrintable(worstPointName), worstThickRedone,
              qPrintable(worstNameRedone));
        QCOMPARE(levels, 84);
        QVERIFY2(worstPoint <= 0.5 / 16384 + 1e-12, qPrintable(QString::number(worstPoint)));
        QVERIFY2(worstThick <= 1 / 255.0 + 1e-9, qPrintable(QString::number(worstThick)));
        // Re-encoded from the strokes, a quadratic flattened to one segment (straight, within 0.1 px)
        // has no vertex inside it: its middle control point cannot be recovered (the stroke's shape is;
        // readStrokesGetTheirChainsBack). Measured: 0.089 units (0.2 px along a straight quadratic),
        // thickness 0.5 of the largest on a 0.16-unit hairline. Reported, not asserted as exact.
        QVERIFY2(worstPointRedone < 0.1 && worstThickRedone <= 0.5 + 1e-9, qPrintable(QString::number(worstPointRedone)));
    }

    void closedFilledShapesBecomeFillRegions()
    {
        // Two squares drawn either way round and a line crossing a third: the first two get a region
        // each in their style, which OpenToonz's tracing (fillRegions) finds again after writing.
        auto square = [](double x, double y, bool clockwise) {
            Polyline p = {Vec2(x, y), Vec2(x + 100, y), Vec2(x + 100, y + 100), Vec2(x, y + 100)};
            if (!clockwise) std::reverse(p.begin() + 1, p.end());
            Stroke s = test::makeStroke(p, 3);
            s.closed = true;
            return s;
        };
        std::vector<Stroke> strokes = {square(100, 100, true), square(400, 100, false), square(700, 100, true),
                                       test::makeStroke({Vec2(650, 150), Vec2(850, 150)}, 2)};
        strokes[0].color = "#000000";
        strokes[1].color = "#000000";
        StrokeGraph g = graphFromStrokes(strokes, 1920, 1080, 1e-6);
        const std::vector<unsigned> styles = {2, 3, 2, 0};
        const ShapeFills made = closedShapeFills(g, styles);
        QCOMPARE(made.notFilled, std::vector<int>{2});  // crossed by the line
        QCOMPARE(made.fills.size(), size_t(4));
        const PliLevel back = readPli(writePli(oneFrameLevel(g, made.fills, {"#000000", "#ff0000", "#00ff00"})));
        const std::vector<PliRegion> regions = fillRegions(back.frames[0]);
        std::map<unsigned, double> areaByStyle;
        for (const PliRegion& r : regions) areaByStyle[r.style] += r.area;
        QVERIFY2(areaByStyle.size() == 2 && std::abs(areaByStyle[2] - 1e4) < 50 && std::abs(areaByStyle[3] - 1e4) < 50,
                 qPrintable(QString("%1 regions").arg(regions.size())));
    }

    void holesOfFilledShapesAreWrittenAsUnfilledLoops()
    {
        // OpenToonz finds a loaded frame's regions in its fill data only, so an unfilled loop inside a
        // filled one is written as a loop of its own, unfilled: read back, it is the outer region's
        // hole (a sub-region). An unfilled loop inside nothing filled gets nothing.
        auto square = [](double x, double y, double side) {
            Stroke s = test::makeStroke({Vec2(x, y), Vec2(x + side, y), Vec2(x + side, y + side), Vec2(x, y + side)}, 3);
            s.closed = true;
            return s;
        };
        StrokeGraph g = graphFromStrokes({square(100, 100, 200), square(175, 175, 50), square(600, 100, 80)}, 1920, 1080, 1e-6);
        const ShapeFills made = closedShapeFills(g, {2, 0, 0});
        QVERIFY(made.notFilled.empty());
        QCOMPARE(made.fills.size(), size_t(4));  // the filled square's loop and its hole's
        const std::vector<PliRegion> regions = fillRegions(readPli(writePli(oneFrameLevel(g, made.fills, {"#000000", "#ff0000"}))).frames[0]);
        QCOMPARE(regions.size(), size_t(2));
        QCOMPARE(regions[0].style, 2u);
        QVERIFY(std::abs(regions[0].area - 4e4) < 1);
        QCOMPARE(regions[0].holes.size(), size_t(1));
        QCOMPARE(regions[1].style, 0u);
        QVERIFY(std::abs(regions[1].area - 2500) < 1);
        QCOMPARE(regions[0].holes[0], regions[1].polygon);
    }

    void redrawnFramesKeepTheirFills()
    {
        // Every frame with fills of the stock levels, its strokes moved by a small smooth warp and
        // resampled (new vertices, as a denoised frame has): its fill regions are carried, and the areas
        // OpenToonz traces on it have the source's styles and nearly its areas.
        int frames = 0, carried = 0;
        double worstArea = 0;
        std::string firstProblem;
        for (const char* name : {"bubb2.pli", "ant.pli", "ball.pli", "bubb.pli"}) {
            const PliLevel l = level(name);
            for (const PliFrame& f : l.frames) {
                if (f.fills.empty()) continue;
                ++frames;
                StrokeGraph g = f.drawing;
                for (int i = 0; i < g.strokeCount(); ++i) {
                    Stroke& s = g.stroke(i);
                    const int id = s.id, from = s.from, to = s.to;
                    s = resampleSpacing(s, 2.0);
                    s.id = id;
                    s.from = from;
                    s.to = to;
                    for (Vec2& p : s.points) p += Vec2(0.8 * std::sin(p.y() / 90), 0.8 * std::cos(p.x() / 110));
                }
                PliFrame target = f;
                const RedrawnFills r = fillsForRedrawn(f, g);
                target.replaceDrawing(g);
                target.fills = r.fills;
                carried += r.carried;
                if (!r.carried) {
                    if (firstProblem.empty()) firstProblem = std::string(name) + " frame " + std::to_string(f.number) + ": " + r.problem;
                    continue;
                }
                PliLevel out = l;
                for (PliFrame& x : out.frames)
                    if (x.number == f.number && x.suffix == f.suffix) x = target;
                const PliLevel back = readPli(writePli(out));
                for (const PliFrame& x : back.frames) {
                    if (x.number != f.number || x.suffix != f.suffix) continue;
                    std::map<unsigned, double> before, after;
                    for (const PliRegion& reg : fillRegions(f)) before[reg.style] += reg.area;
                    for (const PliRegion& reg : fillRegions(x)) after[reg.style] += reg.area;
                    for (const auto& [style, area] : before)
                        if (style && area > 100) worstArea = std::max(worstArea, std::abs(after[style] - area) / area);
                }
            }
        }
        qInfo("%d filled frames redrawn, %d carried, worst area change %.3f; %s", frames, carried, worstArea, firstProblem.c_str());
        QVERIFY(frames >= 10);
        QVERIFY2(carried >= frames * 8 / 10, qPrintable(QString("%1 of %2").arg(carried).arg(frames)));
        QVERIFY2(worstArea < 0.1, qPrintable(QString::number(worstArea)));
    }

    void cameraMappingIsConfigurable()
    {
        PliReadOptions o;
        o.cameraWidth = 960;
        o.cameraHeight = 540;  // same 16-inch camera at half the pixels: everything halves about the centre
        const PliLevel full = level("otlogo.pli");
        const PliLevel half = readPli(readFile(levelPath("otlogo.pli")), o);
        const Vec2 a = full.frames[0].drawing.stroke(3).points[0], b = half.frames[0].drawing.stroke(3).points[0];
        QVERIFY(((a - Vec2(960, 540)) * 0.5 - (b - Vec2(480, 270))).norm() < 1e-9);
        QVERIFY(std::abs(full.frames[0].drawing.stroke(3).width[0] * 0.5 - half.frames[0].drawing.stroke(3).width[0]) < 1e-9);
    }

    void writeReadRoundTrip_data() { readsEveryVersion_data(); }
    void writeReadRoundTrip()
    {
        QFETCH(QString, file);
        const PliLevel a = level(file.toUtf8().constData());
        const PliLevel b = readPli(writePli(a));
        QCOMPARE(b.versionMajor, a.framesCopyable() && a.versionMajor >= 120 ? 120 : 71);
        QCOMPARE(b.frames.size(), a.frames.size());
        double worstPoint = 0, worstWidth = 0;
        for (size_t f = 0; f < a.frames.size(); ++f) {
            QCOMPARE(b.frames[f].number, a.frames[f].number);
            const StrokeGraph &ga = a.frames[f].drawing, &gb = b.frames[f].drawing;
            QCOMPARE(gb.strokeCount(), ga.strokeCount());
            QVERIFY(findProblems(gb).empty());
            for (int i = 0; i < ga.strokeCount(); ++i) {
                const Stroke &sa = ga.stroke(i), &sb = gb.stroke(i);
                QCOMPARE(sb.closed, sa.closed);
                if (!sa.color.empty()) QCOMPARE(sb.color, sa.color);
                QCOMPARE(sb.properties.at("pli_style"), sa.properties.at("pli_style"));
                QCOMPARE(sb.label.empty(), sa.label.empty());
                QCOMPARE(sb.size(), sa.size());  // one quadratic per segment: the vertices come back
                double maxW = 0;
                for (double w : sa.width) maxW = std::max(maxW, w);
                for (int k = 0; k < sa.size(); ++k) {
                    worstPoint = std::max(worstPoint, (sa.points[k] - sb.points[k]).norm());
                    worstWidth = std::max(worstWidth, std::abs(sa.width[k] - sb.width[k]) / std::max(1.0, maxW));
                }
            }
        }
        // Quantisation: 1/16384 stage unit (1.4e-4 px) per point, half a step of 1/255 of the widest.
        QVERIFY2(worstPoint < 2e-4, qPrintable(QString::number(worstPoint)));
        QVERIFY2(worstWidth < 0.01, qPrintable(QString::number(worstWidth)));
        // Writing again changes nothing: no drift.
        QCOMPARE(writePli(readPli(writePli(b))), writePli(b));
    }

    void unchangedFramesKeepEverything()
    {
        // Levels OpenToonz wrote (6.6 … 120): frames copied tag by tag — fill data (INTERSECTION_DATA),
        // outline options and all — and read back identically.
        for (const char* name : {"arrow.pli", "circle.pli", "otlogo.pli", "branch.pli"}) {
            const PliLevel a = level(name);
            QVERIFY(a.framesCopyable());
            const PliLevel b = readPli(writePli(a));
            for (int t : {10, 21, 23, 24, 26}) {
                const int before = a.tagCounts.count(t) ? a.tagCounts.at(t) : 0, after = b.tagCounts.count(t) ? b.tagCounts.at(t) : 0;
                QVERIFY2(before == after, qPrintable(QString("%1: tag %2: %3 → %4").arg(name).arg(t).arg(before).arg(after)));
            }
            for (size_t f = 0; f < a.frames.size(); ++f) {
                QCOMPARE(test::graphDifference(b.frames[f].drawing, a.frames[f].drawing), std::string());
                QVERIFY(b.frames[f].fills == a.frames[f].fills);
            }
        }
        // A modified frame is encoded from its graph instead; its fill data comes along, re-expressed on
        // the written polylines (test_pli_fills), and a new drawing (replaceDrawing) drops it.
        PliLevel m = level("otlogo.pli");
        QVERIFY(!m.frames[0].fills.empty());
        m.frames[0].modified = true;
        QCOMPARE(readPli(writePli(m)).frames[0].fills.size(), m.frames[0].fills.size());
        m.frames[0].replaceDrawing(m.frames[0].drawing);
        QCOMPARE(readPli(writePli(m)).tagCounts.count(21), size_t(0));
        // Old levels (5.5) cannot be copied: their frame layout differs from 71.0 (see the next test).
        QVERIFY(!level("ant.pli").framesCopyable());
    }

    void newStrokesAreFittedWithinTolerance()
    {
        // Strokes that were never quadratics (the vertices of a resampled, moved drawing) are fitted
        // with thick quadratics within 0.25 px both ways: every vertex near the chain, every point of
        // the chain near the polyline, thickness too, ends exact — with far fewer control points.
        const PliLevel l = level("ant.pli");
        StrokeGraph moved = l.frames[0].drawing;
        for (int i = 0; i < moved.strokeCount(); ++i) {
            Stroke& s = moved.stroke(i);
            s = resampleCount(s, 4 * s.size());  // vertices off the original curves' samples
            for (Vec2& p : s.points) p += Vec2(3 * std::sin(p.y() / 40), 2 * std::cos(p.x() / 50));
        }
        int segmentsIn = 0, quadraticsOut = 0;
        double worst = 0, worstThick = 0;
        for (const Stroke& s : moved.strokes()) {
            std::vector<double> half;
            for (double w : s.width) half.push_back(0.5 * w);
            const ThickQuadraticChain c = fitThickQuadratics(s.points, half, s.closed, 0.25);
            QVERIFY((c.points.front() - s.points.front()).norm() < 1e-12);
            if (!s.closed) QVERIFY((c.points.back() - s.points.back()).norm() < 1e-12);
            segmentsIn += s.closed ? s.size() : s.size() - 1;
            quadraticsOut += c.quadratics();
            // The chain, finely sampled, against the polyline; the vertices against the chain.
            Polyline curve;
            std::vector<double> thick;
            for (int q = 0; q < c.quadratics(); ++q)
                for (int k = 0; k <= 64; ++k) {  // fine enough that the samples' chords do not sag by 1e-3 px
                    const double t = k / 64.0, a = (1 - t) * (1 - t), b = 2 * t * (1 - t), e = t * t;
                    curve.push_back(a * c.points[2 * q] + b * c.points[2 * q + 1] + e * c.points[2 * q + 2]);
                    thick.push_back(a * c.thickness[2 * q] + b * c.thickness[2 * q + 1] + e * c.thickness[2 * q + 2]);
                }
            Stroke poly = s, fine;
            fine.points = curve;
            fine.closed = false;
            if (s.closed) poly.points.push_back(poly.points.front());
            poly.closed = false;
            for (const Vec2& p : curve) worst = std::max(worst, test::distanceToPolyline(p, poly.points));
            for (const Vec2& p : s.points) worst = std::max(worst, test::distanceToPolyline(p, curve));
            for (int k = 0; k < s.size(); ++k) {
                const double g = c.vertexParameter[k];
                const int q = std::min(static_cast<int>(g), c.quadratics() - 1);
                const double t = g - q, a = (1 - t) * (1 - t), b = 2 * t * (1 - t), e = t * t;
                worstThick = std::max(worstThick, std::abs(a * c.thickness[2 * q] + b * c.thickness[2 * q + 1] + e * c.thickness[2 * q + 2] - half[k]));
            }
        }
        QVERIFY2(worst <= 0.25 + 1e-6, qPrintable(QString::number(worst)));
        QVERIFY2(worstThick <= 0.25 + 1e-6, qPrintable(QString::number(worstThick)));
        QVERIFY2(quadraticsOut * 4 < segmentsIn, qPrintable(QString("%1 quadratics for %2 segments").arg(quadraticsOut).arg(segmentsIn)));
        // Tolerance 0: one quadratic per segment, the polyline exactly.
        const Stroke& s0 = moved.stroke(0);
        const ThickQuadraticChain exact = fitThickQuadratics(s0.points, s0.width, s0.closed, 0);
        QCOMPARE(exact.quadratics(), s0.closed ? s0.size() : s0.size() - 1);
        for (int k = 0; k < s0.size(); ++k) QCOMPARE(exact.points[2 * k], s0.points[k]);
        // Written and read back, the frame keeps its shape within the tolerance and the flattening.
        PliLevel out = l;
        out.frames.resize(1);
        out.frames[0].replaceDrawing(moved);
        const PliLevel back = readPli(writePli(out));
        for (int i = 0; i < moved.strokeCount(); ++i) {
            Polyline poly = moved.stroke(i).points;
            if (moved.stroke(i).closed) poly.push_back(poly.front());
            // + 0.0125 px: the control points on OpenToonz's 1/128-unit grid (newStrokesLieOnOpenToonzRegionGrid)
            for (const Vec2& p : back.frames[0].drawing.stroke(i).points) QVERIFY(test::distanceToPolyline(p, poly) < 0.25 + 0.1 + 0.0125);
        }
    }

    void newStrokesLieOnOpenToonzRegionGrid()
    {
        // OpenToonz truncates a stroke's control points to 1/128 stage unit when it computes the
        // regions of a frame without fill data on load (tcomputeregions.cpp roundStroke): new strokes
        // of such a frame are written on that grid so that they do not move, as OpenToonz's own
        // drawings lie on it. (Frames with fill data load as written, at 1/16384.)
        const PliLevel l = level("ant.pli");
        StrokeGraph moved = l.frames[0].drawing;
        for (int i = 0; i < moved.strokeCount(); ++i)
            for (Vec2& p : moved.stroke(i).points) p += Vec2(0.3 * std::sin(p.y() / 40), 0.2 * std::cos(p.x() / 50));
        PliLevel out = l;
        out.frames.resize(1);
        out.frames[0].replaceDrawing(moved);
        const PliLevel back = readPli(writePli(out));
        auto onGrid = [](const PliControlPoint& p) {
            return std::abs(p.x * 128 - std::round(p.x * 128)) < 1e-9 && std::abs(p.y * 128 - std::round(p.y * 128)) < 1e-9;
        };
        auto near = [](const PliControlPoint& a, const PliControlPoint& b) { return std::hypot(a.x - b.x, a.y - b.y) < 1.0 / 128; };
        int points = 0, offGrid = 0;
        for (const auto& chain : back.frames[0].controlPoints)
            for (size_t k = 0; k < chain.size(); ++k) {
                // A middle point on an end is moved off it on read, as OpenToonz does (chainsAreReadAsOpenToonzReadsThem).
                if (k % 2 == 1 && (near(chain[k], chain[k - 1]) || near(chain[k], chain[k + 1]))) continue;
                ++points;
                offGrid += !onGrid(chain[k]);
            }
        QVERIFY2(points > 150, qPrintable(QString::number(points)));
        QCOMPARE(offGrid, 0);
        // The level drawn in OpenToonz: every point on the grid.
        int sourcePoints = 0, sourceOff = 0;
        for (const PliFrame& f : l.frames)
            for (const auto& chain : f.controlPoints)
                for (const PliControlPoint& p : chain) {
                    ++sourcePoints;
                    sourceOff += !onGrid(p);
                }
        QVERIFY(sourcePoints > 1000);
        QCOMPARE(sourceOff, 0);
    }

    void framesWithoutFillDataAreReadOnTheRegionGrid()
    {
        // OpenToonz computes the regions of a frame without fill data on load and first truncates the
        // control points of its strokes to 1/128 unit (tcomputeregions.cpp roundStroke). Five stock
        // vector-brush levels have points off that grid; ToonAlgo read them as the file has them, up
        // to 0.0078 unit away from what OpenToonz shows. thickening.pli's first control point as
        // OpenToonz loads it (ot_load_pli --points): (−252.9921875, 0.3203125); the file: (−252.997253, 0.327515).
        const std::string lib = std::string(TOONALGO_TEST_DATA) + "/opentoonz/library/vector_brushes/";
        int offGrid = 0, points = 0;
        for (const char* name : {"greek_frieze.pli", "toonz_vector_brushes/branch.pli", "toonz_vector_brushes/simple_trail.pli",
                                 "toonz_vector_brushes/simple_wave.pli", "toonz_vector_brushes/thickening.pli"})
            for (const PliFrame& f : readPli(readFile(lib + name)).frames) {
                QVERIFY(f.fills.empty());
                for (const auto& chain : f.controlPoints)
                    for (const PliControlPoint& p : chain) {
                        ++points;
                        offGrid += p.x * 128 != std::trunc(p.x * 128) || p.y * 128 != std::trunc(p.y * 128);
                    }
            }
        QCOMPARE(points, 41 + 473 + 137 + 85 + 5);
        QCOMPARE(offGrid, 3);  // branch.pli's one dot (3 control points), which OpenToonz leaves as it is
        const PliLevel thickening = readPli(readFile(lib + "toonz_vector_brushes/thickening.pli"));
        QCOMPARE(thickening.frames[0].controlPoints[0][0].x, -252.9921875);
        QCOMPARE(thickening.frames[0].controlPoints[0][0].y, 0.3203125);
        // The drawing is made from the same points: one of its stroke's ends is that point in px.
        const Stroke& drawn = thickening.frames[0].drawing.stroke(0);
        const double k = thickening.frames[0].pxPerUnit;
        const Vec2 expect = thickening.frames[0].pxCentre + k * Vec2(-252.9921875, -0.3203125);
        QVERIFY((drawn.points.front() - expect).norm() < 1e-9 || (drawn.points.back() - expect).norm() < 1e-9);
        // A frame with fill data is loaded as written (OpenToonz computes no regions for it).
        int kept = 0;
        for (const PliFrame& f : readPli(readFile(std::string(TOONALGO_TEST_DATA) + "/opentoonz/library/custom_styles/pansee.pli")).frames)
            for (const auto& chain : f.controlPoints)
                for (const PliControlPoint& p : chain) kept += p.x * 128 != std::trunc(p.x * 128);
        QVERIFY(kept > 0);
    }

    void slimRegionsAreDroppedAsOpenToonzDropsThem()
    {
        // OpenToonz keeps a traced region when the "quasi area" of a coarse outline (per edge its ends
        // and on-curve control points, or two samples when few) exceeds 0.1 unit² (tcomputeregions.cpp
        // isValidArea). The true area of the flattened outline against 0.25 px² kept a sliver of 0.4 px²
        // in pansee's frames 2 and 3 and lost one of stencil_flame's regions. The counts are OpenToonz's
        // own (ot_load_pli --points, scripts/opentoonz-check.sh; the old test gave 24, 28, 26 and 370).
        const std::string lib = std::string(TOONALGO_TEST_DATA) + "/opentoonz/library/";
        auto filled = [&](const std::string& name) {
            std::vector<int> counts;
            for (const PliFrame& f : readPli(readFile(lib + name)).frames) {
                int n = 0;
                for (const PliRegion& r : fillRegions(f)) n += r.style != 0;
                counts.push_back(n);
            }
            return counts;
        };
        QCOMPARE(filled("custom_styles/pansee.pli"), (std::vector<int>{24, 27, 25}));
        QCOMPARE(filled("vector_brushes/toonz_vector_brushes/stencil_flame.pli"), (std::vector<int>{371}));
    }

    void chainsAreReadAsOpenToonzReadsThem()
    {
        // OpenToonz's reader moves a quadratic's middle control point off an end it sits on, by 1/1000
        // of the chord (pli_io.cpp readThickQuadraticChainTag): P1 = P0 + 0.001 (P2 − P0) when P1 = P0,
        // P1 = P2 − 0.001 (P2 − P0) when P1 = P2. ToonAlgo reads it alike.
        auto build = [](int d1x, int d2x, unsigned chainTag = 10) {
            HandLevel h{false, {}};
            std::string& b = h.b;
            auto u8 = [&](unsigned v) { h.u8(v); };
            auto p16 = [&](std::string& p, unsigned v) { h.p16(p, v); };
            b += "PLIM";
            u8(71); u8(0);
            u8(0); u8(0);                      // empty creator
            for (int k = 0; k < 4; ++k) u8(0);  // file length
            u8(1); u8(0);                      // one frame
            u8(2); u8(1); u8(15);              // autoclose 1.15
            std::string st; p16(st, 1); p16(st, 0); st += '\x02'; p16(st, 3); p16(st, 0);
            for (int c : {0, 0, 0, 255}) { st += '\x01'; st += static_cast<char>(c); }
            const size_t s1 = h.tag(20, st);
            std::string grp; grp += '\x05'; p16(grp, static_cast<unsigned>(s1));
            h.tag(14, grp);
            std::string ib; p16(ib, 1); ib += '\0';
            h.tag(22, ib);
            u8(2);
            std::string prec; p16(prec, 128);
            const size_t o1 = h.tag(25, prec);
            std::string ch; ch += static_cast<char>(2);
            p16(ch, 0); p16(ch, 0); ch += static_cast<char>(255);
            p16(ch, static_cast<unsigned>(d1x)); p16(ch, 0); ch += static_cast<char>(255);
            p16(ch, static_cast<unsigned>(d2x)); p16(ch, 0); ch += static_cast<char>(255);
            const size_t o2 = h.tag(chainTag, ch);
            std::string img; p16(img, 1); img += '\0'; p16(img, static_cast<unsigned>(o1)); p16(img, static_cast<unsigned>(o2));
            h.tag(16, img);
            u8(0);
            return readPli(b);
        };
        // A chord of 100 units; the frame has no fill data, so the nudged point then goes onto the region
        // grid as OpenToonz's region computation puts it (truncated to 1/128 unit: 0.1 → 12/128).
        const PliLevel first = build(0, 12800), last = build(12800, 0), plain = build(40, 60);
        auto onGrid = [](double x) { return std::trunc(x * 128) / 128; };
        QCOMPARE(first.frames[0].controlPoints[0].size(), size_t(3));
        QCOMPARE(first.frames[0].controlPoints[0][1].x, onGrid(0.001 * 100));
        QCOMPARE(first.frames[0].controlPoints[0][2].x, 100.0);
        QCOMPARE(last.frames[0].controlPoints[0][1].x, onGrid(0.999 * 100));
        QCOMPARE(last.frames[0].controlPoints[0][2].x, 100.0);
        QCOMPARE(plain.frames[0].controlPoints[0][1].x, 40 / 128.0);
        // A loop's ends meet at their midpoint, thickness too (TStroke::setSelfLoop on load).
        const PliLevel loop = build(40, 60, 23);
        QCOMPARE(loop.frames[0].controlPoints[0].front().x, 50 / 128.0);
        QCOMPARE(loop.frames[0].controlPoints[0].back().x, 50 / 128.0);
        // Every loop of the stock levels, as OpenToonz loads it: first control point = last (before, 109
        // loops of 6 levels — custom_styles/big_, domino, foot, pansee, scho, stai — were up to 0.09
        // unit apart).
        int loops = 0, apart = 0;
        for (const auto& e : std::filesystem::recursive_directory_iterator(std::string(TOONALGO_TEST_DATA) + "/opentoonz/library")) {
            if (e.path().extension() != ".pli") continue;
            const PliLevel l = readPli(readFile(e.path().string()));
            for (const PliFrame& f : l.frames)
                for (size_t i = 0; i < f.controlPoints.size(); ++i) {
                    if (!f.drawing.stroke(static_cast<int>(i)).closed) continue;
                    ++loops;
                    const PliControlPoint &a = f.controlPoints[i].front(), &b = f.controlPoints[i].back();
                    apart += a.x != b.x || a.y != b.y || a.thickness != b.thickness;
                }
        }
        QVERIFY2(loops > 100, qPrintable(QString::number(loops)));
        QCOMPARE(apart, 0);
    }

    void readStrokesGetTheirChainsBack()
    {
        // A frame read from a level and written from its graph (big-endian levels; frames marked
        // modified) gets back the very chains it was flattened from: every stock frame reads back to
        // the same polylines within the format's quantisation, its fill data unchanged.
        double worst = 0;
        int frames = 0;
        for (const auto& e : std::filesystem::recursive_directory_iterator(std::string(TOONALGO_TEST_DATA) + "/opentoonz/library")) {
            if (e.path().extension() != ".pli") continue;
            PliLevel a = readPli(readFile(e.path().string()));
            for (PliFrame& f : a.frames) f.modified = true;
            const PliLevel b = readPli(writePli(a));
            for (size_t k = 0; k < a.frames.size(); ++k) {
                const StrokeGraph &ga = a.frames[k].drawing, &gb = b.frames[k].drawing;
                QCOMPARE(gb.strokeCount(), ga.strokeCount());
                QVERIFY(b.frames[k].fills == a.frames[k].fills);
                QVERIFY(b.frames[k].quadratics == a.frames[k].quadratics);
                for (int i = 0; i < ga.strokeCount(); ++i) {
                    QCOMPARE(gb.stroke(i).size(), ga.stroke(i).size());
                    for (int v = 0; v < ga.stroke(i).size(); ++v) worst = std::max(worst, (gb.stroke(i).points[v] - ga.stroke(i).points[v]).norm());
                }
                ++frames;
            }
        }
        QVERIFY(frames >= 200);
        QVERIFY2(worst < 2e-4, qPrintable(QString::number(worst)));
    }

    void everyStyleComesBackAsItWas()
    {
        // Styles of every version and kind — solid colours, centreline strokes (tag 2), textures and
        // vector brushes (120, 1135, 1138) — are written back with their parameters as read, on their
        // pages, so OpenToonz rebuilds the same palette (before: old levels' styles became plain colours).
        int styles = 0, notSolid = 0;
        for (const auto& e : std::filesystem::recursive_directory_iterator(std::string(TOONALGO_TEST_DATA) + "/opentoonz/library")) {
            if (e.path().extension() != ".pli") continue;
            const PliLevel a = readPli(readFile(e.path().string()));
            const PliLevel b = readPli(writePli(a));
            QCOMPARE(b.styles.size(), a.styles.size());
            if (!a.pageNames.empty()) QVERIFY(b.pageNames == a.pageNames);
            for (size_t i = 0; i < a.styles.size(); ++i) {
                const PliStyle &x = a.styles[i], &y = b.styles[i];
                QVERIFY2(y.id == x.id && y.params == x.params && y.tagId == x.tagId && y.name == x.name,
                         qPrintable(QString("%1 style %2").arg(e.path().filename().c_str()).arg(x.id)));
                QCOMPARE(y.page, x.page);
                ++styles;
                notSolid += x.tagId != 3;
            }
        }
        QVERIFY(styles >= 400);
        QVERIFY(notSolid >= 70);
    }

    void oldLevelsKeepTheirFillsWhenTranscoded()
    {
        // Every stock level of 5.5 or 6.4 (little-endian, not copyable): unchanged frames are rewritten
        // tag by tag in 71.0's layout. Their fill regions come back branch for branch, outline options
        // and groups stay, the control points are exact (the flattened strokes are the same points)
        // and the widths within the 1/255 thickness step.
        int levels = 0, withFills = 0;
        size_t branches = 0;
        for (const auto& e : std::filesystem::recursive_directory_iterator(std::string(TOONALGO_TEST_DATA) + "/opentoonz/library")) {
            if (e.path().extension() != ".pli") continue;
            const PliLevel a = readPli(readFile(e.path().string()));
            if (!a.framesTranscodable()) continue;
            ++levels;
            const PliLevel b = readPli(writePli(a));
            const QString name = QString::fromStdString(e.path().filename().string());
            QCOMPARE(b.versionMajor, 71);
            QVERIFY(b.framesCopyable());
            for (int t : {10, 14, 17, 21, 23, 24}) {
                // COLOR and GROUP tags: the palette group and our colours are counted too, so at least.
                const int before = a.tagCounts.count(t) ? a.tagCounts.at(t) : 0, after = b.tagCounts.count(t) ? b.tagCounts.at(t) : 0;
                QVERIFY2(t == 14 || t == 17 ? after >= before : after == before, qPrintable(QString("%1: tag %2: %3 → %4").arg(name).arg(t).arg(before).arg(after)));
            }
            bool fills = false;
            QCOMPARE(b.frames.size(), a.frames.size());
            for (size_t f = 0; f < a.frames.size(); ++f) {
                const PliFrame &fa = a.frames[f], &fb = b.frames[f];
                QCOMPARE(fb.number, fa.number);
                QVERIFY2(fb.fills == fa.fills, qPrintable(name + " frame " + QString::number(fa.number)));
                fills = fills || !fa.fills.empty();
                // The source decodes to a plausible region graph: parameters in [0, 1], branches pointing
                // inside the list, strokes of the frame — or negative indices, OpenToonz's autoclose
                // (gap-closing) virtual strokes.
                for (const PliFillBranch& br : fa.fills) {
                    QVERIFY2(br.w >= 0 && br.w <= 1 && br.stroke < fa.drawing.strokeCount() && br.next < fa.fills.size() && br.intersection != 0,
                             qPrintable(name + QString(": branch stroke %1 w %2 next %3").arg(br.stroke).arg(br.w).arg(br.next)));
                }
                branches += fa.fills.size();
                const StrokeGraph &ga = fa.drawing, &gb = fb.drawing;
                QCOMPARE(gb.strokeCount(), ga.strokeCount());
                for (int i = 0; i < ga.strokeCount(); ++i) {
                    const Stroke &sa = ga.stroke(i), &sb = gb.stroke(i);
                    QVERIFY2(sb.points == sa.points, qPrintable(name + ": stroke points"));
                    QCOMPARE(sb.label, sa.label);
                    QCOMPARE(sb.properties.at("pli_style"), sa.properties.at("pli_style"));
                    double maxW = 0, worst = 0;
                    for (double w : sa.width) maxW = std::max(maxW, w);
                    for (int k = 0; k < sa.size(); ++k) worst = std::max(worst, std::abs(sb.width[k] - sa.width[k]));
                    QVERIFY2(worst <= maxW / 255.0 + 1e-9, qPrintable(name + QString(": width off by %1 of %2").arg(worst).arg(maxW)));
                }
            }
            withFills += fills;
            // The 71.0 file is then copied as it is: writing again changes nothing.
            QCOMPARE(writePli(readPli(writePli(b))), writePli(b));
        }
        qInfo("%d old levels transcoded, %d with fill regions (%zu branches) kept", levels, withFills, branches);
        QCOMPARE(levels, 52);
        QCOMPARE(withFills, 31);
    }

    void paletteRead()
    {
        const TplPalette p = readTpl(readFile(std::string(TOONALGO_TEST_DATA) + "/opentoonz/basics.tpl"));
        QVERIFY(p.styles.size() >= 13);
        QCOMPARE(p.styles[12].name, std::string("white"));
        QVERIFY(p.styles[12].hasColor());
        QCOMPARE(formatColor(p.styles[12].color()), std::string("#ffffff"));
        QCOMPARE(p.styles[9].name, std::string("brown"));
        QCOMPARE(formatColor(p.styles[9].color()), std::string("#722200"));
        QVERIFY(p.styles[9].globalName.rfind("-1464902312_19169-9", 0) == 0);
        QCOMPARE(p.pages.size(), size_t(1));
        QCOMPARE(p.pages[0].name, std::string("colors"));
        QCOMPARE(p.pages[0].indices.size(), p.styles.size());
        QCOMPARE(p.extra.size(), size_t(1));  // <shortcuts>, kept verbatim
    }

    void paletteRoundTrip_data()
    {
        QTest::addColumn<QString>("file");
        QTest::newRow("basics") << "basics.tpl";
        QTest::newRow("cleanup_legacy") << "cleanup_legacy.tpl";
        QTest::newRow("color_key (edit flags)") << "color_key.tpl";
    }
    void paletteRoundTrip()
    {
        QFETCH(QString, file);
        const TplPalette a = readTpl(readFile(std::string(TOONALGO_TEST_DATA) + "/opentoonz/" + file.toStdString()));
        const std::string text = writeTpl(a);
        const TplPalette b = readTpl(text);
        QCOMPARE(b.name, a.name);
        QCOMPARE(b.version, a.version);
        QCOMPARE(b.styles.size(), a.styles.size());
        for (size_t i = 0; i < a.styles.size(); ++i) {
            QCOMPARE(b.styles[i].name, a.styles[i].name);
            QCOMPARE(b.styles[i].globalName, a.styles[i].globalName);
            QCOMPARE(b.styles[i].flags, a.styles[i].flags);
            QCOMPARE(b.styles[i].tagId, a.styles[i].tagId);
            QCOMPARE(b.styles[i].params, a.styles[i].params);
        }
        QCOMPARE(b.pages.size(), a.pages.size());
        QCOMPARE(b.extra, a.extra);
        QCOMPARE(writeTpl(b), text);
    }

    void sceneCellsAndRewrite()
    {
        // Scenes OpenToonz 1.8 saved (tests/data/opentoonz/scenes/README.md).
        const std::string dir = std::string(TOONALGO_TEST_DATA) + "/opentoonz/scenes/";
        const std::string xml = readFile(dir + "ant_holds.tnz"), xml2 = readFile(dir + "two_columns.tnz");
        const TnzScene s = readTnz(xml);
        QCOMPARE(s.version, std::string("71.1"));
        QCOMPARE(s.frameCount, 6);
        QCOMPARE(s.levels.size(), size_t(1));
        QCOMPARE(s.levels[0].name, std::string("ant"));
        QCOMPARE(s.levels[0].path, std::string("$scenefolder/ant.pli"));
        const std::vector<TnzExposure> rows = s.exposure(1);
        const std::vector<TnzExposure> expect = {{1, 1}, {1, 1}, {1, 1}, {1, 4}, {1, 4}, {1, 4}};
        QCOMPARE(rows, expect);
        const TnzScene s2 = readTnz(xml2);
        QCOMPARE(s2.levels.size(), size_t(2));
        QCOMPARE(s2.level(2)->name, std::string("hook"));
        QCOMPARE(s2.exposure(1), (std::vector<TnzExposure>{{1, 1}, {1, 1}, {1, 1}, {1, 1}, {1, 7}, {1, 7}, {1, 7}, {1, 7}}));
        QCOMPARE(s2.exposure(2), (std::vector<TnzExposure>{{2, 1}, {2, 1}, {2, 5}, {2, 5}, {2, 5}, {2, 10}}));
        // Writing the same cells back gives OpenToonz's own file, byte for byte: the layout is its own.
        QVERIFY(rewriteTnz(xml, 1, rows, {}) == xml);
        QVERIFY(rewriteTnz(xml2, 1, s2.exposure(1), {}) == xml2);
        QVERIFY(rewriteTnz(xml2, 2, s2.exposure(2), {}) == xml2);
        QVERIFY(rewriteTnz(xml, 1, rows, {{1, "$scenefolder/ant.pli"}}) == xml);
        // A new timing: 1, 8, 9, 4, 4, 4, 5, 6 → runs "0 1 1", "1 2 8 +1", "3 3 4 hold", "6 2 5 +1".
        std::vector<TnzExposure> next = rows;
        next[1] = {1, 8};
        next[2] = {1, 9};
        next.push_back({1, 5});
        next.push_back({1, 6});
        const std::string out = rewriteTnz(xml, 1, next, {{1, "$scenefolder/other.pli"}});
        const TnzScene back = readTnz(out);
        QCOMPARE(back.exposure(1), next);
        QCOMPARE(back.columns[0].runs.size(), size_t(4));
        QCOMPARE(back.columns[0].runs[1].increment, 1);
        QCOMPARE(back.frameCount, 8);
        QCOMPARE(back.levels[0].path, std::string("$scenefolder/other.pli"));
        // Outside the cells, the path and the frame count, every byte is OpenToonz's.
        const size_t cellsAt = xml.find("<cells>"), cellsEnd = xml.find("</cells>") + 8;
        QCOMPARE(out.substr(out.find("</cells>") + 8), xml.substr(cellsEnd));
        const std::string head = xml.substr(0, cellsAt), outHead = out.substr(0, out.find("<cells>"));
        QCOMPARE(outHead.size(), head.size() + 2);  // "other" for "ant" in the path; framecount 6 → 8 keeps its length
        QVERIFY(out.find("<tnz framecount=\"8\" version=\"71.1\">") == 0);
        QVERIFY(out.find("            6 2 <level id='1'/>0005 1 \n") != std::string::npos);
        QVERIFY_THROWS_EXCEPTION(Error, readTnz("<tnz><xsheet><columns><levelColumn><cells><cell>zero</cell></cells></levelColumn></columns></xsheet></tnz>"));
        QVERIFY_THROWS_EXCEPTION(Error, rewriteTnz(xml, 2, rows, {}));  // no column 2
    }

    void letteredFrameIdsSurviveARewrite()
    {
        // OpenToonz gives a run's letter to its first row only and writes a lettered drawing as one cell
        // per row (TXshLevelColumn::loadData/saveData); "0004a" used to come back as 4 and be written "0004".
        const std::string dir = std::string(TOONALGO_TEST_DATA) + "/opentoonz/scenes/";
        const std::string xml = readFile(dir + "ant_holds.tnz");
        std::vector<TnzExposure> rows = readTnz(xml).exposure(1);
        rows[3] = rows[4] = rows[5] = {1, 4, "a"};
        rows.push_back({1, 5, "b"});
        rows.push_back({1, 5});
        rows.push_back({1, 6});
        const std::string out = rewriteTnz(xml, 1, rows, {});
        const TnzScene back = readTnz(out);
        QCOMPARE(back.exposure(1), rows);
        // Runs: 0 3 0001 hold; 3 1 0004a, 4 1 0004a, 5 1 0004a; 6 1 0005b; 7 2 0005 +1.
        QCOMPARE(back.columns[0].runs.size(), size_t(6));
        for (int k = 1; k <= 4; ++k) QCOMPARE(back.columns[0].runs[k].count, 1);
        QCOMPARE(back.columns[0].runs[4].suffix, std::string("b"));
        QCOMPARE(back.columns[0].runs[5].increment, 1);
        QVERIFY(out.find("            4 1 <level id='1'/>0004a 0 \n") != std::string::npos);
        QVERIFY(out.find("            7 2 <level id='1'/>0005 1 \n") != std::string::npos);
        // A lettered run longer than one row (not OpenToonz's, but readable): the letter on its first row.
        std::string longRun = xml;
        longRun.replace(longRun.find("3 3 <level id='1'/>0004 0"), 25, "3 3 <level id='1'/>0004c 0");
        const std::vector<TnzExposure> lr = readTnz(longRun).exposure(1);
        QVERIFY(lr[3] == (TnzExposure{1, 4, "c"}) && lr[4] == (TnzExposure{1, 4}) && lr[5] == (TnzExposure{1, 4}));
        // Letters TFilePath's frame-id pattern never accepts are refused; '&' is kept and escaped.
        std::string bad = longRun;
        bad.replace(bad.find("0004c"), 5, "0004_c");
        QVERIFY_THROWS_EXCEPTION(Error, readTnz(bad));
        std::vector<TnzExposure> amp = rows;
        amp[6].suffix = "&";
        const std::string withAmp = rewriteTnz(xml, 1, amp, {});
        QVERIFY(withAmp.find("0005&amp; 0 ") != std::string::npos);
        QCOMPARE(readTnz(withAmp).exposure(1)[6].suffix, std::string("&"));
    }

    void damagedLevelsNeverCrash()
    {
        // Truncated and byte-flipped levels (fixed seed): reading fails with an Error or gives a level
        // that writes, traces its fill regions and carries them onto itself without crashing.
        std::mt19937 rng(7);
        int damaged = 0, read = 0;
        for (const char* name : {"arrow.pli", "ant.pli", "otlogo.pli", "star.pli"}) {
            const std::string whole = readFile(levelPath(name));
            for (int trial = 0; trial < 120; ++trial) {
                std::string bytes = whole;
                if (trial % 3 == 0) bytes.resize(std::uniform_int_distribution<size_t>(0, whole.size() - 1)(rng));
                else
                    for (int k = 0; k < 1 + trial % 5; ++k)
                        bytes[std::uniform_int_distribution<size_t>(0, whole.size() - 1)(rng)] = static_cast<char>(rng() & 0xff);
                ++damaged;
                try {
                    const PliLevel l = readPli(bytes);
                    ++read;
                    for (const PliFrame& f : l.frames) {
                        (void)fillRegions(f);
                        (void)transferFills(f, f.drawing);
                    }
                    (void)readPli(writePli(l));
                } catch (const Error&) {
                    // a one-line error: fine
                }
            }
        }
        QCOMPARE(damaged, 480);
        QVERIFY(read > 0 && read < damaged);
    }

    void malformedFilesFailWithOneLine()
    {
        QVERIFY_THROWS_EXCEPTION(Error, readTpl("<palette><styles><style>\"|unterminated</style></styles></palette>"));
        QVERIFY_THROWS_EXCEPTION(Error, readTpl("<notapalette/>"));
        QVERIFY_THROWS_EXCEPTION(Error, readPli("PLIM"));
        QVERIFY_THROWS_EXCEPTION(Error, readPli("GIF89a......"));
        const std::string whole = readFile(levelPath("arrow.pli"));
        try {
            readPli(whole.substr(0, whole.size() / 2));
            QFAIL("a truncated level must not read");
        } catch (const Error& e) {
            QVERIFY(QString::fromUtf8(e.what()).startsWith("pli: byte "));
        }
    }
};

QTEST_GUILESS_MAIN(TestPli)
#include "test_pli.moc"
