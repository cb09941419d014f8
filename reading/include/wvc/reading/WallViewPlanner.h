#pragma once
/// @file WallViewPlanner.h
/// @brief Chooses where to look from to show unseen colon wall: the fly-through stop and the
/// direction from which a set of unseen surface elements is best in view (docs/READING.md).

#include "wvc/core/CenterlineStops.h"
#include "wvc/reading/SeenMarks.h"
#include "wvc/reading/SurfaceElements.h"
#include "wvc/reading/ViewingRules.h"

#include <glm/vec3.hpp>

#include <vector>

namespace wvc {

/// @brief A view aimed at unseen wall: a fly-through stop and the point to face from it.
struct PlannedView {
    int cameraIndex = -1;  ///< -1: no stop has any of the wall in view
    glm::dvec3 aimMm{0.0}; ///< the point to turn the camera to face
    /// The unseen area the view is expected to show (mm^2, weighted by how densely the
    /// frame's sample rays fall on each element).
    double expectedMm2 = 0.0;
    std::vector<int> expected; ///< the unseen elements expected inside the view
};

/// @brief One element as a stop sees it: the unit direction from the eye and its weight.
struct ElementInView {
    int element = -1;
    glm::dvec3 direction{0.0};
    double weightMm2 = 0.0;
};

/// @brief Predicts, from the lumen mask, which surface elements a frame from a fly-through
/// stop would show, and picks the stop and aim that show the most unseen wall.
///
/// An element is predicted in view from an eye when it is within 90 % of the viewing
/// distance, seen at most `maxGrazingDeg - 10` degrees from face-on, and the straight line
/// from the eye to it runs through the lumen (the margins: the rendered wall lies up to half
/// a voxel off the element's centre, and the frame's rays meet it at slightly other angles).
/// Its weight is its area times the chance that one of the frame's sample rays lands on it
/// (its foreshortened area over the area between neighbouring rays there, at most 1), so
/// near, face-on views are preferred. A view shows the elements within a cone of half the
/// view angle less 5 degrees around the aim.
class WallViewPlanner {
public:
    /// `cameras`: the centerline camera positions (mm); `stops`: which of them a fly-through
    /// stops at (only stops are viewpoints). Keeps a reference to `elements`.
    WallViewPlanner(const SurfaceElements& elements, std::vector<glm::dvec3> cameras,
                    CenterlineStops stops, ViewingRules rules = {}, double viewAngleDeg = 70.0);

    /// The best view of the unseen ones among `elements` from the stops that can reach
    /// them; cameraIndex -1 when no stop has any of them in view.
    PlannedView bestView(const std::vector<int>& elements, const SeenMarks& marks) const;
    /// The weight (mm^2, 0 when not predicted in view) of `element` seen from `eye`, and the
    /// unit direction to it in `direction`.
    double weightFrom(int element, const glm::dvec3& eye, glm::dvec3& direction) const;
    /// The aim (unit direction) that puts the most weight of `seen` inside the view; the
    /// weight inside in `insideMm2`, those elements appended to `inside` when not null.
    glm::dvec3 bestAim(const std::vector<ElementInView>& seen, double& insideMm2,
                       std::vector<int>* inside) const;

    int stopCount() const { return static_cast<int>(stopIndex_.size()); }
    /// The camera index of the `n`-th stop.
    int stop(int n) const { return stopIndex_[static_cast<std::size_t>(n)]; }
    const glm::dvec3& camera(int index) const { return cameras_[static_cast<std::size_t>(index)]; }
    /// The farthest an element predicted in view may be from the eye (mm).
    double reachMm() const { return reachMm_; }
    const SurfaceElements& elements() const { return elements_; }

private:
    const SurfaceElements& elements_;
    std::vector<glm::dvec3> cameras_;
    std::vector<int> stopIndex_;
    double reachMm_ = 0.0;
    double minCos_ = 0.0;
    double coneCos_ = 0.0;
    double rayAngleRad_ = 0.0; ///< angle between neighbouring sample rays
};

} // namespace wvc
