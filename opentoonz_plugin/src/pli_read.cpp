// .pli reader (see pli.h and ../shared/docs/opentoonz-pli.md; section numbers refer to those notes).
#include "toonalgo/opentoonz/pli.h"
#include "pli_chain.h"

#include "toonalgo/core/build_nodes.h"
#include "toonalgo/core/error.h"
#include "toonalgo/core/limits.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <functional>
#include <map>

namespace toonalgo {
namespace {

enum Tag {
    END_CNTRL = 0, SET_DATA_8 = 1, SET_DATA_16 = 2, SET_DATA_32 = 3, TEXT = 4, GROUP = 14, IMAGE = 16, COLOR = 17,
    STYLE = 20, INTERSECTION_DATA = 21, IMAGE_BEGIN = 22, THICK_QUADRATIC_CHAIN = 10, THICK_QUADRATIC_LOOP = 23,
    OUTLINE_OPTIONS = 24, PRECISION_SCALE = 25, AUTOCLOSE_TOLERANCE = 26,
};

const char* tagName(unsigned type)
{
    switch (type) {
    case TEXT: return "TEXT";
    case GROUP: return "GROUP";
    case IMAGE: return "IMAGE";
    case COLOR: return "COLOR";
    case STYLE: return "STYLE";
    case INTERSECTION_DATA: return "INTERSECTION_DATA";
    case IMAGE_BEGIN: return "IMAGE_BEGIN";
    case THICK_QUADRATIC_CHAIN: return "THICK_QUADRATIC_CHAIN";
    case THICK_QUADRATIC_LOOP: return "THICK_QUADRATIC_LOOP";
    case OUTLINE_OPTIONS: return "OUTLINE_OPTIONS";
    case PRECISION_SCALE: return "PRECISION_SCALE";
    case AUTOCLOSE_TOLERANCE: return "AUTOCLOSE_TOLERANCE";
    default: return "unknown";
    }
}

class Reader {
public:
    Reader(std::string_view bytes, const PliReadOptions& opt) : b_(bytes), opt_(opt) {}

    PliLevel read()
    {
        if (b_.size() < 6) fail(0, "too short for a .pli file");
        if (b_.substr(0, 4) == "PLIM") swap_ = false;
        else if (b_.substr(0, 4) == "MILP") swap_ = true;
        else fail(0, "not an OpenToonz level (no PLIM magic)");
        level_.bigEndian = swap_;
        pos_ = 4;
        end_ = b_.size();
        level_.versionMajor = u8();
        level_.versionMinor = u8();
        if (!atLeast(5, 5)) fail(4, "version " + version() + " is older than any OpenToonz reads (5.5)");
        if (atLeast(150, 1)) fail(4, "version " + version() + " is newer than any OpenToonz writes (150)");
        // §3 header
        if (atLeast(5, 8)) level_.creator = string();
        u32();  // file length: ignored, garbage in some stock files
        const int frameCount = u16();
        if (!atLeast(5, 7)) level_.headerMaxThickness = static_cast<int>(oldMaxThickness_ = u8());
        const int s = atLeast(6, 5) ? u8() : 2;
        const int i = u8(), d = u8();
        level_.autocloseTolerance = (s - 1) * (i + d / 100.0);
        width_ = 2;
        readTags();
        (void)frameCount;  // informative: the IMAGE tags found are what the level holds
        std::sort(level_.frames.begin(), level_.frames.end(), [](const PliFrame& a, const PliFrame& b) {
            return a.number != b.number ? a.number < b.number : a.suffix < b.suffix;
        });
        level_.source = std::string(b_);
        return std::move(level_);
    }

private:
    [[noreturn]] void fail(size_t at, const std::string& what) const { throw Error("pli: byte " + std::to_string(at) + ": " + what); }
    std::string version() const { return std::to_string(level_.versionMajor) + "." + std::to_string(level_.versionMinor); }
    bool atLeast(int major, int minor) const
    {
        return level_.versionMajor > major || (level_.versionMajor == major && level_.versionMinor >= minor);
    }
    void need(size_t n) const
    {
        if (pos_ + n > end_) fail(pos_, "unexpected end of data");
    }
    unsigned u8()
    {
        need(1);
        return static_cast<unsigned char>(b_[pos_++]);
    }
    unsigned u16()
    {
        need(2);
        const unsigned a = static_cast<unsigned char>(b_[pos_]), c = static_cast<unsigned char>(b_[pos_ + 1]);
        pos_ += 2;
        return swap_ ? (a << 8 | c) : (c << 8 | a);
    }
    unsigned long u32()
    {
        need(4);
        unsigned long v = 0;
        for (int k = 0; k < 4; ++k) {
            const unsigned long byte = static_cast<unsigned char>(b_[pos_ + k]);
            v |= swap_ ? byte << (8 * (3 - k)) : byte << (8 * k);
        }
        pos_ += 4;
        return v;
    }
    std::string string()
    {
        const unsigned n = u16();
        need(n);
        std::string s(b_.substr(pos_, n));
        pos_ += n;
        return s;
    }
    // §1 dynamic integers: width W from the last SET_DATA; signed ones are sign-magnitude.
    unsigned long udyn(int w)
    {
        if (w == 1) return u8();
        if (w == 2) return u16();
        return u32();
    }
    long sdyn(int w)
    {
        const unsigned long v = udyn(w);
        const unsigned long signBit = 1ul << (8 * w - 1);
        const long magnitude = static_cast<long>(v & (signBit - 1));
        return (v & signBit) ? -magnitude : magnitude;
    }
    static double signMagnitude16(unsigned v) { return (v & 0x8000) ? -static_cast<double>(v & 0x7fff) : static_cast<double>(v & 0x7fff); }
    // §1 "float": signed integer part + unsigned fraction / 65536, both 2 bytes (as read: u16 values).
    static double fixedFloat(unsigned wholeBits, unsigned fractionBits)
    {
        const long whole = (wholeBits & 0x8000) ? -static_cast<long>(wholeBits & 0x7fff) : static_cast<long>(wholeBits);
        const double frac = static_cast<double>(fractionBits) / 65536.0;
        return whole < 0 ? whole - frac : whole + frac;
    }

    void readTags()
    {
        while (pos_ < end_) {
            const size_t start = pos_;
            const unsigned first = u8();
            unsigned type, lenCode;
            if (first != 0xFF) {
                type = first & 0x3F;
                lenCode = first >> 6;
            } else {
                const unsigned t = u16();
                type = t & 0x3FFF;
                lenCode = t >> 14;
            }
            size_t len = 0;
            if (lenCode == 1) len = u8();
            else if (lenCode == 2) len = u16();
            else if (lenCode == 3) len = u32();
            ++level_.tagCounts[static_cast<int>(type)];
            if (type == END_CNTRL) return;
            if (type == SET_DATA_8) { width_ = 1; continue; }
            if (type == SET_DATA_16) { width_ = 2; continue; }
            if (type == SET_DATA_32) { width_ = 4; continue; }
            const size_t payload = pos_, payloadEnd = pos_ + len;
            const size_t savedEnd = end_;
            try {
                need(len);
                end_ = payloadEnd;
                tag(type, start, len);
            } catch (const Error& e) {
                throw Error(std::string(e.what()) + " (in the " + tagName(type) + " tag at byte " + std::to_string(start) + ")");
            }
            end_ = savedEnd;
            pos_ = payloadEnd;
            (void)payload;
        }
        fail(pos_, "the END tag is missing (truncated file?)");
    }

    void frameHeader(PliFrame& f)
    {
        f.number = static_cast<int>(u16());
        if (atLeast(150, 0)) {
            const unsigned long n = u32();
            need(n);
            f.suffix = std::string(b_.substr(pos_, n));
            pos_ += n;
        } else if (atLeast(6, 6)) {
            const unsigned c = u8();
            if (c) f.suffix = std::string(1, static_cast<char>(c));
        }
    }

    void tag(unsigned type, size_t start, size_t len)
    {
        switch (type) {
        case STYLE: style(start); break;
        case GROUP: {
            const unsigned groupType = u8();
            std::vector<size_t> children;
            while (pos_ < end_) children.push_back(udyn(width_));
            groups_[start] = {groupType, children};
            if (groupType == 5) paletteGroup(children);
            break;
        }
        case IMAGE_BEGIN:
            width_ = 2;  // the reader starts every frame at W = 2 (§1)
            current_ = PliFrame();
            current_.rawBegin = start;
            current_.sourcePrecision = precision_;
            frameHeader(current_);
            chains_.clear();
            colors_.clear();
            groups_.clear();
            break;
        case PRECISION_SCALE: precision_ = static_cast<double>(sdyn(width_)); break;
        case AUTOCLOSE_TOLERANCE: level_.autocloseTolerance = static_cast<double>(sdyn(width_)) / 1000.0; break;
        case COLOR: {
            u8();  // style (1 SOLID)
            u8();  // attribute (3 STROKE_COLOR)
            colors_[start] = pos_ < end_ ? static_cast<int>(udyn(width_)) : 0;
            break;
        }
        case THICK_QUADRATIC_CHAIN:
        case THICK_QUADRATIC_LOOP: chains_[start] = chain(len, type == THICK_QUADRATIC_LOOP); break;
        case INTERSECTION_DATA: fills(); break;
        case IMAGE: image(); break;
        default: break;  // TEXT, OUTLINE_OPTIONS, BITMAP, …: not geometry
        }
    }

    // §4 THICK_QUADRATIC_CHAIN / LOOP
    ChainTag chain(size_t len, bool loop)
    {
        ChainTag c;
        c.loop = loop;
        const int W = width_;
        const bool modern = atLeast(5, 7);
        double ratio;
        size_t n;
        if (modern) {
            ratio = u8() / 255.0;
            n = len >= static_cast<size_t>(2 * W + 2) ? (len - 2 * W - 2) / (4 * W + 2) : 0;
        } else {
            ratio = oldMaxThickness_ / 255.0;
            n = len >= static_cast<size_t>(2 * W + 1) ? (len - 2 * W - 1) / (4 * W + 3) : 0;
        }
        const double scale = precision_ > 0 ? precision_ : 128.0;
        // (Two reads, two statements: the order of evaluation of constructor arguments is unspecified.)
        auto readPoint = [&] {
            const double x = static_cast<double>(sdyn(W));
            const double y = static_cast<double>(sdyn(W));
            return Vec2(x, y);
        };
        Vec2 p = readPoint();
        double t = u8() * ratio;
        for (size_t k = 0; k < n; ++k) {
            Quadratic q;
            q.p[0] = p / scale;
            q.t[0] = t;
            const Vec2 d1 = readPoint();
            // Before 5.7 the middle thickness takes two bytes: a 16-bit sign-magnitude integer in the
            // file's byte order, times the ratio, as the ends (pli_io.cpp readThickQuadraticChainTag,
            // complement2; pare.pli: 0x001e, 0x0032, 0x0042 → 30, 50, 66 × 40/255).
            const double t1 = modern ? u8() * ratio : signMagnitude16(u16()) * ratio;
            const Vec2 d2 = readPoint();
            const double t2 = u8() * ratio;
            q.p[1] = (p + d1) / scale;
            q.p[2] = (p + d1 + d2) / scale;
            // A middle point on an end is moved off it by 1/1000 of the chord, as OpenToonz's reader
            // does (pli_io.cpp readThickQuadraticChainTag: such points break increaseControlPoints).
            const bool d1Zero = d1.x() == 0 && d1.y() == 0, d2Zero = d2.x() == 0 && d2.y() == 0;
            if (d1Zero && !d2Zero) q.p[1] = (p + 0.001 * d2) / scale;
            else if (d2Zero && !d1Zero) q.p[1] = (p + 0.999 * d1) / scale;
            q.t[1] = t1;
            q.t[2] = t2;
            p = p + d1 + d2;
            t = t2;
            c.quads.push_back(q);
        }
        if (loop && !c.quads.empty()) {  // the ends of a loop meet at their midpoint (TStroke::setSelfLoop)
            Quadratic& a = c.quads.front();
            Quadratic& b = c.quads.back();
            const Vec2 m = 0.5 * (a.p[0] + b.p[2]);
            const double tm = 0.5 * (a.t[0] + b.t[2]);
            a.p[0] = b.p[2] = m;
            a.t[0] = b.t[2] = tm;
        }
        return c;
    }

    // §4 INTERSECTION_DATA: raw u32 count; per branch sdyn stroke, sdyn ±(intersection + 1), udyn next,
    // u16 style, w as one byte (top bit set; 0x81: 1, 0x80: 0) or 8: the high u32 big-endian, then the
    // low u32 in the file's byte order (pli_io.cpp readIntersectionDataTag).
    void fills()
    {
        const unsigned long count = u32();
        checkLimit("pli_count", static_cast<std::int64_t>(count), "pli: INTERSECTION_DATA at byte " + std::to_string(pos_ - 4), "branch count");
        for (unsigned long k = 0; k < count; ++k) {
            PliFillBranch b;
            b.stroke = sdyn(width_);
            b.intersection = sdyn(width_);
            b.next = udyn(width_);
            b.style = u16();
            need(1);
            const unsigned char first = static_cast<unsigned char>(b_[pos_]);
            if (first & 0x80) {  // a double in [0, 1] never has its sign bit set
                b.w = (first & 1) ? 1.0 : 0.0;
                ++pos_;
            } else {
                need(8);
                uint64_t hi = 0;
                for (int i = 0; i < 4; ++i) hi = hi << 8 | static_cast<unsigned char>(b_[pos_ + i]);
                pos_ += 4;
                const uint64_t bits = hi << 32 | u32();
                std::memcpy(&b.w, &bits, sizeof b.w);
            }
            current_.fills.push_back(b);
        }
    }

    // §4 STYLE: params, then name / tag id / colour.
    void style(size_t)
    {
        PliStyle s;
        s.id = static_cast<int>(u16());
        if (atLeast(5, 6)) s.page = static_cast<int>(u16());
        struct Param { int type; double number; std::string text; };
        std::vector<Param> params;
        // The parameters again, little-endian as 71.0 has them: a style of any version or byte order is
        // written back as it was (pli_io.cpp readStyleTag: the same encoding since 5.5).
        std::string le;
        auto le16 = [&](unsigned v) { le += static_cast<char>(v & 0xff); le += static_cast<char>((v >> 8) & 0xff); };
        while (pos_ < end_) {
            const int type = static_cast<int>(u8());
            Param prm{type, 0, {}};
            le += static_cast<char>(type);
            switch (type) {
            case 1: {  // the byte itself is kept: a double of 128–255 cast to char is undefined (found by fuzz_pli)
                const unsigned byte = u8();
                prm.number = byte;
                le += static_cast<char>(byte);
                break;
            }
            case 2: case 3: {  // sign-magnitude integer part and 1/65536 fraction, two bytes each
                const unsigned whole = u16(), fraction = u16();
                prm.number = fixedFloat(whole, fraction);
                le16(whole);
                le16(fraction);
                break;
            }
            case 4: prm.number = u16(); le16(static_cast<unsigned>(prm.number)); break;
            case 5: {
                const unsigned lx = u16(), ly = u16();
                need(static_cast<size_t>(lx) * ly * 4);
                le16(lx);
                le16(ly);
                le += std::string(b_.substr(pos_, static_cast<size_t>(lx) * ly * 4));
                pos_ += static_cast<size_t>(lx) * ly * 4;
                break;
            }
            case 6: prm.text = string(); le16(static_cast<unsigned>(prm.text.size())); le += prm.text; break;
            default:  // unknown parameter type: the rest is opaque, kept as it is only in little-endian files
                if (swap_) le.clear();
                else le += std::string(b_.substr(pos_, end_ - pos_));
                pos_ = end_;
                break;
            }
            params.push_back(prm);
            if (le.empty()) break;
        }
        s.params = le;
        if (s.id == 0) {  // the page names (§7): every parameter a string
            for (const Param& prm : params)
                if (prm.type == 6) pageNames_.push_back(prm.text);
        }
        size_t k = 0;
        while (k < params.size() && params[k].type == 6 && !params[k].text.empty() &&
               (params[k].text[0] == '_' || params[k].text[0] == '|' || params[k].text[0] == '@'))
            ++k;
        if (k < params.size() && params[k].type == 6) s.name = params[k++].text;
        if (k < params.size() && (params[k].type == 2 || params[k].type == 3)) s.tagId = static_cast<int>(std::lround(params[k++].number));
        // The colour: the first four BYTE parameters (solid colours, tag 3, hold exactly r, g, b, a).
        std::vector<double> bytes;
        for (size_t j = k; j < params.size() && bytes.size() < 4; ++j)
            if (params[j].type == 1) bytes.push_back(params[j].number);
            else if (!bytes.empty()) break;
        if (bytes.size() == 4) {
            s.color = {bytes[0] / 255.0, bytes[1] / 255.0, bytes[2] / 255.0, bytes[3] / 255.0};
            s.hasColor = true;
        }
        styles_[s.id] = s;
        pendingStyles_.push_back(s);
    }

    void paletteGroup(const std::vector<size_t>&)
    {
        if (paletteRead_) return;  // only the first palette group counts (§4)
        paletteRead_ = true;
        level_.pageNames = pageNames_;
        for (const PliStyle& s : pendingStyles_)
            if (s.id > 0) level_.styles.push_back(s);
    }

    // §5: the IMAGE tag lists the frame's objects; walk them in order.
    void image()
    {
        PliFrame f;
        frameHeader(f);
        std::vector<size_t> objects;
        while (pos_ < end_) objects.push_back(udyn(width_));
        f.suffix = current_.suffix.empty() ? f.suffix : current_.suffix;
        std::vector<Stroke> strokes;
        int style = 1, groupCounter = 0, loadIndex = 0;
        std::function<void(size_t, const std::string&)> walk = [&](size_t offset, const std::string& label) {
            if (auto c = colors_.find(offset); c != colors_.end()) { style = c->second; return; }
            if (auto g = groups_.find(offset); g != groups_.end()) {
                if (g->second.type != 1) return;
                const std::string name = "group-" + std::to_string(++groupCounter);
                for (size_t child : g->second.children) walk(child, label.empty() ? name : label);
                return;
            }
            auto ch = chains_.find(offset);
            if (ch == chains_.end()) return;
            const int index = loadIndex++;  // OpenToonz adds a stroke for every chain, in this order
            if (ch->second.quads.empty()) return;
            const ChainTag chain = current_.fills.empty() ? onRegionGrid(ch->second) : ch->second;
            std::vector<double> vertexW;
            Stroke s = flattenChain(chain, opt_, vertexW);
            if (s.points.size() < 2) return;
            f.loadIndex.push_back(index);
            f.vertexW.push_back(std::move(vertexW));
            f.quadratics.push_back(static_cast<int>(ch->second.quads.size()));
            std::vector<PliControlPoint> cps;
            for (const Quadratic& q : chain.quads)
                for (int j = cps.empty() ? 0 : 1; j < 3; ++j) cps.push_back({q.p[j].x(), q.p[j].y(), q.t[j]});
            f.controlPoints.push_back(std::move(cps));
            s.label = label;
            auto st = styles_.find(style);
            if (st != styles_.end() && st->second.hasColor) s.color = formatColor(st->second.color);
            s.properties["pli_style"] = std::to_string(style);
            strokes.push_back(std::move(s));
        };
        for (size_t o : objects) walk(o, "");
        f.pxPerUnit = opt_.cameraWidth / (opt_.cameraInches * opt_.unitsPerInch);
        f.pxCentre = Vec2(opt_.cameraWidth / 2, opt_.cameraHeight / 2);
        f.rawBegin = current_.rawBegin;
        f.sourcePrecision = current_.sourcePrecision;
        f.fills = std::move(current_.fills);
        current_.fills.clear();
        f.rawEnd = end_;  // the IMAGE tag ends the frame
        f.drawing = graphFromStrokes(std::move(strokes), opt_.cameraWidth, opt_.cameraHeight,
                                     1e-6 * std::hypot(opt_.cameraWidth, opt_.cameraHeight));
        level_.frames.push_back(std::move(f));
    }

    std::string_view b_;
    PliReadOptions opt_;
    size_t pos_ = 0, end_ = 0;
    bool swap_ = false;
    int width_ = 2;
    unsigned oldMaxThickness_ = 255;
    double precision_ = 128;
    PliLevel level_;
    PliFrame current_;
    struct GroupTag { unsigned type; std::vector<size_t> children; };
    std::map<size_t, ChainTag> chains_;
    std::map<size_t, int> colors_;
    std::map<size_t, GroupTag> groups_;
    std::map<int, PliStyle> styles_;
    std::vector<PliStyle> pendingStyles_;
    std::vector<std::string> pageNames_;
    bool paletteRead_ = false;
};

}  // namespace

PliLevel readPli(std::string_view bytes, const PliReadOptions& options) { return Reader(bytes, options).read(); }

bool PliFrame::hasSourceChains() const
{
    const size_t n = static_cast<size_t>(drawing.strokeCount());
    if (loadIndex.size() != n || vertexW.size() != n || quadratics.size() != n) return false;
    for (size_t i = 0; i < n; ++i)
        if (vertexW[i].size() != drawing.stroke(static_cast<int>(i)).points.size() || quadratics[i] <= 0) return false;
    return true;
}

bool PliLevel::framesCopyable() const
{
    const bool from66 = versionMajor > 6 || (versionMajor == 6 && versionMinor >= 6);
    return !bigEndian && from66 && versionMajor < 150 && !source.empty();
}

bool PliLevel::framesTranscodable() const
{
    const bool from66 = versionMajor > 6 || (versionMajor == 6 && versionMinor >= 6);
    return !bigEndian && !from66 && !source.empty();
}

}  // namespace toonalgo
