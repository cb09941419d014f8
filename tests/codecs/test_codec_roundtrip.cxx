/// @file test_codec_roundtrip.cxx
/// @brief Round trips of the eight codecs: lossless ones exact, lossy ones above a PSNR floor,
/// payload sizes as the formats state, odd image sizes.
///
/// PSNR floors (decoded image against the original, paper Eq. 4/5, before RGB565), from
/// `wvc-bench codecs` (worst frame of each set):
///   codec, q85 4:2:0   synthetic 480x576/240x288   real server frames 480x576/240x288
///   jpeg               42.0 / 40.2                 44.3 / 41.8
///   fs                 41.9 / 43.0                 41.4 / 39.9
///   ccc (palette)      41.4 / 38.7                 36.7 / 33.1
/// (real: 9 frames of wvc-server on a small phantom study, endoscopic/overview/axial main
/// views, no overlay burnt in; with the overlay burnt in, JPEG's worst frame drops to 34.5 /
/// 32.6 dB, which is the paper's point in Table 1). The floors leave a few dB for other
/// renderings; a frame of tests/data/frames/ below them is a regression or a wrong floor and
/// should be looked at, not hidden.

#include "TestFrames.h"

#include "wvc/codecs/ImageCodec.h"
#include "wvc/codecs/ImageQuality.h"
#include "wvc/codecs/SyntheticFrame.h"
#include "wvc/core/Error.h"

#include <gtest/gtest.h>

#include <set>

namespace wvc {
namespace {

constexpr double kJpeg85FloorDb = 35.0;
constexpr double kFsFloorDb = 30.0;
constexpr double kCccPaletteFloorDb = 28.0;
constexpr double kCccRgb565FloorDb = 29.0;

RgbImage roundTrip(CodecId id, const RgbImage& image, const CodecParams& params = {}) {
    auto codec = makeCodec(id, params);
    EXPECT_EQ(codec->id(), id);
    const std::vector<std::uint8_t> payload = codec->encode(image);
    // A fresh object decodes it: payloads carry everything the decoder needs.
    return makeCodec(id)->decode(payload, image.width, image.height);
}

size_t cccCells(int w, int h) {
    return size_t((w + 3) / 4) * size_t((h + 3) / 4);
}

TEST(CodecNames, ParseAndPrintEveryCodec) {
    const char* names[] = {"raw", "zlib", "png", "jpeg", "fs", "fs-png", "ccc", "ccc-zlib"};
    for (int i = 0; i < kCodecCount; ++i) {
        const auto id = parseCodecId(names[i]);
        ASSERT_TRUE(id) << names[i];
        EXPECT_EQ(static_cast<int>(*id), i);
        EXPECT_STREQ(codecName(*id), names[i]);
        EXPECT_EQ(codecIdFromWire(static_cast<std::uint8_t>(i)), id);
    }
    EXPECT_FALSE(parseCodecId("JPEG"));
    EXPECT_FALSE(parseCodecId(""));
    EXPECT_FALSE(codecIdFromWire(8));
    EXPECT_EQ(parseSubsampling("4:2:2"), JpegSubsampling::S422);
    EXPECT_FALSE(parseSubsampling("411"));
}

TEST(CodecRoundTrip, LosslessCodecsAreExact) {
    for (CodecId id : {CodecId::Raw, CodecId::Zlib, CodecId::Png})
        for (const auto& f : test::codecTestFrames())
            EXPECT_TRUE(roundTrip(id, f.image) == f.image) << codecName(id) << " on " << f.name;
}

TEST(CodecRoundTrip, LossyCodecsKeepTheirPsnrFloor) {
    CodecParams rgb565;
    rgb565.cccColors = CccColors::Rgb565;
    for (const auto& f : test::codecTestFrames()) {
        EXPECT_GE(psnr(f.image, roundTrip(CodecId::Jpeg, f.image)), kJpeg85FloorDb) << f.name;
        EXPECT_GE(psnr(f.image, roundTrip(CodecId::Fs, f.image)), kFsFloorDb) << f.name;
        EXPECT_GE(psnr(f.image, roundTrip(CodecId::FsPng, f.image)), kFsFloorDb) << f.name;
        EXPECT_GE(psnr(f.image, roundTrip(CodecId::Ccc, f.image)), kCccPaletteFloorDb) << f.name;
        EXPECT_GE(psnr(f.image, roundTrip(CodecId::CccZlib, f.image)), kCccPaletteFloorDb)
            << f.name;
        EXPECT_GE(psnr(f.image, roundTrip(CodecId::Ccc, f.image, rgb565)), kCccRgb565FloorDb)
            << f.name;
    }
}

TEST(CodecRoundTrip, WrappedPayloadsDecodeLikeTheirInnerCodec) {
    // fs-png holds the same palette and indices as fs; ccc-zlib the same cells as ccc.
    for (const auto& f : test::codecTestFrames()) {
        EXPECT_TRUE(roundTrip(CodecId::FsPng, f.image) == roundTrip(CodecId::Fs, f.image))
            << f.name;
        EXPECT_TRUE(roundTrip(CodecId::CccZlib, f.image) == roundTrip(CodecId::Ccc, f.image))
            << f.name;
    }
}

TEST(CodecRoundTrip, JpegQualityAndSubsamplingTradeBytesForPsnr) {
    const RgbImage image = makeSyntheticFrame(480, 576, 3);
    CodecParams low, high, full444;
    low.jpegQuality = 40;
    high.jpegQuality = 95;
    full444.subsampling = JpegSubsampling::S444;
    const auto lowBytes = makeCodec(CodecId::Jpeg, low)->encode(image).size();
    const auto highBytes = makeCodec(CodecId::Jpeg, high)->encode(image).size();
    EXPECT_LT(lowBytes, highBytes);
    EXPECT_LT(psnr(image, roundTrip(CodecId::Jpeg, image, low)),
              psnr(image, roundTrip(CodecId::Jpeg, image, high)));
    EXPECT_GT(psnr(image, roundTrip(CodecId::Jpeg, image, full444)),
              psnr(image, roundTrip(CodecId::Jpeg, image)));
    CodecParams s422;
    s422.subsampling = JpegSubsampling::S422;
    EXPECT_GE(psnr(image, roundTrip(CodecId::Jpeg, image, s422)), kJpeg85FloorDb);
}

TEST(CodecRoundTrip, FsPayloadIsPaletteAndOneIndexPerPixel) {
    for (const auto& f : test::codecTestFrames()) {
        const auto payload = makeCodec(CodecId::Fs)->encode(f.image);
        ASSERT_GE(payload.size(), 2u);
        const size_t count = payload[0] | (payload[1] << 8);
        EXPECT_GE(count, 1u);
        EXPECT_LE(count, 256u);
        EXPECT_EQ(payload.size(), 2 + 3 * count + size_t(f.image.width) * f.image.height) << f.name;
    }
}

TEST(CodecRoundTrip, FsReproducesImagesThatFitThePalette) {
    // 27 well separated colours (one per 5-bit histogram bin): no quantization error, so no
    // error to diffuse, so the image comes back exactly.
    RgbImage image(64, 48);
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x) {
            const int k = (x / 8 + y / 8 * 8) % 27;
            image.row(y)[x * 3] = static_cast<std::uint8_t>((k % 3) * 120);
            image.row(y)[x * 3 + 1] = static_cast<std::uint8_t>((k / 3 % 3) * 120);
            image.row(y)[x * 3 + 2] = static_cast<std::uint8_t>((k / 9) * 120);
        }
    EXPECT_TRUE(roundTrip(CodecId::Fs, image) == image);
    EXPECT_TRUE(roundTrip(CodecId::FsPng, image) == image);
}

TEST(CodecRoundTrip, CccIsAboutTwoBitsPerPixel) {
    for (const auto& f : test::codecTestFrames()) {
        const int w = f.image.width, h = f.image.height;
        const auto payload = makeCodec(CodecId::Ccc)->encode(f.image);
        ASSERT_GE(payload.size(), 3u);
        EXPECT_EQ(payload[0], 0); // palette mode
        const size_t table = payload[1] | (payload[2] << 8);
        EXPECT_EQ(payload.size(), 3 + 3 * table + 4 * cccCells(w, h)) << f.name;
        // 32 bits per 4x4 cell is 2 bits per pixel; the table adds at most 771 bytes.
        EXPECT_LE(payload.size() * 8.0 / (double(w) * h), 2.0 + 771 * 8.0 / (double(w) * h));
        CodecParams rgb565;
        rgb565.cccColors = CccColors::Rgb565;
        EXPECT_EQ(makeCodec(CodecId::Ccc, rgb565)->encode(f.image).size(), 1 + 6 * cccCells(w, h));
    }
}

TEST(CodecRoundTrip, CccReproducesTwoColourCellsExactly) {
    // Each 4x4 cell holds two RGB565-exact colours: both CCC modes must give it back.
    RgbImage image(32, 16);
    const std::uint8_t colours[4][3] = {{255, 0, 0}, {0, 0, 255}, {0, 255, 0}, {255, 255, 255}};
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x) {
            const int cell = x / 4 + y / 4;
            const auto* c = colours[((x + y) % 2 ? cell : cell + 1) % 4];
            std::copy(c, c + 3, image.row(y) + x * 3);
        }
    CodecParams rgb565;
    rgb565.cccColors = CccColors::Rgb565;
    EXPECT_TRUE(roundTrip(CodecId::Ccc, image, rgb565) == image);
    EXPECT_TRUE(roundTrip(CodecId::Ccc, image) == image);
    EXPECT_TRUE(roundTrip(CodecId::CccZlib, image) == image);
}

TEST(CodecRoundTrip, OddSizesWorkForEveryCodec) {
    const int sizes[][2] = {{1, 1}, {3, 5}, {5, 7}, {17, 13}, {241, 289}, {4, 1}};
    CodecParams rgb565;
    rgb565.cccColors = CccColors::Rgb565;
    for (const auto& s : sizes) {
        const RgbImage image = makeSyntheticFrame(s[0], s[1], 9);
        for (int i = 0; i < kCodecCount; ++i) {
            const auto id = static_cast<CodecId>(i);
            const RgbImage back = roundTrip(id, image);
            ASSERT_EQ(back.width, s[0]) << codecName(id);
            ASSERT_EQ(back.height, s[1]) << codecName(id);
            ASSERT_EQ(back.pixels.size(), image.pixels.size());
            if (isLossless(id)) {
                EXPECT_TRUE(back == image) << codecName(id) << " " << s[0] << "x" << s[1];
            }
        }
        EXPECT_EQ(roundTrip(CodecId::CccZlib, image, rgb565).width, s[0]);
    }
}

TEST(CodecRoundTrip, EncodersRefuseBadImages) {
    for (int i = 0; i < kCodecCount; ++i) {
        auto codec = makeCodec(static_cast<CodecId>(i));
        EXPECT_THROW(codec->encode(RgbImage()), InputError) << codecName(codec->id());
        RgbImage inconsistent(4, 4);
        inconsistent.pixels.resize(5);
        EXPECT_THROW(codec->encode(inconsistent), InputError) << codecName(codec->id());
    }
}

TEST(CodecRoundTrip, OneCodecObjectServesManyFrames) {
    // Handles and buffers are reused between calls: results must not depend on history.
    for (int i = 0; i < kCodecCount; ++i) {
        const auto id = static_cast<CodecId>(i);
        auto codec = makeCodec(id);
        const RgbImage big = makeSyntheticFrame(480, 576, 4),
                       small = makeSyntheticFrame(240, 288, 5);
        const auto first = codec->encode(small);
        codec->encode(big);
        EXPECT_EQ(codec->encode(small), first) << codecName(id);
        EXPECT_TRUE(codec->decode(first, 240, 288) == makeCodec(id)->decode(first, 240, 288));
    }
}

TEST(CodecRoundTrip, RealRenderedFramesAreCoveredWhenPresent) {
    if (test::realRenderedFrames().empty())
        GTEST_SKIP() << "no PNG frames in tests/data/frames/: only synthetic frames were tested";
    for (const auto& f : test::realRenderedFrames()) {
        EXPECT_GT(f.image.width, 0) << f.name;
        EXPECT_GT(f.image.height, 0) << f.name;
    }
}

} // namespace
} // namespace wvc
