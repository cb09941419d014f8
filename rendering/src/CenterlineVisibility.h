#pragma once
/// @file CenterlineVisibility.h
/// @brief Which parts of the centerline a rendered perspective view shows: projection with the
/// renderer's camera and a depth test against the depth buffer the view wrote. Private.

#include <glm/vec3.hpp>

#include <array>
#include <vector>

class vtkCamera;
class vtkImageData;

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

    /// Depths for mappers that do not write the depth buffer (VTK's stock GPU mapper): for
    /// each pixel on which a point of `points` projects, the window depth of the first
    /// non-lumen voxel on the straight line from the camera to that point (1 where the line
    /// stays in the lumen), found by marching the lumen mask in half-voxel steps; other pixels
    /// stay 1. Feed the result to visibleRuns().
    static std::vector<float> lumenDepths(const std::vector<glm::dvec3>& points, vtkCamera* camera,
                                          int width, int height, vtkImageData* lumen);
};

} // namespace wvc
