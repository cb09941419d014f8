#pragma once
/// @file PatchGeometry.h
/// @brief Private: the size of a patch of surface points seen face-on.

#include <glm/vec3.hpp>

#include <vector>

namespace wvc {

/// @brief Centroid and diameters of a weighted point set, measured in its best-fitting plane
/// (the two principal axes of largest spread): the smallest diameter is the outline's
/// smallest caliper width, the largest its largest caliper width (the diameter of its convex
/// hull).
struct PatchGeometry {
    glm::dvec3 centroid{0.0};
    double minWidth = 0.0;
    double maxWidth = 0.0;

    /// `weights` (same length as `points`, >= 0) weigh the centroid and the principal axes.
    static PatchGeometry of(const std::vector<glm::dvec3>& points,
                            const std::vector<double>& weights);
};

} // namespace wvc
