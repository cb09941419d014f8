#include "wvc/rendering/PatientAxes.h"

#include <glm/geometric.hpp>

namespace wvc {

namespace {
glm::dvec3 unitOr(const glm::dvec3& v, const glm::dvec3& fallback) {
    const double n = glm::length(v);
    return n > 1e-9 ? v / n : fallback;
}
} // namespace

PatientAxes PatientAxes::fromStudy(const StudyInfo& info) {
    const auto& a = info.axesLps;
    // Row r of `a` is index axis r expressed in LPS, so LPS direction c in world (index-aligned)
    // coordinates is column c of `a`: world = transpose(A) * lps for an orthonormal A.
    glm::dvec3 l{a[0], a[3], a[6]};
    glm::dvec3 p{a[1], a[4], a[7]};
    l = unitOr(l, {1, 0, 0});
    p = unitOr(p - glm::dot(p, l) * l,
               glm::abs(l.y) < 0.9 ? glm::dvec3{0, 1, 0} : glm::dvec3{0, 0, 1});
    p = unitOr(p - glm::dot(p, l) * l, {0, 1, 0});
    PatientAxes axes;
    axes.left = l;
    axes.posterior = p;
    // S is taken from the matrix too (not L x P): a head-down scan has a left-handed index frame.
    const glm::dvec3 s{a[2], a[5], a[8]};
    const glm::dvec3 lxp = glm::cross(l, p);
    axes.superior = glm::dot(s, lxp) < 0 ? -lxp : lxp;
    return axes;
}

} // namespace wvc
