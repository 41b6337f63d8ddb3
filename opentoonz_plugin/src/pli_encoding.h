// .pli byte encoding shared by the writer's stages (notes §1, §2, §4 of ../shared/docs/opentoonz-pli.md):
// little-endian integers, dynamic integers of width W (1, 2 or 4 bytes, sign-magnitude when signed),
// the payloads of chains, fill data and frame headers, and reading the tags of a source frame.
#pragma once

#include "toonalgo/core/error.h"
#include "toonalgo/opentoonz/pli.h"

#include <cmath>
#include <cstdlib>
#include <string>
#include <utility>
#include <vector>

namespace toonalgo::pli_encoding {

inline void putU16To(std::string& p, unsigned v)
{
    p += static_cast<char>(v & 0xff);
    p += static_cast<char>((v >> 8) & 0xff);
}
inline void putU32To(std::string& p, unsigned long v)
{
    for (int k = 0; k < 4; ++k) p += static_cast<char>((v >> (8 * k)) & 0xff);
}
inline void putStringTo(std::string& p, const std::string& s)
{
    putU16To(p, static_cast<unsigned>(s.size()));
    p += s;
}
inline void udyn(std::string& p, unsigned long v, int w)
{
    for (int k = 0; k < w; ++k) p += static_cast<char>((v >> (8 * k)) & 0xff);
}
inline void sdyn(std::string& p, long v, int w)
{
    const unsigned long magnitude = static_cast<unsigned long>(std::labs(v));
    const unsigned long sign = v < 0 ? 1ul << (8 * w - 1) : 0;
    udyn(p, magnitude | sign, w);
}
inline int widthFor(long maxAbs) { return maxAbs <= 127 ? 1 : maxAbs <= 32767 ? 2 : 4; }
inline int widthForUnsigned(unsigned long maxValue) { return maxValue <= 255 ? 1 : maxValue <= 65535 ? 2 : 4; }
inline void fixedFloat(std::string& p, double v)  // §1: W forced to 2
{
    const long whole = static_cast<long>(std::trunc(v));
    sdyn(p, whole, 2);
    udyn(p, static_cast<unsigned long>(std::lround(std::abs(v - whole) * 65536.0)) & 0xffff, 2);
}

// IMAGE_BEGIN's and IMAGE's frame header in 71.0/120.0: the number and one letter (0: none).
std::string frameHeader(const PliFrame& f);
// THICK_QUADRATIC_CHAIN/LOOP payload in 71.0 (§4): M = the ceiling of the largest thickness, the
// first control point absolute, then deltas from the previous quantised point (no drift), each
// point with its thickness in 1/255 of M. `q`: control points in 1/16384 unit; `thick`: their thickness.
std::string chainPayload(const std::vector<std::pair<long, long>>& q, const std::vector<double>& thick, int w);
// INTERSECTION_DATA payload (§4): u32 branch count, then per branch the stroke index, ±(intersection
// + 1), the next branch, the fill style and w (one byte for 0 and 1, else the double's halves).
std::string fillPayload(const std::vector<PliFillBranch>& fills, int w);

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
SourceTag sourceTag(const FrameBytes& bytes, size_t pos);

}  // namespace toonalgo::pli_encoding
