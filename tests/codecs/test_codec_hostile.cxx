/// @file test_codec_hostile.cxx
/// @brief Decoders fed hostile bytes: truncated, random, flipped, oversized, zlib bombs. Each
/// must throw ProtocolError (or, for a corrupted but well-formed payload, return an image of
/// exactly the expected size), never crash or allocate without bound.

#include "wvc/codecs/ImageCodec.h"
#include "wvc/codecs/SyntheticFrame.h"
#include "wvc/codecs/Zlib.h"
#include "wvc/core/Error.h"

#include <gtest/gtest.h>

#include <random>

namespace wvc {
namespace {

constexpr int kW = 240, kH = 288;

std::vector<std::uint8_t> validPayload(CodecId id) {
    return makeCodec(id)->encode(makeSyntheticFrame(kW, kH, 11));
}

/// Decoding either throws ProtocolError or yields a kW x kH image; anything else fails.
void expectRefusedOrWellFormed(ImageCodec& codec, const std::vector<std::uint8_t>& bytes,
                               const std::string& what) {
    try {
        const RgbImage image = codec.decode(bytes, kW, kH);
        EXPECT_EQ(image.width, kW) << what;
        EXPECT_EQ(image.height, kH) << what;
        EXPECT_EQ(image.pixels.size(), size_t(kW) * kH * 3) << what;
    } catch (const ProtocolError&) {
    }
}

class EveryCodec : public ::testing::TestWithParam<int> {
protected:
    CodecId id() const { return static_cast<CodecId>(GetParam()); }
};

TEST_P(EveryCodec, EmptyAndTruncatedPayloadsThrow) {
    auto codec = makeCodec(id());
    EXPECT_THROW(codec->decode(nullptr, 0, kW, kH), ProtocolError);
    const auto payload = validPayload(id());
    for (size_t cut : {size_t(1), size_t(2), size_t(7), payload.size() / 3, payload.size() / 2,
                       payload.size() - 1}) {
        const std::vector<std::uint8_t> truncated(payload.begin(), payload.begin() + cut);
        EXPECT_THROW(codec->decode(truncated, kW, kH), ProtocolError)
            << codecName(id()) << " cut at " << cut;
    }
}

TEST_P(EveryCodec, TrailingBytesOrWrongSizeThrow) {
    auto codec = makeCodec(id());
    auto payload = validPayload(id());
    EXPECT_THROW(codec->decode(payload, kW / 2, kH / 2), ProtocolError) << codecName(id());
    EXPECT_THROW(codec->decode(payload, kW + 1, kH), ProtocolError) << codecName(id());
    if (id() != CodecId::Jpeg) {
        // The JPEG reader stops at its end marker; every other format is exact-length.
        payload.push_back(0);
        EXPECT_THROW(codec->decode(payload, kW, kH), ProtocolError) << codecName(id());
    }
}

TEST_P(EveryCodec, AbsurdExpectedSizesThrowBeforeAllocating) {
    auto codec = makeCodec(id());
    const auto payload = validPayload(id());
    for (auto wh : {std::pair{100000, 100000}, std::pair{0, 10}, std::pair{-5, 10},
                    std::pair{kMaxCodecImageSide + 1, 1}})
        EXPECT_THROW(codec->decode(payload, wh.first, wh.second), ProtocolError)
            << codecName(id()) << " " << wh.first << "x" << wh.second;
}

TEST_P(EveryCodec, RandomBytesThrowOrDecode) {
    auto codec = makeCodec(id());
    std::mt19937 rng(1234 + GetParam());
    for (size_t n : {size_t(1), size_t(16), size_t(1000), size_t(kW) * kH, size_t(kW) * kH * 3}) {
        std::vector<std::uint8_t> bytes(n);
        for (auto& b : bytes)
            b = static_cast<std::uint8_t>(rng());
        expectRefusedOrWellFormed(*codec, bytes, std::string(codecName(id())) + " random");
    }
}

TEST_P(EveryCodec, FlippedBytesThrowOrDecode) {
    auto codec = makeCodec(id());
    const auto payload = validPayload(id());
    std::mt19937 rng(99 + GetParam());
    for (int trial = 0; trial < 40; ++trial) {
        auto bytes = payload;
        const size_t at = rng() % std::min<size_t>(bytes.size(), trial < 20 ? 64 : bytes.size());
        bytes[at] ^= static_cast<std::uint8_t>(1 + rng() % 255);
        expectRefusedOrWellFormed(*codec, bytes, std::string(codecName(id())) + " flip");
    }
}

INSTANTIATE_TEST_SUITE_P(Codecs, EveryCodec, ::testing::Range(0, kCodecCount),
                         [](const auto& info) {
                             std::string n = codecName(static_cast<CodecId>(info.param));
                             for (auto& c : n)
                                 if (c == '-')
                                     c = '_';
                             return n;
                         });

TEST(HostilePayloads, ZlibBombsStopAtTheLimit) {
    const std::vector<std::uint8_t> zeros(64u << 20, 0); // 64 MiB inflate from ~64 KiB
    const auto bomb = zlibCompress(zeros.data(), zeros.size(), 9);
    ASSERT_LT(bomb.size(), 100000u);
    EXPECT_THROW(makeCodec(CodecId::Zlib)->decode(bomb, 480, 576), ProtocolError);
    EXPECT_THROW(makeCodec(CodecId::CccZlib)->decode(bomb, 480, 576), ProtocolError);
    EXPECT_THROW(zlibDecompress(bomb.data(), bomb.size(), 1000), ProtocolError);
    // Exactly at the limit is fine, one byte over is not.
    const auto exact = zlibCompress(zeros.data(), 1000, 1);
    EXPECT_EQ(zlibDecompress(exact.data(), exact.size(), 1000).size(), 1000u);
    EXPECT_THROW(zlibDecompress(exact.data(), exact.size(), 999), ProtocolError);
}

TEST(HostilePayloads, ZlibPayloadOfTheWrongLengthThrows) {
    const std::vector<std::uint8_t> shortPixels(size_t(kW) * kH * 3 - 3, 7);
    const auto z = zlibCompress(shortPixels.data(), shortPixels.size(), 1);
    EXPECT_THROW(makeCodec(CodecId::Zlib)->decode(z, kW, kH), ProtocolError);
}

std::vector<std::uint8_t> fsPayload(int count, int width, int height, std::uint8_t index) {
    std::vector<std::uint8_t> p{static_cast<std::uint8_t>(count & 0xff),
                                static_cast<std::uint8_t>(count >> 8)};
    p.resize(p.size() + size_t(std::max(count, 0)) * 3, 100);
    p.resize(p.size() + size_t(width) * height, index);
    return p;
}

TEST(HostilePayloads, FsPaletteCountsAndIndicesAreChecked) {
    auto fs = makeCodec(CodecId::Fs);
    EXPECT_EQ(fs->decode(fsPayload(4, 8, 8, 3), 8, 8).width, 8);
    EXPECT_THROW(fs->decode(fsPayload(0, 8, 8, 0), 8, 8), ProtocolError);
    EXPECT_THROW(fs->decode(fsPayload(257, 8, 8, 0), 8, 8), ProtocolError);
    EXPECT_THROW(fs->decode(fsPayload(65535, 8, 8, 0), 8, 8), ProtocolError);
    EXPECT_THROW(fs->decode(fsPayload(4, 8, 8, 4), 8, 8), ProtocolError); // index >= count
    EXPECT_THROW(fs->decode(fsPayload(4, 8, 7, 0), 8, 8), ProtocolError); // too few indices
}

TEST(HostilePayloads, CccModesTablesAndIndicesAreChecked) {
    auto ccc = makeCodec(CodecId::Ccc);
    // 8x8 = 4 cells. Palette mode with a 2-entry table.
    std::vector<std::uint8_t> good{0, 2, 0, 10, 20, 30, 40, 50, 60};
    for (int i = 0; i < 4; ++i)
        good.insert(good.end(), {0xff, 0x00, 0, 1});
    EXPECT_EQ(ccc->decode(good, 8, 8).width, 8);
    auto badMode = good;
    badMode[0] = 2;
    EXPECT_THROW(ccc->decode(badMode, 8, 8), ProtocolError);
    auto badIndex = good;
    badIndex.back() = 2;
    EXPECT_THROW(ccc->decode(badIndex, 8, 8), ProtocolError);
    auto emptyTable = good;
    emptyTable[1] = 0;
    EXPECT_THROW(ccc->decode(emptyTable, 8, 8), ProtocolError);
    auto hugeTable = good;
    hugeTable[1] = 0x2c;
    hugeTable[2] = 0x01; // 300 entries
    EXPECT_THROW(ccc->decode(hugeTable, 8, 8), ProtocolError);
    EXPECT_THROW(ccc->decode(good, 12, 8), ProtocolError); // 6 cells expected
    // RGB565 mode: 6 bytes per cell.
    std::vector<std::uint8_t> rgb{1};
    rgb.resize(1 + 4 * 6, 0xab);
    EXPECT_EQ(ccc->decode(rgb, 8, 8).height, 8);
    rgb.pop_back();
    EXPECT_THROW(ccc->decode(rgb, 8, 8), ProtocolError);
}

TEST(HostilePayloads, ImageFilesOfAnotherSizeThrow) {
    // A well-formed PNG or JPEG of 16x16 is not a 240x288 frame.
    const RgbImage tiny = makeSyntheticFrame(16, 16, 1);
    for (CodecId id : {CodecId::Png, CodecId::Jpeg, CodecId::FsPng}) {
        const auto payload = makeCodec(id)->encode(tiny);
        EXPECT_THROW(makeCodec(id)->decode(payload, kW, kH), ProtocolError) << codecName(id);
    }
    // A PNG whose header claims a huge size is refused from the header alone.
    auto png = makeCodec(CodecId::Png)->encode(tiny);
    png[16] = 0x7f; // width 0x7f000010
    EXPECT_THROW(makeCodec(CodecId::Png)->decode(png, kW, kH), ProtocolError);
}

} // namespace
} // namespace wvc
