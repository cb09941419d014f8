#pragma once
/// @file PatientAxes.h
/// @brief Patient directions (left, posterior, superior) as unit vectors in study world
/// coordinates, from StudyInfo::axesLps. Slices and the overview orient themselves with it.

#include "wvc/study/Study.h"

#include <glm/vec3.hpp>

namespace wvc {

/// @brief World-space unit vectors of the patient's LPS directions. For the identity
/// axesLps: left = +x (i), posterior = +y (j), superior = +z (k).
struct PatientAxes {
    glm::dvec3 left{1, 0, 0};
    glm::dvec3 posterior{0, 1, 0};
    glm::dvec3 superior{0, 0, 1};

    glm::dvec3 right() const { return -left; }
    glm::dvec3 anterior() const { return -posterior; }
    glm::dvec3 inferior() const { return -superior; }

    /// From StudyInfo::axesLps (rows: the i, j, k axes in LPS). The matrix is
    /// orthonormalised first, so a slightly skewed header still gives a right-handed frame.
    static PatientAxes fromStudy(const StudyInfo& info);
};

} // namespace wvc
