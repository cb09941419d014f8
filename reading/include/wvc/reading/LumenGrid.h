#pragma once
/// @file LumenGrid.h
/// @brief A read-only view of a lumen mask on its voxel grid, without VTK types.

#include <array>
#include <cstddef>
#include <cstdint>

namespace wvc {

/// @brief The lumen mask of a study as plain memory: `voxels` holds dims[0] * dims[1] *
/// dims[2] bytes, i fastest, nonzero = lumen; world mm = origin + index * spacing. The memory
/// belongs to the study (its lumen volume), which must outlive every user of the view.
struct LumenGrid {
    std::array<int, 3> dims{};
    std::array<double, 3> spacingMm{1.0, 1.0, 1.0};
    std::array<double, 3> originMm{};
    const std::uint8_t* voxels = nullptr;

    bool inside(int i, int j, int k) const {
        return i >= 0 && j >= 0 && k >= 0 && i < dims[0] && j < dims[1] && k < dims[2];
    }
    std::size_t linear(int i, int j, int k) const {
        return static_cast<std::size_t>(i) +
               static_cast<std::size_t>(dims[0]) *
                   (static_cast<std::size_t>(j) + static_cast<std::size_t>(dims[1]) * k);
    }
    /// Lumen at (i, j, k); false outside the grid.
    bool lumen(int i, int j, int k) const { return inside(i, j, k) && voxels[linear(i, j, k)]; }
    std::size_t voxelCount() const {
        return static_cast<std::size_t>(dims[0]) * dims[1] * static_cast<std::size_t>(dims[2]);
    }
};

} // namespace wvc
