/// @file test_image_quality.cxx
/// @brief PSNR as paper Eq. 4/5 (per channel, then averaged) and the RGB565 display model.

#include "wvc/codecs/ImageQuality.h"
#include "wvc/codecs/SyntheticFrame.h"
#include "wvc/core/Error.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace wvc {
namespace {

RgbImage randomImage(int w, int h, unsigned seed) {
    RgbImage image(w, h);
    std::mt19937 rng(seed);
    for (auto& p : image.pixels)
        p = static_cast<std::uint8_t>(rng());
    return image;
}

TEST(Psnr, IdenticalChannelsCountAsTheCap) {
    const RgbImage a = makeSyntheticFrame(64, 48, 1);
    const auto c = channelPsnr(a, a);
    for (double v : c)
        EXPECT_EQ(v, kPsnrIdenticalDb);
    EXPECT_EQ(psnr(a, a), kPsnrIdenticalDb);
}

TEST(Psnr, ConstantOffsetOfOneIs48Point13PerChannel) {
    RgbImage a(40, 30), b(40, 30);
    for (size_t i = 0; i < a.pixels.size(); ++i) {
        a.pixels[i] = static_cast<std::uint8_t>(i % 200);
        b.pixels[i] = static_cast<std::uint8_t>(a.pixels[i] + 1);
    }
    const double expected = 10.0 * std::log10(255.0 * 255.0); // MSE = 1
    EXPECT_NEAR(expected, 48.1308, 1e-4);
    for (double v : channelPsnr(a, b))
        EXPECT_NEAR(v, expected, 1e-9);
    EXPECT_NEAR(psnr(a, b), expected, 1e-9);
}

TEST(Psnr, ChannelsAreAveragedNotPooled) {
    // Only red differs, by 10 everywhere: red 28.13 dB, green and blue identical.
    RgbImage a(16, 16), b(16, 16);
    for (size_t i = 0; i < b.pixels.size(); i += 3)
        b.pixels[i] = 10;
    const auto c = channelPsnr(a, b);
    const double red = 10.0 * std::log10(255.0 * 255.0 / 100.0);
    EXPECT_NEAR(c[0], red, 1e-9);
    EXPECT_EQ(c[1], kPsnrIdenticalDb);
    EXPECT_EQ(c[2], kPsnrIdenticalDb);
    EXPECT_NEAR(psnr(a, b), (red + 2 * kPsnrIdenticalDb) / 3.0, 1e-9);
}

TEST(Psnr, HalfThePixelsOffByTwo) {
    // MSE = (0 + 4) / 2 = 2 on every channel.
    RgbImage a(10, 10), b(10, 10);
    for (int y = 0; y < 10; ++y)
        for (int x = 0; x < 10; ++x)
            for (int c = 0; c < 3; ++c)
                b.row(y)[x * 3 + c] = (x + y) % 2 ? 2 : 0;
    EXPECT_NEAR(psnr(a, b), 10.0 * std::log10(65025.0 / 2.0), 1e-9);
}

TEST(Psnr, DifferentSizesAreRefused) {
    EXPECT_THROW(psnr(RgbImage(4, 4), RgbImage(4, 5)), InputError);
    EXPECT_THROW(psnr(RgbImage(), RgbImage()), InputError);
}

TEST(Rgb565, BitReplicationOfKnownValues) {
    RgbImage image(3, 1);
    const std::uint8_t in[9] = {255, 255, 255, 0, 0, 0, 132, 132, 7};
    std::copy(in, in + 9, image.pixels.begin());
    const RgbImage q = quantizeRgb565(image);
    // 132: r5 = 16 -> 128 | 4 = 132; g6 = 33 -> 132 | 2 = 134. 7: b5 = 0 -> 0.
    const std::uint8_t expected[9] = {255, 255, 255, 0, 0, 0, 132, 134, 0};
    for (int i = 0; i < 9; ++i)
        EXPECT_EQ(q.pixels[i], expected[i]) << i;
}

TEST(Rgb565, IsIdempotentAndBoundedInError) {
    const RgbImage image = randomImage(97, 61, 5);
    const RgbImage q = quantizeRgb565(image);
    EXPECT_TRUE(quantizeRgb565(q) == q);
    for (size_t i = 0; i < image.pixels.size(); ++i) {
        const int bound = (i % 3 == 1) ? 3 : 7; // 6-bit green, 5-bit red and blue
        EXPECT_LE(std::abs(int(image.pixels[i]) - int(q.pixels[i])), bound) << i;
    }
    // Hence at least 10 log10(255^2 / 7^2) = 31.2 dB on any image.
    EXPECT_GE(psnr(image, q), 10.0 * std::log10(65025.0 / 49.0));
}

} // namespace
} // namespace wvc
