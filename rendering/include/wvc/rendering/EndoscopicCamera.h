#pragma once
/// @file EndoscopicCamera.h
/// @brief The endoscopic camera along the centerline (paper section 2): pure math, no VTK.

#include "wvc/core/NavigationState.h"
#include "wvc/study/Study.h"

#include <glm/vec3.hpp>

#include <vector>

namespace wvc {

/// @brief A perspective camera: eye, focal point, up vector, view angle and clipping range.
struct CameraPose {
    glm::dvec3 eye{0.0};
    glm::dvec3 focal{0.0, 0.0, 1.0};
    glm::dvec3 up{0.0, 1.0, 0.0};
    double viewAngleDeg = 70.0;
    double nearMm = 0.5;
    double farMm = 300.0;
};

/// @brief Computes the endoscopic camera pose for a navigation state on a study path.
///
/// The eye is the state's camera position; the view points to the path position a fixed arc
/// length ahead in the state's direction (what is left of the path near its ends), turned by
/// 180 degrees when flipped, then turned by the yaw (about up) and pitch (about right)
/// offsets. The up vector is carried along the path by parallel transport (rotation minimal
/// frames), so it never flips suddenly; it is computed once per path.
class EndoscopicCamera {
public:
    static constexpr double kLookAheadMm = 10.0;
    static constexpr double kNearMm = 0.5;
    static constexpr double kFarMm = 300.0;
    static constexpr double kFocalDistanceMm = 10.0; ///< eye to focal point

    /// Throws InputError when the path is empty.
    explicit EndoscopicCamera(std::vector<CenterlinePoint> path);

    /// The pose for `state`; the camera index is clamped to the path.
    CameraPose pose(const NavigationState& state) const;
    /// `from` moved to camera `index` and turned to face `targetMm`: the flip that keeps the
    /// yaw within +-90 degrees, then yaw and pitch (pitch clamped to +-kMaxPitchDeg); the
    /// direction and the zoom of `from` stay.
    NavigationState aimAt(const NavigationState& from, int index, const glm::dvec3& targetMm) const;

    int cameraCount() const { return static_cast<int>(points_.size()); }
    /// Unit tangent (rectum to cecum) at a camera position.
    glm::dvec3 tangent(int index) const { return tangents_.at(clampIndex(index)); }
    /// Transported up vector at a camera position (unit, perpendicular to the tangent).
    glm::dvec3 up(int index) const { return ups_.at(clampIndex(index)); }

private:
    int clampIndex(int index) const;
    /// The point `distanceMm` of arc length from `index` towards `step` (+1 or -1).
    glm::dvec3 pointAlong(int index, int step, double distanceMm) const;
    void computeFrames();

    std::vector<glm::dvec3> points_;
    std::vector<glm::dvec3> tangents_;
    std::vector<glm::dvec3> ups_;
};

} // namespace wvc
