#pragma once
/// @file CccCell.h
/// @brief Pixel access for one 4x4 cell of Color Cell Compression (private to codecs).

#include <cstddef> // before RgbImage.h, which uses size_t without it

#include "wvc/core/RgbImage.h"

#include <algorithm>
#include <cstdint>

namespace wvc::codecs {

/// @brief The pixels of the cell at (cellX, cellY), clipped to the image.
struct CccCellView {
    int x0, y0, w, h; ///< top-left pixel and clipped size (1..4)
    CccCellView(const RgbImage& image, int cellX, int cellY)
        : x0(cellX * 4), y0(cellY * 4), w(std::min(4, image.width - cellX * 4)),
          h(std::min(4, image.height - cellY * 4)) {}
};

inline int cccLuminance(const std::uint8_t* p) {
    return (77 * p[0] + 150 * p[1] + 29 * p[2]) >> 8;
}

inline int squaredDistance(const std::uint8_t* p, const int c[3]) {
    const int dr = p[0] - c[0], dg = p[1] - c[1], db = p[2] - c[2];
    return dr * dr + dg * dg + db * db;
}

inline std::uint16_t toRgb565(const int c[3]) {
    return static_cast<std::uint16_t>(((c[0] >> 3) << 11) | ((c[1] >> 2) << 5) | (c[2] >> 3));
}

inline void fromRgb565(std::uint16_t v, std::uint8_t out[3]) {
    const int r = v >> 11, g = (v >> 5) & 63, b = v & 31;
    out[0] = static_cast<std::uint8_t>((r << 3) | (r >> 2));
    out[1] = static_cast<std::uint8_t>((g << 2) | (g >> 4));
    out[2] = static_cast<std::uint8_t>((b << 3) | (b >> 2));
}

/// Mask of the cell's pixels for the two stored colours: bit set where colour 1 is nearer.
inline std::uint16_t cccMask(const RgbImage& image, const CccCellView& cell, const int c0[3],
                             const int c1[3]) {
    std::uint16_t mask = 0;
    for (int dy = 0; dy < cell.h; ++dy) {
        const std::uint8_t* p = image.row(cell.y0 + dy) + cell.x0 * 3;
        for (int dx = 0; dx < cell.w; ++dx, p += 3)
            if (squaredDistance(p, c1) < squaredDistance(p, c0))
                mask = static_cast<std::uint16_t>(mask | (1u << (dy * 4 + dx)));
    }
    return mask;
}

} // namespace wvc::codecs
