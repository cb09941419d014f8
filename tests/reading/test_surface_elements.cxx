/// @file test_surface_elements.cxx
/// @brief Surface elements (areas, normals, hit attribution, signature, neighbours), seen
/// marks and the view marker's viewing rules.

#include "ReadingTestMasks.h"

#include "PatchGeometry.h"
#include "wvc/core/Error.h"
#include "wvc/reading/StudyReading.h"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include <cmath>
#include <cstdio>

using namespace wvc;

namespace {

constexpr double kPi = 3.14159265358979323846;

LumenGrid gridOf(vtkImageData* mask) {
    Study s;
    s.lumen = mask;
    return lumenGridOf(s);
}

} // namespace

TEST(SurfaceElements, AreasOfASphereAddUpToItsSurface) {
    for (const std::array<double, 3> spacing :
         {std::array<double, 3>{1, 1, 1}, std::array<double, 3>{0.7, 0.7, 1.0}}) {
        const double r = 14.0;
        const auto mask = test::makeMask(
            {48, 48, 36}, spacing, {-24 * spacing[0], -24 * spacing[1], -18},
            [r](double x, double y, double z) { return x * x + y * y + z * z < r * r; });
        const SurfaceElements e(gridOf(mask));
        std::printf("sphere r %.0f mm, spacing %.1f: elements' area / true area %.4f\n", r,
                    spacing[0], e.totalAreaMm2() / (4 * kPi * r * r));
        EXPECT_NEAR(e.totalAreaMm2() / (4 * kPi * r * r), 1.0, 0.02);
        // Normals point into the lumen, towards the centre.
        int inward = 0;
        for (int i = 0; i < e.count(); ++i)
            inward += glm::dot(glm::dvec3(e.normal(i)), -glm::normalize(e.positionMm(i))) > 0.9;
        EXPECT_GT(inward, 0.97 * e.count());
    }
}

TEST(SurfaceElements, ASlantedPlaneHasItsArea) {
    // Lumen below the plane x + 0.5 y = 20 in a box: the plane's area inside the box's
    // interior (away from the borders) is its projection onto x = 0 times |n| / |n_x|.
    const auto mask = test::makeMask({40, 40, 20}, {1, 1, 1}, {0, 0, 0},
                                     [](double x, double y, double) { return x + 0.5 * y < 20; });
    const SurfaceElements e(gridOf(mask));
    double area = 0.0;
    for (int i = 0; i < e.count(); ++i) {
        const auto v = e.voxel(i);
        if (v[1] >= 5 && v[1] < 25 && v[2] >= 5 && v[2] < 15)
            area += e.areaMm2(i);
    }
    const double truth = 20.0 * 10.0 * std::sqrt(1.0 + 0.25); // y span 20, z span 10
    std::printf("slanted plane: elements' area / true area %.4f\n", area / truth);
    EXPECT_NEAR(area / truth, 1.0, 0.03);
}

TEST(SurfaceElements, AHitIsCreditedToTheLumenVoxelInFrontOfIt) {
    // A 1-voxel-thick fold (x = 20) between two lumen compartments.
    const auto mask = test::makeMask({40, 20, 20}, {1, 1, 1}, {0, 0, 0},
                                     [](double x, double, double) { return x != 20.0; });
    const SurfaceElements e(gridOf(mask));
    const glm::dvec3 ray(1, 0, 0);
    for (double x : {19.6, 20.0, 20.4}) { // wherever the opacity reached 0.5 inside the fold
        const int hit = e.elementAtHit({x, 10, 10}, ray);
        ASSERT_GE(hit, 0);
        EXPECT_EQ(e.voxel(hit)[0], 19) << "near side, hit at x = " << x;
    }
    const int back = e.elementAtHit({20.2, 10, 10}, -ray); // seen from the other side
    ASSERT_GE(back, 0);
    EXPECT_EQ(e.voxel(back)[0], 21);
    EXPECT_EQ(e.elementAtHit({10, 10, 10}, ray), -1); // deep in the lumen: no wall there
}

TEST(SurfaceElements, EveryElementOfATerracedFloorIsCreditedWhenTheRenderedWallLiesDeeper) {
    // A gently sloping floor on 0.7 x 0.7 x 1 mm voxels: a staircase of 1 mm terraces. The
    // rendered wall (the CT's opacity 0.5) may lie a fraction of a voxel beyond the mask's
    // boundary (0.3 mm on the phantom); a hit there is credited where the ray entered the
    // mask's wall, so the voxel at each terrace's edge gets the hits on its own share of the
    // wall instead of the voxel of the terrace below.
    auto floorZ = [](double y) { return 5.0 + 0.1 * y; };
    const auto mask = test::makeMask({30, 60, 20}, {0.7, 0.7, 1.0}, {0, 0, 0},
                                     [&](double, double y, double z) { return z > floorZ(y); });
    const SurfaceElements e(gridOf(mask));
    const glm::dvec3 ray = glm::normalize(glm::dvec3(0.0, 0.5, -1.0));
    std::vector<bool> credited(static_cast<std::size_t>(e.count()), false);
    for (double x = 4.0; x <= 17.0; x += 0.1)
        for (double y = 6.0; y <= 36.0; y += 0.1) {
            const glm::dvec3 wall(x, y, floorZ(y));
            const int hit = e.elementAtHit(wall + 0.35 * ray, ray);
            if (hit >= 0)
                credited[static_cast<std::size_t>(hit)] = true;
        }
    int floor = 0, missed = 0;
    for (int i = 0; i < e.count(); ++i) {
        const glm::dvec3 p = e.positionMm(i);
        if (p.x < 6.0 || p.x > 15.0 || p.y < 10.0 || p.y > 30.0)
            continue;
        ++floor;
        if (!credited[static_cast<std::size_t>(i)])
            ++missed;
    }
    ASSERT_GT(floor, 200);
    EXPECT_EQ(missed, 0) << "of " << floor << " floor elements";
}

TEST(SurfaceElements, SignatureNumberingAndNeighbours) {
    auto inside = [](double x, double y, double z) {
        return (x - 10) * (x - 10) + (y - 10) * (y - 10) + (z - 10) * (z - 10) < 49;
    };
    const auto a = test::makeMask({20, 20, 20}, {1, 1, 1}, {0, 0, 0}, inside);
    const auto b = test::makeMask({20, 20, 20}, {1, 1, 1}, {0, 0, 0}, inside);
    const SurfaceElements ea(gridOf(a)), eb(gridOf(b));
    EXPECT_EQ(ea.signature(), eb.signature());
    static_cast<unsigned char*>(b->GetScalarPointer(10, 10, 16))[0] = 0;
    const SurfaceElements ec(gridOf(b));
    EXPECT_NE(ea.signature(), ec.signature());
    for (int i = 0; i < ea.count(); ++i) {
        const auto v = ea.voxel(i);
        EXPECT_EQ(ea.find(v[0], v[1], v[2]), i);
        int n = 0;
        const std::uint32_t* list = ea.neighbours(i, n);
        for (int m = 0; m < n; ++m) {
            const auto w = ea.voxel(static_cast<int>(list[m]));
            EXPECT_LE(std::abs(w[0] - v[0]) + std::abs(w[1] - v[1]) + std::abs(w[2] - v[2]), 3);
            int back = 0;
            const std::uint32_t* other = ea.neighbours(static_cast<int>(list[m]), back);
            EXPECT_NE(std::find(other, other + back, static_cast<std::uint32_t>(i)), other + back);
        }
    }
    EXPECT_THROW(SurfaceElements(LumenGrid{}), InputError);
}

TEST(SeenMarks, CoverageFollowsTheMarksPerPass) {
    const Study s = test::flatWallStudy();
    const SurfaceElements e(lumenGridOf(s));
    SeenMarks marks(e);
    const int half = e.count() / 2;
    double area = 0.0;
    for (int i = 0; i < half; ++i) {
        marks.mark(i, kSeenForward);
        area += e.areaMm2(i);
    }
    Coverage c = marks.coverage();
    EXPECT_NEAR(c.forward, area / e.totalAreaMm2(), 1e-9);
    EXPECT_EQ(c.backward, 0.0);
    EXPECT_NEAR(c.both, c.forward, 1e-12);
    EXPECT_NEAR(c.seen, c.forward, 1e-12);
    marks.mark(0, kSeenBackward);
    marks.mark(e.count() - 1, kSeenOther);
    c = marks.coverage();
    EXPECT_NEAR(c.both, c.forward, 1e-12); // element 0 was already seen forward
    EXPECT_GT(c.seen, c.both);
    const std::uint64_t g = marks.generation();
    EXPECT_FALSE(marks.mark(0, kSeenForward)); // nothing new
    EXPECT_EQ(marks.generation(), g);
    marks.reset();
    EXPECT_EQ(marks.coverage().seen, 0.0);
    EXPECT_THROW(marks.assign(std::vector<std::uint8_t>(3)), InputError);
}

TEST(SeenMarks, PassOfAFrame) {
    NavigationState s;
    EXPECT_EQ(readingPassOf(s), ReadingPass::Forward);
    s.direction = -1;
    EXPECT_EQ(readingPassOf(s), ReadingPass::Backward);
    s.flipped = true; // flying back, looking towards the cecum
    EXPECT_EQ(readingPassOf(s), ReadingPass::Forward);
    s.yawDeg = 10.0f;
    EXPECT_EQ(readingPassOf(s), ReadingPass::Other);
}

TEST(ViewMarker, CountsTheWallWithinTheViewingDistanceAndAngle) {
    const Study s = test::flatWallStudy(20.0);
    StudyReading reading(s, "");
    // Facing the wall from 12 mm: every element in the view is marked.
    RenderedView view = test::viewFrom({8, 20, 30}, {1, 0, 0});
    std::vector<float> depths = test::planeDepths(view, 19.8);
    view.depths = depths.data();
    const ViewMarker::Result r = reading.markView(view, ReadingPass::Forward);
    EXPECT_EQ(r.samples, 120 * 120);
    EXPECT_EQ(r.wallHits, r.samples);
    // The wall patch in the frustum: 2 * 11.8 * tan(35 deg) mm across, seen once each.
    const double side = 2.0 * 11.8 * std::tan(35.0 * kPi / 180.0);
    const double seenArea = reading.coverage().forward * reading.coverage().surfaceAreaMm2;
    EXPECT_NEAR(seenArea / (side * side), 1.0, 0.12);

    // Too far: from 70 mm nothing counts (the grid is small, so look along the wall's z).
    StudyReading far(s, "");
    RenderedView distant = test::viewFrom({19.8 - 70.0, 20, 30}, {1, 0, 0});
    depths = test::planeDepths(distant, 19.8);
    distant.depths = depths.data();
    EXPECT_EQ(far.markView(distant, ReadingPass::Forward).wallHits, 0);

    // Grazing: looking along the wall from 1 mm off it, only rays within 80 degrees of the
    // wall's normal and 60 mm count: the same sample rays counted by hand.
    StudyReading grazing(s, "");
    RenderedView along = test::viewFrom({18.8, 20, 2}, {0.05, 0, 1});
    depths = test::planeDepths(along, 19.8);
    along.depths = depths.data();
    const ViewMarker::Result g = grazing.markView(along, ReadingPass::Backward);
    const double tanV = std::tan(35.0 * kPi / 180.0);
    const glm::dvec3 right = glm::normalize(glm::cross(along.forward, along.up));
    int inner = 0, outer = 0, beyondAngle = 0;
    for (int y = 1; y < 240; y += 2)
        for (int x = 1; x < 240; x += 2) {
            const glm::dvec3 ray =
                glm::normalize(along.forward + (2.0 * (x + 0.5) / 240 - 1.0) * tanV * right +
                               (1.0 - 2.0 * (y + 0.5) / 240) * tanV * along.up);
            if (ray.x <= 0.0)
                continue;
            const double t = 1.0 / ray.x;
            const glm::dvec3 p = along.eye + t * ray;
            if (t > 60.0)
                continue;
            if (ray.x < std::cos(80.0 * kPi / 180.0)) {
                beyondAngle += p.y > 1 && p.y < 38 && p.z > 1 && p.z < 58;
                continue;
            }
            inner += p.y > 1 && p.y < 38 && p.z > 1 && p.z < 58;
            outer += p.y > -1 && p.y < 40 && p.z > -1 && p.z < 60;
        }
    EXPECT_GT(beyondAngle, 100); // the test looks at rays the angle rules out
    EXPECT_GE(g.wallHits, inner);
    EXPECT_LE(g.wallHits, outer);
    EXPECT_EQ(grazing.coverage().forward, 0.0);
    EXPECT_GT(grazing.coverage().backward, 0.0);
}

TEST(PatchGeometry, WidthsOfARectangleAndADisc) {
    std::vector<glm::dvec3> points;
    std::vector<double> weights;
    for (int a = 0; a <= 30; ++a)
        for (int b = 0; b <= 8; ++b) { // a 30 x 8 rectangle, tilted in 3D
            const glm::dvec3 u = glm::normalize(glm::dvec3(1, 1, 0)), v(0, 0, 1);
            points.push_back(double(a) * u + double(b) * v);
            weights.push_back(1.0);
        }
    PatchGeometry g = PatchGeometry::of(points, weights);
    EXPECT_NEAR(g.minWidth, 8.0, 1e-6);
    EXPECT_NEAR(g.maxWidth, std::hypot(30.0, 8.0), 1e-6);
    points.clear();
    weights.clear();
    for (int a = 0; a < 360; ++a)
        for (double r : {1.0, 3.0, 5.0}) {
            points.push_back({r * std::cos(a * kPi / 180), r * std::sin(a * kPi / 180), 2.0});
            weights.push_back(1.0);
        }
    g = PatchGeometry::of(points, weights);
    EXPECT_NEAR(g.minWidth, 10.0, 0.01);
    EXPECT_NEAR(g.maxWidth, 10.0, 0.01);
    EXPECT_NEAR(glm::length(g.centroid - glm::dvec3(0, 0, 2)), 0.0, 1e-9);
}
