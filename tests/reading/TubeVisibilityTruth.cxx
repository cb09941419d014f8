#include "TubeVisibilityTruth.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>

namespace wvc::test {

namespace {
constexpr double kPi = 3.14159265358979323846;
constexpr int kAround = 180; ///< 2 degrees
} // namespace

TubeVisibilityTruth::TubeVisibilityTruth(const TubeSpec& spec, const ViewingRules& rules,
                                         double stepMm)
    : spec_(spec), rules_(rules) {
    const double R = spec.radius, h = spec.ringHoleRadius, half = 0.5 * spec.foldThickness;
    const double z0 = spec.origin[2] - 0.5 * spec.spacing[2];
    const double z1 = spec.origin[2] + (spec.dims[2] - 0.5) * spec.spacing[2];
    const double dPhi = 2.0 * kPi / kAround;
    auto inFold = [&](double z) {
        for (double zf : spec.ringFoldZ)
            if (std::abs(z - zf) < half)
                return true;
        return false;
    };
    for (int a = 0; a < kAround; ++a) {
        const double phi = (a + 0.5) * dPhi;
        const glm::dvec3 radial(std::cos(phi), std::sin(phi), 0.0);
        for (double z = z0 + 0.5 * stepMm; z < z1; z += stepMm)
            if (!inFold(z))
                samples_.push_back({R * radial + glm::dvec3(0, 0, z), -radial, R * dPhi * stepMm});
        for (double zf : spec.ringFoldZ) {
            for (double r = h + 0.5 * stepMm; r < R; r += stepMm) {
                const double area = r * dPhi * stepMm;
                samples_.push_back({r * radial + glm::dvec3(0, 0, zf - half), {0, 0, -1}, area});
                samples_.push_back({r * radial + glm::dvec3(0, 0, zf + half), {0, 0, 1}, area});
            }
            for (double z = zf - half + 0.5 * stepMm; z < zf + half; z += stepMm)
                samples_.push_back({h * radial + glm::dvec3(0, 0, z), -radial, h * dPhi * stepMm});
        }
    }
}

double TubeVisibilityTruth::totalAreaMm2() const {
    double total = 0.0;
    for (const Sample& s : samples_)
        total += s.area;
    return total;
}

bool TubeVisibilityTruth::blocked(const glm::dvec3& eye, const glm::dvec3& p) const {
    // The eye is on the axis, so the distance from the axis grows linearly along the line:
    // within a fold's slab the line is inside tissue where that distance reaches the hole.
    const double half = 0.5 * spec_.foldThickness;
    const double rP = std::hypot(p.x, p.y);
    const double dz = p.z - eye.z;
    for (double zf : spec_.ringFoldZ) {
        if (std::abs(dz) < 1e-12)
            continue;
        double t0 = (zf - half - eye.z) / dz, t1 = (zf + half - eye.z) / dz;
        if (t0 > t1)
            std::swap(t0, t1);
        const double tEnd = std::min(t1, 1.0 - 1e-9); // the point itself is not in the way
        if (tEnd <= std::max(t0, 0.0))
            continue;
        if (tEnd * rP >= spec_.ringHoleRadius)
            return true;
    }
    return false;
}

bool TubeVisibilityTruth::visible(const Sample& sample, const CameraPose& pose) const {
    // Rays are cast between the first and last voxel centres: the half voxel beyond them is
    // never drawn; its element is seen where its drawn half is.
    Sample s = sample;
    s.p.z = std::clamp(s.p.z, spec_.origin[2],
                       spec_.origin[2] + (spec_.dims[2] - 1) * spec_.spacing[2]);
    const glm::dvec3 v = s.p - pose.eye;
    const double dist = glm::length(v);
    if (dist > rules_.viewingDistanceMm || dist <= 0.0)
        return false;
    const glm::dvec3 forward = glm::normalize(pose.focal - pose.eye);
    const glm::dvec3 right = glm::normalize(glm::cross(forward, pose.up));
    const glm::dvec3 up = glm::cross(right, forward);
    const double z = glm::dot(v, forward);
    if (z <= pose.nearMm)
        return false;
    const double tanHalf = std::tan(0.5 * pose.viewAngleDeg * kPi / 180.0);
    if (std::abs(glm::dot(v, right)) > z * tanHalf || std::abs(glm::dot(v, up)) > z * tanHalf)
        return false;
    if (-glm::dot(v / dist, s.n) < std::cos(rules_.maxGrazingDeg * kPi / 180.0))
        return false;
    return !blocked(pose.eye, s.p);
}

double TubeVisibilityTruth::visibleFraction(const std::vector<CameraPose>& poses) const {
    double seen = 0.0, total = 0.0;
    for (const Sample& s : samples_) {
        total += s.area;
        for (const CameraPose& pose : poses)
            if (visible(s, pose)) {
                seen += s.area;
                break;
            }
    }
    return total > 0.0 ? seen / total : 0.0;
}

} // namespace wvc::test
