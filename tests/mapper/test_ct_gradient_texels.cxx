// The packed per-voxel central differences of the CT gradient texture: exact on a linear ramp,
// one-sided at the faces, clamped, and (the property the shader relies on) trilinear filtering
// of them equals the central difference of the trilinearly filtered CT, up to quantisation.
#include "CtGradientTexels.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

using wvc::CtGradientTexels;

namespace {

constexpr int kOffset = 32768; // the CT texture's HU offset

std::array<double, 3> unpack(std::uint32_t texel) {
    std::array<double, 3> d{};
    for (int a = 0; a < 3; ++a)
        d[a] = (double((texel >> (10 * a)) & 1023u) - CtGradientTexels::kZeroLevel) *
               CtGradientTexels::kUnitHu;
    return d;
}

size_t at(const int dims[3], int i, int j, int k) {
    return size_t(i) + size_t(dims[0]) * (size_t(j) + size_t(dims[1]) * size_t(k));
}

/// Trilinear interpolation of fn(voxel index) at p (p inside the volume).
template <class Fn> double trilinear(const int dims[3], const std::array<double, 3>& p, Fn fn) {
    int base[3];
    double f[3];
    for (int a = 0; a < 3; ++a) {
        base[a] = std::min(int(std::floor(p[a])), dims[a] - 2);
        f[a] = p[a] - base[a];
    }
    double sum = 0.0;
    for (int c = 0; c < 8; ++c) {
        double w = 1.0;
        int v[3];
        for (int a = 0; a < 3; ++a) {
            const int bit = (c >> a) & 1;
            v[a] = base[a] + bit;
            w *= bit ? f[a] : 1.0 - f[a];
        }
        sum += w * fn(v[0], v[1], v[2]);
    }
    return sum;
}

} // namespace

TEST(CtGradientTexels, LinearRampGivesExactDifferencesAndOneSidedFaces) {
    const int dims[3] = {6, 5, 4};
    std::vector<unsigned short> ct(size_t(dims[0]) * dims[1] * dims[2]);
    for (int k = 0; k < dims[2]; ++k)
        for (int j = 0; j < dims[1]; ++j)
            for (int i = 0; i < dims[0]; ++i)
                ct[at(dims, i, j, k)] =
                    static_cast<unsigned short>(kOffset + 8 * i + 20 * j - 40 * k);
    const std::vector<std::uint32_t> packed = CtGradientTexels::compute(ct, dims);
    ASSERT_EQ(packed.size(), ct.size());
    const auto inner = unpack(packed[at(dims, 2, 2, 2)]);
    EXPECT_DOUBLE_EQ(inner[0], 16.0);
    EXPECT_DOUBLE_EQ(inner[1], 40.0);
    EXPECT_DOUBLE_EQ(inner[2], -80.0);
    const auto corner = unpack(packed[at(dims, 0, 0, 0)]);
    EXPECT_DOUBLE_EQ(corner[0], 8.0);
    EXPECT_DOUBLE_EQ(corner[1], 20.0);
    EXPECT_DOUBLE_EQ(corner[2], -40.0);
    const auto far = unpack(packed[at(dims, 5, 4, 3)]);
    EXPECT_DOUBLE_EQ(far[0], 8.0);
    EXPECT_DOUBLE_EQ(far[2], -40.0);
    EXPECT_EQ(packed[at(dims, 1, 1, 1)] >> 30, 3u); // alpha bits set
}

TEST(CtGradientTexels, LargeDifferencesAreClamped) {
    const int dims[3] = {3, 2, 2};
    std::vector<unsigned short> ct(12, kOffset - 1000);
    for (int k = 0; k < 2; ++k)
        for (int j = 0; j < 2; ++j)
            ct[at(dims, 2, j, k)] = kOffset + 3000; // air to dense bone: 4000 HU across
    const auto d = unpack(CtGradientTexels::compute(ct, dims)[at(dims, 1, 0, 0)]);
    EXPECT_DOUBLE_EQ(d[0], CtGradientTexels::kMaxLevel * CtGradientTexels::kUnitHu);
    EXPECT_DOUBLE_EQ(d[1], 0.0);
}

TEST(CtGradientTexels, FilteredDifferencesEqualCentralDifferencesOfTheFilteredCt) {
    const int dims[3] = {9, 8, 7};
    std::mt19937 random(7);
    std::uniform_int_distribution<int> hu(-1000, 200);
    std::vector<unsigned short> ct(size_t(dims[0]) * dims[1] * dims[2]);
    for (auto& v : ct)
        v = static_cast<unsigned short>(kOffset + hu(random));
    const std::vector<std::uint32_t> packed = CtGradientTexels::compute(ct, dims);
    auto huAt = [&](int i, int j, int k) { return double(ct[at(dims, i, j, k)]) - kOffset; };
    for (int n = 0; n < 200; ++n) {
        std::array<double, 3> p{};
        for (int a = 0; a < 3; ++a) // at least one voxel from the faces: no clamping involved
            p[a] = std::uniform_real_distribution<double>(1.0, dims[a] - 2.0)(random);
        for (int a = 0; a < 3; ++a) {
            auto plus = p, minus = p;
            plus[a] += 1.0;
            minus[a] -= 1.0;
            const double central = trilinear(dims, plus, huAt) - trilinear(dims, minus, huAt);
            const double filtered = trilinear(
                dims, p, [&](int i, int j, int k) { return unpack(packed[at(dims, i, j, k)])[a]; });
            EXPECT_NEAR(filtered, central, 0.5 * CtGradientTexels::kUnitHu + 1e-9)
                << "axis " << a << " at " << p[0] << "," << p[1] << "," << p[2];
        }
    }
}
