#include "toonalgo/core/png_codec.h"

#include "toonalgo/core/error.h"
#include "toonalgo/core/limits.h"

#include <png.h>

#include <csetjmp>
#include <cstring>
#include <vector>

namespace toonalgo {
namespace {

// libpng reports errors by longjmp to the setjmp below: between the two only C frames run, and every
// object with a destructor lives outside the jump (in the callers), so nothing is skipped.
struct PngMessage {
    char text[200] = "";
};

void onPngError(png_structp png, png_const_charp message)
{
    auto* m = static_cast<PngMessage*>(png_get_error_ptr(png));
    std::snprintf(m->text, sizeof m->text, "%s", message);
    png_longjmp(png, 1);
}

void onPngWarning(png_structp, png_const_charp) {}

struct ByteCursor {
    const unsigned char* at;
    size_t left;
};

void readFromCursor(png_structp png, png_bytep out, png_size_t size)
{
    auto* c = static_cast<ByteCursor*>(png_get_io_ptr(png));
    if (size > c->left) png_error(png, "the file ends early");
    std::memcpy(out, c->at, size);
    c->at += size;
    c->left -= size;
}

void appendToString(png_structp png, png_bytep data, png_size_t size)
{
    static_cast<std::string*>(png_get_io_ptr(png))->append(reinterpret_cast<const char*>(data), size);
}

void flushNothing(png_structp) {}

bool hostIsLittleEndian()
{
    const std::uint16_t probe = 1;
    return *reinterpret_cast<const unsigned char*>(&probe) == 1;
}

struct PngHeader {
    png_uint_32 width = 0, height = 0;
    int bitDepth = 0, colorType = 0;
    bool transparency = false;
};

// Stage 1: the header, with the transformations that give OpenCV's layout set up.
bool readPngHeader(png_structp png, png_infop info, PngHeader& h)
{
    if (setjmp(png_jmpbuf(png))) return false;
    png_read_info(png, info);
    png_get_IHDR(png, info, &h.width, &h.height, &h.bitDepth, &h.colorType, nullptr, nullptr, nullptr);
    h.transparency = png_get_valid(png, info, PNG_INFO_tRNS) != 0;
    const bool grey = (h.colorType & PNG_COLOR_MASK_COLOR) == 0;
    if (h.colorType == PNG_COLOR_TYPE_PALETTE) png_set_palette_to_rgb(png);
    if (grey && h.bitDepth < 8) png_set_expand_gray_1_2_4_to_8(png);
    if (!grey && h.transparency) png_set_tRNS_to_alpha(png);  // grey keeps one channel, as OpenCV
    if (h.colorType == PNG_COLOR_TYPE_GRAY_ALPHA) png_set_gray_to_rgb(png);
    if (!grey || h.colorType == PNG_COLOR_TYPE_GRAY_ALPHA) png_set_bgr(png);
    if (h.bitDepth == 16 && hostIsLittleEndian()) png_set_swap(png);  // PNG's samples are big-endian
    png_set_interlace_handling(png);
    png_read_update_info(png, info);
    return true;
}

// Stage 2: every row into place.
bool readPngRows(png_structp png, png_infop info, png_bytepp rows)
{
    if (setjmp(png_jmpbuf(png))) return false;
    png_read_image(png, rows);
    png_read_end(png, info);
    return true;
}

bool writePngAll(png_structp png, png_infop info, const cv::Mat& image, int colorType, png_bytepp rows,
                 std::string& out)
{
    if (setjmp(png_jmpbuf(png))) return false;
    png_set_write_fn(png, &out, appendToString, flushNothing);
    png_set_IHDR(png, info, static_cast<png_uint_32>(image.cols), static_cast<png_uint_32>(image.rows),
                 image.depth() == CV_16U ? 16 : 8, colorType, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
                 PNG_FILTER_TYPE_DEFAULT);
    png_set_compression_level(png, 3);
    png_write_info(png, info);
    if (image.channels() >= 3) png_set_bgr(png);
    if (image.depth() == CV_16U && hostIsLittleEndian()) png_set_swap(png);
    png_write_image(png, rows);
    png_write_end(png, info);
    return true;
}

}  // namespace

bool looksLikePng(std::string_view bytes)
{
    return bytes.size() >= 8 && png_sig_cmp(reinterpret_cast<png_const_bytep>(bytes.data()), 0, 8) == 0;
}

cv::Mat decodePng(std::string_view bytes, const std::string& what)
{
    if (!looksLikePng(bytes)) throw Error(what + ": not a PNG file");
    // The declared size (IHDR: big-endian width and height at bytes 16–23) meets the limit before libpng
    // reads on, so a few bytes that declare a huge picture are refused as that, not as truncated.
    if (bytes.size() >= 24 && bytes.substr(12, 4) == "IHDR") {
        auto u32 = [&](size_t at) {
            const auto* b = reinterpret_cast<const unsigned char*>(bytes.data()) + at;
            return std::int64_t(b[0]) << 24 | std::int64_t(b[1]) << 16 | std::int64_t(b[2]) << 8 | b[3];
        };
        checkImageSize(u32(16), u32(20), what);
    }
    PngMessage message;
    png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &message, onPngError, onPngWarning);
    png_infop info = png ? png_create_info_struct(png) : nullptr;
    if (!info) {
        png_destroy_read_struct(&png, nullptr, nullptr);
        throw Error(what + ": out of memory reading PNG");
    }
    // Huge declared sizes are refused by our limit, not by libpng's own (1,000,000 × 1,000,000).
    png_set_user_limits(png, 0x7fffffff, 0x7fffffff);
    ByteCursor cursor{reinterpret_cast<const unsigned char*>(bytes.data()), bytes.size()};
    png_set_read_fn(png, &cursor, readFromCursor);
    PngHeader h;
    cv::Mat image;
    std::vector<png_bytep> rows;
    bool ok = readPngHeader(png, info, h);
    if (ok) {
        // The size met the limit above: libpng reads the same IHDR, which a PNG must open with.
        const int channels = png_get_channels(png, info);
        image.create(static_cast<int>(h.height), static_cast<int>(h.width),
                     CV_MAKETYPE(h.bitDepth == 16 ? CV_16U : CV_8U, channels));
        rows.resize(h.height);
        for (png_uint_32 y = 0; y < h.height; ++y) rows[y] = image.ptr(static_cast<int>(y));
        ok = readPngRows(png, info, rows.data());
    }
    png_destroy_read_struct(&png, &info, nullptr);
    if (!ok) throw Error(what + ": damaged PNG (" + message.text + ")");
    return image;
}

std::string encodePng(const cv::Mat& image)
{
    if (image.empty() || (image.depth() != CV_8U && image.depth() != CV_16U) ||
        (image.channels() != 1 && image.channels() != 3 && image.channels() != 4))
        throw Error("PNG holds 8- or 16-bit images of 1, 3 or 4 channels");
    const int colorType = image.channels() == 1   ? PNG_COLOR_TYPE_GRAY
                          : image.channels() == 3 ? PNG_COLOR_TYPE_RGB
                                                  : PNG_COLOR_TYPE_RGB_ALPHA;
    PngMessage message;
    png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &message, onPngError, onPngWarning);
    png_infop info = png ? png_create_info_struct(png) : nullptr;
    if (!info) {
        png_destroy_write_struct(&png, nullptr);
        throw Error("out of memory writing PNG");
    }
    std::vector<png_bytep> rows(static_cast<size_t>(image.rows));
    for (int y = 0; y < image.rows; ++y) rows[static_cast<size_t>(y)] = const_cast<png_bytep>(image.ptr(y));
    std::string out;
    out.reserve(image.total() * image.elemSize() / 4 + 1024);
    const bool ok = writePngAll(png, info, image, colorType, rows.data(), out);
    png_destroy_write_struct(&png, &info);
    if (!ok) throw Error(std::string("cannot encode PNG (") + message.text + ")");
    return out;
}

}  // namespace toonalgo
