#pragma once
/// @file CtGradientTexels.h
/// @brief Per-voxel central differences of the CT, packed for the ray caster's gradient
/// texture (private to wvc_rendering).

#include <cstdint>
#include <vector>

namespace wvc {

/// @brief The CT's central differences at every voxel, f(i+1) - f(i-1) per axis (neighbours
/// clamped at the volume's faces), quantised to kUnitHu and packed as GL's RGB10_A2 (x in bits
/// 0-9, y in 10-19, z in 20-29, each stored as level + kZeroLevel).
///
/// Trilinear interpolation commutes with whole-voxel shifts, so filtering this texture
/// linearly at a sample gives the central difference of the trilinearly filtered CT there:
/// the shader's gradient in one texture read instead of six, equal up to the quantisation.
class CtGradientTexels {
public:
    static constexpr double kUnitHu = 4.0; ///< HU per level
    static constexpr int kZeroLevel = 512; ///< stored value of a zero difference
    static constexpr int kMaxLevel = 511;  ///< |level| is clamped to this (+-2044 HU)

    /// `texels`: the CT texture's values (HU + 32768), i fastest, dims[0] * dims[1] * dims[2]
    /// of them. Runs on every core.
    static std::vector<std::uint32_t> compute(const std::vector<unsigned short>& texels,
                                              const int dims[3]);
};

} // namespace wvc
