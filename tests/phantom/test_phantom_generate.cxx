// The generated phantom CT against its own ground truth.
#include "PhantomTestUtil.h"

#include "wvc/core/Error.h"
#include "wvc/phantom/Phantom.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cstring>
#include <map>
#include <set>

using namespace wvc;
using wvc::test::Grid;

namespace {

const Phantom& mediumPhantom() {
    static const Phantom phantom = generatePhantom({PhantomSize::Medium, 1});
    return phantom;
}

double distance(const std::array<double, 3>& a, const std::array<double, 3>& b) {
    return std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) +
                     (a[2] - b[2]) * (a[2] - b[2]));
}

/// Index of the truth centerline sample nearest to `p` (coarse search, then refined).
int nearestSample(const PhantomTruth& t, const std::array<double, 3>& p) {
    const int n = static_cast<int>(t.centerlineMm.size());
    int best = 0;
    double bestD = 1e30;
    for (int i = 0; i < n; i += 8) {
        const double d = distance(p, t.centerlineMm[i]);
        if (d < bestD) {
            bestD = d;
            best = i;
        }
    }
    const int lo = std::max(0, best - 8), hi = std::min(n - 1, best + 8);
    for (int i = lo; i <= hi; ++i) {
        const double d = distance(p, t.centerlineMm[i]);
        if (d < bestD) {
            bestD = d;
            best = i;
        }
    }
    return best;
}

struct Stats {
    double mean = 0, sd = 0;
    long long n = 0;
};

/// HU statistics over the voxels of a box of half-size `halfMm` around `centerMm`.
Stats boxStats(const Phantom& p, const std::array<double, 3>& centerMm, double halfMm) {
    const Grid g(p.ct);
    const std::int16_t* ct = test::shorts(p.ct);
    double sum = 0, sum2 = 0;
    long long n = 0;
    for (int k = 0; k < g.nz; ++k)
        for (int j = 0; j < g.ny; ++j)
            for (int i = 0; i < g.nx; ++i) {
                const auto q = g.point(i, j, k);
                if (std::fabs(q[0] - centerMm[0]) > halfMm ||
                    std::fabs(q[1] - centerMm[1]) > halfMm ||
                    std::fabs(q[2] - centerMm[2]) > halfMm)
                    continue;
                const double v = ct[g.index(i, j, k)];
                sum += v;
                sum2 += v * v;
                ++n;
            }
    Stats s;
    s.n = n;
    if (n > 0) {
        s.mean = sum / n;
        s.sd = std::sqrt(std::max(0.0, sum2 / n - s.mean * s.mean));
    }
    return s;
}

/// True when all 26 neighbours of an interior voxel are in the mask too.
bool deepInside(const Grid& g, const std::uint8_t* mask, int i, int j, int k) {
    for (int dk = -1; dk <= 1; ++dk)
        for (int dj = -1; dj <= 1; ++dj)
            for (int di = -1; di <= 1; ++di)
                if (!g.contains(i + di, j + dj, k + dk) || !mask[g.index(i + di, j + dj, k + dk)])
                    return false;
    return true;
}

} // namespace

TEST(PhantomGenerate, SameSeedGivesIdenticalBytesOtherSeedDiffers) {
    const Phantom a = generatePhantom({PhantomSize::Small, 3});
    const Phantom b = generatePhantom({PhantomSize::Small, 3});
    const Phantom c = generatePhantom({PhantomSize::Small, 4});
    const Grid g(a.ct);
    ASSERT_EQ(std::memcmp(test::shorts(a.ct), test::shorts(b.ct), g.count() * 2), 0);
    ASSERT_EQ(
        std::memcmp(test::bytes(a.truth.trueLumen), test::bytes(b.truth.trueLumen), g.count()), 0);
    EXPECT_EQ(a.truth.centerlineMm, b.truth.centerlineMm);
    EXPECT_NE(std::memcmp(test::shorts(a.ct), test::shorts(c.ct), g.count() * 2), 0);
    EXPECT_NE(a.truth.centerlineMm, c.truth.centerlineMm);
}

TEST(PhantomGenerate, GridOfEachSize) {
    const Phantom small = generatePhantom({PhantomSize::Small, 1});
    const Phantom& medium = mediumPhantom();
    for (const Phantom* p : {&small, &medium}) {
        const PhantomSize size = p == &small ? PhantomSize::Small : PhantomSize::Medium;
        std::array<int, 3> dims;
        std::array<double, 3> sp, org;
        phantomGrid(size, dims, sp, org);
        const Grid g(p->ct);
        EXPECT_EQ(g.nx, dims[0]);
        EXPECT_EQ(g.ny, dims[1]);
        EXPECT_EQ(g.nz, dims[2]);
        for (int a = 0; a < 3; ++a) {
            EXPECT_DOUBLE_EQ(g.sp[a], sp[a]);
            EXPECT_DOUBLE_EQ(g.org[a], org[a]);
            EXPECT_EQ(p->truth.dims[a], dims[a]);
            EXPECT_DOUBLE_EQ(p->truth.originMm[a], org[a]);
        }
        EXPECT_EQ(p->ct->GetScalarType(), VTK_SHORT);
        EXPECT_EQ(p->truth.trueLumen->GetScalarType(), VTK_UNSIGNED_CHAR);
        const std::int16_t* ct = test::shorts(p->ct);
        const auto [lo, hi] = std::minmax_element(ct, ct + g.count());
        EXPECT_GE(*lo, -1024);
        EXPECT_LE(*hi, 3071);
    }
    std::array<int, 3> dims;
    std::array<double, 3> sp, org;
    phantomGrid(PhantomSize::Full, dims, sp, org);
    EXPECT_EQ(dims, (std::array<int, 3>{512, 512, 361}));
    EXPECT_EQ(sp, (std::array<double, 3>{0.7, 0.7, 1.0}));
}

TEST(PhantomGenerate, CenterlineLiesInsideTrueLumenRectumFirst) {
    const Phantom& p = mediumPhantom();
    const PhantomTruth& t = p.truth;
    const Grid g(t.trueLumen);
    const std::uint8_t* lumen = test::bytes(t.trueLumen);
    ASSERT_GT(t.centerlineMm.size(), 1000u);
    ASSERT_EQ(t.centerlineIjk.size(), t.centerlineMm.size());
    ASSERT_EQ(t.radiiMm.size(), t.centerlineMm.size());
    for (std::size_t i = 0; i < t.centerlineMm.size(); ++i) {
        int ijk[3];
        ASSERT_TRUE(g.nearest(t.centerlineMm[i], ijk)) << "point " << i << " outside";
        ASSERT_EQ(lumen[g.index(ijk[0], ijk[1], ijk[2])], 1) << "point " << i;
        for (int a = 0; a < 3; ++a)
            ASSERT_NEAR(t.centerlineIjk[i][a], (t.centerlineMm[i][a] - g.org[a]) / g.sp[a], 1e-9);
        if (i > 0) {
            ASSERT_LE(distance(t.centerlineMm[i], t.centerlineMm[i - 1]), 1.0);
        }
    }
    std::vector<std::string> names;
    for (const PhantomSegment& s : t.segments)
        names.push_back(s.name);
    const std::vector<std::string> expected = {"rectum",          "sigmoid",    "descending",
                                               "splenic flexure", "transverse", "hepatic flexure",
                                               "ascending",       "cecum"};
    EXPECT_EQ(names, expected);
    EXPECT_EQ(t.segments.front().firstIndex, 0);
    EXPECT_EQ(t.segments.back().lastIndex, static_cast<int>(t.centerlineMm.size()) - 1);
}

TEST(PhantomGenerate, LumenVoxelCountMatchesMask) {
    const Phantom& p = mediumPhantom();
    const Grid g(p.truth.trueLumen);
    const std::uint8_t* lumen = test::bytes(p.truth.trueLumen);
    long long ones = 0;
    for (std::size_t v = 0; v < g.count(); ++v) {
        ASSERT_LE(lumen[v], 1);
        ones += lumen[v];
    }
    EXPECT_EQ(ones, p.truth.lumenVoxels);
    EXPECT_GT(ones, 100000);
}

TEST(PhantomGenerate, PolypsSitOnTheWallOutsideTheLumen) {
    const Phantom& p = mediumPhantom();
    const PhantomTruth& t = p.truth;
    const Grid g(t.trueLumen);
    const std::uint8_t* lumen = test::bytes(t.trueLumen);
    ASSERT_GE(t.polyps.size(), 3u);
    std::set<double> diameters;
    for (const PhantomPolyp& polyp : t.polyps) {
        SCOPED_TRACE(polyp.segment);
        diameters.insert(polyp.diameterMm);
        int c[3];
        ASSERT_TRUE(g.nearest(polyp.centerMm, c));
        EXPECT_EQ(lumen[g.index(c[0], c[1], c[2])], 0) << "polyp center must be tissue";
        const int s = nearestSample(t, polyp.centerMm);
        const double rho = distance(polyp.centerMm, t.centerlineMm[s]);
        EXPECT_GT(rho, t.radiiMm[s] - 0.5 * polyp.diameterMm);
        EXPECT_LT(rho, t.radiiMm[s] + 3.0);
        // The polyp borders the lumen: some lumen voxel within its radius plus a voxel.
        const double reach = 0.5 * polyp.diameterMm + 2.5;
        bool touches = false;
        for (int k = 0; k < g.nz && !touches; ++k)
            for (int j = 0; j < g.ny && !touches; ++j)
                for (int i = 0; i < g.nx && !touches; ++i)
                    touches = lumen[g.index(i, j, k)] &&
                              distance(g.point(i, j, k), polyp.centerMm) < reach;
        EXPECT_TRUE(touches);
        for (int a = 0; a < 3; ++a)
            EXPECT_NEAR(polyp.centerIjk[a], (polyp.centerMm[a] - g.org[a]) / g.sp[a], 1e-9);
    }
    EXPECT_GE(diameters.size(), 3u) << "polyps of several known sizes";
}

TEST(PhantomGenerate, TaggedFluidLiesInDependentLumen) {
    const Phantom& p = mediumPhantom();
    const PhantomTruth& t = p.truth;
    const Grid g(p.ct);
    const std::int16_t* ct = test::shorts(p.ct);
    const std::uint8_t* lumen = test::bytes(t.trueLumen);
    long long fluid = 0, fluidInLumen = 0, dependent = 0;
    std::map<std::string, long long> perSegment;
    for (int k = 0; k < g.nz; ++k)
        for (int j = 0; j < g.ny; ++j)
            for (int i = 0; i < g.nx; ++i) {
                const std::size_t v = g.index(i, j, k);
                if (ct[v] < 350 || ct[v] > 650)
                    continue;
                const auto q = g.point(i, j, k);
                const int s = nearestSample(t, q);
                if (distance(q, t.centerlineMm[s]) > t.radiiMm[s] + 3.0)
                    continue; // bone, far from the colon
                ++fluid;
                fluidInLumen += lumen[v];
                dependent += q[1] > t.centerlineMm[s][1];
                for (const PhantomSegment& seg : t.segments)
                    if (s >= seg.firstIndex && s <= seg.lastIndex)
                        ++perSegment[seg.name];
            }
    ASSERT_GT(fluid, 1000);
    EXPECT_EQ(fluidInLumen, fluid) << "every tagged-fluid voxel is true lumen";
    EXPECT_EQ(dependent, fluid) << "fluid lies on the dependent (+y) side of the axis";
    EXPECT_GE(t.fluidPools.size(), 2u);
    for (const PhantomFluidPool& pool : t.fluidPools)
        EXPECT_GT(perSegment[pool.segment], 100) << pool.segment;
}

TEST(PhantomGenerate, FluidFillsAFifthToTwoFifthsOfPoolCrossSections) {
    const Phantom& p = mediumPhantom();
    const PhantomTruth& t = p.truth;
    const Grid g(p.ct);
    const std::int16_t* ct = test::shorts(p.ct);
    const std::uint8_t* lumen = test::bytes(t.trueLumen);
    for (const PhantomFluidPool& pool : t.fluidPools) {
        SCOPED_TRACE(pool.segment);
        const int third = (pool.lastIndex - pool.firstIndex) / 3;
        long long inside = 0, wet = 0;
        for (int k = 0; k < g.nz; ++k)
            for (int j = 0; j < g.ny; ++j)
                for (int i = 0; i < g.nx; ++i) {
                    const std::size_t v = g.index(i, j, k);
                    if (!lumen[v])
                        continue;
                    const int s = nearestSample(t, g.point(i, j, k));
                    if (s < pool.firstIndex + third || s > pool.lastIndex - third)
                        continue;
                    ++inside;
                    wet += ct[v] > -250;
                }
        ASSERT_GT(inside, 500);
        const double fraction = static_cast<double>(wet) / inside;
        EXPECT_GT(fraction, 0.15);
        EXPECT_LT(fraction, 0.45);
    }
}

TEST(PhantomGenerate, TissueClassesHaveTheirHu) {
    const Phantom& p = mediumPhantom();
    const Stats outside = boxStats(p, {-170, -170, 0}, 6);
    EXPECT_NEAR(outside.mean, -1000, 5);
    EXPECT_GT(outside.sd, 12);
    EXPECT_LT(outside.sd, 24);
    const Stats fat = boxStats(p, {0, -125 + 9, -20}, 3.5);
    EXPECT_NEAR(fat.mean, -100, 10);
    const Stats tissue = boxStats(p, {0, -90, -165}, 5);
    EXPECT_NEAR(tissue.mean, 40, 8);
    const Stats bone = boxStats(p, {0, 80, 0}, 6);
    EXPECT_NEAR(bone.mean, 700, 15);
    const Stats lung = boxStats(p, {85, 15, 176}, 4);
    EXPECT_NEAR(lung.mean, -850, 15);
    // Colon gas and tagged fluid, well inside the lumen.
    const Grid g(p.ct);
    const std::int16_t* ct = test::shorts(p.ct);
    const std::uint8_t* lumen = test::bytes(p.truth.trueLumen);
    double gasSum = 0, fluidSum = 0;
    long long gas = 0, fluid = 0;
    for (int k = 1; k + 1 < g.nz; ++k)
        for (int j = 1; j + 1 < g.ny; ++j)
            for (int i = 1; i + 1 < g.nx; ++i) {
                const std::size_t v = g.index(i, j, k);
                if (!lumen[v] || !deepInside(g, lumen, i, j, k))
                    continue;
                if (ct[v] < -700) {
                    gasSum += ct[v];
                    ++gas;
                } else if (ct[v] > 300) {
                    fluidSum += ct[v];
                    ++fluid;
                }
            }
    ASSERT_GT(gas, 10000);
    ASSERT_GT(fluid, 1000);
    EXPECT_NEAR(gasSum / gas, -1000, 6);
    EXPECT_NEAR(fluidSum / fluid, 500, 15);
}

TEST(PhantomGenerate, SmallBowelPocketsAreNotConnectedToTheColon) {
    const Phantom& p = mediumPhantom();
    const PhantomTruth& t = p.truth;
    const Grid g(p.ct);
    const std::int16_t* ct = test::shorts(p.ct);
    const std::uint8_t* lumen = test::bytes(t.trueLumen);
    std::vector<std::uint8_t> gasMask(g.count());
    for (std::size_t v = 0; v < g.count(); ++v)
        gasMask[v] = ct[v] < -800;
    const std::vector<int> label = test::labelComponents(g, gasMask);
    std::map<int, long long> colonLabels;
    long long colonGas = 0;
    for (std::size_t v = 0; v < g.count(); ++v)
        if (lumen[v] && label[v]) {
            ++colonLabels[label[v]];
            ++colonGas;
        }
    long long largest = 0;
    for (const auto& [l, n] : colonLabels)
        largest = std::max(largest, n);
    EXPECT_GT(static_cast<double>(largest) / colonGas, 0.99) << "colon gas is one region";
    ASSERT_GE(t.smallBowelPockets.size(), 3u);
    for (const PhantomGasPocket& pocket : t.smallBowelPockets) {
        int c[3];
        ASSERT_TRUE(g.nearest(pocket.centerMm, c));
        const std::size_t v = g.index(c[0], c[1], c[2]);
        ASSERT_TRUE(gasMask[v]) << "pocket center is gas";
        EXPECT_EQ(lumen[v], 0);
        EXPECT_EQ(colonLabels.count(label[v]), 0u) << "pocket joined the colon";
    }
    int lung[3], air[3];
    ASSERT_TRUE(g.nearest({85, 15, 176}, lung));
    ASSERT_TRUE(g.nearest({-170, -170, 0}, air));
    EXPECT_EQ(colonLabels.count(label[g.index(lung[0], lung[1], lung[2])]), 0u);
    EXPECT_EQ(colonLabels.count(label[g.index(air[0], air[1], air[2])]), 0u);
}

TEST(PhantomGenerate, ReportsProgressAndHonoursCancel) {
    Progress progress;
    double last = -1;
    bool done = false;
    progress.report = [&](const std::string& stage, double fraction) {
        EXPECT_GE(fraction, 0.0);
        EXPECT_LE(fraction, 1.0);
        done = done || (stage == "phantom: done" && fraction == 1.0);
        last = fraction;
    };
    generatePhantom({PhantomSize::Small, 2}, progress);
    EXPECT_TRUE(done);
    EXPECT_EQ(last, 1.0);
    std::atomic<bool> cancel{true};
    Progress cancelled;
    cancelled.cancel = &cancel;
    EXPECT_THROW(generatePhantom({PhantomSize::Small, 2}, cancelled), CancelledError);
}
