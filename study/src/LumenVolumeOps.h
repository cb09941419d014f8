#pragma once
/// @file LumenVolumeOps.h
/// @brief Private voxel loops of the lumen segmentation: threading, smoothing, dilation.

#include <cstddef>
#include <cstdint>
#include <functional>
#include <vector>

namespace wvc {

/// @brief Dimensions of a voxel grid stored i fastest, then j, then k.
struct LumenGrid {
    int nx = 0, ny = 0, nz = 0;
    std::size_t voxels() const { return std::size_t(nx) * ny * nz; }
    std::size_t index(int i, int j, int k) const { return (std::size_t(k) * ny + j) * nx + i; }
};

/// @brief Small parallel loops and separable filters on whole volumes (own loops: they are
/// several times faster than the general VTK imaging filters for these fixed kernels).
class LumenVolumeOps {
public:
    /// Runs fn(begin, end) on `threads` contiguous sub-ranges of [0, count).
    static void parallelFor(int count, int threads, const std::function<void(int, int)>& fn);

    /// Binomial [1 2 1]/4 smoothing along i, j and k (a light 3x3x3 low-pass). Edges clamp.
    static std::vector<std::int16_t> smoothBinomial(const std::int16_t* hu, const LumenGrid& g,
                                                    int threads);

    /// Sets `bit` in every voxel whose box neighbourhood of radius r (Chebyshev distance <= r)
    /// holds a voxel with `sourceBit`. Bits other than `bit` are untouched.
    static void dilateBit(std::vector<std::uint8_t>& flags, const LumenGrid& g,
                          std::uint8_t sourceBit, std::uint8_t bit, int r, int threads);
};

} // namespace wvc
