#pragma once
/// @file ColonPath.h
/// @brief The colon's smooth 3D path: a centripetal Catmull-Rom spline through control
/// points, resampled at a uniform arc-length step, with radius, segment and a
/// rotation-minimizing frame at each sample.

#include "Vec3.h"

#include <vector>

namespace wvc {

/// @brief A control point of the path: position (LPS mm), tube radius and the segment that the
/// path enters at this point.
struct PathControlPoint {
    Vec3 p;
    double radiusMm = 0;
    int segment = 0;
};

/// @brief A sample of the resampled path.
struct PathSample {
    Vec3 p;                         ///< position on the path (mm)
    double s = 0;                   ///< arc length from the first sample (mm)
    double radiusMm = 0;            ///< tube radius
    int segment = 0;                ///< index into the segment names
    Vec3 tangent, normal, binormal; ///< rotation-minimizing orthonormal frame
};

/// @brief A smooth tube axis from rectum to cecum, densely and uniformly sampled.
class ColonPath {
public:
    ColonPath() = default;
    /// Spline through `points` (at least 2), resampled every `stepMm`.
    ColonPath(const std::vector<PathControlPoint>& points, double stepMm);
    /// The path through already dense samples (positions, radii and segments of another
    /// path after a deformation), resampled every `stepMm` with fresh frames.
    static ColonPath fromSamples(const std::vector<PathSample>& samples, double stepMm);

    const std::vector<PathSample>& samples() const { return samples_; }
    double lengthMm() const { return samples_.empty() ? 0.0 : samples_.back().s; }
    double stepMm() const { return step_; }
    /// Index of the sample nearest to arc length `s` (clamped).
    int indexAt(double s) const;
    /// Smallest radius of curvature along the path (mm), from samples 2 mm apart.
    double minCurvatureRadiusMm() const;

private:
    void resample(const std::vector<Vec3>& dense, const std::vector<double>& radius,
                  const std::vector<int>& segment);
    void smoothAndResample();
    void computeFrames();

    std::vector<PathSample> samples_;
    double step_ = 0.5;
};

} // namespace wvc
