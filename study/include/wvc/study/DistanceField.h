#pragma once
/// @file DistanceField.h
/// @brief Exact Euclidean distance transform of a lumen mask (paper section 6).

#include "wvc/core/Progress.h"

#include <vtkImageData.h>
#include <vtkSmartPointer.h>

#include <vector>

namespace wvc {

/// @brief Exact Euclidean distance transform of a lumen mask.
///
/// Separable squared EDT (lower envelope of parabolas, one pass per axis, anisotropic spacing
/// honoured) in linear time, parallel over the lines of each pass. Voxels outside the volume
/// count as non-lumen. Distances are between voxel centres: a lumen voxel next to the wall
/// has distance one voxel spacing.
class DistanceField {
public:
    /// @brief Both results of one transform.
    struct Fields {
        vtkSmartPointer<vtkImageData> voxels; ///< as compute()
        std::vector<float> mm;                ///< as computeMm()
    };

    /// For each lumen voxel (mask != 0) the distance to the nearest non-lumen voxel in mm,
    /// expressed in units of the smallest voxel spacing and rounded down (so skipping by it
    /// never overshoots), capped at 255; 0 outside the lumen. VTK_UNSIGNED_CHAR on the
    /// mask's grid. threads = 0 uses every core. Throws InputError on a missing or
    /// multi-component mask, CancelledError when cancelled.
    static vtkSmartPointer<vtkImageData> compute(vtkImageData* lumenMask,
                                                 const Progress& progress = {}, int threads = 0);

    /// Same transform, the exact distances in mm as floats (0 outside), voxel order of the
    /// mask (i fastest).
    static std::vector<float> computeMm(vtkImageData* lumenMask, const Progress& progress = {},
                                        int threads = 0);

    /// Both of the above from a single transform (what preparation needs).
    static Fields computeBoth(vtkImageData* lumenMask, const Progress& progress = {},
                              int threads = 0);

    /// The rounding compute() applies: squared distance in units of the smallest spacing
    /// squared -> stored byte (floor of the root, capped at 255). Public so that tests can
    /// build a reference with exactly the same arithmetic.
    static unsigned char toByte(float squaredInMinSpacingUnits);
};

} // namespace wvc
