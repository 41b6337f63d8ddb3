// .pli payloads and source tags (see pli_encoding.h).
#include "pli_encoding.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>

namespace toonalgo::pli_encoding {

std::string frameHeader(const PliFrame& f)
{
    std::string p;
    putU16To(p, static_cast<unsigned>(f.number));
    p += f.suffix.empty() ? '\0' : f.suffix[0];
    return p;
}

std::string chainPayload(const std::vector<std::pair<long, long>>& q, const std::vector<double>& thick, int w)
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

std::string fillPayload(const std::vector<PliFillBranch>& fills, int w)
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

}  // namespace toonalgo::pli_encoding
