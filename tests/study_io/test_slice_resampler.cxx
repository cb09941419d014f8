/// The slice-stack geometry and resampler on synthetic tilted, unevenly spaced slices of a
/// linear HU field: linear interpolation must reproduce the field at every voxel whose
/// neighbours were scanned, and gaps or duplicates must be refused.

#include "SeriesGeometry.h"
#include "SliceStackResampler.h"

#include "wvc/core/Error.h"

#include <gtest/gtest.h>

#include <cmath>

namespace {

using wvc::SeriesGeometry;
using wvc::SliceStack;
using wvc::SliceStackResampler;
using wvc::Vec3;

constexpr int kPixels = 40;
constexpr double kTilt = 15.0 * M_PI / 180.0;

double field(const Vec3& p) {
    return 2.0 * p[0] + 3.0 * p[1] + 4.0 * p[2] - 100.0;
}

/// Axial-table slices at heights `z` whose planes are tilted by kTilt about the x axis.
SliceStack tiltedStack(const std::vector<double>& z) {
    SliceStack stack;
    stack.rowDirection = {1, 0, 0};
    stack.columnDirection = {0, std::cos(kTilt), -std::sin(kTilt)};
    stack.hu = vtkSmartPointer<vtkImageData>::New();
    stack.hu->SetDimensions(kPixels, kPixels, int(z.size()));
    stack.hu->AllocateScalars(VTK_SHORT, 1);
    for (size_t m = 0; m < z.size(); ++m) {
        stack.positions.push_back({-5.0, 2.0, z[m]});
        for (int j = 0; j < kPixels; ++j)
            for (int i = 0; i < kPixels; ++i) {
                Vec3 p = stack.positions.back();
                for (int a = 0; a < 3; ++a)
                    p[a] += i * stack.rowDirection[a] + j * stack.columnDirection[a];
                *static_cast<short*>(stack.hu->GetScalarPointer(i, j, int(m))) =
                    short(std::lround(field(p)));
            }
    }
    return stack;
}

double dot(const Vec3& a, const Vec3& b) {
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

/// True when the in-plane position of `q` lies inside slice `m` (all 4 neighbours scanned).
bool insideSlice(const SliceStack& stack, const Vec3& q, size_t m) {
    const Vec3 d{q[0] - stack.positions[m][0], q[1] - stack.positions[m][1],
                 q[2] - stack.positions[m][2]};
    const double x = dot(d, stack.rowDirection), y = dot(d, stack.columnDirection);
    return x >= 0.0 && y >= 0.0 && x <= kPixels - 1.0 && y <= kPixels - 1.0;
}

TEST(SliceStackResampler, ReproducesALinearFieldAcrossTiltAndUnevenGaps) {
    const std::vector<double> z{0, 3, 6, 9, 11, 13, 17, 21, 24, 27};
    const SliceStack stack = tiltedStack(z);
    const SeriesGeometry geometry(stack);
    EXPECT_TRUE(geometry.tilted());
    EXPECT_FALSE(geometry.evenlySpaced());
    EXPECT_NEAR(geometry.tiltDegrees(), 15.0, 1e-6);
    EXPECT_NEAR(geometry.medianSpacing(), 3.0 * std::cos(kTilt), 1e-9);
    const SliceStackResampler resampler(stack, geometry);
    const auto out = resampler.resample({});
    int dims[3];
    out->GetDimensions(dims);
    EXPECT_EQ(dims[0], kPixels);
    EXPECT_EQ(dims[1], kPixels + int(std::ceil(27 * std::sin(kTilt) - 0.05)));
    EXPECT_EQ(dims[2], int(std::floor(27.0 * std::cos(kTilt) / geometry.medianSpacing())) + 1);
    const Vec3 n = geometry.normal();
    long checked = 0, wrong = 0;
    for (int k = 0; k < dims[2]; ++k)
        for (int j = 0; j < dims[1]; ++j)
            for (int i = 0; i < dims[0]; ++i) {
                Vec3 q;
                for (int a = 0; a < 3; ++a)
                    q[a] = out->GetOrigin()[a] + i * stack.rowDirection[a] +
                           j * stack.columnDirection[a] + k * resampler.sliceSpacing() * n[a];
                const double s = dot({q[0] - stack.positions[0][0], q[1] - stack.positions[0][1],
                                      q[2] - stack.positions[0][2]},
                                     n);
                size_t m = 0;
                while (m + 2 < z.size() && geometry.offsets()[m + 1] <= s)
                    ++m;
                if (!insideSlice(stack, q, m) || !insideSlice(stack, q, m + 1))
                    continue;
                ++checked;
                const short got = *static_cast<short*>(out->GetScalarPointer(i, j, k));
                wrong += std::abs(got - field(q)) > 1.01;
            }
    EXPECT_GT(checked, long(dims[0]) * dims[1] * dims[2] / 3);
    EXPECT_EQ(wrong, 0) << "of " << checked << " interior voxels";
    // The last slices are shifted 6-7 mm back along the columns: their far rows were never
    // scanned, so those voxels are air.
    EXPECT_EQ(*static_cast<short*>(out->GetScalarPointer(0, dims[1] - 1, dims[2] - 1)), -1024)
        << "outside the scanned field is air";
}

TEST(SeriesGeometry, EvenUntiltedStackNeedsNoResampling) {
    SliceStack stack = tiltedStack({0, 2, 4, 6, 8, 10, 12, 14});
    stack.columnDirection = {0, 1, 0};
    const SeriesGeometry geometry(stack);
    EXPECT_TRUE(geometry.evenlySpaced());
    EXPECT_FALSE(geometry.tilted());
    EXPECT_NEAR(geometry.medianSpacing(), 2.0, 1e-12);
}

TEST(SeriesGeometry, MissingSliceInRegularSeriesIsRefused) {
    SliceStack stack = tiltedStack({0, 2, 4, 6, 10, 12, 14, 16, 18});
    stack.columnDirection = {0, 1, 0};
    try {
        SeriesGeometry geometry(stack);
        FAIL() << "a 4 mm gap in a 2 mm series was accepted";
    } catch (const wvc::InputError& e) {
        EXPECT_NE(std::string(e.what()).find("missing slices between z=6.0 and z=10.0 mm"),
                  std::string::npos)
            << e.what();
    }
}

TEST(SeriesGeometry, DuplicateSlicesAreRefused) {
    SliceStack stack = tiltedStack({0, 2, 4, 4, 6, 8, 10, 12});
    stack.columnDirection = {0, 1, 0};
    EXPECT_THROW(SeriesGeometry geometry(stack), wvc::InputError);
}

} // namespace
