/// @file test_endoscopic_camera.cxx
/// @brief The endoscopic camera pose along a path: direction, flip, look-around, stable up.

#include "TubeStudy.h"

#include "wvc/core/Error.h"
#include "wvc/rendering/EndoscopicCamera.h"

#include <glm/geometric.hpp>

#include <gtest/gtest.h>

using namespace wvc;

namespace {

std::vector<CenterlinePoint> straightPath(int n) {
    std::vector<CenterlinePoint> path(n);
    for (int i = 0; i < n; ++i)
        path[i].xyzMm = {1.0, 2.0, 3.0 + i};
    return path;
}

glm::dvec3 viewDir(const CameraPose& p) {
    return glm::normalize(p.focal - p.eye);
}

} // namespace

TEST(EndoscopicCamera, LooksAheadAlongThePathInTheStatesDirection) {
    EndoscopicCamera camera(straightPath(50));
    NavigationState s;
    s.cameraIndex = 10;
    CameraPose p = camera.pose(s);
    EXPECT_NEAR(p.eye.z, 13.0, 1e-12);
    EXPECT_NEAR(viewDir(p).z, 1.0, 1e-9);
    s.direction = -1;
    EXPECT_NEAR(viewDir(camera.pose(s)).z, -1.0, 1e-9);
    s.flipped = true;
    EXPECT_NEAR(viewDir(camera.pose(s)).z, 1.0, 1e-9);
    EXPECT_DOUBLE_EQ(p.viewAngleDeg, 70.0);
    EXPECT_DOUBLE_EQ(p.nearMm, EndoscopicCamera::kNearMm);
    EXPECT_DOUBLE_EQ(p.farMm, EndoscopicCamera::kFarMm);
}

TEST(EndoscopicCamera, KeepsLookingTheSameWayAtThePathEnds) {
    EndoscopicCamera camera(straightPath(5));
    NavigationState s;
    s.cameraIndex = 4; // last point, forward: nothing ahead
    EXPECT_NEAR(viewDir(camera.pose(s)).z, 1.0, 1e-9);
    s.cameraIndex = 0;
    s.direction = -1;
    EXPECT_NEAR(viewDir(camera.pose(s)).z, -1.0, 1e-9);
    s.cameraIndex = 99; // clamped
    EXPECT_NEAR(camera.pose(s).eye.z, 7.0, 1e-12);
}

TEST(EndoscopicCamera, YawAndPitchTurnAboutUpAndRight) {
    EndoscopicCamera camera(straightPath(50));
    NavigationState s;
    s.cameraIndex = 20;
    const CameraPose base = camera.pose(s);
    const glm::dvec3 right = glm::cross(viewDir(base), base.up);
    s.yawDeg = 90.0f;
    const CameraPose yawed = camera.pose(s);
    EXPECT_NEAR(glm::dot(viewDir(yawed), -right), 1.0, 1e-6); // positive yaw turns left
    EXPECT_NEAR(glm::dot(yawed.up, base.up), 1.0, 1e-6);
    s.yawDeg = 0.0f;
    s.pitchDeg = 30.0f;
    const CameraPose pitched = camera.pose(s);
    EXPECT_NEAR(glm::dot(viewDir(pitched), base.up), 0.5, 1e-6); // positive pitch looks up
    EXPECT_NEAR(glm::dot(viewDir(pitched), pitched.up), 0.0, 1e-9);
}

TEST(EndoscopicCamera, UpVectorIsPerpendicularAndTurnsSmoothlyAlongACurvedPath) {
    const Study tube = test::makeTubeStudy();
    EndoscopicCamera camera(tube.path);
    NavigationState s;
    glm::dvec3 lastUp(0.0);
    for (int i = 0; i < camera.cameraCount(); ++i) {
        s.cameraIndex = i;
        const CameraPose p = camera.pose(s);
        EXPECT_NEAR(glm::length(p.up), 1.0, 1e-9);
        EXPECT_NEAR(glm::dot(p.up, viewDir(p)), 0.0, 1e-9);
        if (i > 0) {
            EXPECT_GT(glm::dot(p.up, lastUp), 0.99) << "up jumps at camera " << i;
        }
        lastUp = p.up;
    }
}

TEST(EndoscopicCamera, RefusesAnEmptyPath) {
    EXPECT_THROW(EndoscopicCamera(std::vector<CenterlinePoint>{}), InputError);
}
