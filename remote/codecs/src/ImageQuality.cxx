/// @file ImageQuality.cxx
#include "wvc/codecs/ImageQuality.h"

#include "wvc/core/Error.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace wvc {

std::array<double, 3> channelPsnr(const RgbImage& reference, const RgbImage& shown) {
    const size_t bytes = static_cast<size_t>(reference.width) * reference.height * 3;
    if (reference.empty() || reference.width != shown.width || reference.height != shown.height ||
        reference.pixels.size() != bytes || shown.pixels.size() != bytes)
        throw InputError("psnr: images of different or empty sizes (" +
                         std::to_string(reference.width) + "x" + std::to_string(reference.height) +
                         " and " + std::to_string(shown.width) + "x" +
                         std::to_string(shown.height) + ")");
    std::uint64_t squared[3] = {0, 0, 0};
    const std::uint8_t* a = reference.pixels.data();
    const std::uint8_t* b = shown.pixels.data();
    for (size_t i = 0; i < bytes; i += 3)
        for (int c = 0; c < 3; ++c) {
            const int d = int(a[i + c]) - int(b[i + c]);
            squared[c] += static_cast<std::uint64_t>(d * d);
        }
    const double pixels = static_cast<double>(bytes / 3);
    std::array<double, 3> result{};
    for (int c = 0; c < 3; ++c) {
        const double mse = double(squared[c]) / pixels;
        result[c] = mse == 0.0 ? kPsnrIdenticalDb
                               : std::min(kPsnrIdenticalDb, 10.0 * std::log10(255.0 * 255.0 / mse));
    }
    return result;
}

double psnr(const RgbImage& reference, const RgbImage& shown) {
    const std::array<double, 3> c = channelPsnr(reference, shown);
    return (c[0] + c[1] + c[2]) / 3.0;
}

RgbImage quantizeRgb565(const RgbImage& image) {
    RgbImage out = image;
    for (size_t i = 0; i + 2 < out.pixels.size(); i += 3) {
        const int r = out.pixels[i] >> 3, g = out.pixels[i + 1] >> 2, b = out.pixels[i + 2] >> 3;
        out.pixels[i] = static_cast<std::uint8_t>((r << 3) | (r >> 2));
        out.pixels[i + 1] = static_cast<std::uint8_t>((g << 2) | (g >> 4));
        out.pixels[i + 2] = static_cast<std::uint8_t>((b << 3) | (b >> 2));
    }
    return out;
}

} // namespace wvc
