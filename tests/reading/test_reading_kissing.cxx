/// @file test_reading_kissing.cxx
/// @brief Acceptance: when the path misses a loop, the loop is reported. On a colon loop whose
/// legs kiss, with the centerline forced through the merge (KissingLoopStudy), the two passes
/// leave the loop beyond the merge unseen; it is among the largest missed regions, and "next
/// missed region" turns the camera to look into it.

#include "KissingLoopStudy.h"

#include "wvc/reading/StudyReading.h"
#include "wvc/rendering/EndoscopicScene.h"
#include "wvc/rendering/ReadingMarker.h"

#include <gtest/gtest.h>
#include <vtkCamera.h>
#include <vtkNew.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>

#include <glm/geometric.hpp>

#include <cstdio>

using namespace wvc;
using wvc::test::KissingLoop;

namespace {

/// @brief An endoscopic view of the study in its own 120 x 120 window (120 sample rays).
struct View {
    explicit View(const Study& study) : scene(study) {
        window->SetOffScreenRendering(1);
        window->SetMultiSamples(0);
        window->SetSize(120, 120);
        window->AddRenderer(scene.renderer());
    }
    void show(const NavigationState& s, StudyReading& reading) {
        scene.setNavigation(s);
        window->Render();
        ReadingMarker::markRendered(reading, window, scene.renderer(), s);
    }
    EndoscopicScene scene;
    vtkNew<vtkRenderWindow> window;
};

/// Area of the region's elements above the skipped height.
double loopArea(const MissedRegion& r, const SurfaceElements& e) {
    double area = 0.0;
    for (int element : r.elements)
        if (e.positionMm(element).z > KissingLoop::kSkippedAboveZ)
            area += e.areaMm2(element);
    return area;
}

} // namespace

TEST(ReadingKissing, TheSkippedLoopIsReportedAndNextMissedLooksIntoIt) {
    const Study study = test::makeKissingLoopStudy();
    StudyReading reading(study, "");
    View view(study);
    const int cameras = static_cast<int>(study.path.size());
    for (int direction : {1, -1})
        for (int i = 0; i < cameras; ++i) {
            NavigationState s;
            s.direction = static_cast<std::int8_t>(direction);
            s.cameraIndex = direction > 0 ? i : cameras - 1 - i;
            view.show(s, reading);
        }
    const SurfaceElements& e = reading.elements();
    double skippedWall = 0.0; // the loop's wall beyond reach of every camera of the path
    for (int i = 0; i < e.count(); ++i)
        if (e.positionMm(i).z > KissingLoop::kSkippedAboveZ)
            skippedWall += e.areaMm2(i);
    ASSERT_GT(skippedWall, 5000.0);
    const Coverage both = reading.coverage();
    EXPECT_LT(both.both, 1.0 - skippedWall / both.surfaceAreaMm2 + 0.01);

    // The loop is one of the largest missed regions, and holds all of the skipped wall.
    const auto regions = reading.missedRegions();
    ASSERT_FALSE(regions->empty());
    int loop = -1;
    for (int r = 0; r < std::min<int>(3, static_cast<int>(regions->size())); ++r)
        if (loopArea((*regions)[r], e) > 0.99 * skippedWall)
            loop = r;
    ASSERT_GE(loop, 0) << "the skipped loop is not among the three largest missed regions";
    const MissedRegion& skipped = (*regions)[loop];
    std::printf("the loop: region %d of %zu, %.0f mm2, %.1f x %.1f mm, viewed from camera %d\n",
                loop + 1, regions->size(), skipped.areaMm2, skipped.minDiameterMm,
                skipped.maxDiameterMm, skipped.cameraIndex);
    EXPECT_GT(skipped.minDiameterMm, 5.0);

    // "Next missed region" goes to the regions largest first; the loop's turn comes.
    std::optional<MissedRegion> next;
    for (int r = 0; r <= loop; ++r)
        next = reading.takeNextMissedRegion();
    ASSERT_TRUE(next.has_value());
    ASSERT_GT(loopArea(*next, e), 0.99 * skippedWall);
    const double seenBefore = reading.seenFraction(*next);
    const NavigationState aimed =
        view.scene.aimAt(NavigationState{}, next->cameraIndex, next->aimMm);
    view.show(aimed, reading);
    // The camera stands where the path passes the loop's mouth and looks up into it.
    const auto& at = study.path[static_cast<std::size_t>(aimed.cameraIndex)].xyzMm;
    EXPECT_NEAR(at[2], KissingLoop::kWaistZ, 15.0);
    double dop[3];
    view.scene.renderer()->GetActiveCamera()->GetDirectionOfProjection(dop);
    EXPECT_GT(dop[2], 0.8) << "looking up the loop";
    const double shownMm2 = (reading.seenFraction(*next) - seenBefore) * next->areaMm2;
    std::printf("the view into the loop showed %.0f mm2 of it\n", shownMm2);
    EXPECT_GT(shownMm2, 100.0) << "the view shows the loop (more than a 10 x 10 mm patch)";
}
