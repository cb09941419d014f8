#pragma once
/// @file FluidLevels.h
/// @brief Private to LumenSegmenter: air-fluid levels, where tagged fluid lies directly under
/// colon gas, and which way is down.

#include "LumenComponents.h"

#include <array>
#include <cstdint>
#include <vector>

namespace wvc {

/// @brief Finds the air-fluid levels of tagged fluid pools.
///
/// Tagged fluid in the colon settles under the gas: its surface is a flat, horizontal level
/// with gas straight above it, across a partial-volume rim of a voxel or two. A pool that
/// fills a segment completely still meets the gas at its ends with such a level. Contrast
/// in the small bowel, bone, or a catheter's wall meet colon gas, if at all, across a wall
/// or from the side: no wide horizontal patch with gas straight above.
class FluidLevels {
public:
    /// @brief Which voxel axis direction points down (fluid lies towards `sign`).
    struct Down {
        int axis = 1;
        int sign = 1;
        bool inferred = false; ///< from the levels (else the fallback given)
        long long votes = 0;   ///< fluid voxels with gas straight above along it
    };

    /// @brief The level of one fluid region: its widest horizontal patch with gas above.
    struct Level {
        double areaMm2 = 0;            ///< the patch's area (voxels times their horizontal face)
        double widthMm = 0;            ///< the patch's smaller horizontal extent
        double lengthMm = 0;           ///< the patch's larger horizontal extent
        int height = -1;               ///< the patch's voxel coordinate along the down axis
        std::array<int, 2> lo{}, hi{}; ///< its extent on the two horizontal axes (voxels)
    };

    /// The voxel axis direction along which the most `fluidBit` voxels have a `gasBit`
    /// voxel within `reach` voxels above; `fallback` when fewer than `minVotes` do.
    static Down inferDown(const std::vector<std::uint8_t>& flags, const LumenGrid& grid,
                          std::uint8_t gasBit, std::uint8_t fluidBit, int reach, long long minVotes,
                          Down fallback, int threads);

    /// For each component of `pools`: the patch of its voxels with `gasBit` within `reach`
    /// voxels straight above, at the most common height (give or take one voxel).
    static std::vector<Level> levels(const LumenComponents& pools,
                                     const std::vector<std::uint8_t>& flags, const LumenGrid& grid,
                                     const std::array<double, 3>& spacing, std::uint8_t gasBit,
                                     const Down& down, int reach);
};

} // namespace wvc
