#pragma once
/// @file CenterlineVisibility.h
/// @brief Which parts of the centerline a rendered perspective view shows: projection with the
/// renderer's camera and a depth test against the depth buffer the view wrote. Private.

#include <glm/vec3.hpp>

#include <array>
#include <vector>

class vtkCamera;

namespace wvc {

/// @brief Projects 3D points with a vtkCamera into a `width` x `height` viewport and keeps
/// those in front of the depth buffer: the runs of consecutive visible points.
class CenterlineVisibility {
public:
    using Run = std::vector<std::array<float, 2>>;

    /// `depths`: window depths (0 near .. 1 far) of the viewport, rows top to bottom, as
    /// rendered with `camera` (its clipping range then). A point is visible when it lies
    /// ahead of the camera, inside the viewport and the clipping range, and no farther than
    /// `toleranceMm` behind the surface the depth buffer holds at its pixel. Pixel
    /// coordinates: origin top-left, y down, pixel centres at +0.5.
    static std::vector<Run> visibleRuns(const std::vector<glm::dvec3>& points, vtkCamera* camera,
                                        int width, int height, const std::vector<float>& depths,
                                        double toleranceMm);
};

} // namespace wvc
