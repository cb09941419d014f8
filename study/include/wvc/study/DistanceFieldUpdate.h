#pragma once
/// @file DistanceFieldUpdate.h
/// @brief The exact distance field of an edited lumen, recomputed only around the edit.

#include "wvc/core/Progress.h"
#include "wvc/study/DistanceField.h"

#include <array>

namespace wvc {

/// @brief Brings DistanceField::computeBoth's fields of one lumen mask to those of an edited
/// mask on the same grid, recomputing only a box around the voxels that differ.
///
/// Let B be the bounding box of the voxels that differ and m a distance no voxel outside B
/// had to the wall before the edit. A voxel farther than m from B keeps its distance: its
/// nearest wall voxel was not in B, so it is still wall, and no nearer one appeared (any new
/// one lies in B, farther than m). The box W = B grown by m is transformed again inside
/// S = W grown by m, where S's own sides count as wall; that is exact for every voxel of W
/// whose new distance is at most m, because anything outside S is farther than m. When some
/// voxel of W ends up deeper than m (an included region wider than the colon), m is raised
/// to that depth and the step repeated. When S would hold most of the volume, the whole
/// field is transformed again. The result is identical to computeBoth on the edited mask.
class DistanceFieldUpdate {
public:
    /// @brief What an update did.
    struct Outcome {
        bool changed = false;     ///< the masks differ
        bool local = false;       ///< only the box was transformed (else all, or nothing)
        std::array<int, 6> box{}; ///< the transformed box S (i0, i1, j0, j1, k0, k1), exclusive
        double boxFraction = 0;   ///< S's share of the volume (0 when unchanged, 1 when whole)
        int rounds = 0;           ///< local transforms tried
    };

    /// `fields` must be computeBoth(before); on return they are computeBoth(after). The byte
    /// image is replaced by a new one (the old one may still be on show elsewhere); the mm
    /// values are changed in place. Throws InputError when the grids differ or the fields do
    /// not match them, CancelledError when cancelled.
    static Outcome apply(vtkImageData* before, vtkImageData* after, DistanceField::Fields& fields,
                         const Progress& progress = {}, int threads = 0);
};

} // namespace wvc
