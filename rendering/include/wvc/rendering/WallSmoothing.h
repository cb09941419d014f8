#pragma once
/// @file WallSmoothing.h
/// @brief The endoscopic view's wall smoothing: an edge-preserving filtered copy of the CT that
/// the distance-field mapper renders, so that low-dose noise and slice steps do not show as
/// bumps and terraces on the wall. The raw CT stays for slices, HU read-outs and measurement.

#include <array>
#include <cstdint>
#include <optional>
#include <string>

namespace wvc {

/// @brief How strongly the rendered wall is smoothed (View > Endoscopic look, `wvc-server
/// --wall-smoothing`). Standard is the default.
enum class WallSmoothingPreset {
    Off,      ///< the raw CT is rendered
    Low,      ///< light: keeps the finest mucosal texture, removes part of the noise
    Standard, ///< the default: removes low-dose noise bumps and slice terraces
    High,     ///< strong: very noisy or thick-slice scans
};
constexpr int kWallSmoothingPresetCount = 4;

/// Settings and command-line name: "off", "low", "standard", "high".
const char* wallSmoothingPresetName(WallSmoothingPreset preset);
/// Menu text, e.g. "Wall smoothing: standard".
const char* wallSmoothingPresetTitle(WallSmoothingPreset preset);
/// Parses a name written by wallSmoothingPresetName; empty when unknown.
std::optional<WallSmoothingPreset> parseWallSmoothingPreset(const std::string& name);

/// @brief A preset's filter: a separable Gaussian whose sigma is given in voxels of each axis,
/// so that in millimetres it follows the grid: along z it is matched to the slice spacing
/// (thicker slices get the z smoothing that removes their terraces, thin ones less, up to the
/// cap below). It keeps the
/// partial-volume values that place the wall between voxels (an edge-stopping filter such as a
/// bilateral one pushes them to either side and the wall snaps to the voxel grid in steps).
/// On coarse grids (voxels over about 1.4 mm, slices over 2 mm for the default) a sigma in
/// voxels would blur away folds and small polyps, so it is capped in millimetres, in-plane and
/// along z. The default's z cap is its sigma on a 2 mm grid: a thicker-slice scan is smoothed
/// no more along z than a 2 mm one, because its own slice profile has blurred it along z
/// already (the 2.5 mm phantom of five seeds, against a cap of 2.3 mm: the least contrast a
/// 6-10 mm polyp kept rose from 0.76 to 0.79 of the reference's, the PSNR gain by 0.7-1 dB).
struct WallSmoothingKernel {
    double sigmaVoxels = 0; ///< 0: the preset is Off
    double maxSigmaMm = 0;  ///< cap along x and y
    double maxSigmaZMm = 0; ///< cap along z
    int passes = 0;         ///< 0: Off
    /// The sigma along an axis of `spacingMm` (x and y: `alongZ` false), in voxels.
    double sigmaAlong(double spacingMm, bool alongZ) const;
    /// How much longer the mapper's ray step is on the filtered copy (1 when Off): the
    /// filtered wall's edge is wider than the CT's own by sqrt(1 + sigma^2) (sigma in voxels,
    /// the CT's point spread about one voxel), along the smallest voxel edge (`spacingMm`: x,
    /// y, z), which sets the step. A ray then takes as many samples across the filtered edge as
    /// across the raw one, so a frame costs what it costs on the raw CT.
    double stepScale(const std::array<double, 3>& spacingMm) const;
};
WallSmoothingKernel wallSmoothingKernel(WallSmoothingPreset preset);

/// @brief Computes the filtered copy in place, on all cores.
class WallSmoothing {
public:
    /// The HU value that lumen voxels far from the wall are clamped to at most (the transfer
    /// functions' transparent level): see apply().
    static constexpr std::int16_t kLumenCeilingHu = -600;
    /// Lumen voxels whose distance-field value is at least this are clamped. The mapper's
    /// skips keep every skipped sample half a voxel diagonal from the wall voxels, so the
    /// voxels it interpolates there are wall voxels (a small weight), the first lumen layer
    /// (partial volume, raw or filtered alike) and, beyond, clamped lumen: a skipped sample of
    /// the filtered CT is as transparent as one of the raw CT (test_mapper_render and
    /// test_mapper_phantom compare skipping on and off for every preset).
    static constexpr int kClampedDistance = 2;

    /// Filters `hu` (x fastest, dims[0] x dims[1] x dims[2]) with `preset`'s kernel, on
    /// std::thread::hardware_concurrency() threads. With a distance field on the same grid
    /// (`distance`, voxels to the wall, 0 in the wall) every voxel with distance >=
    /// kClampedDistance ends at most kLumenCeilingHu, so that skipped samples stay transparent.
    /// Off leaves `hu` untouched.
    static void apply(std::int16_t* hu, const std::array<int, 3>& dims,
                      const std::array<double, 3>& spacingMm, WallSmoothingPreset preset,
                      const std::uint8_t* distance = nullptr);
};

} // namespace wvc
