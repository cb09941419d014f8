/// @file test_distance_field_update.cxx
/// @brief DistanceFieldUpdate against a whole transform of the edited mask: small edits,
/// a region wider than the colon (the boxes grow), a region taken out, edits at the volume's
/// faces, an edit too large for a local update, and no edit at all.

#include "wvc/study/DistanceFieldUpdate.h"

#include "wvc/core/Error.h"

#include <gtest/gtest.h>

#include <vtkImageData.h>
#include <vtkSmartPointer.h>

#include <algorithm>
#include <cmath>
#include <random>

namespace {

constexpr int kNx = 90, kNy = 80, kNz = 70;

vtkSmartPointer<vtkImageData> emptyMask() {
    auto mask = vtkSmartPointer<vtkImageData>::New();
    mask->SetDimensions(kNx, kNy, kNz);
    mask->SetSpacing(0.7, 0.7, 1.25); // anisotropic, as CT is
    mask->SetOrigin(-12.0, 4.0, 30.0);
    mask->AllocateScalars(VTK_UNSIGNED_CHAR, 1);
    std::fill_n(static_cast<unsigned char*>(mask->GetScalarPointer()), size_t(kNx) * kNy * kNz, 0);
    return mask;
}

vtkSmartPointer<vtkImageData> copyOf(vtkImageData* mask) {
    auto copy = vtkSmartPointer<vtkImageData>::New();
    copy->DeepCopy(mask);
    return copy;
}

/// Sets every voxel within `radius` mm of the segment a-b (mm from voxel 0) to `value`.
void paintCapsule(vtkImageData* mask, std::array<double, 3> a, std::array<double, 3> b,
                  double radius, unsigned char value) {
    const double* s = mask->GetSpacing();
    auto* v = static_cast<unsigned char*>(mask->GetScalarPointer());
    for (int k = 0; k < kNz; ++k)
        for (int j = 0; j < kNy; ++j)
            for (int i = 0; i < kNx; ++i) {
                const double p[3] = {i * s[0], j * s[1], k * s[2]};
                double ab2 = 0, t = 0;
                for (int c = 0; c < 3; ++c) {
                    ab2 += (b[c] - a[c]) * (b[c] - a[c]);
                    t += (p[c] - a[c]) * (b[c] - a[c]);
                }
                t = ab2 > 0 ? std::clamp(t / ab2, 0.0, 1.0) : 0.0;
                double d2 = 0;
                for (int c = 0; c < 3; ++c) {
                    const double q = a[c] + t * (b[c] - a[c]) - p[c];
                    d2 += q * q;
                }
                if (d2 <= radius * radius)
                    v[size_t(i) + size_t(kNx) * (size_t(j) + size_t(kNy) * k)] = value;
            }
}

/// A colon-like mask: a bent tube of 5 to 7 mm radius with a few haustral bumps.
vtkSmartPointer<vtkImageData> tubeMask() {
    auto mask = emptyMask();
    paintCapsule(mask, {8, 8, 10}, {50, 14, 20}, 6.0, 1);
    paintCapsule(mask, {50, 14, 20}, {52, 45, 40}, 7.0, 1);
    paintCapsule(mask, {52, 45, 40}, {12, 48, 70}, 5.0, 1);
    std::mt19937 random(7);
    std::uniform_real_distribution<double> along(0.0, 1.0);
    for (int n = 0; n < 6; ++n) {
        const double t = along(random);
        const std::array<double, 3> c{8 + 42 * t, 8 + 6 * t, 10 + 10 * t};
        paintCapsule(mask, c, c, 7.5, 1);
    }
    return mask;
}

/// Checks an update of `before`'s fields to `after` against a whole transform of `after`.
wvc::DistanceFieldUpdate::Outcome checkUpdate(vtkImageData* before, vtkImageData* after) {
    wvc::DistanceField::Fields fields = wvc::DistanceField::computeBoth(before);
    const vtkSmartPointer<vtkImageData> oldBytes = fields.voxels;
    const auto outcome = wvc::DistanceFieldUpdate::apply(before, after, fields);
    const wvc::DistanceField::Fields truth = wvc::DistanceField::computeBoth(after);
    const auto* got = static_cast<const unsigned char*>(fields.voxels->GetScalarPointer());
    const auto* want = static_cast<const unsigned char*>(truth.voxels->GetScalarPointer());
    size_t byteMismatches = 0, mmMismatches = 0;
    for (size_t v = 0; v < truth.mm.size(); ++v) {
        byteMismatches += got[v] != want[v];
        mmMismatches += std::abs(fields.mm[v] - truth.mm[v]) > 1e-5f;
    }
    EXPECT_EQ(byteMismatches, 0u);
    EXPECT_EQ(mmMismatches, 0u);
    if (outcome.changed) {
        EXPECT_NE(fields.voxels.Get(), oldBytes.Get()) << "the byte image on show must not change";
    }
    return outcome;
}

} // namespace

using wvc::DistanceFieldUpdate;

TEST(DistanceFieldUpdate, NoEditChangesNothing) {
    auto mask = tubeMask();
    auto same = copyOf(mask);
    const auto outcome = checkUpdate(mask, same);
    EXPECT_FALSE(outcome.changed);
    EXPECT_EQ(outcome.boxFraction, 0.0);
}

TEST(DistanceFieldUpdate, SmallAddedPocketIsLocalAndExact) {
    auto before = tubeMask();
    auto after = copyOf(before);
    paintCapsule(after, {30, 4, 8}, {34, 4, 8}, 3.0, 1); // a pocket beside the tube
    const auto outcome = checkUpdate(before, after);
    EXPECT_TRUE(outcome.changed);
    EXPECT_TRUE(outcome.local);
    EXPECT_LT(outcome.boxFraction, 0.6);
}

TEST(DistanceFieldUpdate, RegionWiderThanTheColonGrowsTheBoxes) {
    auto before = tubeMask();
    auto after = copyOf(before);
    paintCapsule(after, {20, 40, 50}, {22, 40, 50}, 11.0, 1); // deeper than any tube voxel
    const auto outcome = checkUpdate(before, after);
    EXPECT_TRUE(outcome.changed);
    EXPECT_TRUE(outcome.local);
    EXPECT_GE(outcome.rounds, 2);
}

TEST(DistanceFieldUpdate, TakenOutRegionAndFacesAreExact) {
    auto before = tubeMask();
    paintCapsule(before, {0, 0, 0}, {10, 0, 0}, 4.0, 1); // runs into the volume's corner
    auto after = copyOf(before);
    paintCapsule(after, {50, 14, 20}, {52, 30, 30}, 7.5, 0); // cuts the tube
    paintCapsule(after, {0, 0, 0}, {4, 0, 0}, 4.5, 0);
    const auto outcome = checkUpdate(before, after);
    EXPECT_TRUE(outcome.changed);
}

TEST(DistanceFieldUpdate, EditOverMostOfTheVolumeTransformsItWhole) {
    auto before = tubeMask();
    auto after = copyOf(before);
    paintCapsule(after, {2, 2, 2}, {60, 52, 85}, 3.0, 1); // corner to corner
    const auto outcome = checkUpdate(before, after);
    EXPECT_TRUE(outcome.changed);
    EXPECT_FALSE(outcome.local);
    EXPECT_EQ(outcome.boxFraction, 1.0);
}

TEST(DistanceFieldUpdate, LumenValuesOtherThanOneAreLumen) {
    auto before = tubeMask();
    auto after = copyOf(before);
    auto* v = static_cast<unsigned char*>(after->GetScalarPointer());
    std::replace(v, v + size_t(kNx) * kNy * kNz, (unsigned char)1, (unsigned char)255);
    const auto outcome = checkUpdate(before, after);
    EXPECT_FALSE(outcome.changed);
}

TEST(DistanceFieldUpdate, MismatchedGridsAreRefused) {
    auto before = tubeMask();
    auto other = vtkSmartPointer<vtkImageData>::New();
    other->SetDimensions(10, 10, 10);
    other->AllocateScalars(VTK_UNSIGNED_CHAR, 1);
    wvc::DistanceField::Fields fields = wvc::DistanceField::computeBoth(before);
    EXPECT_THROW(DistanceFieldUpdate::apply(before, other, fields), wvc::InputError);
}
