// The synthetic colon's geometry before any voxel is painted: valid for many seeds.
#include "BodyModel.h"
#include "ColonAnatomy.h"

#include <gtest/gtest.h>

#include <algorithm>

using namespace wvc;

namespace {

double segmentMeanCoordinate(const ColonPath& path, int segment, int axis) {
    double sum = 0;
    int n = 0;
    for (const PathSample& s : path.samples())
        if (s.segment == segment) {
            sum += axis == 0 ? s.p.x : axis == 1 ? s.p.y : s.p.z;
            ++n;
        }
    return n ? sum / n : 0.0;
}

void expectAnatomicalOrder(const ColonAnatomy& a) {
    const auto& s = a.path.samples();
    ASSERT_GT(s.size(), 1000u);
    EXPECT_EQ(s.front().segment, kRectum);
    EXPECT_EQ(s.back().segment, kCecum);
    for (std::size_t i = 1; i < s.size(); ++i)
        ASSERT_LE(s[i - 1].segment, s[i].segment) << "segments out of order at " << i;
    // Rectum low, midline, posterior pelvis; descending left (+x), ascending right (-x),
    // transverse anterior (-y), flexures superior.
    EXPECT_LT(s.front().p.z, -120);
    EXPECT_LT(std::fabs(s.front().p.x), 15);
    EXPECT_GT(s.front().p.y, 10);
    EXPECT_GT(segmentMeanCoordinate(a.path, kDescending, 0), 60);
    EXPECT_LT(segmentMeanCoordinate(a.path, kAscending, 0), -60);
    EXPECT_LT(segmentMeanCoordinate(a.path, kTransverse, 1), -30);
    EXPECT_GT(segmentMeanCoordinate(a.path, kSplenicFlexure, 2), 40);
    EXPECT_GT(segmentMeanCoordinate(a.path, kHepaticFlexure, 2), 40);
    EXPECT_LT(s.back().p.z, -30);
    EXPECT_LT(s.back().p.x, -50);
}

void expectFolds(const ColonAnatomy& a) {
    ASSERT_GT(a.folds.size(), 15u);
    for (std::size_t f = 0; f < a.folds.size(); ++f) {
        EXPECT_GE(2 * a.folds[f].halfWidthMm, 2.0);
        EXPECT_LE(2 * a.folds[f].halfWidthMm, 4.0);
        EXPECT_GE(a.folds[f].depthFraction, 0.2);
        EXPECT_LE(a.folds[f].depthFraction, 0.4);
        if (f > 0) {
            const double gap = a.folds[f].s - a.folds[f - 1].s;
            EXPECT_GE(gap, 25.0);
            EXPECT_LE(gap, 35.0);
        }
    }
}

void expectPocketsClear(const ColonAnatomy& a) {
    ASSERT_GE(a.pockets.size(), 6u);
    for (const GasPocketSpec& g : a.pockets) {
        EXPECT_GE(g.radiusMm, 5.0);
        EXPECT_LE(g.radiusMm, 12.0);
        EXPECT_TRUE(BodyModel::insideInterior(g.center.x, g.center.y, g.radiusMm));
        for (const PathSample& s : a.path.samples())
            ASSERT_GT((s.p - g.center).norm(), s.radiusMm + a.wallMm + g.radiusMm);
    }
}

} // namespace

TEST(PhantomAnatomy, ValidForManySeeds) {
    for (std::uint32_t seed = 1; seed <= 60; ++seed) {
        SCOPED_TRACE("seed " + std::to_string(seed));
        const ColonAnatomy a = buildColonAnatomy(seed);
        EXPECT_TRUE(colonPathIsValid(a.path, a.wallMm, a.haloMm));
        expectAnatomicalOrder(a);
        expectFolds(a);
        expectPocketsClear(a);
        ASSERT_EQ(a.polyps.size(), 4u);
        ASSERT_GE(a.pools.size(), 2u);
        for (const FluidPoolSpec& p : a.pools) {
            EXPECT_GE(p.fillFraction, 0.2);
            EXPECT_LE(p.fillFraction, 0.4);
        }
        for (const PathSample& s : a.path.samples()) {
            EXPECT_GE(s.radiusMm, 12.0);
            EXPECT_LE(s.radiusMm, 25.0);
        }
    }
}

TEST(PhantomAnatomy, PathIsUniformlySampledAndSmooth) {
    const ColonAnatomy a = buildColonAnatomy(1);
    const auto& s = a.path.samples();
    for (std::size_t i = 1; i < s.size(); ++i) {
        const double step = (s[i].p - s[i - 1].p).norm();
        ASSERT_NEAR(step, 0.5, 0.01) << "at sample " << i;
        ASSERT_NEAR(s[i].tangent.norm(), 1.0, 1e-9);
        ASSERT_NEAR(s[i].normal.dot(s[i].tangent), 0.0, 1e-6);
    }
    EXPECT_GT(a.path.minCurvatureRadiusMm(), 0.85 * 12.0);
    EXPECT_GT(a.path.lengthMm(), 700.0);
}

TEST(PhantomAnatomy, PolypsSitOnTheWallBetweenFolds) {
    const ColonAnatomy a = buildColonAnatomy(5);
    const double expected[4] = {6, 8, 10, 7};
    for (std::size_t p = 0; p < a.polyps.size(); ++p) {
        const PolypSpec& polyp = a.polyps[p];
        EXPECT_EQ(polyp.diameterMm, expected[p]);
        const PathSample& c = a.path.samples()[polyp.sampleIndex];
        EXPECT_EQ(c.segment, polyp.segment);
        const double rho = (polyp.center - c.p).norm();
        EXPECT_NEAR(rho, c.radiusMm - 0.35 * polyp.diameterMm, 0.5);
        EXPECT_LT(polyp.center.y - c.p.y, 0.0) << "polyp on the dependent side";
        EXPECT_EQ(a.foldAtSample[polyp.sampleIndex], -1) << "polyp on a fold";
    }
}
