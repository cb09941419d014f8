#pragma once
/// @file FloydSteinbergDither.h
/// @brief Floyd-Steinberg error diffusion onto a palette (private to codecs).

#include "MedianCutPalette.h"
#include <cstddef> // before RgbImage.h, which uses size_t without it

#include "wvc/core/RgbImage.h"

#include <cstdint>
#include <vector>

namespace wvc::codecs {

/// @brief Quantizes an RGB image to palette indices, diffusing each pixel's error to its
/// neighbours with the weights 7/16 (ahead), 3/16, 5/16, 1/16 (next row), scanning rows in
/// alternating directions (serpentine) to avoid directional streaks. Keeps its error rows
/// between calls.
class FloydSteinbergDither {
public:
    /// Writes width*height indices into `indices`.
    void dither(const RgbImage& image, const Palette& palette, NearestColorCache& nearest,
                std::vector<std::uint8_t>& indices);

private:
    void ditherRow(const RgbImage& image, int y, const Palette& palette, NearestColorCache& nearest,
                   std::uint8_t* out);
    /// Errors in 1/16 units, (width + 2) * 3 entries each; index 0 and width+1 are padding.
    std::vector<int> current_, next_;
};

} // namespace wvc::codecs
