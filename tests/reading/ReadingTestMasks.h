#pragma once
/// @file ReadingTestMasks.h
/// @brief Synthetic lumen masks and studies for the reading unit tests, and depth buffers of
/// a wall plane seen by a perspective camera.

#include "wvc/reading/ViewMarker.h"
#include "wvc/study/Study.h"

#include <functional>
#include <vector>

namespace wvc::test {

/// A uint8 mask on a grid: lumen where `inside(x, y, z)` (world mm) holds.
vtkSmartPointer<vtkImageData> makeMask(const std::array<int, 3>& dims,
                                       const std::array<double, 3>& spacing,
                                       const std::array<double, 3>& origin,
                                       const std::function<bool(double, double, double)>& inside);

/// A study with only a lumen and a path: lumen x < wallX in a 40 x 40 x 60 grid of 1 mm
/// (a flat wall facing -x at x = wallX), the path along x = 10, y = 20, z = 5..55.
Study flatWallStudy(double wallX = 20.0);

/// The window depths (rows top to bottom) of the plane x = planeX seen by `view` (its
/// eye, forward, up, angle, clipping range, size); 1 where a ray misses the plane.
std::vector<float> planeDepths(const RenderedView& view, double planeX);

/// A view from `eye` looking along `forward` (up +z, or +y when looking along z), 70 deg,
/// clipping 0.5..300 mm, `side` x `side` pixels, depths not set.
RenderedView viewFrom(const glm::dvec3& eye, const glm::dvec3& forward, int side = 240);

} // namespace wvc::test
