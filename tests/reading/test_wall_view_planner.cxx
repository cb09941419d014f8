/// @file test_wall_view_planner.cxx
/// @brief Choosing views of unseen wall: the back face of a ridge is looked at from the stop
/// it faces, not from the nearest one; the sweep shows scattered specks with few views,
/// marked through ViewMarker; a view that shows nothing is not offered again; wall that no
/// stop can see is reported as out of view.

#include "ReadingTestMasks.h"

#include "wvc/reading/StudyReading.h"
#include "wvc/reading/UnseenWallSweep.h"
#include "wvc/reading/WallViewPlanner.h"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <set>
#include <utility>

using namespace wvc;

namespace {

constexpr double kPiForPlanner = 3.14159265358979323846;

std::vector<glm::dvec3> plannerCameras(const Study& s) {
    std::vector<glm::dvec3> out;
    for (const auto& p : s.path)
        out.emplace_back(p.xyzMm[0], p.xyzMm[1], p.xyzMm[2]);
    return out;
}

/// The flat wall x = 20 with a ridge of tissue across it: z 27..30, from the wall to x = 13.
Study ridgeStudy() {
    Study s = test::flatWallStudy(20.0);
    s.lumen = test::makeMask({40, 40, 60}, {1, 1, 1}, {0, 0, 0}, [](double x, double, double z) {
        return x < 20.0 && !(z >= 27.0 && z <= 30.0 && x >= 13.0);
    });
    return s;
}

/// The ridge's back face (the lumen voxels at z = 31 over it, facing +z) near y = 20.
bool onBackFace(const glm::dvec3& p) {
    return p.z == 31.0 && p.x >= 13.0 && std::abs(p.y - 20.0) <= 3.0;
}

double degreesBetween(const glm::dvec3& a, const glm::dvec3& b) {
    return std::acos(std::clamp(glm::dot(glm::normalize(a), glm::normalize(b)), -1.0, 1.0)) *
           180.0 / kPiForPlanner;
}

/// Renders the flat wall (x = 19.8, where the iso-surface lies) from a planned view and
/// marks what it shows, like a frame of the review.
void showOnFlatWall(const PlannedView& view, const WallViewPlanner& planner,
                    const SurfaceElements& e, SeenMarks& marks) {
    const glm::dvec3 eye = planner.camera(view.cameraIndex);
    RenderedView rendered = test::viewFrom(eye, view.aimMm - eye, 240);
    const std::vector<float> depths = test::planeDepths(rendered, 19.8);
    rendered.depths = depths.data();
    ViewMarker::mark(rendered, e, marks, kSeenOther);
}

} // namespace

TEST(WallViewPlanner, TheBackOfARidgeIsViewedFromTheStopItFaces) {
    const Study s = ridgeStudy();
    const SurfaceElements e(lumenGridOf(s));
    SeenMarks marks(e);
    std::vector<int> back;
    double backArea = 0.0;
    for (int i = 0; i < e.count(); ++i) {
        if (onBackFace(e.positionMm(i))) {
            back.push_back(i);
            backArea += e.areaMm2(i);
        } else {
            marks.mark(i, kSeenForward);
        }
    }
    ASSERT_GT(back.size(), 20u);
    const WallViewPlanner planner(e, plannerCameras(s), centerlineStops(s));
    const PlannedView view = planner.bestView(back, marks);
    ASSERT_GE(view.cameraIndex, 0);
    // The nearest stops (z 30..32) see the face edge-on; it faces the stops beyond z 34.
    const glm::dvec3 eye = planner.camera(view.cameraIndex);
    EXPECT_GE(eye.z, 34.0);
    EXPECT_LE(eye.z, 45.0);
    // Every element it expects to show is within the viewing rules, and inside the view.
    const ViewingRules rules;
    double expectedArea = 0.0;
    for (int i : view.expected) {
        const glm::dvec3 ray = e.positionMm(i) - eye;
        EXPECT_LE(glm::length(ray), rules.viewingDistanceMm);
        EXPECT_LE(degreesBetween(-ray, glm::dvec3(e.normal(i))), rules.maxGrazingDeg);
        EXPECT_LE(degreesBetween(ray, view.aimMm - eye), 35.0);
        expectedArea += e.areaMm2(i);
    }
    EXPECT_GT(expectedArea, 0.8 * backArea);
    std::printf("the ridge's back: viewed from z = %.0f mm, %.0f of %.0f mm2 expected\n", eye.z,
                expectedArea, backArea);

    // The reading's "next missed region" uses the same choice.
    StudyReading reading(s, "");
    MissedRegion patch;
    patch.elements = back;
    const MissedRegion region = reading.aimed(patch);
    EXPECT_EQ(region.cameraIndex, view.cameraIndex);
    EXPECT_LT(glm::distance(region.aimMm, view.aimMm), 1e-9);
}

TEST(UnseenWallSweep, ScatteredSpecksAreShownWithFewViews) {
    const Study s = test::flatWallStudy(20.0);
    const SurfaceElements e(lumenGridOf(s));
    SeenMarks marks(e);
    int specks = 0;
    for (int i = 0; i < e.count(); ++i) {
        const auto v = e.voxel(i);
        const bool speck = (v[1] + v[2]) % 3 == 0 && v[1] >= 5 && v[1] <= 35 && v[2] >= 5 &&
                           v[2] <= 55 && v[0] == 19;
        if (speck)
            ++specks;
        else
            marks.mark(i, kSeenForward);
    }
    ASSERT_GT(specks, 400);
    const WallViewPlanner planner(e, plannerCameras(s), centerlineStops(s));
    UnseenWallSweep sweep(planner, marks);
    EXPECT_EQ(sweep.outOfViewCount(), 0);
    int views = 0;
    for (; views < specks; ++views) {
        const PlannedView view = sweep.next(marks);
        if (view.cameraIndex < 0)
            break;
        EXPECT_GT(view.expectedMm2, 0.0);
        showOnFlatWall(view, planner, e, marks);
        sweep.shown(view, marks);
    }
    std::printf("%d specks shown with %d views\n", specks, views);
    EXPECT_LT(views, specks / 10); // each view shows many specks
    EXPECT_GT(marks.coverage().seen, 0.999);
}

TEST(UnseenWallSweep, AViewThatShowsNothingIsNotOfferedAgain) {
    const Study s = test::flatWallStudy(20.0);
    const SurfaceElements e(lumenGridOf(s));
    const SeenMarks marks(e); // nothing seen, and no frame will mark anything
    const WallViewPlanner planner(e, plannerCameras(s), centerlineStops(s));
    UnseenWallSweep sweep(planner, marks);
    std::set<std::pair<int, std::array<double, 3>>> offered;
    int views = 0;
    for (; views < 5000; ++views) {
        const PlannedView view = sweep.next(marks);
        if (view.cameraIndex < 0)
            break;
        const bool fresh =
            offered.insert({view.cameraIndex, {view.aimMm.x, view.aimMm.y, view.aimMm.z}}).second;
        EXPECT_TRUE(fresh) << "camera " << view.cameraIndex << " offered twice";
        if (!fresh)
            break;
        sweep.shown(view, marks);
    }
    EXPECT_LT(views, 5000); // the sweep ends
    EXPECT_GT(views, 0);
}

TEST(UnseenWallSweep, WallNoStopCanSeeIsOutOfView) {
    // A sealed pocket of lumen inside the tissue beyond the wall: wall, but no line of sight
    // from the path reaches it.
    Study s = test::flatWallStudy(20.0);
    s.lumen = test::makeMask({40, 40, 60}, {1, 1, 1}, {0, 0, 0}, [](double x, double y, double z) {
        return x < 20.0 || std::hypot(x - 30.0, y - 20.0, z - 30.0) < 4.0;
    });
    const SurfaceElements e(lumenGridOf(s));
    SeenMarks marks(e);
    double pocket = 0.0;
    for (int i = 0; i < e.count(); ++i) {
        if (e.positionMm(i).x > 21.0)
            pocket += e.areaMm2(i);
        else
            marks.mark(i, kSeenForward);
    }
    ASSERT_GT(pocket, 100.0); // about 4 pi r^2 = 201 mm^2
    const WallViewPlanner planner(e, plannerCameras(s), centerlineStops(s));
    UnseenWallSweep sweep(planner, marks);
    EXPECT_NEAR(sweep.outOfViewMm2(), pocket, 1e-3);
    EXPECT_LT(sweep.next(marks).cameraIndex, 0);
}
