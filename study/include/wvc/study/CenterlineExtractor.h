#pragma once
/// @file CenterlineExtractor.h
/// @brief The rectum-to-cecum centerline through a lumen mask: the camera positions.

#include "wvc/core/Progress.h"
#include "wvc/study/Study.h"

#include <vtkImageData.h>

#include <array>
#include <string>
#include <vector>

namespace wvc {

/// @brief What the centerline extraction produced.
struct CenterlineResult {
    std::vector<CenterlinePoint> points; ///< rectum first, uniform step
    double lengthMm = 0;                 ///< sum of the steps between consecutive points
    int segments = 0;                    ///< lumen pieces joined into the path
    std::vector<std::string> notes;      ///< human-readable remarks (joined gaps, ...)
};

/// @brief Rectum-to-cecum centerline through a lumen mask.
///
/// Per connected lumen piece (26-neighbourhood): the two ends are found as the farthest
/// voxels (breadth-first hops from any voxel, then from that end); the path between them is
/// the minimal path whose cost per mm is 1 / d^3 (d: distance to the wall), which keeps it
/// central and away from narrow shortcuts. Each end is trimmed back to the centre of the
/// last inscribed ball that touches the end of the lumen. Pieces are chained from the
/// rectum end by nearest ends, bridged straight across the gaps, then the path is smoothed,
/// re-centred in its normal planes on the distance field, and resampled at a uniform step.
/// Large lumens and volumes are searched on a 2x (up to 4x) coarser grid, then refined on
/// the full one.
class CenterlineExtractor {
public:
    /// @brief Settings.
    struct Options {
        double stepMm = 1.0; ///< distance between consecutive camera positions
    };

    /// lumen: mask (non-zero = lumen); distanceMm: DistanceField::computeMm of it; axesLps:
    /// as StudyInfo::axesLps (decides which end is the rectum: the more inferior, i.e.
    /// smaller LPS z, end; near ties go to the more posterior and midline end). Throws
    /// NoColonError if the lumen is empty or too small, InputError on inconsistent input,
    /// CancelledError when cancelled.
    static CenterlineResult extract(vtkImageData* lumen, const std::vector<float>& distanceMm,
                                    const std::array<double, 9>& axesLps, const Options& options,
                                    const Progress& progress = {});
};

} // namespace wvc
