/// @file test_centerline.cxx
/// @brief CenterlineExtractor on synthetic tubes with a known axis.

#include "wvc/study/CenterlineExtractor.h"
#include "wvc/study/DistanceField.h"

#include <gtest/gtest.h>

#include <vtkImageData.h>
#include <vtkSmartPointer.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <functional>
#include <iostream>
#include <random>

namespace {

using Vec = std::array<double, 3>;
using Curve = std::function<Vec(double)>;
const std::array<double, 9> kIdentity{1, 0, 0, 0, 1, 0, 0, 0, 1};

double dist(const Vec& a, const Vec& b) {
    return std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) +
                     (a[2] - b[2]) * (a[2] - b[2]));
}

/// A lumen mask on a grid, built from balls (the union of balls along a curve is a tube with
/// round ends whose axis is the curve).
struct Phantom {
    vtkSmartPointer<vtkImageData> mask = vtkSmartPointer<vtkImageData>::New();
    std::array<int, 3> dims;
    std::array<double, 3> spacing;

    Phantom(std::array<int, 3> d, std::array<double, 3> s) : dims(d), spacing(s) {
        mask->SetDimensions(d[0], d[1], d[2]);
        mask->SetSpacing(s[0], s[1], s[2]);
        mask->SetOrigin(100.0, -50.0, 20.0);
        mask->AllocateScalars(VTK_UNSIGNED_CHAR, 1);
        std::fill_n(bytes(), size_t(d[0]) * d[1] * d[2], 0);
    }
    unsigned char* bytes() { return static_cast<unsigned char*>(mask->GetScalarPointer()); }
    /// Sets every voxel whose centre (mm from voxel 0) lies within radius of c to value.
    void ball(const Vec& c, double radius, unsigned char value = 1) {
        int lo[3], hi[3];
        for (int a = 0; a < 3; ++a) {
            lo[a] = std::max(0, int(std::floor((c[a] - radius) / spacing[a])));
            hi[a] = std::min(dims[a] - 1, int(std::ceil((c[a] + radius) / spacing[a])));
        }
        for (int k = lo[2]; k <= hi[2]; ++k)
            for (int j = lo[1]; j <= hi[1]; ++j)
                for (int i = lo[0]; i <= hi[0]; ++i)
                    if (dist({i * spacing[0], j * spacing[1], k * spacing[2]}, c) <= radius)
                        bytes()[size_t(i) + size_t(dims[0]) * (j + size_t(dims[1]) * k)] = value;
    }
    void tube(const Curve& curve, double t0, double t1, double radius) {
        for (double t = t0; t <= t1 + 1e-9; t += (t1 - t0) / 2000.0)
            ball(curve(t), radius);
    }
    /// A tube whose radius varies along the curve; balls under 0.5 mm add nothing.
    void taperedTube(const Curve& curve, double t0, double t1,
                     const std::function<double(double)>& radius) {
        for (double t = t0; t <= t1 + 1e-9; t += (t1 - t0) / 2000.0)
            if (radius(t) >= 0.5)
                ball(curve(t), radius(t));
    }
    wvc::CenterlineResult extract(const std::array<double, 9>& axes = kIdentity,
                                  double step = 1.0) {
        const std::vector<float> d = wvc::DistanceField::computeMm(mask);
        wvc::CenterlineExtractor::Options options;
        options.stepMm = step;
        return wvc::CenterlineExtractor::extract(mask, d, axes, options);
    }
    /// Grid mm (from voxel 0) of a centerline point, from its ijk.
    Vec gridMm(const wvc::CenterlinePoint& p) const {
        return {p.ijk[0] * spacing[0], p.ijk[1] * spacing[1], p.ijk[2] * spacing[2]};
    }
};

/// Distance from p to a curve sampled finely over [t0, t1].
double distanceToCurve(const Vec& p, const Curve& curve, double t0, double t1) {
    double best = 1e300;
    for (double t = t0; t <= t1 + 1e-9; t += (t1 - t0) / 4000.0)
        best = std::min(best, dist(p, curve(t)));
    return best;
}

struct AxisError {
    double mean = 0, max = 0;
};

AxisError axisError(const Phantom& ph, const wvc::CenterlineResult& r, const Curve& curve,
                    double t0, double t1) {
    AxisError e;
    for (const auto& p : r.points) {
        const double d = distanceToCurve(ph.gridMm(p), curve, t0, t1);
        e.mean += d / double(r.points.size());
        e.max = std::max(e.max, d);
    }
    std::cout << "[ axis distance ] mean " << e.mean << " mm, max " << e.max << " mm over "
              << r.points.size() << " points\n";
    return e;
}

void expectUniformStep(const wvc::CenterlineResult& r, double step) {
    ASSERT_GE(r.points.size(), 3u);
    double total = 0;
    for (size_t i = 1; i < r.points.size(); ++i) {
        const double d = dist(r.points[i - 1].xyzMm, r.points[i].xyzMm);
        total += d;
        if (i + 1 < r.points.size())
            EXPECT_NEAR(d, step, 0.02 * step) << "step " << i;
        else
            EXPECT_LE(d, step * 1.0001);
    }
    EXPECT_NEAR(total, r.lengthMm, 1e-6 * total);
}

void expectXyzFromIjk(const Phantom& ph, const wvc::CenterlineResult& r) {
    const double* origin = ph.mask->GetOrigin();
    for (const auto& p : r.points)
        for (int a = 0; a < 3; ++a)
            EXPECT_NEAR(p.xyzMm[a], origin[a] + p.ijk[a] * ph.spacing[a], 1e-9);
}

Vec helix(double t) {
    return {25 + 15 * std::cos(t), 25 + 15 * std::sin(t), 8 + 10 * t};
}
constexpr double kHelixEnd = 4.5;

TEST(Centerline, CurvedTubeFollowsTheAxisFromTheInferiorEnd) {
    Phantom ph({64, 64, 64}, {0.8, 0.8, 1.0});
    const double radius = 5.0;
    ph.tube(helix, 0, kHelixEnd, radius);
    const auto r = ph.extract();
    const AxisError e = axisError(ph, r, helix, 0, kHelixEnd);
    EXPECT_LT(e.mean, 0.8) << "mean distance to the axis, mm (one voxel = 0.8 mm)";
    EXPECT_LT(e.max, 1.6);
    EXPECT_LT(dist(ph.gridMm(r.points.front()), helix(0)), 2.0); // the inferior end first
    EXPECT_LT(dist(ph.gridMm(r.points.back()), helix(kHelixEnd)), 2.0);
    const double axisLength = kHelixEnd * std::sqrt(15.0 * 15.0 + 10.0 * 10.0);
    EXPECT_NEAR(r.lengthMm, axisLength, 0.03 * axisLength);
    EXPECT_EQ(r.segments, 1);
    expectUniformStep(r, 1.0);
    expectXyzFromIjk(ph, r);
    const auto& middle = r.points[r.points.size() / 2];
    EXPECT_NEAR(middle.radiusMm, radius, 1.0);
}

TEST(Centerline, RectumEndFollowsThePatientAxes) {
    Phantom ph({64, 64, 64}, {0.8, 0.8, 1.0});
    ph.tube(helix, 0, kHelixEnd, 5.0);
    // k axis pointing to the feet: the high-k end is now the inferior one.
    const auto r = ph.extract({1, 0, 0, 0, 1, 0, 0, 0, -1}, 0.5);
    EXPECT_LT(dist(ph.gridMm(r.points.front()), helix(kHelixEnd)), 2.0);
    EXPECT_LT(dist(ph.gridMm(r.points.back()), helix(0)), 2.0);
    expectUniformStep(r, 0.5);
}

TEST(Centerline, EqualHeightEndsGoToThePosteriorEnd) {
    // A U in the y-z plane: both ends at the bottom, one at low y (anterior), one at high y.
    const Curve u = [](double t) { return Vec{20, 25 + 15 * std::cos(t), 12 - 18 * std::sin(t)}; };
    Phantom ph({40, 64, 50}, {1.0, 1.0, 1.0});
    ph.tube(u, M_PI, 2 * M_PI, 4.0);
    const auto r = ph.extract();
    // u(pi) has y = 10, u(2 pi) has y = 40: with identity axes larger LPS y is posterior.
    EXPECT_LT(dist(ph.gridMm(r.points.front()), u(2 * M_PI)), 2.0);
    EXPECT_GT(ph.gridMm(r.points.front())[1], ph.gridMm(r.points.back())[1]);
}

Vec gentle(double t) {
    return {25 + 4 * std::sin(t / 12.0), 25, 5 + t};
}

TEST(Centerline, JoinsTwoPiecesAcrossAGap) {
    // The colon collapses around t = 41: the lumen narrows to nothing over 5 mm each side.
    Phantom ph({50, 50, 90}, {1.0, 1.0, 1.0});
    ph.taperedTube(gentle, 0, 80,
                   [](double t) { return std::clamp(std::abs(t - 41) - 3, 0.0, 5.0); });
    const auto r = ph.extract();
    EXPECT_EQ(r.segments, 2);
    ASSERT_FALSE(r.notes.empty());
    const bool reported = std::any_of(r.notes.begin(), r.notes.end(), [](const std::string& n) {
        return n.find("joined 2 segments across gaps of") != std::string::npos;
    });
    EXPECT_TRUE(reported);
    const AxisError e = axisError(ph, r, gentle, 0, 80);
    EXPECT_LT(e.mean, 1.0);
    EXPECT_LT(e.max, 2.0);
    EXPECT_LT(dist(ph.gridMm(r.points.front()), gentle(0)), 2.0);
    EXPECT_LT(dist(ph.gridMm(r.points.back()), gentle(80)), 2.0);
    expectUniformStep(r, 1.0);
}

Vec straight(double t) {
    return {25, 25, 5 + t};
}

TEST(Centerline, IgnoresASidePocket) {
    Phantom ph({50, 50, 70}, {0.9, 0.9, 1.0});
    ph.tube(straight, 0, 55, 5.0);
    ph.ball({25 + 9, 25, 32}, 6.0); // a haustral pocket bulging out of the middle
    const auto r = ph.extract();
    const AxisError e = axisError(ph, r, straight, 0, 55);
    EXPECT_LT(e.mean, 0.9);
    EXPECT_LT(e.max, 5.0) << "the path must not enter the pocket";
    EXPECT_LT(dist(ph.gridMm(r.points.front()), straight(0)), 2.0);
    EXPECT_LT(dist(ph.gridMm(r.points.back()), straight(55)), 2.0);
    EXPECT_EQ(r.segments, 1);
}

TEST(Centerline, LeavesOutARoundGasPocketApartFromTheColon) {
    Phantom ph({60, 50, 70}, {1.0, 1.0, 1.0});
    ph.tube(straight, 0, 55, 5.0);
    ph.ball({48, 25, 30}, 7.0); // a separate small-bowel gas pocket, 10 mm from the wall
    const auto r = ph.extract();
    EXPECT_EQ(r.segments, 1);
    const bool noted = std::any_of(r.notes.begin(), r.notes.end(), [](const std::string& n) {
        return n.find("round lumen pieces") != std::string::npos;
    });
    EXPECT_TRUE(noted);
    EXPECT_LT(axisError(ph, r, straight, 0, 55).max, 1.0);
}

TEST(Centerline, RefusesAnEmptyOrTinyLumen) {
    Phantom ph({20, 20, 20}, {1.0, 1.0, 1.0});
    EXPECT_THROW(ph.extract(), wvc::NoColonError);
    ph.ball({10, 10, 10}, 1.5);
    EXPECT_THROW(ph.extract(), wvc::NoColonError);
    const std::vector<float> wrongSize(7, 1.f);
    EXPECT_THROW(wvc::CenterlineExtractor::extract(ph.mask, wrongSize, kIdentity, {}),
                 wvc::InputError);
}

TEST(Centerline, NoiseIsRefusedOrGivesAValidPathQuickly) {
    Phantom ph({40, 40, 40}, {1.0, 1.0, 1.0});
    std::mt19937 rng(5);
    std::bernoulli_distribution lumen(0.08);
    for (size_t v = 0; v < 40 * 40 * 40; ++v)
        ph.bytes()[v] = lumen(rng) ? 1 : 0;
    try {
        const auto r = ph.extract();
        ASSERT_GE(r.points.size(), 2u);
        for (const auto& p : r.points)
            for (int a = 0; a < 3; ++a) {
                EXPECT_GE(p.ijk[a], -0.5);
                EXPECT_LE(p.ijk[a], 39.5);
            }
        EXPECT_GE(r.segments, 1);
    } catch (const wvc::NoColonError&) {
        SUCCEED();
    }
}

TEST(Centerline, HonoursCancel) {
    Phantom ph({50, 50, 70}, {1.0, 1.0, 1.0});
    ph.tube(straight, 0, 55, 5.0);
    const std::vector<float> d = wvc::DistanceField::computeMm(ph.mask);
    std::atomic<bool> cancel{true};
    wvc::Progress progress;
    progress.cancel = &cancel;
    EXPECT_THROW(wvc::CenterlineExtractor::extract(ph.mask, d, kIdentity, {}, progress),
                 wvc::CancelledError);
}

} // namespace

namespace {

/// A colon stretch with a loop: straight from z = 5 to 95 (the shortcut between z = 30 and 70)
/// and a half circle of radius 20 mm bulging out to x = 50 between the same two points.
Vec loopArc(double t) { // t in [0, pi]
    return {30 + 20 * std::sin(t), 30, 50 - 20 * std::cos(t)};
}
Vec stem(double t) {
    return {30, 30, t};
}

Phantom loopWithShortcut() {
    Phantom ph({64, 60, 100}, {1.0, 1.0, 1.0});
    ph.tube(stem, 5, 95, 4.0);
    ph.tube(loopArc, 0, 3.14159265, 4.0);
    return ph;
}

double nearestTo(const Phantom& ph, const wvc::CenterlineResult& r, const Vec& p) {
    double best = 1e300;
    for (const auto& q : r.points)
        best = std::min(best, dist(ph.gridMm(q), p));
    return best;
}

/// The path with a waypoint at `at` (grid mm from voxel 0).
wvc::CenterlineResult throughWaypoint(Phantom& ph, const Vec& at) {
    const std::vector<float> d = wvc::DistanceField::computeMm(ph.mask);
    wvc::CenterlineExtractor::Options options;
    const double* origin = ph.mask->GetOrigin();
    options.waypointsMm = {{origin[0] + at[0], origin[1] + at[1], origin[2] + at[2]}};
    return wvc::CenterlineExtractor::extract(ph.mask, d, kIdentity, options);
}

bool notedWaypoint(const wvc::CenterlineResult& r) {
    return std::any_of(r.notes.begin(), r.notes.end(), [](const std::string& n) {
        return n.find("waypoint") != std::string::npos;
    });
}

} // namespace

TEST(Centerline, AWaypointOnEitherWayRoundALoopIsFlownThrough) {
    // Where two ways lead from one point to another (loops merged at the voxel grid), the
    // reader's waypoint decides: round the loop through its apex, or along the shortcut.
    Phantom ph = loopWithShortcut();
    const auto round = throughWaypoint(ph, loopArc(1.5708));
    EXPECT_LT(nearestTo(ph, round, loopArc(1.5708)), 2.0) << "through the loop's apex";
    EXPECT_LT(nearestTo(ph, round, loopArc(0.6)), 2.0) << "round the loop, not in and out";
    EXPECT_LT(nearestTo(ph, round, loopArc(2.5)), 2.0) << "round the loop, not in and out";
    EXPECT_GT(nearestTo(ph, round, stem(50)), 10.0) << "not along the shortcut";
    EXPECT_TRUE(notedWaypoint(round));
    const auto shortcut = throughWaypoint(ph, stem(50));
    EXPECT_LT(nearestTo(ph, shortcut, stem(50)), 2.0) << "along the shortcut";
    EXPECT_GT(nearestTo(ph, shortcut, loopArc(1.5708)), 10.0) << "not round the loop";
    for (const auto* r : {&round, &shortcut}) {
        EXPECT_LT(dist(ph.gridMm(r->points.front()), stem(5)), 5.0) << "from the rectum end";
        EXPECT_LT(dist(ph.gridMm(r->points.back()), stem(95)), 5.0) << "to the cecum end";
    }
    EXPECT_GT(round.lengthMm, shortcut.lengthMm + 15.0);
}

TEST(Centerline, ADeadEndWaypointIsVisitedAndTheRestKept) {
    Phantom ph({50, 64, 70}, {1.0, 1.0, 1.0});
    ph.tube(straight, 0, 55, 5.0);
    ph.tube([](double t) { return Vec{25, 25 + t, 30}; }, 0, 18, 3.5); // a blind side branch
    const auto r = throughWaypoint(ph, {25, 25 + 15, 30});
    EXPECT_LT(nearestTo(ph, r, {25, 25 + 15, 30}), 5.0) << "into the branch";
    EXPECT_LT(dist(ph.gridMm(r.points.front()), straight(0)), 3.0) << "from one end";
    EXPECT_LT(dist(ph.gridMm(r.points.back()), straight(55)), 3.0) << "to the other";
}

TEST(Centerline, AWaypointOutsideTheLumenIsNotedAndLeftOut) {
    Phantom ph({50, 50, 70}, {1.0, 1.0, 1.0});
    ph.tube(straight, 0, 55, 5.0);
    const std::vector<float> d = wvc::DistanceField::computeMm(ph.mask);
    wvc::CenterlineExtractor::Options options;
    options.waypointsMm = {{0.0, 0.0, 0.0}};
    const auto r = wvc::CenterlineExtractor::extract(ph.mask, d, kIdentity, options);
    const bool noted = std::any_of(r.notes.begin(), r.notes.end(), [](const auto& n) {
        return n.find("waypoint 1 is not in the lumen") != std::string::npos;
    });
    EXPECT_TRUE(noted);
    EXPECT_LT(dist(ph.gridMm(r.points.front()), straight(0)), 2.0);
}
