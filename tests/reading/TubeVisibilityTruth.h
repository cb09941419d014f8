#pragma once
/// @file TubeVisibilityTruth.h
/// @brief The exact seen fraction of a straight tube with ring folds (TubeSpec with no
/// bend), computed on its analytic surface from the camera poses and the viewing rules,
/// without rendering: the truth the measured coverage is checked against.

#include "TubeStudy.h"

#include "wvc/reading/ViewingRules.h"
#include "wvc/rendering/EndoscopicCamera.h"

#include <vector>

namespace wvc::test {

/// @brief The visible fraction of the lumen boundary of `spec` (straight: bendAmplitude 0,
/// so the axis is x = y = 0) for a set of poses. The surface: the cylinder r = radius over
/// the grid's z extent (cell faces: first centre - spacing/2 to last + spacing/2) less the
/// folds' bases, and for each ring fold its two faces (z = zf -+ thickness/2, hole radius
/// to radius) and its rim (r = hole radius). A surface point counts when some pose has it
/// inside its square frustum (the view angle across both sides), within the viewing
/// distance, at most the grazing angle from its normal, and the straight line to it does not
/// cross a fold's tissue. Surface sampled every `stepMm` along and 2 degrees around. The
/// renderer casts rays between the first and last voxel centres only, so a point in the half
/// voxel beyond them counts as seen where the nearest drawn point is.
class TubeVisibilityTruth {
public:
    TubeVisibilityTruth(const TubeSpec& spec, const ViewingRules& rules, double stepMm = 0.1);
    /// Visible area / total area for `poses`.
    double visibleFraction(const std::vector<CameraPose>& poses) const;
    double totalAreaMm2() const;

private:
    struct Sample {
        glm::dvec3 p;
        glm::dvec3 n;
        double area;
    };
    bool visible(const Sample& s, const CameraPose& pose) const;
    bool blocked(const glm::dvec3& eye, const glm::dvec3& p) const;

    TubeSpec spec_;
    ViewingRules rules_;
    std::vector<Sample> samples_;
};

} // namespace wvc::test
