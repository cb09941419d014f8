#pragma once
/// @file WallBand.h
/// @brief The voxels around the colon wall that the wall smoothing changes (private to
/// wvc_rendering).

#include <array>
#include <cstdint>
#include <vector>

namespace wvc {

/// @brief Marks (1) the voxels within `width` voxels of the lumen boundary on both sides: lumen
/// voxels whose distance-field value is at most `width`, and wall voxels (value 0) within
/// `width` voxels (chessboard) of a lumen voxel. Computed with separable running passes on
/// all cores.
class WallBand {
public:
    static std::vector<std::uint8_t> compute(const std::uint8_t* distance,
                                             const std::array<int, 3>& dims, int width);
};

} // namespace wvc
