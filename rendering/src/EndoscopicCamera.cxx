#include "wvc/rendering/EndoscopicCamera.h"

#include "wvc/core/Error.h"

#define GLM_ENABLE_EXPERIMENTAL
#include <glm/geometric.hpp>
#include <glm/gtc/constants.hpp>
#include <glm/gtx/rotate_vector.hpp>

#include <algorithm>
#include <cmath>

namespace wvc {

namespace {

constexpr double kTiny = 1e-9;

/// Any unit vector perpendicular to `t`, chosen from the world axes most perpendicular to it.
glm::dvec3 anyPerpendicular(const glm::dvec3& t) {
    const glm::dvec3 axes[3] = {{0, 0, 1}, {0, 1, 0}, {1, 0, 0}};
    glm::dvec3 best = axes[0];
    double bestDot = 2.0;
    for (const auto& a : axes) {
        const double d = std::abs(glm::dot(a, t));
        if (d < bestDot) {
            bestDot = d;
            best = a;
        }
    }
    return glm::normalize(best - glm::dot(best, t) * t);
}

/// `v` made perpendicular to unit `t` and normalised; `fallback` when `v` is parallel to `t`.
glm::dvec3 perpendicularPart(const glm::dvec3& v, const glm::dvec3& t, const glm::dvec3& fallback) {
    const glm::dvec3 p = v - glm::dot(v, t) * t;
    const double len = glm::length(p);
    return len > 1e-6 ? p / len : fallback;
}

} // namespace

EndoscopicCamera::EndoscopicCamera(std::vector<CenterlinePoint> path) {
    if (path.empty())
        throw InputError("endoscopic camera: the study has no camera positions");
    points_.reserve(path.size());
    for (const auto& p : path)
        points_.emplace_back(p.xyzMm[0], p.xyzMm[1], p.xyzMm[2]);
    computeFrames();
}

int EndoscopicCamera::clampIndex(int index) const {
    return std::clamp(index, 0, static_cast<int>(points_.size()) - 1);
}

glm::dvec3 EndoscopicCamera::pointAlong(int index, int step, double distanceMm) const {
    const int n = static_cast<int>(points_.size());
    double travelled = 0.0;
    int i = index;
    while (i + step >= 0 && i + step < n) {
        const double seg = glm::length(points_[i + step] - points_[i]);
        if (travelled + seg >= distanceMm && seg > kTiny) {
            const double f = (distanceMm - travelled) / seg;
            return points_[i] + f * (points_[i + step] - points_[i]);
        }
        travelled += seg;
        i += step;
    }
    return points_[i];
}

void EndoscopicCamera::computeFrames() {
    const int n = static_cast<int>(points_.size());
    tangents_.assign(n, glm::dvec3(0, 0, 1));
    ups_.assign(n, glm::dvec3(0, 1, 0));
    glm::dvec3 last(0, 0, 1);
    for (int i = 0; i < n; ++i) {
        glm::dvec3 t = pointAlong(i, +1, kLookAheadMm) - pointAlong(i, -1, kLookAheadMm);
        const double len = glm::length(t);
        tangents_[i] = len > kTiny ? t / len : last;
        last = tangents_[i];
    }
    // Parallel transport: rotate the previous up by the rotation taking the previous tangent
    // onto this one, then remove any drift out of the normal plane.
    ups_[0] = anyPerpendicular(tangents_[0]);
    for (int i = 1; i < n; ++i) {
        const glm::dvec3& a = tangents_[i - 1];
        const glm::dvec3& b = tangents_[i];
        glm::dvec3 u = ups_[i - 1];
        const glm::dvec3 axis = glm::cross(a, b);
        const double s = glm::length(axis);
        if (s > kTiny)
            u = glm::rotate(u, std::atan2(s, glm::dot(a, b)), axis / s);
        ups_[i] = perpendicularPart(u, b, anyPerpendicular(b));
    }
}

CameraPose EndoscopicCamera::pose(const NavigationState& state) const {
    const int i = clampIndex(state.cameraIndex);
    const int step = state.direction < 0 ? -1 : 1;
    const glm::dvec3 eye = points_[i];
    glm::dvec3 view = pointAlong(i, step, kLookAheadMm) - eye;
    if (glm::length(view) < kTiny) // at the end of the path: keep looking the same way
        view = eye - pointAlong(i, -step, kLookAheadMm);
    if (glm::length(view) < kTiny)
        view = tangents_[i] * double(step);
    view = glm::normalize(view);
    if (state.flipped)
        view = -view;
    glm::dvec3 up = perpendicularPart(ups_[i], view, anyPerpendicular(view));
    const glm::dvec3 right = glm::normalize(glm::cross(view, up));
    // Yaw turns about the up axis (positive to the left), pitch about the right axis (up).
    const double yaw = glm::radians(double(state.yawDeg));
    const double pitch = glm::radians(double(state.pitchDeg));
    view = glm::rotate(view, yaw, up);
    const glm::dvec3 right2 = glm::rotate(right, yaw, up);
    view = glm::rotate(view, pitch, right2);
    up = glm::normalize(glm::cross(right2, view));

    CameraPose pose;
    pose.eye = eye;
    pose.focal = eye + kFocalDistanceMm * view;
    pose.up = up;
    pose.viewAngleDeg =
        std::clamp(double(state.viewAngleDeg), double(kMinViewAngleDeg), double(kMaxViewAngleDeg));
    pose.nearMm = kNearMm;
    pose.farMm = kFarMm;
    return pose;
}

NavigationState EndoscopicCamera::aimAt(const NavigationState& from, int index,
                                        const glm::dvec3& targetMm) const {
    NavigationState s = from;
    s.cameraIndex = clampIndex(index);
    s.yawDeg = s.pitchDeg = 0.0f;
    s.flipped = false;
    CameraPose base = pose(s);
    glm::dvec3 view = glm::normalize(base.focal - base.eye);
    const glm::dvec3 toTarget = targetMm - base.eye;
    if (glm::length(toTarget) < kTiny)
        return s;
    const glm::dvec3 v = glm::normalize(toTarget);
    if (glm::dot(v, view) < 0.0) { // behind: flip first, so that the yaw stays small
        s.flipped = true;
        base = pose(s);
        view = glm::normalize(base.focal - base.eye);
    }
    // pose() turns view by yaw about up (towards -right), then by pitch towards up:
    // v = cos(pitch) (cos(yaw) view - sin(yaw) right) + sin(pitch) up.
    const glm::dvec3 up = base.up;
    const glm::dvec3 right = glm::normalize(glm::cross(view, up));
    const double pitch = std::asin(std::clamp(glm::dot(v, up), -1.0, 1.0));
    const double yaw = std::atan2(-glm::dot(v, right), glm::dot(v, view));
    s.yawDeg = static_cast<float>(glm::degrees(yaw));
    s.pitchDeg = std::clamp(static_cast<float>(glm::degrees(pitch)), -kMaxPitchDeg, kMaxPitchDeg);
    return s;
}

} // namespace wvc
