#include "gif_writer.h"

#include "toonalgo/core/atomic_file.h"
#include "toonalgo/core/error.h"

#include <gif_lib.h>

#include <algorithm>
#include <cmath>
#include <cstring>

namespace toonalgo::cli {
namespace {

int appendBytes(GifFileType* gif, const GifByteType* data, int length)
{
    auto* out = static_cast<std::string*>(gif->UserData);
    out->append(reinterpret_cast<const char*>(data), static_cast<size_t>(length));
    return length;
}

// Index in the palette: grays first (exact for gray ink on white), then the 6×6×6 cube.
GifPixelType paletteIndex(const cv::Vec4b& bgra)
{
    const int b = bgra[0], g = bgra[1], r = bgra[2];
    if (std::abs(r - g) < 8 && std::abs(g - b) < 8) return static_cast<GifPixelType>(std::lround((r + g + b) / 3.0 * 39.0 / 255.0));
    auto q = [](int v) { return std::clamp(static_cast<int>(std::lround(v / 51.0)), 0, 5); };
    return static_cast<GifPixelType>(40 + 36 * q(r) + 6 * q(g) + q(b));
}

}  // namespace

void writeAnimatedGif(const std::string& path, const std::vector<Raster>& frames, int delayMs)
{
    if (frames.empty()) throw Error("an animation needs at least one frame");
    const int w = frames[0].width(), h = frames[0].height();
    std::string bytes;
    int err = 0;
    GifFileType* gif = EGifOpen(&bytes, appendBytes, &err);
    if (!gif) throw Error("cannot start GIF " + path + ": " + GifErrorString(err));
    ColorMapObject* map = GifMakeMapObject(256, nullptr);
    for (int i = 0; i < 40; ++i) {
        const GifByteType v = static_cast<GifByteType>(std::lround(i * 255.0 / 39.0));
        map->Colors[i] = {v, v, v};
    }
    for (int i = 0; i < 216; ++i)
        map->Colors[40 + i] = {static_cast<GifByteType>(51 * (i / 36)), static_cast<GifByteType>(51 * ((i / 6) % 6)), static_cast<GifByteType>(51 * (i % 6))};
    EGifSetGifVersion(gif, true);
    bool ok = EGifPutScreenDesc(gif, w, h, 8, 0, map) == GIF_OK;
    // Loop forever (the NETSCAPE2.0 application extension).
    static const GifByteType netscape[] = {'N', 'E', 'T', 'S', 'C', 'A', 'P', 'E', '2', '.', '0'};
    static const GifByteType loop[] = {1, 0, 0};
    ok = ok && EGifPutExtensionLeader(gif, APPLICATION_EXT_FUNC_CODE) == GIF_OK && EGifPutExtensionBlock(gif, 11, netscape) == GIF_OK &&
         EGifPutExtensionBlock(gif, 3, loop) == GIF_OK && EGifPutExtensionTrailer(gif) == GIF_OK;
    std::vector<GifPixelType> line(w);
    for (const Raster& f : frames) {
        if (f.width() != w || f.height() != h) {
            EGifCloseFile(gif, &err);
            GifFreeMapObject(map);
            throw Error("animation frames differ in size");
        }
        const int centis = std::max(1, delayMs / 10);
        const GifByteType control[] = {0, static_cast<GifByteType>(centis & 0xff), static_cast<GifByteType>(centis >> 8), 0};
        ok = ok && EGifPutExtension(gif, GRAPHICS_EXT_FUNC_CODE, 4, control) == GIF_OK;
        ok = ok && EGifPutImageDesc(gif, 0, 0, w, h, false, nullptr) == GIF_OK;
        const cv::Mat px = f.toBgra8();
        for (int y = 0; y < h && ok; ++y) {
            const cv::Vec4b* row = px.ptr<cv::Vec4b>(y);
            for (int x = 0; x < w; ++x) line[x] = paletteIndex(row[x]);
            ok = EGifPutLine(gif, line.data(), w) == GIF_OK;
        }
    }
    const int closeResult = EGifCloseFile(gif, &err);
    GifFreeMapObject(map);
    if (!ok || closeResult != GIF_OK) throw Error("cannot encode GIF " + path);
    writeFileAtomically(path, bytes);
}

}  // namespace toonalgo::cli
