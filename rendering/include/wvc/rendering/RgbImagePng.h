#pragma once
/// @file RgbImagePng.h
/// @brief PNG files of RgbImage through VTK's PNG reader/writer (snapshots, baselines).

#include "wvc/core/RgbImage.h"

#include <string>

namespace wvc {

/// @brief Encodes RgbImage as 24-bit PNG files (written atomically) and decodes them back.
class RgbImagePng {
public:
    /// Writes `image` to `path` atomically. Throws IoError.
    static void write(const std::string& path, const RgbImage& image);
    /// Reads a PNG as RGB8 (grey is expanded, alpha dropped). Throws IoError when it cannot be
    /// read, InputError when it is not a PNG.
    static RgbImage read(const std::string& path);
};

} // namespace wvc
