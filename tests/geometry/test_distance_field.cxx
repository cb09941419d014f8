/// @file test_distance_field.cxx
/// @brief DistanceField against a brute-force reference, thread independence, the 255 cap.

#include "wvc/study/DistanceField.h"

#include <gtest/gtest.h>

#include <vtkImageData.h>
#include <vtkPointData.h>
#include <vtkSmartPointer.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <random>

namespace {

vtkSmartPointer<vtkImageData> makeMask(int nx, int ny, int nz, double sx, double sy, double sz) {
    auto mask = vtkSmartPointer<vtkImageData>::New();
    mask->SetDimensions(nx, ny, nz);
    mask->SetSpacing(sx, sy, sz);
    mask->SetOrigin(-3.0, 2.0, 10.0);
    mask->AllocateScalars(VTK_UNSIGNED_CHAR, 1);
    std::fill_n(static_cast<unsigned char*>(mask->GetScalarPointer()), size_t(nx) * ny * nz, 0);
    return mask;
}

unsigned char* voxels(vtkImageData* image) {
    return static_cast<unsigned char*>(image->GetScalarPointer());
}

/// Reference: for each lumen voxel, the minimum over every background voxel and every voxel
/// outside the volume (the nearest of which lies straight across one face) of the squared
/// distance, evaluated with the same float arithmetic and rounding as DistanceField.
std::vector<float> bruteForceSquared(vtkImageData* mask) {
    int d[3];
    mask->GetDimensions(d);
    const double* s = mask->GetSpacing();
    const double smin = std::min({s[0], s[1], s[2]});
    float w[3];
    for (int a = 0; a < 3; ++a)
        w[a] = float((s[a] / smin) * (s[a] / smin));
    const unsigned char* m = voxels(mask);
    auto at = [&](int i, int j, int k) {
        return size_t(i) + size_t(d[0]) * (j + size_t(d[1]) * k);
    };
    auto sq = [&](int dx, int dy, int dz) {
        return (float(dx * dx) * w[0] + float(dy * dy) * w[1]) + float(dz * dz) * w[2];
    };
    std::vector<float> out(size_t(d[0]) * d[1] * d[2], 0.f);
    for (int k = 0; k < d[2]; ++k)
        for (int j = 0; j < d[1]; ++j)
            for (int i = 0; i < d[0]; ++i) {
                if (!m[at(i, j, k)])
                    continue;
                float best = std::min({sq(i + 1, 0, 0), sq(d[0] - i, 0, 0), sq(0, j + 1, 0),
                                       sq(0, d[1] - j, 0), sq(0, 0, k + 1), sq(0, 0, d[2] - k)});
                for (int c = 0; c < d[2]; ++c)
                    for (int b = 0; b < d[1]; ++b)
                        for (int a = 0; a < d[0]; ++a)
                            if (!m[at(a, b, c)])
                                best = std::min(best, sq(i - a, j - b, k - c));
                out[at(i, j, k)] = best;
            }
    return out;
}

void expectEqualToReference(vtkImageData* mask, int threads) {
    const std::vector<float> reference = bruteForceSquared(mask);
    auto bytes = wvc::DistanceField::compute(mask, {}, threads);
    const std::vector<float> mm = wvc::DistanceField::computeMm(mask, {}, threads);
    const double* s = mask->GetSpacing();
    const float smin = float(std::min({s[0], s[1], s[2]}));
    ASSERT_EQ(bytes->GetScalarType(), VTK_UNSIGNED_CHAR);
    int dims[3];
    bytes->GetDimensions(dims);
    int mdims[3];
    mask->GetDimensions(mdims);
    ASSERT_TRUE(std::equal(dims, dims + 3, mdims));
    const unsigned char* got = voxels(bytes);
    size_t mismatches = 0;
    for (size_t v = 0; v < reference.size(); ++v) {
        mismatches += got[v] != wvc::DistanceField::toByte(reference[v]);
        EXPECT_NEAR(mm[v], std::sqrt(reference[v]) * smin, 1e-4f * (1.f + mm[v])) << v;
    }
    EXPECT_EQ(mismatches, 0u);
}

vtkSmartPointer<vtkImageData> randomMask(int nx, int ny, int nz, double sx, double sy, double sz,
                                         double fill, unsigned seed) {
    auto mask = makeMask(nx, ny, nz, sx, sy, sz);
    std::mt19937 rng(seed);
    std::bernoulli_distribution lumen(fill);
    unsigned char* m = voxels(mask);
    for (size_t v = 0; v < size_t(nx) * ny * nz; ++v)
        m[v] = lumen(rng) ? 1 : 0;
    return mask;
}

/// A curved thick tube plus a ball: shapes with long distances and all directions.
vtkSmartPointer<vtkImageData> shapedMask(int nx, int ny, int nz, double sx, double sy, double sz) {
    auto mask = makeMask(nx, ny, nz, sx, sy, sz);
    unsigned char* m = voxels(mask);
    for (int k = 0; k < nz; ++k)
        for (int j = 0; j < ny; ++j)
            for (int i = 0; i < nx; ++i) {
                const double x = i * sx, y = j * sy, z = k * sz;
                const double cx = 0.5 * nx * sx + 3.0 * std::sin(z * 0.4);
                const double tube = std::hypot(x - cx, y - 0.4 * ny * sy);
                const double ball = std::sqrt((x - 3) * (x - 3) + (y - 9) * (y - 9) +
                                              (z - 0.5 * nz * sz) * (z - 0.5 * nz * sz));
                m[size_t(i) + size_t(nx) * (j + size_t(ny) * k)] = tube < 4.5 || ball < 5.0;
            }
    return mask;
}

TEST(DistanceField, RandomAnisotropicEqualsBruteForce) {
    for (unsigned seed = 1; seed <= 3; ++seed)
        expectEqualToReference(randomMask(20, 17, 13, 0.7, 0.7, 1.0, 0.85, seed), 2);
}

TEST(DistanceField, RandomIsotropicEqualsBruteForce) {
    expectEqualToReference(randomMask(19, 16, 14, 1.0, 1.0, 1.0, 0.9, 7), 3);
    expectEqualToReference(randomMask(11, 13, 17, 0.5, 0.5, 0.5, 0.6, 8), 1);
}

TEST(DistanceField, ShapedMasksEqualBruteForce) {
    expectEqualToReference(shapedMask(20, 17, 13, 0.7, 0.7, 1.0), 2);
    expectEqualToReference(shapedMask(18, 18, 18, 1.0, 1.0, 1.0), 2);
    expectEqualToReference(shapedMask(16, 21, 12, 0.6, 0.9, 1.3), 4);
}

TEST(DistanceField, FullMaskCountsOutsideAsBackground) {
    auto mask = makeMask(9, 7, 5, 1.0, 1.0, 1.0);
    std::fill_n(voxels(mask), 9 * 7 * 5, 1);
    auto bytes = wvc::DistanceField::compute(mask);
    const unsigned char* d = voxels(bytes);
    EXPECT_EQ(d[0], 1);                   // corner: one step to the outside
    EXPECT_EQ(d[4 + 9 * (3 + 7 * 2)], 3); // centre (4,3,2): 3 steps to the z faces
    expectEqualToReference(mask, 2);
}

TEST(DistanceField, ThreadCountDoesNotChangeTheResult) {
    auto mask = shapedMask(40, 33, 29, 0.7, 0.7, 1.0);
    const std::vector<float> one = wvc::DistanceField::computeMm(mask, {}, 1);
    for (int threads : {2, 3, 8}) {
        const std::vector<float> many = wvc::DistanceField::computeMm(mask, {}, threads);
        EXPECT_TRUE(one == many) << threads << " threads";
    }
    auto a = wvc::DistanceField::compute(mask, {}, 1);
    auto b = wvc::DistanceField::compute(mask, {}, 0);
    EXPECT_TRUE(std::equal(voxels(a), voxels(a) + 40 * 33 * 29, voxels(b)));
}

TEST(DistanceField, CapsAt255) {
    // 10 mm voxels in x, y and 0.1 mm in z: deep voxels are > 255 small spacings away.
    auto mask = makeMask(8, 8, 700, 10.0, 10.0, 0.1);
    unsigned char* m = voxels(mask);
    std::fill_n(m, 8 * 8 * 700, 0);
    for (int k = 20; k < 680; ++k)
        for (int j = 1; j < 7; ++j)
            for (int i = 1; i < 7; ++i)
                m[i + 8 * (j + 8 * k)] = 1;
    auto bytes = wvc::DistanceField::compute(mask);
    const std::vector<float> mm = wvc::DistanceField::computeMm(mask);
    const unsigned char* d = voxels(bytes);
    const size_t centre = 3 + 8 * (3 + 8 * 350);
    EXPECT_NEAR(mm[centre], 30.0f, 1e-3f);       // 3 voxels of 10 mm to the side walls
    EXPECT_EQ(d[centre], 255);                   // 300 small spacings, capped
    const size_t nearEnd = 3 + 8 * (3 + 8 * 25); // 0.6 mm from the z wall: 6 spacings
    EXPECT_EQ(d[nearEnd], 6);
    EXPECT_EQ(d[0], 0);
    EXPECT_EQ(wvc::DistanceField::toByte(1e9f), 255);
}

TEST(DistanceField, ComputeBothMatchesTheSeparateCalls) {
    auto mask = shapedMask(24, 20, 16, 0.7, 0.7, 1.0);
    const auto both = wvc::DistanceField::computeBoth(mask);
    auto bytes = wvc::DistanceField::compute(mask);
    EXPECT_TRUE(both.mm == wvc::DistanceField::computeMm(mask));
    EXPECT_TRUE(std::equal(voxels(bytes), voxels(bytes) + 24 * 20 * 16, voxels(both.voxels)));
}

TEST(DistanceField, RejectsBadInputAndHonoursCancel) {
    EXPECT_THROW(wvc::DistanceField::compute(nullptr), wvc::InputError);
    auto empty = vtkSmartPointer<vtkImageData>::New();
    EXPECT_THROW(wvc::DistanceField::compute(empty), wvc::InputError);
    auto mask = shapedMask(20, 20, 20, 1.0, 1.0, 1.0);
    std::atomic<bool> cancel{true};
    wvc::Progress progress;
    progress.cancel = &cancel;
    EXPECT_THROW(wvc::DistanceField::compute(mask, progress), wvc::CancelledError);
}

} // namespace
