// .pli writer, version 71.0 (see pli.h and ../shared/docs/opentoonz-pli.md).
#include "toonalgo/opentoonz/pli.h"
#include "toonalgo/opentoonz/quadratic_fit.h"

#include "toonalgo/core/error.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <map>

namespace toonalgo {
namespace {

// A tag of a little-endian source frame (§2): where it starts, its payload, its end, its type.
struct SourceTag {
    size_t start = 0, payload = 0, end = 0;
    unsigned type = 0;
};

// Little-endian bytes of a source frame: n of them at `at`, all before `limit` (the frame's end).
class FrameBytes {
public:
    FrameBytes(const std::string& src, size_t limit, int frame) : src_(src), limit_(limit), frame_(frame) {}
    void need(size_t at, size_t n) const
    {
        if (at + n > limit_) throw Error("pli: frame " + std::to_string(frame_) + ": a tag runs past the frame");
    }
    unsigned long u(size_t at, int n) const
    {
        need(at, static_cast<size_t>(n));
        unsigned long v = 0;
        for (int k = 0; k < n; ++k) v |= static_cast<unsigned long>(static_cast<unsigned char>(src_[at + k])) << (8 * k);
        return v;
    }
    long s(size_t at, int n) const  // sign-magnitude (§1)
    {
        const unsigned long v = u(at, n), sign = 1ul << (8 * n - 1);
        const long magnitude = static_cast<long>(v & (sign - 1));
        return (v & sign) ? -magnitude : magnitude;
    }
    unsigned byte(size_t at) const { return static_cast<unsigned>(u(at, 1)); }

private:
    const std::string& src_;
    size_t limit_;
    int frame_;
};

// The tag at `pos` (§2).
SourceTag sourceTag(const FrameBytes& bytes, size_t pos)
{
    auto le = [&](size_t at, int n) { return bytes.u(at, n); };
    SourceTag t;
    t.start = pos;
    const unsigned first = static_cast<unsigned>(le(pos++, 1));
    unsigned code;
    if (first != 0xFF) {
        t.type = first & 0x3F;
        code = first >> 6;
    } else {
        const unsigned v = static_cast<unsigned>(le(pos, 2));
        pos += 2;
        t.type = v & 0x3FFF;
        code = v >> 14;
    }
    size_t len = 0;
    if (code == 1) len = le(pos++, 1);
    else if (code == 2) { len = le(pos, 2); pos += 2; }
    else if (code == 3) { len = le(pos, 4); pos += 4; }
    bytes.need(pos, len);
    t.payload = pos;
    t.end = pos + len;
    return t;
}

class Writer {
public:
    explicit Writer(const PliReadOptions& o) : opt_(o), k_(o.cameraWidth / (o.cameraInches * o.unitsPerInch)) {}

    std::string write(const PliLevel& level)
    {
        level_ = &level;
        out_ = "PLIM";
        // 120.0 when the level came as 120 (its frames may carry AUTOCLOSE tags), else 71.0 (§3).
        const bool v120 = level.framesCopyable() && level.versionMajor >= 120;
        out_ += static_cast<char>(v120 ? 120 : 71);
        out_ += static_cast<char>(0);
        putString("ToonAlgo");
        putU32(0);  // file length: readers ignore it
        putU16(static_cast<unsigned>(level.frames.size()));
        out_ += static_cast<char>(2);  // s
        out_ += static_cast<char>(1);  // i   autoclose 1.15 (§3)
        out_ += static_cast<char>(15); // d
        width_ = 2;
        palette(level);
        for (const PliFrame& f : level.frames) {
            const bool raw = !f.modified && f.rawEnd > f.rawBegin && f.rawEnd <= level.source.size();
            if (raw && level.framesCopyable()) copyFrame(level.source, f);
            else if (raw && level.framesTranscodable()) transcodeFrame(level, f);
            else frame(f);
        }
        out_ += static_cast<char>(0);  // END_CNTRL
        return out_;
    }

private:
    void putU16(unsigned v)
    {
        out_ += static_cast<char>(v & 0xff);
        out_ += static_cast<char>((v >> 8) & 0xff);
    }
    void putU32(unsigned long v)
    {
        for (int k = 0; k < 4; ++k) out_ += static_cast<char>((v >> (8 * k)) & 0xff);
    }
    void putString(const std::string& s)
    {
        putU16(static_cast<unsigned>(s.size()));
        out_ += s;
    }
    static void udyn(std::string& p, unsigned long v, int w)
    {
        for (int k = 0; k < w; ++k) p += static_cast<char>((v >> (8 * k)) & 0xff);
    }
    static void sdyn(std::string& p, long v, int w)
    {
        const unsigned long magnitude = static_cast<unsigned long>(std::labs(v));
        const unsigned long sign = v < 0 ? 1ul << (8 * w - 1) : 0;
        udyn(p, magnitude | sign, w);
    }
    static int widthFor(long maxAbs) { return maxAbs <= 127 ? 1 : maxAbs <= 32767 ? 2 : 4; }
    static int widthForUnsigned(unsigned long maxValue) { return maxValue <= 255 ? 1 : maxValue <= 65535 ? 2 : 4; }
    void setWidth(int w)
    {
        if (w == width_) return;
        out_ += static_cast<char>(w == 1 ? 1 : w == 2 ? 2 : 3);  // SET_DATA_8/16/32, no payload
        width_ = w;
    }
    // Tag header (§2) + payload; returns the tag's offset.
    size_t tag(unsigned type, const std::string& payload)
    {
        const size_t at = out_.size();
        const size_t len = payload.size();
        const unsigned code = len == 0 ? 0 : len < 256 ? 1 : len < 65535 ? 2 : 3;
        out_ += static_cast<char>((code << 6) | type);
        if (code == 1) out_ += static_cast<char>(len);
        else if (code == 2) putU16(static_cast<unsigned>(len));
        else if (code == 3) putU32(len);
        out_ += payload;
        return at;
    }
    static void fixedFloat(std::string& p, double v)  // §1: W forced to 2
    {
        const long whole = static_cast<long>(std::trunc(v));
        sdyn(p, whole, 2);
        udyn(p, static_cast<unsigned long>(std::lround(std::abs(v - whole) * 65536.0)) & 0xffff, 2);
    }

    // The stroke's own palette style when it came from a level and kept its colour (a style without a
    // colour — a texture, a brush — is read as the default ink), else −1.
    int ownStyle(const Stroke& s) const
    {
        auto ps = s.properties.find("pli_style");
        if (ps == s.properties.end()) return -1;
        const int id = std::atoi(ps->second.c_str());
        auto st = styleById_.find(id);
        if (id == 0 || (st != styleById_.end() && (s.color.empty() || (st->second.hasColor && formatColor(st->second.color) == s.color))))
            return id;
        return -1;
    }

    void palette(const PliLevel& level)
    {
        // Styles: the level's own, then one per stroke colour not among them.
        std::vector<PliStyle> styles = level.styles;
        int nextId = 1;
        for (const PliStyle& s : styles) nextId = std::max(nextId, s.id + 1);
        for (const PliStyle& s : styles) styleById_[s.id] = s;
        for (const PliFrame& f : level.frames)
            for (const Stroke& st : f.drawing.strokes()) {
                const std::string c = st.color.empty() ? "#000000" : st.color;
                if (styleOf_.count(c) || ownStyle(st) >= 0) continue;
                auto known = std::find_if(styles.begin(), styles.end(), [&](const PliStyle& s) { return s.hasColor && formatColor(s.color) == c; });
                if (known != styles.end()) { styleOf_[c] = known->id; continue; }
                PliStyle s;
                s.id = nextId++;
                s.name = "color_" + std::to_string(s.id);
                s.tagId = 3;
                s.color = parseColor(c).value_or(Rgba{0, 0, 0, 1});
                s.hasColor = true;
                styles.push_back(s);
                styleOf_[c] = s.id;
            }
        for (const PliStyle& s : styles) {
            if (s.hasColor) styleOf_.emplace(formatColor(s.color), s.id);
            styleById_[s.id] = s;
        }
        std::vector<size_t> children;
        std::string pages;
        putU16To(pages, 0);
        putU16To(pages, 0);
        const std::vector<std::string> pageNames = level.pageNames.empty() ? std::vector<std::string>{"colors"} : level.pageNames;
        for (const std::string& name : pageNames) {
            pages += static_cast<char>(6);
            putStringTo(pages, name);
        }
        children.push_back(tag(20, pages));  // STYLE id 0: the page names
        for (const PliStyle& s : styles) {
            // A style on a page the palette lacks (levels before 5.6 have none) goes to the first;
            // 65535 (on no page) stays.
            const unsigned page = s.page == 65535 || (s.page >= 0 && s.page < static_cast<int>(pageNames.size())) ? static_cast<unsigned>(s.page) : 0u;
            std::string p;
            putU16To(p, static_cast<unsigned>(s.id));
            putU16To(p, page);
            if (!s.params.empty()) {  // as read: textures, flags and all
                children.push_back(tag(20, p + s.params));
                continue;
            }
            p += static_cast<char>(6);
            putStringTo(p, s.name.empty() ? "color_" + std::to_string(s.id) : s.name);
            p += static_cast<char>(2);
            fixedFloat(p, 3);  // solid colour
            for (double c : {s.color.r, s.color.g, s.color.b, s.color.a}) {
                p += static_cast<char>(1);
                p += static_cast<char>(std::lround(std::clamp(c, 0.0, 1.0) * 255.0));
            }
            children.push_back(tag(20, p));
        }
        group(5, children);
    }
    static void putU16To(std::string& p, unsigned v)
    {
        p += static_cast<char>(v & 0xff);
        p += static_cast<char>((v >> 8) & 0xff);
    }
    static void putStringTo(std::string& p, const std::string& s)
    {
        putU16To(p, static_cast<unsigned>(s.size()));
        p += s;
    }
    // IMAGE_BEGIN's and IMAGE's frame header in 71.0/120.0: the number and one letter (0: none).
    static std::string frameHeader(const PliFrame& f)
    {
        std::string p;
        putU16To(p, static_cast<unsigned>(f.number));
        p += f.suffix.empty() ? '\0' : f.suffix[0];
        return p;
    }

    size_t group(unsigned type, const std::vector<size_t>& children)
    {
        unsigned long maxOffset = 0;
        for (size_t c : children) maxOffset = std::max<unsigned long>(maxOffset, c);
        setWidth(std::max(width_, widthForUnsigned(maxOffset)));
        std::string p;
        p += static_cast<char>(type);
        for (size_t c : children) udyn(p, c, width_);
        return tag(14, p);
    }

    Vec2 toUnits(const Vec2& px) const { return Vec2((px.x() - opt_.cameraWidth / 2) / k_, (opt_.cameraHeight / 2 - px.y()) / k_); }

    // A stroke as a THICK_QUADRATIC_CHAIN (or LOOP). A stroke read from a level comes back as the chain
    // it was flattened from (its vertices' w known: chainFromParameters), any other is fitted within
    // the fit tolerance. Returns the tag's offset; `chain` receives the chain (its vertex parameters
    // carry fill data onto it).
    size_t chain(const Stroke& s, const std::vector<double>* sourceW, int sourceQuadratics, bool regionGrid, ThickQuadraticChain& c)
    {
        std::vector<double> half(s.width.size());
        for (size_t i = 0; i < half.size(); ++i) half[i] = 0.5 * s.width[i];
        if (sourceW) {
            std::vector<double> g;
            for (double w : *sourceW) g.push_back(w * sourceQuadratics);
            if (s.closed) g.push_back(sourceQuadratics);
            c = chainFromParameters(s.points, half, s.closed, g);
        } else {
            c = fitThickQuadratics(s.points, half, s.closed, opt_.fitTolerance);
        }
        // Quantise absolute points once; deltas come from the quantised points (no drift). Written at
        // precision 16384 as OpenToonz writes; with `regionGrid` (new strokes of a frame without fill
        // data) on its region grid of 1/128 unit: OpenToonz truncates every control point of a stroke
        // to that grid when it computes the regions of such a frame on load (tcomputeregions.cpp
        // roundStroke, REGION_COMPUTING_PRECISION), so points off it would move; its own drawings lie
        // on it. A frame with fill data is loaded as written; a chain recovered from a level keeps its
        // points as they were.
        const double scale = 16384, grid = !sourceW && regionGrid ? 128 : scale;
        std::vector<std::pair<long, long>> q;  // control points: vertex, middle, vertex, …
        std::vector<double> thick;
        for (size_t i = 0; i < c.points.size(); ++i) {
            const Vec2 u = toUnits(c.points[i]) * grid;
            const long step = static_cast<long>(scale / grid);
            q.emplace_back(std::lround(u.x()) * step, std::lround(u.y()) * step);
            thick.push_back(c.thickness[i] / k_);
        }
        long maxAbs = std::max(std::labs(q[0].first), std::labs(q[0].second));
        for (size_t i = 1; i < q.size(); ++i)
            maxAbs = std::max({maxAbs, std::labs(q[i].first - q[i - 1].first), std::labs(q[i].second - q[i - 1].second)});
        setWidth(widthFor(maxAbs));
        return tag(s.closed ? 23 : 10, chainPayload(q, thick, width_));
    }

    // Fill data in polyline parameters (w = vertex parameter / segments, as transferFills gives it) on
    // the chains written: w = g / m at the same place.
    static std::vector<PliFillBranch> onChains(std::vector<PliFillBranch> fills, const StrokeGraph& g, const std::vector<ThickQuadraticChain>& chains)
    {
        for (PliFillBranch& b : fills) {
            if (b.stroke < 0 || b.stroke >= static_cast<long>(chains.size()) || b.w == 0.0 || b.w == 1.0) continue;
            const Stroke& s = g.stroke(static_cast<int>(b.stroke));
            const std::vector<double>& vp = chains[static_cast<size_t>(b.stroke)].vertexParameter;
            const int segments = s.closed ? s.size() : s.size() - 1;
            const double v = std::clamp(b.w * segments, 0.0, static_cast<double>(segments));
            const int k = std::min(static_cast<int>(v), segments - 1);
            const double gAt = vp[k] + (v - k) * (vp[k + 1] - vp[k]);
            b.w = std::clamp(gAt / chains[static_cast<size_t>(b.stroke)].quadratics(), 1e-9, 1 - 1e-9);
        }
        return fills;
    }

    // THICK_QUADRATIC_CHAIN/LOOP payload in 71.0 (§4): M = the ceiling of the largest thickness, the
    // first control point absolute, then deltas from the previous quantised point (no drift), each
    // point with its thickness in 1/255 of M.
    static std::string chainPayload(const std::vector<std::pair<long, long>>& q, const std::vector<double>& thick, int w)
    {
        double maxT = 0;
        for (double t : thick) maxT = std::max(maxT, t);
        const int M = std::clamp(static_cast<int>(std::ceil(maxT)), 1, 255);
        auto tb = [&](double t) { return static_cast<char>(std::clamp(std::lround(t / M * 255.0), 0l, 255l)); };
        std::string p;
        p += static_cast<char>(M);
        sdyn(p, q[0].first, w);
        sdyn(p, q[0].second, w);
        p += tb(thick[0]);
        for (size_t i = 1; i < q.size(); ++i) {
            sdyn(p, q[i].first - q[i - 1].first, w);
            sdyn(p, q[i].second - q[i - 1].second, w);
            p += tb(thick[i]);
        }
        return p;
    }

    // INTERSECTION_DATA payload (§4): u32 branch count, then per branch the stroke index, ±(intersection
    // + 1), the next branch, the fill style and w (one byte for 0 and 1, else the double's halves).
    static std::string fillPayload(const std::vector<PliFillBranch>& fills, int w)
    {
        std::string p;
        putU32To(p, fills.size());
        for (const PliFillBranch& b : fills) {
            sdyn(p, b.stroke, w);
            sdyn(p, b.intersection, w);
            udyn(p, b.next, w);
            putU16To(p, b.style);
            if (b.w == 0.0 || b.w == 1.0) p += static_cast<char>(b.w == 1.0 ? 0x81 : 0x80);
            else {
                uint64_t bits;
                std::memcpy(&bits, &b.w, sizeof bits);
                for (int i = 3; i >= 0; --i) p += static_cast<char>((bits >> (32 + 8 * i)) & 0xff);
                for (int i = 0; i < 4; ++i) p += static_cast<char>((bits >> (8 * i)) & 0xff);
            }
        }
        return p;
    }

    // A frame's fill regions after its strokes, at a width that holds every index (autoclose strokes
    // have indices of −10⁶ and more). Computed ones must name the frame's strokes in its load order;
    // read ones are written as they were (OpenToonz ignores branches on strokes it lacks).
    size_t fillTag(const PliFrame& f, const std::vector<PliFillBranch>& fills, bool computed)
    {
        long maxAbs = 0;
        unsigned long maxNext = 0;
        for (const PliFillBranch& b : fills) {
            if (computed && b.stroke >= f.drawing.strokeCount())
                throw Error("pli: frame " + std::to_string(f.number) + ": a fill region names stroke " + std::to_string(b.stroke) + " of " +
                            std::to_string(f.drawing.strokeCount()));
            if (computed && b.next >= fills.size() && b.next != 0xffffffffUL)
                throw Error("pli: frame " + std::to_string(f.number) + ": a fill branch links to branch " + std::to_string(b.next) + " of " +
                            std::to_string(fills.size()));
            maxAbs = std::max({maxAbs, std::labs(b.stroke), std::labs(b.intersection)});
            maxNext = std::max(maxNext, b.next);
        }
        setWidth(std::max({width_, widthFor(maxAbs), widthForUnsigned(maxNext)}));
        return tag(21, fillPayload(fills, width_));
    }

    void frame(const PliFrame& f)
    {
        tag(22, frameHeader(f));     // IMAGE_BEGIN
        out_ += static_cast<char>(2);  // the SET_DATA byte readers of 6.6–150 skip (§4)
        width_ = 2;
        std::vector<size_t> objects;
        std::string prec;
        sdyn(prec, 16384, 2);
        objects.push_back(tag(25, prec));  // PRECISION_SCALE
        int current = -1;
        const StrokeGraph& g = f.drawing;
        // The stroke's own palette style when it came from a level and kept its colour, else by colour.
        auto styleOf = [&](const Stroke& s) {
            const int own = ownStyle(s);
            return own >= 0 ? own : styleOf_.at(s.color.empty() ? "#000000" : s.color);
        };
        // COLOR before each change of style — inside groups too, as OpenToonz writes them.
        auto colorTag = [&](const Stroke& s, std::vector<size_t>& into) {
            const int style = styleOf(s);
            if (style == current) return;
            setWidth(std::max(width_, widthForUnsigned(static_cast<unsigned long>(style))));
            std::string c;
            c += static_cast<char>(1);
            c += static_cast<char>(3);
            udyn(c, static_cast<unsigned long>(style), width_);
            into.push_back(tag(17, c));
            current = style;
        };
        // A frame read from a level gets its chains back (its fill data names their w as it is); the
        // strokes of any other are fitted (its fill data is in polyline parameters, moved onto them).
        const bool asRead = f.hasSourceChains();
        const bool withFills = !f.fills.empty() && (asRead || f.vertexW.empty());  // as below
        std::vector<ThickQuadraticChain> chains(static_cast<size_t>(g.strokeCount()));
        auto strokeTag = [&](int i) {
            return chain(g.stroke(i), asRead ? &f.vertexW[i] : nullptr, asRead ? f.quadratics[i] : 0, !withFills, chains[i]);
        };
        // Labels become stroke groups: consecutive strokes of one label form a group.
        for (int i = 0; i < g.strokeCount();) {
            const Stroke& s = g.stroke(i);
            if (s.label.empty()) {
                colorTag(s, objects);
                objects.push_back(strokeTag(i));
                ++i;
                continue;
            }
            std::vector<size_t> members;
            int j = i;
            while (j < g.strokeCount() && g.stroke(j).label == s.label) {
                colorTag(g.stroke(j), members);
                members.push_back(strokeTag(j++));
            }
            objects.push_back(group(1, members));
            i = j;
        }
        // A read frame whose strokes changed in place (not through replaceDrawing) has fill data for
        // strokes it no longer has: none is written.
        std::vector<PliFillBranch> fills;
        if (asRead) fills = f.fills;
        else if (f.vertexW.empty()) fills = onChains(f.fills, g, chains);
        if (!fills.empty()) objects.push_back(fillTag(f, fills, !asRead));
        unsigned long maxOffset = 0;
        for (size_t o : objects) maxOffset = std::max<unsigned long>(maxOffset, o);
        setWidth(std::max(width_, widthForUnsigned(maxOffset)));
        std::string image = frameHeader(f);
        for (size_t o : objects) udyn(image, o, width_);
        tag(16, image);  // IMAGE
    }

    // A frame read from a compatible file, copied tag by tag (§2): offsets inside GROUP and IMAGE tags
    // are mapped to the copies' new positions; a wider dynamic-integer width is set around a relocated
    // tag when its offsets need it, and the original width restored after it.
    void copyFrame(const std::string& src, const PliFrame& f)
    {
        std::map<size_t, size_t> moved;  // old tag offset → new
        size_t pos = f.rawBegin;
        int w = 2;  // readers start every frame at W = 2
        const FrameBytes bytes(src, f.rawEnd, f.number);
        while (pos < f.rawEnd) {
            const SourceTag t = sourceTag(bytes, pos);
            const size_t start = t.start, payload = t.payload, len = t.end - t.payload;
            const unsigned type = t.type;
            pos = t.end;
            if (type >= 1 && type <= 3) {  // SET_DATA
                w = type == 1 ? 1 : type == 2 ? 2 : 4;
                out_ += src.substr(start, pos - start);
                continue;
            }
            if (type != 14 && type != 16) {  // copied as it is
                moved[start] = out_.size();
                out_ += src.substr(start, pos - start);
                continue;
            }
            // GROUP: u8 type + offsets; IMAGE: u16 frame + u8 letter + offsets.
            const size_t head = type == 14 ? 1 : 3;
            std::vector<size_t> offsets;
            for (size_t at = payload + head; at + w <= payload + len; at += w) {
                auto it = moved.find(bytes.u(at, w));
                if (it == moved.end()) throw Error("pli: frame " + std::to_string(f.number) + " refers to a tag outside it");
                offsets.push_back(it->second);
            }
            unsigned long maxOffset = 0;
            for (size_t o : offsets) maxOffset = std::max<unsigned long>(maxOffset, o);
            const int needed = std::max(w, widthForUnsigned(maxOffset));
            if (needed != w) {
                out_ += static_cast<char>(needed == 2 ? 2 : 3);
            }
            std::string p = src.substr(payload, head);
            for (size_t o : offsets) udyn(p, o, needed);
            moved[start] = tag(type, p);
            if (needed != w) out_ += static_cast<char>(w == 1 ? 1 : w == 2 ? 2 : 3);
        }
        width_ = w;
    }

    // A frame of an older little-endian level (5.5–6.5) rewritten tag by tag in 71.0's layout (§3, §4):
    // the frame header gains its letter byte; chains are decoded with the source's rules (thickness
    // scheme, precision scale) and re-encoded at precision 16384 (the points stay exact for the usual
    // source scales, powers of two) with thickness requantised; every dynamic integer — colours,
    // groups, fill branches, outline options — is rewritten at W = 4; fill regions (INTERSECTION_DATA)
    // are kept, their strokes keeping their indices since the objects keep their order.
    void transcodeFrame(const PliLevel& level, const PliFrame& f)
    {
        const std::string& src = level.source;
        const bool modern = level.versionMajor > 5 || (level.versionMajor == 5 && level.versionMinor >= 7);
        std::map<size_t, size_t> moved;  // old tag offset → new
        size_t pos = f.rawBegin;
        int w = 2;
        double precision = f.sourcePrecision > 0 ? f.sourcePrecision : 128;
        const FrameBytes bytes(src, f.rawEnd, f.number);
        constexpr int W = 4;
        size_t precisionTag = 0;
        while (pos < f.rawEnd) {
            const SourceTag t = sourceTag(bytes, pos);
            const size_t start = t.start, at0 = t.payload, end = t.end, len = t.end - t.payload;
            const unsigned type = t.type;
            pos = end;
            if (type >= 1 && type <= 3) { w = type == 1 ? 1 : type == 2 ? 2 : 4; continue; }
            std::string p;
            switch (type) {
            case 22: {  // IMAGE_BEGIN, the SET_DATA byte readers skip, W = 4 for the rest, our precision
                p = frameHeader(f);
                moved[start] = tag(22, p);
                out_ += static_cast<char>(2);
                out_ += static_cast<char>(3);
                width_ = W;
                std::string prec;
                sdyn(prec, 16384, W);
                precisionTag = tag(25, prec);  // the IMAGE's first object, as OpenToonz writes it
                continue;
            }
            case 25:  // PRECISION_SCALE: ours, the chains below are converted to it
                precision = static_cast<double>(bytes.s(at0, w));
                sdyn(p, 16384, W);
                break;
            case 10:
            case 23: {  // THICK_QUADRATIC_CHAIN / LOOP
                const size_t n = modern ? (len >= size_t(2 * w + 2) ? (len - 2 * w - 2) / (4 * w + 2) : 0)
                                        : (len >= size_t(2 * w + 1) ? (len - 2 * w - 1) / (4 * w + 3) : 0);
                size_t at = at0;
                const double ratio = (modern ? bytes.byte(at++) : level.headerMaxThickness) / 255.0;
                std::vector<std::pair<long, long>> pts;
                std::vector<double> thick;
                const double k = 16384.0 / (precision > 0 ? precision : 128);
                long x = bytes.s(at, w), y = bytes.s(at + w, w);
                at += 2 * w;
                pts.emplace_back(std::lround(x * k), std::lround(y * k));
                thick.push_back(bytes.byte(at++) * ratio);
                for (size_t q = 0; q < n; ++q) {
                    x += bytes.s(at, w);
                    y += bytes.s(at + w, w);
                    at += 2 * w;
                    pts.emplace_back(std::lround(x * k), std::lround(y * k));
                    if (modern) thick.push_back(bytes.byte(at++) * ratio);
                    else {  // before 5.7: 16-bit sign-magnitude × ratio (the reader's rule)
                        thick.push_back(static_cast<double>(bytes.s(at, 2)) * ratio);
                        at += 2;
                    }
                    x += bytes.s(at, w);
                    y += bytes.s(at + w, w);
                    at += 2 * w;
                    pts.emplace_back(std::lround(x * k), std::lround(y * k));
                    thick.push_back(bytes.byte(at++) * ratio);
                }
                p = chainPayload(pts, thick, W);
                break;
            }
            case 17:  // COLOR: style, attribute, style ids
                p += static_cast<char>(bytes.byte(at0));
                p += static_cast<char>(bytes.byte(at0 + 1));
                for (size_t at = at0 + 2; at + w <= end; at += w) udyn(p, bytes.u(at, w), W);
                break;
            case 14:    // GROUP: type, offsets
            case 16: {  // IMAGE: frame header, offsets
                size_t at = at0;
                if (type == 14) p += static_cast<char>(bytes.byte(at++));
                else {
                    p = frameHeader(f);
                    at += 2;  // before 6.6 the frame header is the number alone
                    udyn(p, precisionTag, W);
                }
                for (; at + w <= end; at += w) {
                    auto it = moved.find(bytes.u(at, w));
                    if (it == moved.end()) throw Error("pli: frame " + std::to_string(f.number) + " refers to a tag outside it");
                    udyn(p, it->second, W);
                }
                break;
            }
            case 21:  // INTERSECTION_DATA: the fill regions, as read
                p = fillPayload(f.fills, W);
                break;
            case 24:  // OUTLINE_OPTIONS: cap, join, miters
                p += static_cast<char>(bytes.byte(at0));
                p += static_cast<char>(bytes.byte(at0 + 1));
                sdyn(p, bytes.s(at0 + 2, w), W);
                sdyn(p, bytes.s(at0 + 2 + w, w), W);
                break;
            case 26:  // AUTOCLOSE_TOLERANCE
                sdyn(p, bytes.s(at0, w), W);
                break;
            default:  // TEXT, BITMAP, …: as they are
                moved[start] = out_.size();
                out_ += src.substr(start, end - start);
                continue;
            }
            moved[start] = tag(type, p);
        }
    }
    static void putU32To(std::string& p, unsigned long v)
    {
        for (int k = 0; k < 4; ++k) p += static_cast<char>((v >> (8 * k)) & 0xff);
    }

    const PliLevel* level_ = nullptr;
    PliReadOptions opt_;
    double k_;
    std::string out_;
    int width_ = 2;
    std::map<std::string, int> styleOf_;
    std::map<int, PliStyle> styleById_;
};

}  // namespace

std::string writePli(const PliLevel& level, const PliReadOptions& options)
{
    if (level.frames.empty()) throw Error("pli: a level needs at least one frame");
    for (const PliFrame& f : level.frames)
        if (f.number < 1 || f.number > 65535) throw Error("pli: frame number " + std::to_string(f.number) + " is out of range (1 … 65535)");
    return Writer(options).write(level);
}

}  // namespace toonalgo
