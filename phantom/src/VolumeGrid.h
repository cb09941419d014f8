#pragma once
/// @file VolumeGrid.h
/// @brief Dimensions, spacing and origin of an axis-aligned (LPS) voxel grid.

#include "Vec3.h"

#include <cstddef>

namespace wvc {

/// @brief An axis-aligned voxel grid: point = origin + index * spacing.
struct VolumeGrid {
    int nx = 0, ny = 0, nz = 0;
    Vec3 spacing{1, 1, 1};
    Vec3 origin;

    Vec3 point(int i, int j, int k) const {
        return {origin.x + i * spacing.x, origin.y + j * spacing.y, origin.z + k * spacing.z};
    }
    std::size_t sliceSize() const { return static_cast<std::size_t>(nx) * ny; }
    std::size_t voxelCount() const { return sliceSize() * nz; }
};

} // namespace wvc
