/// @file test_wall_smoothing.cxx
/// @brief WallSmoothing on small synthetic volumes: Off changes nothing, the presets reduce
/// noise in flat tissue, an air-to-tissue edge stays where it was, lumen voxels far from the
/// wall end transparent, slice steps on an oblique wall shrink, and the names round-trip.

#include "wvc/rendering/WallSmoothing.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

using namespace wvc;

namespace {

constexpr std::array<int, 3> kDims{48, 40, 36};
constexpr std::array<double, 3> kSpacing{0.8, 0.8, 1.0}; ///< fine enough for no cap

size_t at(int i, int j, int k) {
    return (size_t(k) * kDims[1] + j) * kDims[0] + i;
}

std::vector<std::int16_t> noisyVolume(double meanHu, double sigmaHu, unsigned seed) {
    std::mt19937 rng(seed);
    std::normal_distribution<double> noise(0.0, sigmaHu);
    std::vector<std::int16_t> v(size_t(kDims[0]) * kDims[1] * kDims[2]);
    for (auto& x : v)
        x = std::int16_t(std::lround(meanHu + noise(rng)));
    return v;
}

double deviation(const std::vector<std::int16_t>& v) {
    double sum = 0, sq = 0;
    for (auto x : v) {
        sum += x;
        sq += double(x) * x;
    }
    const double n = double(v.size());
    return std::sqrt(sq / n - (sum / n) * (sum / n));
}

/// Air (-1000) for i below `edge`, soft tissue (40) from it on.
std::vector<std::int16_t> stepVolume(int edge) {
    std::vector<std::int16_t> v(size_t(kDims[0]) * kDims[1] * kDims[2]);
    for (int k = 0; k < kDims[2]; ++k)
        for (int j = 0; j < kDims[1]; ++j)
            for (int i = 0; i < kDims[0]; ++i)
                v[at(i, j, k)] = i < edge ? -1000 : 40;
    return v;
}

/// Where the row (j, k) crosses -480 HU, by linear interpolation along i.
double crossing(const std::vector<std::int16_t>& v, int j, int k) {
    for (int i = 0; i + 1 < kDims[0]; ++i) {
        const double a = v[at(i, j, k)], b = v[at(i + 1, j, k)];
        if (a < -480 && b >= -480)
            return i + (-480 - a) / (b - a);
    }
    return -1;
}

} // namespace

TEST(WallSmoothing, OffLeavesTheVolumeUntouched) {
    auto v = noisyVolume(40, 60, 1);
    const auto before = v;
    WallSmoothing::apply(v.data(), kDims, kSpacing, WallSmoothingPreset::Off);
    EXPECT_EQ(v, before);
}

TEST(WallSmoothing, PresetsReduceNoiseInFlatTissueMoreTheStrongerTheyAre) {
    double last = 60.0;
    for (auto preset :
         {WallSmoothingPreset::Low, WallSmoothingPreset::Standard, WallSmoothingPreset::High}) {
        auto v = noisyVolume(40, 60, 2);
        WallSmoothing::apply(v.data(), kDims, kSpacing, preset);
        const double sd = deviation(v);
        EXPECT_LT(sd, last) << wallSmoothingPresetName(preset);
        last = sd;
    }
    EXPECT_LT(last, 20.0); // high: at most a third of the noise is left
}

TEST(WallSmoothing, KeepsTheAirToTissueEdgeInPlace) {
    for (auto preset :
         {WallSmoothingPreset::Low, WallSmoothingPreset::Standard, WallSmoothingPreset::High}) {
        auto v = stepVolume(20);
        const double before = crossing(v, 20, 18);
        WallSmoothing::apply(v.data(), kDims, kSpacing, preset);
        EXPECT_NEAR(crossing(v, 20, 18), before, 0.1) << wallSmoothingPresetName(preset);
        EXPECT_LE(v[at(10, 20, 18)], -990); // deep air stays air
        EXPECT_GE(v[at(30, 20, 18)], 30);   // deep tissue stays tissue
    }
}

TEST(WallSmoothing, LumenVoxelsFarFromTheWallEndTransparent) {
    auto v = stepVolume(20);
    std::vector<std::uint8_t> distance(v.size());
    for (int k = 0; k < kDims[2]; ++k)
        for (int j = 0; j < kDims[1]; ++j)
            for (int i = 0; i < kDims[0]; ++i)
                distance[at(i, j, k)] = std::uint8_t(i < 20 ? 20 - i : 0);
    v[at(15, 10, 10)] = 500; // something bright in the lumen, five voxels from the wall
    for (int k = 0; k < kDims[2]; ++k)
        for (int j = 0; j < kDims[1]; ++j)
            v[at(19, j, k)] = -200; // the partial-volume layer next to the wall
    WallSmoothing::apply(v.data(), kDims, kSpacing, WallSmoothingPreset::Standard, distance.data());
    for (size_t n = 0; n < v.size(); ++n) {
        if (distance[n] >= WallSmoothing::kClampedDistance) {
            ASSERT_LE(v[n], WallSmoothing::kLumenCeilingHu) << "voxel " << n;
        }
    }
    EXPECT_GT(v[at(19, 10, 10)], -600); // next to the wall nothing is clamped
}

TEST(WallSmoothing, SlicesStepsOnAnObliqueWallShrink) {
    // An oblique wall sampled by thick slices: the edge jumps by 3 voxels from one slice to the
    // next. Along z the smoothing mixes neighbouring slices, so the jumps between slices shrink.
    std::vector<std::int16_t> v(size_t(kDims[0]) * kDims[1] * kDims[2]);
    for (int k = 0; k < kDims[2]; ++k)
        for (int j = 0; j < kDims[1]; ++j)
            for (int i = 0; i < kDims[0]; ++i)
                v[at(i, j, k)] = i < 10 + (k / 4) ? -1000 : 40; // a step every 4 slices...
    auto steps = [&](const std::vector<std::int16_t>& x) {
        double worst = 0;
        for (int k = 1; k + 1 < kDims[2]; ++k)
            worst = std::max(worst, std::abs(crossing(x, 20, k) - crossing(x, 20, k - 1)));
        return worst;
    };
    const double before = steps(v);
    WallSmoothing::apply(v.data(), kDims, kSpacing, WallSmoothingPreset::Standard);
    EXPECT_LT(steps(v), before);
}

TEST(WallSmoothing, SigmaFollowsTheGridUpToACapInMillimetres) {
    const WallSmoothingKernel k = wallSmoothingKernel(WallSmoothingPreset::Standard);
    EXPECT_DOUBLE_EQ(k.sigmaAlong(0.7, false), k.sigmaVoxels);      // fine voxels: in voxels
    EXPECT_DOUBLE_EQ(k.sigmaAlong(2.0, true), k.sigmaVoxels);       // 2 mm slices too
    EXPECT_DOUBLE_EQ(k.sigmaAlong(2.8, false), k.maxSigmaMm / 2.8); // coarse: capped
    EXPECT_DOUBLE_EQ(k.sigmaAlong(5.0, true), k.maxSigmaZMm / 5.0);
}

TEST(WallSmoothing, RayStepGrowsAsMuchAsTheFilteredEdgeWidens) {
    // The edge of a wall whose own point spread is about one voxel, filtered with sigma voxels,
    // is sqrt(1 + sigma^2) voxels wide; the step grows by as much, taken along the finest axis.
    EXPECT_DOUBLE_EQ(wallSmoothingKernel(WallSmoothingPreset::Off).stepScale({0.7, 0.7, 1.0}), 1.0);
    const WallSmoothingKernel k = wallSmoothingKernel(WallSmoothingPreset::Standard);
    const double fine = k.sigmaAlong(0.7, false);
    EXPECT_DOUBLE_EQ(k.stepScale({0.7, 0.7, 1.0}), std::sqrt(1.0 + fine * fine));
    const double coarse = k.sigmaAlong(2.8, false); // capped in mm: fewer voxels
    EXPECT_DOUBLE_EQ(k.stepScale({2.8, 2.8, 5.0}), std::sqrt(1.0 + coarse * coarse));
    const double zFinest = k.sigmaAlong(0.5, true); // thin slices, coarse pixels: along z
    EXPECT_DOUBLE_EQ(k.stepScale({0.9, 0.9, 0.5}), std::sqrt(1.0 + zFinest * zFinest));
    EXPECT_LT(wallSmoothingKernel(WallSmoothingPreset::Low).stepScale({0.7, 0.7, 1.0}),
              k.stepScale({0.7, 0.7, 1.0}));
    EXPECT_GT(wallSmoothingKernel(WallSmoothingPreset::High).stepScale({0.7, 0.7, 1.0}),
              k.stepScale({0.7, 0.7, 1.0}));
}

TEST(WallSmoothing, NamesRoundTrip) {
    for (int i = 0; i < kWallSmoothingPresetCount; ++i) {
        const auto preset = static_cast<WallSmoothingPreset>(i);
        EXPECT_EQ(parseWallSmoothingPreset(wallSmoothingPresetName(preset)), preset);
    }
    EXPECT_STREQ(wallSmoothingPresetName(WallSmoothingPreset::Standard), "standard");
    EXPECT_FALSE(parseWallSmoothingPreset("medium"));
    EXPECT_EQ(wallSmoothingKernel(WallSmoothingPreset::Off).passes, 0);
}
