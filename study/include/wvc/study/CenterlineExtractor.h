#pragma once
/// @file CenterlineExtractor.h
/// @brief The rectum-to-cecum centerline through a lumen mask: the camera positions.

#include "wvc/core/Progress.h"
#include "wvc/study/CenterlineCache.h"
#include "wvc/study/Study.h"

#include <vtkImageData.h>

#include <array>
#include <string>
#include <vector>

namespace wvc {

/// @brief A join of the path between two lumen pieces, and what it runs through.
struct CenterlineJoin {
    double lengthMm = 0;
    double fluidMm = 0;  ///< tagged fluid (a submerged segment)
    double tissueMm = 0; ///< soft tissue (a collapsed segment)
    double fatMm = 0;
    double gasMm = 0;                       ///< gas left out of the lumen
    std::vector<std::array<double, 3>> ijk; ///< the join's path, voxel indices
    std::string summary;                    ///< "71 mm: 58 mm soft tissue, 13 mm fat"
};

/// @brief What the centerline extraction produced.
struct CenterlineResult {
    std::vector<CenterlinePoint> points; ///< rectum first, uniform step
    double lengthMm = 0;                 ///< sum of the steps between consecutive points
    int segments = 0;                    ///< lumen pieces joined into the path
    std::vector<CenterlineJoin> joins;   ///< between consecutive pieces, rectum first
    /// Fraction of the lumen within reach of the path: within the local radius plus 5 mm
    /// of some camera position.
    double lumenCoverage = 0;
    std::vector<std::string> notes; ///< human-readable remarks (joined gaps, ends, ...)
};

/// @brief Rectum-to-cecum centerline through a lumen mask.
///
/// Per connected lumen piece (26-neighbourhood): the piece is cut into cells, the basins of
/// the distance field's prominent maxima (LumenCells); of the routes through them that hold
/// nearly the most lumen, the longest wins (PieceRouter) and the path is the minimal path
/// (cost per mm 1 / d^3, d: distance to the wall, which keeps it central) through its cells
/// in turn. Where two loops merge at the voxel grid, the route goes around the loop rather
/// than across the merge. Each end is trimmed back to the centre of the last inscribed ball
/// that touches the end of the lumen. Pieces are chained from the rectum end by nearest
/// ends, joined through what lies between them (JoinRouter: tagged fluid or collapsed
/// lumen before fat, straight without a CT), then the path is smoothed, re-centred in its
/// normal planes on the distance field, and resampled at a uniform step. Large lumens and
/// volumes are searched on a 2x (up to 4x) coarser grid, then refined on the full one.
class CenterlineExtractor {
public:
    /// @brief Settings.
    struct Options {
        double stepMm = 1.0; ///< distance between consecutive camera positions
        /// The CT (int16 HU, the lumen's grid): when given, joins between pieces follow the
        /// cheapest way through tagged fluid or collapsed lumen, else they are straight.
        vtkImageData* ct = nullptr;
        /// Grid position known to be in the rectum (where a catheter opens); -1: none.
        std::array<int, 3> rectumHint{-1, -1, -1};
        /// What the hint is, for the note on the rectum end.
        std::string rectumHintReason = "where the rectal catheter opens";
        /// Points the path must pass through (the radiologist's waypoints; mm, the lumen
        /// grid's world: origin + index * spacing). One outside the lumen is noted, not used.
        std::vector<std::array<double, 3>> waypointsMm;
        /// Routes kept from an earlier extraction over the same grid (a correction's re-run):
        /// pieces found identical there are not routed again. Null: none kept.
        CenterlineCache* cache = nullptr;
    };

    /// lumen: mask (non-zero = lumen); distanceMm: DistanceField::computeMm of it; axesLps:
    /// as StudyInfo::axesLps (decides which end is the rectum: the end nearest the rectum
    /// hint when there is one, else the more inferior, i.e. smaller LPS z, end; near ties go
    /// to the more posterior and midline end). Throws
    /// NoColonError if the lumen is empty or too small, InputError on inconsistent input,
    /// CancelledError when cancelled.
    static CenterlineResult extract(vtkImageData* lumen, const std::vector<float>& distanceMm,
                                    const std::array<double, 9>& axesLps, const Options& options,
                                    const Progress& progress = {});
};

} // namespace wvc
