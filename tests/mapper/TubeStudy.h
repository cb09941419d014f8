#pragma once
/// @file TubeStudy.h
/// @brief A synthetic prepared study for the mapper tests: a curved air-filled tube in tissue
/// with ring folds (and optionally a half-moon fold), its lumen, distance field and path.

#include "wvc/study/Study.h"

#include <vector>

namespace wvc::test {

/// @brief Parameters of the synthetic tube; all lengths in mm.
struct TubeSpec {
    int dims[3] = {72, 72, 150};
    double spacing[3] = {1.0, 1.0, 1.0};
    double origin[3] = {-36.0, -36.0, 10.0}; ///< the axis runs near x = y = 0
    double radius = 12.0;
    double bendAmplitude = 10.0; ///< axis x = amplitude * sin(2 pi (z - z0) / length)
    std::vector<double> ringFoldZ = {50.0, 95.0, 130.0}; ///< ring folds (hole radius 6 mm)
    double ringHoleRadius = 6.0;
    double foldThickness = 2.0;
    /// Half-moon folds: tissue across the lumen where y > halfMoonCutY, at these z.
    std::vector<double> halfMoonFoldZ;
    double halfMoonCutY = -2.5;
};

/// The axis point at height z (mm), world coordinates.
std::array<double, 3> tubeAxis(const TubeSpec& spec, double z);

/// CT (-1000 HU air inside, 40 HU tissue outside, a 1.5 mm linear edge), lumen (HU < -450),
/// distance field (DistanceField::compute), path (the axis sampled every 1 mm of arc
/// length, 8 mm away from both ends) and the centerline polyline through the path.
Study makeTubeStudy(const TubeSpec& spec = {});

} // namespace wvc::test
