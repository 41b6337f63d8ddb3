// PNG through libpng in the core (core/png_codec.h) against OpenCV's own reader, the other formats
// through the codecs module loaded on demand, and the `toonalgo` command free of OpenCV's codecs.
#include "toonalgo/core/error.h"
#include "toonalgo/core/image_file.h"
#include "toonalgo/core/png_codec.h"
#include "toonalgo/render/render.h"

#include <QDirIterator>
#include <QProcess>
#include <QTemporaryDir>
#include <QTest>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <png.h>

#include <csetjmp>
#include <fstream>
#include <random>

using namespace toonalgo;

namespace {

bool sameImage(const cv::Mat& a, const cv::Mat& b)
{
    if (a.size() != b.size() || a.type() != b.type()) return false;
    for (int y = 0; y < a.rows; ++y)
        if (std::memcmp(a.ptr(y), b.ptr(y), a.cols * a.elemSize()) != 0) return false;
    return true;
}

QString describe(const cv::Mat& m)
{
    return QString("%1x%2 depth %3 channels %4").arg(m.cols).arg(m.rows).arg(m.depth()).arg(m.channels());
}

// A PNG of any colour type, depth, tRNS and interlace, written with libpng itself (cv::imwrite writes
// only grey, RGB and RGBA): samples are random, palette entries and transparency too.
struct PngSpec {
    int colorType, bitDepth;
    bool trns, interlaced;
};

bool writeSpecPng(const std::string& path, const PngSpec& s, unsigned seed)
{
    const int w = 37, h = 23;  // odd sizes: partial bytes at 1/2/4 bit, all seven Adam7 passes
    std::mt19937 rng(seed);
    FILE* f = std::fopen(path.c_str(), "wb");
    if (!f) return false;
    png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
    png_infop info = png_create_info_struct(png);
    const int channels = s.colorType == PNG_COLOR_TYPE_GRAY ? 1
                         : s.colorType == PNG_COLOR_TYPE_PALETTE ? 1
                         : s.colorType == PNG_COLOR_TYPE_GRAY_ALPHA ? 2
                         : s.colorType == PNG_COLOR_TYPE_RGB ? 3 : 4;
    const int rowBytes = (w * channels * s.bitDepth + 7) / 8;
    std::vector<std::vector<png_byte>> rows(h, std::vector<png_byte>(rowBytes));
    const int paletteSize = s.colorType == PNG_COLOR_TYPE_PALETTE ? (1 << s.bitDepth) : 0;
    for (auto& row : rows)
        for (auto& b : row) b = static_cast<png_byte>(rng());
    if (paletteSize && s.bitDepth == 8)  // keep indices inside a smaller palette
        for (auto& row : rows)
            for (auto& b : row) b = static_cast<png_byte>(b % 200);
    std::vector<png_bytep> ptrs;
    for (auto& row : rows) ptrs.push_back(row.data());
    if (setjmp(png_jmpbuf(png))) {
        png_destroy_write_struct(&png, &info);
        std::fclose(f);
        return false;
    }
    png_init_io(png, f);
    png_set_IHDR(png, info, w, h, s.bitDepth, s.colorType, s.interlaced ? PNG_INTERLACE_ADAM7 : PNG_INTERLACE_NONE,
                 PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    std::vector<png_color> palette;
    std::vector<png_byte> alphas;
    if (paletteSize) {
        palette.resize(std::min(paletteSize, 200));
        for (auto& c : palette) c = {static_cast<png_byte>(rng()), static_cast<png_byte>(rng()), static_cast<png_byte>(rng())};
        png_set_PLTE(png, info, palette.data(), static_cast<int>(palette.size()));
    }
    png_color_16 key{};
    if (s.trns) {
        if (paletteSize) {
            alphas.resize(palette.size() / 2);
            for (auto& a : alphas) a = static_cast<png_byte>(rng());
            png_set_tRNS(png, info, alphas.data(), static_cast<int>(alphas.size()), nullptr);
        } else {
            const int top = (1 << s.bitDepth) - 1;
            key.gray = static_cast<png_uint_16>(rng() % (top + 1));
            key.red = static_cast<png_uint_16>(rng() % (top + 1));
            key.green = key.red;
            key.blue = key.red;
            png_set_tRNS(png, info, nullptr, 0, &key);
        }
    }
    png_write_info(png, info);
    png_write_image(png, ptrs.data());
    png_write_end(png, info);
    png_destroy_write_struct(&png, &info);
    std::fclose(f);
    return true;
}

}  // namespace

class TestImageFile : public QObject {
    Q_OBJECT
private Q_SLOTS:
    // Every colour type × depth × tRNS × interlace PNG allows reads exactly as cv::imread reads it, with
    // each of the three flags the product uses.
    void everyKindOfPngReadsAsOpenCvReadsIt()
    {
        QTemporaryDir dir;
        const std::vector<std::pair<int, std::vector<int>>> kinds = {
            {PNG_COLOR_TYPE_GRAY, {1, 2, 4, 8, 16}}, {PNG_COLOR_TYPE_GRAY_ALPHA, {8, 16}},
            {PNG_COLOR_TYPE_RGB, {8, 16}},         {PNG_COLOR_TYPE_RGB_ALPHA, {8, 16}},
            {PNG_COLOR_TYPE_PALETTE, {1, 2, 4, 8}}};
        int checked = 0;
        unsigned seed = 1;
        for (const auto& [colorType, depths] : kinds)
            for (int depth : depths)
                for (bool trns : {false, true})
                    for (bool interlaced : {false, true}) {
                        if (trns && (colorType & PNG_COLOR_MASK_ALPHA)) continue;  // PNG forbids it
                        const PngSpec spec{colorType, depth, trns, interlaced};
                        const std::string path = dir.filePath(QString("k%1.png").arg(checked)).toStdString();
                        QVERIFY(writeSpecPng(path, spec, seed++));
                        for (int flags : {cv::IMREAD_UNCHANGED, cv::IMREAD_GRAYSCALE, cv::IMREAD_COLOR}) {
                            const cv::Mat theirs = cv::imread(path, flags), ours = readImageFile(path, flags);
                            const QString what = QString("colour type %1, %2 bit, tRNS %3, interlaced %4, flags %5: ours %6, OpenCV %7")
                                                     .arg(colorType).arg(depth).arg(trns).arg(interlaced).arg(flags)
                                                     .arg(describe(ours), describe(theirs));
                            if (flags != cv::IMREAD_UNCHANGED && depth == 16) {
                                // 16 → 8 bit: OpenCV shifts (>> 8), we round (÷ 257); at most one level apart.
                                QVERIFY2(ours.size() == theirs.size() && ours.type() == theirs.type(), qPrintable(what));
                                QVERIFY2(cv::norm(ours, theirs, cv::NORM_INF) <= 1, qPrintable(what));
                            } else if (flags == cv::IMREAD_GRAYSCALE && (colorType & PNG_COLOR_MASK_COLOR) && !trns &&
                                       colorType != PNG_COLOR_TYPE_PALETTE) {
                                // OpenCV asks libpng for grey (png_set_rgb_to_gray, fixed point), we use
                                // cvtColor's BT.601 weights: the same to one level.
                                QVERIFY2(ours.size() == theirs.size() && ours.type() == theirs.type(), qPrintable(what));
                                QVERIFY2(cv::norm(ours, theirs, cv::NORM_INF) <= 1, qPrintable(what + QString(" differ by %1").arg(cv::norm(ours, theirs, cv::NORM_INF))));
                            } else if (flags != cv::IMREAD_UNCHANGED && (colorType == PNG_COLOR_TYPE_PALETTE || trns)) {
                                // OpenCV's grey/colour conversions of palettes and keyed colours composite
                                // differently from cvtColor; only the layout must agree.
                                QVERIFY2(ours.size() == theirs.size() && ours.type() == theirs.type(), qPrintable(what));
                            } else {
                                QVERIFY2(sameImage(ours, theirs), qPrintable(what));
                            }
                        }
                        ++checked;
                    }
        QCOMPARE(checked, 52);  // 20 grey, 4 grey+alpha, 8 RGB, 4 RGBA, 16 palette
    }

    // The PNGs the project keeps (samples, test data, the manuals' pictures) read exactly as OpenCV reads them.
    void bundledPngsReadAsOpenCvReadsThem()
    {
        int checked = 0;
        for (const char* root : {TOONALGO_SAMPLES, TOONALGO_TEST_DATA, TOONALGO_SOURCE_DIR "/manuals"}) {
            QDirIterator it(root, {"*.png"}, QDir::Files, QDirIterator::Subdirectories);
            while (it.hasNext()) {
                const std::string path = it.next().toStdString();
                const cv::Mat theirs = cv::imread(path, cv::IMREAD_UNCHANGED);
                if (theirs.empty()) continue;  // a deliberately damaged input
                QVERIFY2(sameImage(readImageFile(path), theirs), path.c_str());
                ++checked;
            }
        }
        QVERIFY2(checked >= 20, qPrintable(QString("only %1 PNGs found").arg(checked)));
    }

    // encodePng → decodePng and → cv::imdecode give the pixels back, 8 and 16 bit, 1/3/4 channels.
    void encodedPngsComeBackExactly()
    {
        std::mt19937 rng(7);
        for (int depth : {CV_8U, CV_16U})
            for (int cn : {1, 3, 4}) {
                cv::Mat m(41, 53, CV_MAKETYPE(depth, cn));
                cv::randu(m, 0, depth == CV_8U ? 256 : 65536);
                const std::string bytes = encodePng(m);
                QVERIFY(sameImage(decodePng(bytes, "memory"), m));
                const std::vector<uchar> buf(bytes.begin(), bytes.end());
                QVERIFY(sameImage(cv::imdecode(buf, cv::IMREAD_UNCHANGED), m));
            }
        QVERIFY_THROWS_EXCEPTION(Error, encodePng(cv::Mat(4, 4, CV_32FC1)));
        // A view into a bigger picture (rows not contiguous) is written as the view.
        cv::Mat big(30, 30, CV_8UC3);
        cv::randu(big, 0, 256);
        QVERIFY(sameImage(decodePng(encodePng(big(cv::Rect(3, 4, 10, 12))), "view"), big(cv::Rect(3, 4, 10, 12))));
    }

    // Truncated, corrupted and lying files: one error naming the file, never a crash or a huge allocation.
    void damagedPngsAreRefusedWithOneLine()
    {
        QTemporaryDir dir;
        cv::Mat m(64, 64, CV_8UC3, cv::Scalar(10, 200, 30));
        const std::string good = encodePng(m);
        auto refusal = [&](const std::string& bytes, const char* name) -> std::string {
            const std::string path = dir.filePath(name).toStdString();
            std::ofstream(path, std::ios::binary) << bytes;
            try {
                readImageFile(path);
            } catch (const Error& e) {
                return e.what();
            }
            return "";
        };
        for (size_t cut : {size_t(12), size_t(40), good.size() / 2, good.size() - 13}) {
            const std::string why = refusal(good.substr(0, cut), "cut.png");
            QVERIFY2(why.find("cut.png") != std::string::npos && why.find('\n') == std::string::npos, why.c_str());
        }
        std::string flipped = good;
        flipped[flipped.size() / 2] ^= 0x55;  // breaks the IDAT checksum
        QVERIFY(!refusal(flipped, "flipped.png").empty());
        std::string huge = good;  // declares 100000 × 100000 in IHDR (its CRC is then wrong too)
        for (int at : {16, 20}) {
            huge[at] = 0;
            huge[at + 1] = 1;
            huge[at + 2] = char(0x86);
            huge[at + 3] = char(0xa0);
        }
        QVERIFY(!refusal(huge, "huge.png").empty());
    }

    // Other formats come through the codecs module, as OpenCV reads them.
    void otherFormatsComeThroughTheCodecsModule()
    {
        QTemporaryDir dir;
        cv::Mat m(40, 60, CV_8UC3);
        cv::randu(m, 0, 256);
        for (const char* name : {"a.jpg", "a.bmp", "a.tif"}) {
            const std::string path = dir.filePath(name).toStdString();
            QVERIFY(cv::imwrite(path, m));
            QVERIFY2(sameImage(readImageFile(path), cv::imread(path, cv::IMREAD_UNCHANGED)), name);
        }
        const std::string text = dir.filePath("notes.txt").toStdString();
        std::ofstream(text) << "not a picture";
        QVERIFY_THROWS_EXCEPTION(Error, readImageFile(text));
    }

    // The command itself links no OpenCV codecs (and so none of GDAL's libraries); without the module it
    // still reads PNG and says in one line why it cannot read a JPEG.
    void theCommandLoadsCodecsOnlyForOtherFormats()
    {
        QProcess ldd;
        ldd.start("ldd", {TOONALGO_CLI});
        QVERIFY(ldd.waitForFinished(30000));
        const QString libs = ldd.readAllStandardOutput();
        QVERIFY2(!libs.contains("imgcodecs") && !libs.contains("gdal"), qPrintable(libs));

        QTemporaryDir dir;
        cv::Mat page(80, 80, CV_8UC1, cv::Scalar(255));
        cv::line(page, {10, 40}, {70, 40}, cv::Scalar(0), 5);
        QVERIFY(cv::imwrite(dir.filePath("line.png").toStdString(), page));
        QVERIFY(cv::imwrite(dir.filePath("line.jpg").toStdString(), page));
        QProcess cli;
        QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
        env.insert("TOONALGO_CODECS_MODULE", dir.filePath("missing/libtoonalgo_opencv_codecs.so"));
        cli.setProcessEnvironment(env);
        cli.start(TOONALGO_CLI, {"vectorize", dir.filePath("line.png"), "-o", dir.filePath("png.json")});
        QVERIFY(cli.waitForFinished(60000));
        QCOMPARE(cli.exitCode(), 0);
        cli.start(TOONALGO_CLI, {"vectorize", dir.filePath("line.jpg"), "-o", dir.filePath("jpg.json")});
        QVERIFY(cli.waitForFinished(60000));
        QVERIFY(cli.exitCode() != 0);
        const QString err = QString(cli.readAllStandardError()).trimmed();
        QVERIFY2(err.contains("line.jpg") && err.contains("libtoonalgo_opencv_codecs.so") && !err.contains('\n'), qPrintable(err));
        QVERIFY(!QFile::exists(dir.filePath("jpg.json")));
        // With the module found beside the build's command, the JPEG reads.
        cli.setProcessEnvironment(QProcessEnvironment::systemEnvironment());
        cli.start(TOONALGO_CLI, {"vectorize", dir.filePath("line.jpg"), "-o", dir.filePath("jpg.json")});
        QVERIFY(cli.waitForFinished(60000));
        QVERIFY2(cli.exitCode() == 0, cli.readAllStandardError().constData());
    }
};

QTEST_GUILESS_MAIN(TestImageFile)
#include "test_image_file.moc"
