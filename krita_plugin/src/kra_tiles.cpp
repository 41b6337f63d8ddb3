// Krita's paint-layer tile format (KisTiledDataManager, VERSION 2): a text header, then per tile a line
// "x,y,LZF,size" and `size` bytes — a flag byte (1: LZF of the planar channels, 0: raw interleaved).
#include "toonalgo/krita/kra.h"

#include "toonalgo/core/error.h"
#include "toonalgo/core/limits.h"

#include <cstring>
#include <sstream>

namespace toonalgo {

std::string lzfDecompress(const std::string& in, size_t expected)
{
    // liblzf's format: a control byte < 32 starts a literal run of ctrl + 1 bytes; otherwise a back
    // reference of length (ctrl >> 5) + 2 (7 means: add the next byte) at offset ((ctrl & 31) << 8) + next + 1.
    std::string out;
    out.reserve(expected);
    size_t ip = 0;
    while (ip < in.size()) {
        const unsigned ctrl = static_cast<unsigned char>(in[ip++]);
        if (ctrl < 32) {
            const size_t len = ctrl + 1;
            if (ip + len > in.size()) throw Error("LZF: literal run past the end of the data");
            out.append(in, ip, len);
            ip += len;
        } else {
            size_t len = ctrl >> 5;
            if (len == 7) {
                if (ip >= in.size()) throw Error("LZF: truncated length");
                len += static_cast<unsigned char>(in[ip++]);
            }
            if (ip >= in.size()) throw Error("LZF: truncated offset");
            const size_t back = ((ctrl & 31u) << 8) + static_cast<unsigned char>(in[ip++]) + 1;
            if (back > out.size()) throw Error("LZF: reference before the start of the data");
            len += 2;
            const size_t from = out.size() - back;
            for (size_t k = 0; k < len; ++k) out.push_back(out[from + k]);  // may overlap itself
        }
        if (out.size() > expected) throw Error("LZF: more data than the tile holds");
    }
    if (out.size() != expected) throw Error("LZF: tile decompresses to " + std::to_string(out.size()) + " bytes, expected " + std::to_string(expected));
    return out;
}

cv::Mat decodeKraTiles(const std::string& data, int pixelSize, int width, int height, int ox, int oy, const std::string& def)
{
    if (pixelSize != 4 && pixelSize != 8) throw Error("only 8- and 16-bit RGBA paint layers are read (pixel size " + std::to_string(pixelSize) + ")");
    checkImageSize(width, height, "paint layer");
    const int expectedSize = pixelSize;
    // One pixel of `pixelSize` interleaved bytes → 8-bit BGRA: 16-bit channels are little-endian and
    // rounded (v / 257).
    auto to8 = [&](const char* p, uchar* o) {
        for (int c = 0; c < 4; ++c) {
            if (pixelSize == 4) o[c] = static_cast<uchar>(p[c]);
            else {
                const unsigned v = static_cast<unsigned char>(p[2 * c]) | static_cast<unsigned char>(p[2 * c + 1]) << 8;
                o[c] = static_cast<uchar>((v + 128) / 257);
            }
        }
    };
    cv::Mat out(height, width, CV_8UC4);
    cv::Vec4b fill(0, 0, 0, 0);
    if (def.size() >= static_cast<size_t>(pixelSize)) to8(def.data(), fill.val);
    out.setTo(cv::Scalar(fill[0], fill[1], fill[2], fill[3]));
    size_t pos = 0;
    auto line = [&]() {
        const size_t nl = data.find('\n', pos);
        if (nl == std::string::npos) throw Error("tile data: truncated header");
        std::string l = data.substr(pos, nl - pos);
        pos = nl + 1;
        return l;
    };
    int tw = 64, th = 64, count = -1;
    while (count < 0) {
        const std::string l = line();
        std::istringstream in(l);
        std::string key;
        in >> key;
        if (key == "VERSION") {
            int v = 0;
            in >> v;
            if (v != 2) throw Error("tile data: version " + std::to_string(v) + " (only 2 is known)");
        } else if (key == "TILEWIDTH") in >> tw;
        else if (key == "TILEHEIGHT") in >> th;
        else if (key == "PIXELSIZE") in >> pixelSize;
        else if (key == "DATA") in >> count;
        else throw Error("tile data: unexpected header line '" + l + "'");
    }
    if (pixelSize != expectedSize)
        throw Error("tile data: " + std::to_string(pixelSize) + " bytes per pixel, but the layer's colour space has " + std::to_string(expectedSize));
    if (tw <= 0 || th <= 0 || tw > 4096 || th > 4096) throw Error("tile data: bad tile size");
    const size_t tileBytes = static_cast<size_t>(tw) * th * pixelSize;
    for (int t = 0; t < count; ++t) {
        const std::string l = line();
        int x = 0, y = 0;
        size_t size = 0;
        char codec[16] = {0};
        if (std::sscanf(l.c_str(), "%d,%d,%15[^,],%zu", &x, &y, codec, &size) != 4) throw Error("tile data: bad tile line '" + l + "'");
        if (pos + size > data.size() || size < 1) throw Error("tile data: tile " + std::to_string(t) + " runs past the end");
        const unsigned char flag = static_cast<unsigned char>(data[pos]);
        const std::string body = data.substr(pos + 1, size - 1);
        pos += size;
        std::string pixels;
        if (flag == 1) {
            const std::string planar = lzfDecompress(body, tileBytes);
            pixels.resize(tileBytes);
            const size_t n = static_cast<size_t>(tw) * th;
            for (size_t i = 0; i < n; ++i)
                for (int c = 0; c < pixelSize; ++c) pixels[i * pixelSize + c] = planar[c * n + i];
        } else if (flag == 0) {
            if (body.size() != tileBytes) throw Error("tile data: raw tile of " + std::to_string(body.size()) + " bytes");
            pixels = body;
        } else {
            throw Error("tile data: unknown compression flag " + std::to_string(flag));
        }
        for (int r = 0; r < th; ++r) {
            const int py = oy + y + r;
            if (py < 0 || py >= height) continue;
            for (int c = 0; c < tw; ++c) {
                const int px = ox + x + c;
                if (px < 0 || px >= width) continue;
                to8(pixels.data() + (static_cast<size_t>(r) * tw + c) * pixelSize, out.ptr<uchar>(py) + 4 * px);
            }
        }
    }
    return out;
}

std::string encodeKraTiles(const cv::Mat& bgra)
{
    if (bgra.type() != CV_8UC4) throw Error("encodeKraTiles: expected an 8-bit BGRA image");
    std::string tiles;
    int count = 0;
    for (int ty = 0; ty < bgra.rows; ty += 64)
        for (int tx = 0; tx < bgra.cols; tx += 64) {
            std::string px(64 * 64 * 4, '\0');
            bool any = false;
            for (int r = 0; r < 64 && ty + r < bgra.rows; ++r)
                for (int c = 0; c < 64 && tx + c < bgra.cols; ++c) {
                    const uchar* p = bgra.ptr<uchar>(ty + r) + 4 * (tx + c);
                    std::memcpy(&px[(r * 64 + c) * 4], p, 4);
                    any = any || p[3] != 0;
                }
            if (!any) continue;  // the default pixel (transparent)
            tiles += std::to_string(tx) + "," + std::to_string(ty) + ",LZF," + std::to_string(px.size() + 1) + "\n";
            tiles += '\0';
            tiles += px;
            ++count;
        }
    return "VERSION 2\nTILEWIDTH 64\nTILEHEIGHT 64\nPIXELSIZE 4\nDATA " + std::to_string(count) + "\n" + tiles;
}

}  // namespace toonalgo
