#pragma once
/// @file CatheterChannel.h
/// @brief Private to LumenSegmenter: the air channel of a rectal catheter, which is not lumen.

#include "LumenVolumeOps.h"

#include <array>
#include <cstdint>
#include <vector>

namespace wvc {

/// @brief Removes thin gas channels that lead from the colon's gas out of the body.
///
/// A rectal catheter's air channel (a few mm across inside its plastic wall) joins the
/// rectum's gas to the air outside the body, or to the scan's edge, through the anal canal.
/// Colon gas never leaves the body through a channel that narrow. Starting where gas of the
/// kept regions touches air outside the body or the scan's edge, every gas voxel whose
/// in-plane chords (both ways across the axial plane) are at most `thinMm` long is taken
/// out, as far as such voxels reach, when the channel is at least kMinLengthMm long (the
/// anal canal) and opens into wide gas: the thin edge of colon gas cut by the first or last
/// slice is neither.
class CatheterChannel {
public:
    /// @brief What was taken out.
    struct Result {
        long long voxels = 0;
        /// Grid position of the channel's inner end, where it opens into wide gas; -1 when
        /// no channel was found.
        std::array<int, 3> innerEnd{-1, -1, -1};
    };

    static constexpr double kMinLengthMm = 20.0;

    /// Clears `lumenBit` on the channel's voxels and sets `outsideBit` on them (the air
    /// outside the body, which the catheter's channel belongs to); `sliceAxis` is the axis
    /// across the axial planes.
    static Result remove(std::vector<std::uint8_t>& flags, const LumenGrid& grid,
                         const std::array<double, 3>& spacing, int sliceAxis, std::uint8_t lumenBit,
                         std::uint8_t outsideBit, double thinMm);
};

} // namespace wvc
