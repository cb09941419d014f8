#pragma once
/// @file PngFile.h
/// @brief Reading and writing PNG files as RgbImage (test data, benchmarks, tools).

#include <cstddef> // before RgbImage.h, which uses size_t without it

#include "wvc/core/RgbImage.h"

#include <string>

namespace wvc {

/// Reads any PNG (grey, palette, alpha, 16 bit are converted; alpha is dropped, not
/// composited) as RGB8. Throws IoError when the file cannot be read, InputError when it is not
/// a PNG or larger than 16384 pixels a side.
RgbImage readPngFile(const std::string& path);
/// Writes `image` as a 24-bit PNG, atomically. Throws IoError.
void writePngFile(const std::string& path, const RgbImage& image);

} // namespace wvc
