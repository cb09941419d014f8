#pragma once
/// @file VolumeChecks.h
/// @brief Checks and conversions shared by the scan readers: size limits before allocating,
/// slice count, conversion of any scalar type to clamped int16 Hounsfield units, and the
/// value-range test that tells CT from other images.

#include <vtkImageData.h>
#include <vtkSmartPointer.h>

#include <array>
#include <string>
#include <vector>

namespace wvc {

/// Limits on what a reader accepts (checked before the voxels are allocated).
constexpr int kMaxInPlaneVoxels = 1024;
constexpr int kMaxSlices = 2048;
constexpr double kMaxVolumeBytes = 2.0 * 1024.0 * 1024.0 * 1024.0;
constexpr int kMinSlices = 8;
constexpr int kMinInPlaneVoxels = 16;
constexpr short kMinHu = -1024;
constexpr short kMaxHu = 3071;

/// Rescale of stored values to HU: hu = stored * slope + intercept.
struct HuRescale {
    double slope = 1.0;
    double intercept = 0.0;
};

/// @brief Value statistics gathered while converting to HU (before clamping).
struct HuConversionStats {
    double minValue = 0.0;
    double maxValue = 0.0;
    long long nonFiniteVoxels = 0; ///< NaN or infinite values, written as -1024
};

/// Throws InputError when `dims` or `dims * bytesPerVoxel` exceed the limits above, or when a
/// dimension is not positive. `what` names the input in the message.
void checkVolumeSize(const std::array<int, 3>& dims, int bytesPerVoxel, const std::string& what);

/// Throws InputError unless the volume has at least kMinSlices slices and kMinInPlaneVoxels
/// columns and rows.
void checkEnoughSlices(const std::array<int, 3>& dims, const std::string& what);

/// Throws InputError for colour or multi-component images.
void checkSingleComponent(int components, const std::string& what);

/// A new VTK_SHORT image on the same grid (dims, origin, spacing) as `in`, with
/// hu = round(value * slope + intercept) clamped to [kMinHu, kMaxHu]. `rescalePerSlice`
/// holds one entry for the whole volume or one per slice k. Single-component input only.
vtkSmartPointer<vtkImageData> toHounsfieldInt16(vtkImageData* in,
                                                const std::vector<HuRescale>& rescalePerSlice,
                                                HuConversionStats* stats);

/// Throws InputError unless the values look like CT in Hounsfield units: air below -500
/// present, range not absurd, not constant.
void checkLooksLikeHounsfield(const HuConversionStats& stats, const std::string& what);

/// Reverses the order of the slices (k) of a VTK_SHORT image in place.
void reverseSlicesInPlace(vtkImageData* image);

} // namespace wvc
