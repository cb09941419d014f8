/// @file test_reading_tube.cxx
/// @brief Acceptance: coverage measured from rendered frames against the exact visible
/// fraction of synthetic tubes (TubeVisibilityTruth): a straight tube is all visible from the
/// two passes; one ring fold hides a band behind it from the forward pass that the backward
/// pass reveals. Within 1 % of the truth.

#include "TubeStudy.h"
#include "TubeVisibilityTruth.h"

#include "wvc/reading/StudyReading.h"
#include "wvc/rendering/EndoscopicScene.h"
#include "wvc/rendering/ReadingMarker.h"

#include <gtest/gtest.h>
#include <vtkNew.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>

#include <cmath>
#include <cstdio>

using namespace wvc;
using wvc::test::TubeSpec;

namespace {

/// 120 x 120: one pixel per sample ray (ViewingRules: 120 rays across whatever the size),
/// so the marks equal those of a 480 x 480 frame at a sixteenth of the rendering.
constexpr int kSide = 120;

/// A straight tube of radius 12 mm, 140 mm long, on a grid of 0.5 mm voxels whose centres
/// lie half a voxel off the folds' faces.
TubeSpec straightTube() {
    TubeSpec s;
    const double h = 0.5;
    for (int a = 0; a < 3; ++a)
        s.spacing[a] = h;
    s.dims[0] = s.dims[1] = static_cast<int>(std::lround(36.0 / h));
    s.dims[2] = static_cast<int>(std::lround(140.0 / h));
    s.origin[0] = s.origin[1] = -0.5 * (s.dims[0] - 1) * h; // the axis between voxel centres
    s.origin[2] = 0.5 * h;
    s.radius = 12.0;
    s.bendAmplitude = 0.0;
    s.ringFoldZ.clear();
    return s;
}

TubeSpec foldedTube() {
    TubeSpec s = straightTube();
    // 2 mm thick at z = 70.5: exactly four voxel layers of tissue.
    s.ringFoldZ = {70.5};
    s.ringHoleRadius = 6.0;
    s.foldThickness = 2.0;
    return s;
}

/// @brief Coverage after each pass, measured and true.
struct PassFigures {
    double forward = 0, backward = 0, both = 0;
    double trueForward = 0, trueBackward = 0, trueBoth = 0;
    double areaMm2 = 0, trueAreaMm2 = 0;
    /// The wall 1 to 5 mm behind the fold (z 72.5 .. 76.5): its area, and what of it the
    /// forward and the backward pass saw.
    double bandAreaMm2 = 0, bandSeenForwardMm2 = 0, bandSeenBackwardMm2 = 0;
};

std::vector<CameraPose> flyPoses(const EndoscopicScene& scene, int cameras, int direction) {
    std::vector<CameraPose> poses;
    for (int i = 0; i < cameras; ++i) {
        NavigationState s;
        s.direction = static_cast<std::int8_t>(direction);
        s.cameraIndex = direction > 0 ? i : cameras - 1 - i;
        poses.push_back(scene.pose(s));
    }
    return poses;
}

PassFigures measure(const TubeSpec& spec) {
    const Study study = test::makeTubeStudy(spec);
    StudyReading reading(study, "");
    EndoscopicScene scene(study);
    vtkNew<vtkRenderWindow> window;
    window->SetOffScreenRendering(1);
    window->SetMultiSamples(0);
    window->SetSize(kSide, kSide);
    window->AddRenderer(scene.renderer());
    const int cameras = static_cast<int>(study.path.size());
    PassFigures f;
    for (int direction : {1, -1}) {
        for (int i = 0; i < cameras; ++i) {
            NavigationState s;
            s.direction = static_cast<std::int8_t>(direction);
            s.cameraIndex = direction > 0 ? i : cameras - 1 - i;
            scene.setNavigation(s);
            window->Render();
            ReadingMarker::markRendered(reading, window, scene.renderer(), s);
        }
    }
    const Coverage c = reading.coverage();
    f.forward = c.forward;
    f.backward = c.backward;
    f.both = c.both;
    f.areaMm2 = c.surfaceAreaMm2;
    const SurfaceElements& elements = reading.elements();
    for (int e = 0; e < elements.count(); ++e) {
        const glm::dvec3 p = elements.positionMm(e);
        if (p.z < 72.5 || p.z > 76.5 || std::hypot(p.x, p.y) < 10.0)
            continue;
        f.bandAreaMm2 += elements.areaMm2(e);
        if (reading.marksOf(e) & kSeenForward)
            f.bandSeenForwardMm2 += elements.areaMm2(e);
        if (reading.marksOf(e) & kSeenBackward)
            f.bandSeenBackwardMm2 += elements.areaMm2(e);
    }
    const test::TubeVisibilityTruth truth(spec, reading.rules());
    const auto forward = flyPoses(scene, cameras, 1), backward = flyPoses(scene, cameras, -1);
    std::vector<CameraPose> all = forward;
    all.insert(all.end(), backward.begin(), backward.end());
    f.trueForward = truth.visibleFraction(forward);
    f.trueBackward = truth.visibleFraction(backward);
    f.trueBoth = truth.visibleFraction(all);
    f.trueAreaMm2 = truth.totalAreaMm2();
    std::printf("measured forward %.4f backward %.4f both %.4f area %.0f mm2\n"
                "true     forward %.4f backward %.4f both %.4f area %.0f mm2\n",
                f.forward, f.backward, f.both, f.areaMm2, f.trueForward, f.trueBackward, f.trueBoth,
                f.trueAreaMm2);
    return f;
}

/// Each scene is flown once for all the tests.
const PassFigures& figures(bool folded) {
    static const PassFigures straight = measure(straightTube());
    static const PassFigures fold = measure(foldedTube());
    return folded ? fold : straight;
}

} // namespace

TEST(ReadingTube, StraightTubeIsAllVisibleFromBothPasses) {
    const PassFigures& f = figures(false);
    EXPECT_GT(f.trueBoth, 0.9999);  // the scene: every bit of the wall is visible
    EXPECT_LT(f.trueForward, 0.95); // one pass misses the wall behind its first cameras
    EXPECT_NEAR(f.both, f.trueBoth, 0.01);
    EXPECT_NEAR(f.forward, f.trueForward, 0.01);
    EXPECT_NEAR(f.backward, f.trueBackward, 0.01);
    // The elements' areas add up to the wall's (the staircase overcount is removed).
    EXPECT_NEAR(f.areaMm2 / f.trueAreaMm2, 1.0, 0.03);
}

TEST(ReadingTube, RingFoldHidesABandFromTheForwardPassThatTheBackwardPassReveals) {
    const PassFigures& straight = figures(false);
    const PassFigures& fold = figures(true);
    // The scene: the fold hides a band (and its own back face) from the forward pass.
    const double hidden = straight.trueForward - fold.trueForward;
    EXPECT_GT(hidden, 0.04);
    EXPECT_GT(fold.trueBoth, 0.999);
    EXPECT_NEAR(fold.forward, fold.trueForward, 0.01);
    EXPECT_NEAR(fold.backward, fold.trueBackward, 0.01);
    EXPECT_NEAR(fold.both, fold.trueBoth, 0.01);
    EXPECT_GT(fold.both - fold.forward, hidden - 0.01); // the backward pass reveals the band
    // Element by element: behind the fold, the forward pass saw none of the band's wall, the
    // backward pass all of it (1 % spared for the staircase's recessed corner voxels, which
    // one pass's grazing rays may pass over); without the fold the forward pass sees it.
    ASSERT_GT(fold.bandAreaMm2, 250.0);
    EXPECT_EQ(fold.bandSeenForwardMm2, 0.0);
    EXPECT_GT(fold.bandSeenBackwardMm2, 0.99 * fold.bandAreaMm2);
    EXPECT_GT(straight.bandSeenForwardMm2, 0.99 * straight.bandAreaMm2);
}
