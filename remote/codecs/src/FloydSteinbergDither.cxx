/// @file FloydSteinbergDither.cxx
#include "FloydSteinbergDither.h"

#include <algorithm>

namespace wvc::codecs {
namespace {
/// Rounds e/16 to the nearest integer, halves away from zero.
inline int div16(int e) {
    return e >= 0 ? (e + 8) >> 4 : -((-e + 8) >> 4);
}
} // namespace

void FloydSteinbergDither::dither(const RgbImage& image, const Palette& palette,
                                  NearestColorCache& nearest, std::vector<std::uint8_t>& indices) {
    const size_t rowErrors = (static_cast<size_t>(image.width) + 2) * 3;
    current_.assign(rowErrors, 0);
    next_.assign(rowErrors, 0);
    indices.resize(static_cast<size_t>(image.width) * image.height);
    for (int y = 0; y < image.height; ++y) {
        ditherRow(image, y, palette, nearest,
                  indices.data() + static_cast<size_t>(y) * image.width);
        std::swap(current_, next_);
        std::fill(next_.begin(), next_.end(), 0);
    }
}

void FloydSteinbergDither::ditherRow(const RgbImage& image, int y, const Palette& palette,
                                     NearestColorCache& nearest, std::uint8_t* out) {
    const bool leftToRight = (y % 2) == 0;
    const int step = leftToRight ? 1 : -1;
    const std::uint8_t* src = image.row(y);
    int x = leftToRight ? 0 : image.width - 1;
    for (int n = 0; n < image.width; ++n, x += step) {
        const int e = (x + 1) * 3; // error slot of this pixel
        int value[3];
        for (int c = 0; c < 3; ++c)
            value[c] = std::clamp(src[x * 3 + c] + div16(current_[e + c]), 0, 255);
        const std::uint8_t index = nearest.nearest(value[0], value[1], value[2]);
        out[x] = index;
        const int ahead = e + 3 * step, behind = e - 3 * step;
        for (int c = 0; c < 3; ++c) {
            const int err = value[c] - palette[index][c];
            current_[ahead + c] += err * 7;
            next_[behind + c] += err * 3;
            next_[e + c] += err * 5;
            next_[ahead + c] += err;
        }
    }
}

} // namespace wvc::codecs
