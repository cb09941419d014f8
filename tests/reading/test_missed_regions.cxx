/// @file test_missed_regions.cxx
/// @brief Missed regions: unseen patches of known shape on a flat wall (area, smallest and
/// largest diameter, centre), which of them are listed, the viewpoint with a clear line of
/// sight, and "next missed region" going through the list once.

#include "ReadingTestMasks.h"

#include "wvc/reading/StudyReading.h"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include <cmath>

using namespace wvc;

namespace {

constexpr double kPiRadians = 3.14159265358979323846;

/// Marks every element of the flat wall (x = 19 layer) seen except where `unseen(y, z)`.
void markAllBut(const SurfaceElements& e, SeenMarks& marks,
                const std::function<bool(double, double)>& unseen) {
    for (int i = 0; i < e.count(); ++i) {
        const glm::dvec3 p = e.positionMm(i);
        if (!unseen(p.y, p.z))
            marks.mark(i, kSeenForward);
    }
}

std::vector<glm::dvec3> cameras(const Study& s) {
    std::vector<glm::dvec3> out;
    for (const auto& p : s.path)
        out.emplace_back(p.xyzMm[0], p.xyzMm[1], p.xyzMm[2]);
    return out;
}

} // namespace

TEST(MissedRegions, ADiscAndAStripOnAFlatWall) {
    const Study s = test::flatWallStudy(20.0);
    const SurfaceElements e(lumenGridOf(s));
    SeenMarks marks(e);
    markAllBut(e, marks, [](double y, double z) {
        const bool disc = std::hypot(y - 20.0, z - 15.0) < 5.0;          // 10 mm across
        const bool strip = std::abs(y - 20.0) < 1.0 && z > 30 && z < 54; // 2 x 24 mm
        return disc || strip;
    });
    const MissedRegionFinder finder(e, cameras(s), centerlineStops(s));
    const auto listed = finder.find(marks, MissedRegionFinder::kListedMinDiameterMm);
    ASSERT_EQ(listed.size(), 1u); // the strip is too thin for a 5 mm polyp
    const MissedRegion& disc = listed[0];
    EXPECT_NEAR(disc.areaMm2, kPiRadians * 25.0, 0.15 * kPiRadians * 25.0);
    EXPECT_NEAR(disc.minDiameterMm, 10.0, 1.5);
    EXPECT_NEAR(disc.maxDiameterMm, 10.0, 1.5);
    EXPECT_LT(glm::distance(disc.centerMm, glm::dvec3(19, 20, 15)), 1.0);
    // The camera nearest the disc's centre: the path runs along z at x = 10, y = 20.
    ASSERT_GE(disc.cameraIndex, 0);
    EXPECT_NEAR(s.path[static_cast<std::size_t>(disc.cameraIndex)].xyzMm[2], 15.0, 1.0);

    const auto all = finder.find(marks, 0.0);
    ASSERT_EQ(all.size(), 2u);
    EXPECT_GT(all[0].areaMm2, all[1].areaMm2); // largest first
    const MissedRegion& strip = all[1];
    EXPECT_NEAR(strip.minDiameterMm, 2.0, 1.0);
    EXPECT_NEAR(strip.maxDiameterMm, 24.0, 2.0);
    EXPECT_NEAR(finder.seenFraction(strip, marks), 0.0, 1e-12);
}

TEST(MissedRegions, AThinRingIsNotListedButItsWidthIsTheSmallestDiameter) {
    const Study s = test::flatWallStudy(20.0);
    const SurfaceElements e(lumenGridOf(s));
    SeenMarks marks(e);
    markAllBut(e, marks, [](double y, double z) {
        const double r = std::hypot(y - 20.0, z - 30.0);
        return r > 9.0 && r < 11.0; // 2 mm wide, 22 mm across
    });
    const MissedRegionFinder finder(e, cameras(s), centerlineStops(s));
    EXPECT_TRUE(finder.find(marks, 5.0).empty());
    const auto all = finder.find(marks, 0.0);
    ASSERT_EQ(all.size(), 1u);
    EXPECT_LT(all[0].minDiameterMm, 4.0);
    EXPECT_NEAR(all[0].maxDiameterMm, 22.0, 2.0);
}

TEST(MissedRegions, TheViewpointSeesThePatchThroughTheLumen) {
    // Two compartments: x < 20 and x > 22 (tissue between). The path runs in the first at
    // x = 10 (z 5..55) and then a second piece in the other compartment at x = 24, right
    // behind the wall: nearer to a patch on the first compartment's wall, but not in sight.
    Study s = test::flatWallStudy(20.0);
    s.lumen = test::makeMask({40, 40, 60}, {1, 1, 1}, {0, 0, 0},
                             [](double x, double, double) { return x < 20 || x > 22; });
    for (int z = 5; z <= 55; z += 5) {
        CenterlinePoint p;
        p.xyzMm = {24.0, 20.0, double(z)};
        p.radiusMm = 2.0;
        s.path.push_back(p);
    }
    const SurfaceElements e(lumenGridOf(s));
    const MissedRegionFinder finder(e, cameras(s), centerlineStops(s));
    const int at = finder.viewpoint({19, 20, 30});
    ASSERT_GE(at, 0);
    EXPECT_DOUBLE_EQ(s.path[static_cast<std::size_t>(at)].xyzMm[0], 10.0);
    EXPECT_DOUBLE_EQ(s.path[static_cast<std::size_t>(at)].xyzMm[2], 30.0);
}

TEST(MissedRegions, NextMissedRegionGoesThroughTheListOnce) {
    const Study s = test::flatWallStudy(20.0);
    StudyReading reading(s, "");
    // Nothing seen yet: the whole wall (the x = 19 layer, and the grid's other faces) is
    // one region.
    auto regions = reading.missedRegions();
    ASSERT_EQ(regions->size(), 1u);
    EXPECT_NEAR((*regions)[0].areaMm2, reading.coverage().surfaceAreaMm2, 1e-6);
    const auto first = reading.takeNextMissedRegion();
    ASSERT_TRUE(first.has_value());
    EXPECT_FALSE(reading.takeNextMissedRegion().has_value()); // looked at: not offered again
    EXPECT_EQ(reading.coverage().seen, 0.0);                  // looking at it is not seeing it
    EXPECT_EQ(reading.missedRegions()->size(), 1u);
    EXPECT_GT(reading.missedRegions()->front().reviewedFraction, 0.99);
}
