#pragma once
/// @file PhantomScore.h
/// @brief How a preparation compares with a phantom's ground truth: centerline distances and
/// coverage, lumen overlap, path outside the lumen, distractors taken for lumen.

#include "wvc/phantom/Phantom.h"

#include <array>
#include <vector>

#include <vtkImageData.h>

namespace wvc {

using ScorePoint = std::array<double, 3>; ///< mm, the CT grid's world coordinates

/// @brief A prepared study scored against its phantom's truth (see PhantomScore::score).
struct PhantomScoreCard {
    double pathCoverage = 0;      ///< fraction of the true path's length within 5 mm of ours
    double meanDistanceMm = 0;    ///< mean distance of our path's points to the true path
    double startToRectumMm = 0;   ///< our first point to the true path's first (rectum)
    double startToCecumMm = 0;    ///< our first point to the true path's last (cecum)
    bool rectumFirst = false;     ///< our path starts at the rectum end
    double lumenDice = 0;         ///< 2|A∩B| / (|A| + |B|) of the lumen masks
    double outsideLumenMm = 0;    ///< our path's length outside the true lumen, where the
                                  ///< true colon is continuous (collapsed stretches excluded)
    long long stomachVoxels = 0;  ///< our lumen voxels labelled stomach
    long long contrastVoxels = 0; ///< our lumen voxels labelled small-bowel contrast
    long long catheterVoxels = 0; ///< our lumen voxels labelled rectal tube
    long long tableVoxels = 0;    ///< our lumen voxels labelled table
};

/// @brief Distances between polylines and overlaps of masks on one grid.
class PhantomScore {
public:
    /// The whole card: `path` is our centerline (mm), `lumen` our mask on the truth's grid
    /// (null: no Dice and distractor counts).
    static PhantomScoreCard score(const PhantomTruth& truth, const std::vector<ScorePoint>& path,
                                  vtkImageData* lumen);
    /// Fraction of `reference`'s length lying within `toleranceMm` of the polyline `ours`.
    static double coverage(const std::vector<ScorePoint>& reference,
                           const std::vector<ScorePoint>& ours, double toleranceMm);
    /// Mean distance from the points of `ours` to the polyline `reference`.
    static double meanDistance(const std::vector<ScorePoint>& ours,
                               const std::vector<ScorePoint>& reference);
    /// Distance from p to the polyline `line`.
    static double toPolyline(const ScorePoint& p, const std::vector<ScorePoint>& line);
    static double distance(const ScorePoint& a, const ScorePoint& b);
    /// Dice coefficient of two uint8 masks (non-zero = in) on the same grid.
    static double dice(vtkImageData* a, vtkImageData* b);
    /// Our path's length outside the `lumen` mask (nearest voxel), leaving out the points
    /// whose nearest true path sample lies within `excludeMm` of an `excluded` range.
    static double lengthOutside(const std::vector<ScorePoint>& path, vtkImageData* lumen,
                                const PhantomTruth& truth,
                                const std::vector<PhantomPathRange>& excluded, double excludeMm);
};

} // namespace wvc
