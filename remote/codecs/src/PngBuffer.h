#pragma once
/// @file PngBuffer.h
/// @brief PNG encoding and bounded decoding in memory with libpng (private to codecs).

#include <cstddef> // before RgbImage.h, which uses size_t without it

#include "wvc/core/RgbImage.h"

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace wvc::codecs {

/// Encodes a 24-bit RGB PNG at zlib `level` (0..9). Throws Error(Internal) if libpng fails.
std::vector<std::uint8_t> encodePngRgb(const RgbImage& image, int level);
/// Encodes width*height palette indices with `palette` (1..256 entries) as an 8-bit palette
/// PNG.
std::vector<std::uint8_t> encodePngPalette(const std::uint8_t* indices, int width, int height,
                                           const std::vector<std::array<std::uint8_t, 3>>& palette,
                                           int level);

/// Reads the size of a PNG without decoding it. Returns false when the bytes are not a PNG.
bool readPngSize(const std::uint8_t* data, std::size_t size, int& width, int& height);
/// Decodes any PNG into RGB8 after checking that its size is expectedWidth x expectedHeight.
/// With `requireExactEnd` the bytes must end with the IEND chunk (a payload is one whole PNG,
/// nothing cut, nothing after). Throws ProtocolError on bad data or another size.
RgbImage decodePngRgb(const std::uint8_t* data, std::size_t size, int expectedWidth,
                      int expectedHeight, bool requireExactEnd = true);

} // namespace wvc::codecs
