#pragma once
/// @file WallMeshAreas.h
/// @brief Private: the wall's area and normal per surface element, from the lumen mask's
/// full-resolution iso-surface.

#include "wvc/reading/LumenGrid.h"

#include <glm/vec3.hpp>

#include <array>
#include <functional>
#include <vector>

namespace wvc {

/// @brief Contours the mask, blurred by 0.7 voxel, at half way (vtkFlyingEdges3D, every
/// voxel) and gives
/// each triangle's area to the surface element nearest its centroid (`nearest`), with its
/// normal turned into the lumen (towards `inward(element)`). The triangles cut the voxel
/// staircase's corners, so a smooth wall's elements add up to its area, and a fold's crest
/// keeps both its faces.
struct WallMeshAreas {
    std::vector<float> areaMm2;    ///< per element
    std::vector<glm::vec3> normal; ///< per element, unit (area-weighted), or 0
    /// `lo`..`hi`: the voxel bounding box of the elements.
    static WallMeshAreas compute(const LumenGrid& grid, const std::array<int, 3>& lo,
                                 const std::array<int, 3>& hi, int elementCount,
                                 const std::function<int(const glm::dvec3&)>& nearest,
                                 const std::function<glm::vec3(int)>& inward);
};

} // namespace wvc
