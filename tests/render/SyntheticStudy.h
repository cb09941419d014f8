#pragma once
/// @file SyntheticStudy.h
/// @brief A small prepared study built in memory for rendering tests whose checks need exact
/// geometry: an S-shaped air-filled tube (the colon) with one ring fold, inside an
/// elliptical soft-tissue body with a bright spine (posterior) and a bright rod on the
/// patient's left, identity LPS axes.

#include "wvc/study/Study.h"

namespace wvc::test {

/// @brief Builds the synthetic study; also knows its analytic tube axis.
class SyntheticStudy {
public:
    static constexpr double kTubeRadiusMm = 9.0;
    static constexpr double kSpacingMm = 1.5;
    static constexpr int kDims[3] = {72, 60, 80};

    /// The study: CT (HU), lumen, distance field (voxels), surface, centerline, path (1 mm).
    static Study make();
    /// World position (mm) of the spine's axis and of the left rod's axis, at any z.
    static double spineYmm();
    static double leftRodXmm();
};

} // namespace wvc::test
