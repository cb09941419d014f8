#pragma once
/// @file RgbImage.h
/// @brief A plain 8-bit RGB image, rows top to bottom; what views, frames and codecs exchange.

#include <cstddef>
#include <cstdint>
#include <vector>

namespace wvc {

/// @brief Packed RGB8 pixels, row-major, first row at the top of the picture.
struct RgbImage {
    int width = 0;
    int height = 0;
    std::vector<std::uint8_t> pixels; ///< width * height * 3 bytes

    RgbImage() = default;
    RgbImage(int w, int h) : width(w), height(h), pixels(static_cast<size_t>(w) * h * 3, 0) {}
    std::uint8_t* row(int y) { return pixels.data() + static_cast<size_t>(y) * width * 3; }
    const std::uint8_t* row(int y) const {
        return pixels.data() + static_cast<size_t>(y) * width * 3;
    }
    bool empty() const { return width <= 0 || height <= 0; }
    bool operator==(const RgbImage& o) const {
        return width == o.width && height == o.height && pixels == o.pixels;
    }
};

} // namespace wvc
