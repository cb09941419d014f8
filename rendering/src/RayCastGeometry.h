#pragma once
/// @file RayCastGeometry.h
/// @brief Per-frame geometry of the distance-field ray caster (private to wvc_rendering).

#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

class vtkCamera;
class vtkImageData;
class vtkMatrix4x4;

namespace wvc {

/// @brief What the fragment shader needs to cast rays for one frame: camera matrices, the
/// world -> voxel-index map of the volume (prop matrix, origin, spacing) and the step sizes.
struct RayCastGeometry {
    glm::dmat4 worldToNdc{1.0};
    glm::dmat4 ndcToWorld{1.0};
    glm::dmat4 worldToIndex{1.0};
    glm::dmat3 indexGradientToWorld{1.0};
    glm::dmat3 indexToWorld{1.0}; ///< linear part: index-space offsets -> world mm
    glm::dvec3 dims{1.0};
    double minSpacingMm = 1.0; ///< smallest voxel edge in world mm (the distance-field unit)
    double stepMm = 0.5;
    double skipMarginMm = 1.0;
    int maxIterations = 1;

    /// `stepFraction`: the sample distance as a fraction of the smallest voxel edge.
    /// `propMatrix`: the vtkVolume's model -> world matrix (may be null: identity).
    static RayCastGeometry compute(vtkCamera* camera, double aspect, vtkMatrix4x4* propMatrix,
                                   vtkImageData* image, double stepFraction);
};

} // namespace wvc
