/// @file test_render_depth.cxx
/// @brief The endoscopic view's depth (what picking, the centerline overlay and the wall
/// smoothing's polyp silhouettes read) lies on the wall, not on the ray's sample grid: a longer
/// ray step (the wall smoothing lengthens it) neither pushes the visible surface away from the
/// camera nor scatters it by whole steps.

#include "SyntheticStudy.h"
#include "WallSmoothingProbe.h"

#include "wvc/rendering/DistanceFieldRayCastMapper.h"

#include <vtkRenderer.h>
#include <vtkVolume.h>
#include <vtkVolumeCollection.h>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>

using namespace wvc;
using namespace wvc::test;

namespace {

DistanceFieldRayCastMapper* mapperOf(EndoscopicScene& scene) {
    vtkVolumeCollection* volumes = scene.renderer()->GetVolumes();
    volumes->InitTraversal();
    vtkVolume* volume = volumes->GetNextVolume();
    return volume ? DistanceFieldRayCastMapper::SafeDownCast(volume->GetMapper()) : nullptr;
}

/// Per pixel hit in both frames: how much farther from the eye `b`'s visible surface is (mm).
std::vector<double> depthDifferences(const ProbeFrame& a, const ProbeFrame& b,
                                     const glm::dvec3& eye) {
    std::vector<double> d;
    for (size_t i = 0; i < a.hit.size(); ++i)
        if (a.hit[i] && b.hit[i])
            d.push_back(glm::length(b.surface[i] - eye) - glm::length(a.surface[i] - eye));
    return d;
}

} // namespace

TEST(RenderDepth, VisibleSurfaceDoesNotMoveWithTheRayStep) {
    const Study study = SyntheticStudy::make();
    EndoscopicScene scene(study, EndoscopicScene::MapperKind::Wvc, WallSmoothingPreset::Off);
    DistanceFieldRayCastMapper* mapper = mapperOf(scene);
    ASSERT_NE(mapper, nullptr);
    NavigationState state;
    state.cameraIndex = int(study.path.size() / 3);
    const CameraPose pose = scene.pose(state);
    SceneProbe probe(scene, 160);
    constexpr double kFine = 0.5, kCoarse = 0.9; // of the 1.5 mm voxel: 0.75 and 1.35 mm
    mapper->SetStepFraction(kFine);
    const ProbeFrame fine = probe.render(pose);
    mapper->SetStepFraction(kCoarse);
    const ProbeFrame coarse = probe.render(pose);
    std::vector<double> d = depthDifferences(fine, coarse, pose.eye);
    ASSERT_GT(d.size(), fine.hit.size() / 2) << "the view should show the wall";
    double bias = 0.0;
    for (double x : d)
        bias += x;
    bias /= double(d.size());
    for (double& x : d)
        x = std::abs(x);
    std::nth_element(d.begin(), d.begin() + long(d.size() / 2), d.end());
    const double median = d[d.size() / 2];
    const double coarseStepMm = kCoarse * SyntheticStudy::kSpacingMm;
    std::cout << "coarse against fine step: surface " << bias << " mm farther on average, median "
              << median << " mm apart (coarse step " << coarseStepMm << " mm)\n";
    // Taken at whole samples the depth lies up to a step into the wall: the coarse surface
    // was 0.76 mm farther on average, 0.57 mm apart at the median (0.56 and 0.42 of its step).
    // Placed where the opacity reaches one half within its step, it is 0.06 and 0.13 mm.
    EXPECT_LT(std::abs(bias), 0.1 * coarseStepMm);
    EXPECT_LT(median, 0.2 * coarseStepMm);
}
