/// @file test_lumen_segmenter.cxx
/// @brief LumenSegmenter and SurfaceExtractor on small synthetic CT volumes.

#include "SyntheticCt.h"

#include "wvc/core/Error.h"
#include "wvc/study/LumenSegmenter.h"
#include "wvc/study/SurfaceExtractor.h"

#include <gtest/gtest.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>

#include <atomic>
#include <cmath>

using wvc::test::maskAt;
using wvc::test::SyntheticCt;

namespace {

const std::array<double, 9> kAxial = {1, 0, 0, 0, 1, 0, 0, 0, 1};
/// 2 mm voxels: the tube holds about 20 mL of gas, a colon-sized amount for the rules.
constexpr double kSpacing = 2.0;

/// Colon stand-in: a straight tube along k, radius 6 voxels, centre (24, 32), k in [k0, k1].
bool inTube(int i, int j, int k, int k0 = 4, int k1 = 43) {
    const double di = i - 24.0, dj = j - 32.0;
    return k >= k0 && k <= k1 && di * di + dj * dj <= 36.0;
}
/// Small-bowel stand-in: a gas ball of radius 3.5 voxels.
bool inPocket(int i, int j, int k) {
    const double di = i - 47.0, dj = j - 32.0, dk = k - 24.0;
    return di * di + dj * dj + dk * dk <= 12.25;
}
/// Tagged fluid: the dependent (+j) part of the tube over k 10..30.
bool inFluid(int i, int j, int k) {
    return inTube(i, j, k) && j >= 35 && k >= 10 && k <= 30;
}

struct Overlap {
    long long truth = 0, found = 0, both = 0;
    double dice() const { return 2.0 * both / double(truth + found); }
};

Overlap overlap(vtkImageData* mask, const SyntheticCt& ct,
                const std::function<bool(int, int, int)>& truth) {
    Overlap o;
    for (int k = 0; k < ct.nz; ++k)
        for (int j = 0; j < ct.ny; ++j)
            for (int i = 0; i < ct.nx; ++i) {
                const bool t = truth(i, j, k), f = maskAt(mask, i, j, k) != 0;
                o.truth += t;
                o.found += f;
                o.both += t && f;
            }
    return o;
}

SyntheticCt colonWithPocketAndFluid() {
    SyntheticCt ct(64, 64, 48, kSpacing);
    ct.paint([](int i, int j, int k) { return inTube(i, j, k); }, -1000);
    ct.paint(inPocket, -1000);
    ct.paint(inFluid, 500);
    ct.blur();
    return ct;
}

} // namespace

TEST(LumenSegmenter, KeepsTheColonDropsOutsideAirAndASmallPocket) {
    SyntheticCt ct = colonWithPocketAndFluid();
    const auto result = wvc::LumenSegmenter::segment(ct.image(), kAxial);
    vtkImageData* lumen = result.lumen;
    ASSERT_EQ(lumen->GetScalarType(), VTK_UNSIGNED_CHAR);
    int dims[3];
    lumen->GetDimensions(dims);
    EXPECT_EQ(dims[0], 64);
    EXPECT_EQ(dims[2], 48);
    EXPECT_EQ(result.stats.componentsKept, 1);
    EXPECT_EQ(maskAt(lumen, 0, 0, 0), 0) << "air outside the body";
    EXPECT_EQ(maskAt(lumen, 63, 63, 47), 0) << "air outside the body";
    EXPECT_EQ(maskAt(lumen, 47, 32, 24), 0) << "small-bowel pocket";
    EXPECT_EQ(maskAt(lumen, 24, 28, 20), 1) << "colon gas";
    const Overlap o = overlap(lumen, ct, [](int i, int j, int k) { return inTube(i, j, k); });
    EXPECT_GE(o.dice(), 0.93) << "found " << o.found << " truth " << o.truth;
    EXPECT_EQ(result.stats.lumenVoxels, o.found);
}

TEST(LumenSegmenter, CleansTaggedFluidAndTheAirFluidRim) {
    SyntheticCt ct = colonWithPocketAndFluid();
    const auto result = wvc::LumenSegmenter::segment(ct.image(), kAxial);
    EXPECT_GT(result.stats.fluidVoxelsCleansed, 0);
    EXPECT_GT(result.stats.rimVoxels, 0);
    const Overlap fluid = overlap(result.lumen, ct, inFluid);
    EXPECT_GE(double(fluid.both) / fluid.truth, 0.97) << "fluid voxels joined to the lumen";
    // The air-fluid boundary rows (intermediate HU after the blur) are lumen, not a wall.
    for (int k = 12; k <= 28; k += 4)
        for (int i = 20; i <= 28; ++i)
            for (int j = 34; j <= 35; ++j) {
                ASSERT_GT(ct.at(i, j, k), -700);
                ASSERT_LT(ct.at(i, j, k), 200);
                EXPECT_EQ(maskAt(result.lumen, i, j, k), 1) << i << "," << j << "," << k;
            }
}

TEST(LumenSegmenter, ColonReachingTheFirstAndLastSliceIsNotOutsideAir) {
    SyntheticCt ct(64, 64, 48, kSpacing);
    ct.paint([](int i, int j, int k) { return inTube(i, j, k, 0, 47); }, -1000);
    ct.blur();
    const auto result = wvc::LumenSegmenter::segment(ct.image(), kAxial);
    EXPECT_EQ(maskAt(result.lumen, 24, 32, 0), 1);
    EXPECT_EQ(maskAt(result.lumen, 24, 32, 47), 1);
}

TEST(LumenSegmenter, DropsLungDensityRegions) {
    SyntheticCt ct(64, 64, 48, kSpacing);
    ct.paint([](int i, int j, int k) { return inTube(i, j, k, 4, 30); }, -1000);
    // A lung base: lung-density block at the top, away from the tube, bigger than the colon.
    ct.paint(
        [](int i, int j, int k) { return k >= 30 && i >= 36 && i <= 54 && j >= 20 && j <= 44; },
        -850);
    ct.blur();
    const auto result = wvc::LumenSegmenter::segment(ct.image(), kAxial);
    EXPECT_EQ(result.stats.lungComponents, 1);
    EXPECT_EQ(maskAt(result.lumen, 44, 32, 40), 0) << "lung";
    EXPECT_EQ(maskAt(result.lumen, 24, 32, 20), 1) << "colon";
}

TEST(LumenSegmenter, NoGasMeansNoColon) {
    SyntheticCt ct(48, 48, 24, 1.5);
    ct.paint(
        [](int i, int j, int k) {
            return (i - 10) * (i - 10) + (j - 24) * (j - 24) + (k - 12) * (k - 12) <= 4;
        },
        -1000); // a 0.1 mL bubble is not a colon
    try {
        wvc::LumenSegmenter::segment(ct.image(), kAxial);
        FAIL() << "expected NoColonError";
    } catch (const wvc::NoColonError& e) {
        EXPECT_NE(std::string(e.what()).find("no colon found"), std::string::npos) << e.what();
        EXPECT_EQ(e.exitCode(), 3);
    }
}

TEST(LumenSegmenter, HonoursCancellation) {
    SyntheticCt ct = colonWithPocketAndFluid();
    std::atomic<bool> cancel{true};
    wvc::Progress progress;
    progress.cancel = &cancel;
    EXPECT_THROW(wvc::LumenSegmenter::segment(ct.image(), kAxial, progress), wvc::CancelledError);
}

TEST(SurfaceExtractor, ClosedMeshAroundTheLumenInWorldCoordinates) {
    SyntheticCt ct = colonWithPocketAndFluid();
    const auto result = wvc::LumenSegmenter::segment(ct.image(), kAxial);
    wvc::SurfaceExtractor::Options options;
    options.maxTriangles = 3000;
    vtkSmartPointer<vtkPolyData> mesh = wvc::SurfaceExtractor::extract(result.lumen, options);
    ASSERT_GT(mesh->GetNumberOfPolys(), 100);
    EXPECT_LE(mesh->GetNumberOfPolys(), 3000);
    ASSERT_NE(mesh->GetPointData()->GetNormals(), nullptr);
    double b[6];
    mesh->GetBounds(b);
    // Tube: centre (24, 32) voxels, radius 6 voxels, origin (-32, -32, 0) voxels.
    const double h = kSpacing;
    EXPECT_NEAR(0.5 * (b[0] + b[1]), (24 - 32) * h, h);
    EXPECT_NEAR(0.5 * (b[2] + b[3]), (32 - 32) * h, h);
    EXPECT_NEAR(b[1] - b[0], 2 * 6 * h, 2 * h);
    EXPECT_NEAR(b[5] - b[4], (43 - 4) * h, 2 * h);
}

TEST(SurfaceExtractor, EmptyMaskGivesEmptyMesh) {
    auto mask = vtkSmartPointer<vtkImageData>::New();
    mask->SetDimensions(8, 8, 8);
    mask->AllocateScalars(VTK_UNSIGNED_CHAR, 1);
    std::fill_n(static_cast<unsigned char*>(mask->GetScalarPointer()), 512, 0);
    EXPECT_EQ(wvc::SurfaceExtractor::extract(mask)->GetNumberOfPolys(), 0);
}
