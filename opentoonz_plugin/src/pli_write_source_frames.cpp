// .pli frames written from the level's own bytes: copied tag by tag from a compatible file, or
// transcoded from an older little-endian level into 71.0's layout (see pli_writer.h).
#include "pli_writer.h"
#include "pli_encoding.h"

#include "toonalgo/core/error.h"

#include <algorithm>
#include <cmath>

namespace toonalgo {

using namespace pli_encoding;

// A frame read from a compatible file, copied tag by tag (§2): offsets inside GROUP and IMAGE tags
// are mapped to the copies' new positions; a wider dynamic-integer width is set around a relocated
// tag when its offsets need it, and the original width restored after it.
void PliWriter::copyFrame(const std::string& src, const PliFrame& f)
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
void PliWriter::transcodeFrame(const PliLevel& level, const PliFrame& f)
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

}  // namespace toonalgo
