#pragma once
/// @file VolumeFilters.h
/// @brief In-place partial-volume blur and seeded noise for int16 phantom volumes.

#include "VolumeGrid.h"

#include <cstdint>

namespace wvc {

/// @brief Separable Gaussian blur and Gaussian noise on an int16 volume, in place, with
/// only a few slices of scratch memory.
class VolumeFilters {
public:
    /// Blurs with a Gaussian of `sigma` voxels per axis (0 skips an axis).
    static void gaussianBlur(std::int16_t* data, const VolumeGrid& grid, const Vec3& sigma);
    /// Adds N(0, sigmaHu) noise from a seeded mt19937 stream (through a 65536-entry table of
    /// normal quantiles) and clamps to [-1024, 3071].
    static void addNoise(std::int16_t* data, std::size_t count, double sigmaHu, std::uint32_t seed);
};

} // namespace wvc
