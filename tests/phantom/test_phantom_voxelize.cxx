// Voxelizing the real colon surface (GCA-Models EdinGCA_3D_00090, CC BY 4.0) into a CT.
#include "PhantomTestUtil.h"

#include "wvc/core/Error.h"
#include "wvc/phantom/Phantom.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <vtkCellArray.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkPolyDataReader.h>
#include <vtkSphereSource.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

using namespace wvc;
using wvc::test::Grid;

namespace {

std::string colonModelDir() {
    const char* shared = std::getenv("WVC_SHARED_DATA");
    return shared ? std::string(shared) + "/colon-model" : std::string();
}

} // namespace

TEST(PhantomVoxelize, ExpertPathLiesInTheAirOfTheVoxelizedColon) {
    const std::string dir = colonModelDir();
    if (dir.empty() || !std::filesystem::exists(dir + "/large_intestine_20k.vtk"))
        GTEST_SKIP() << "shared colon model not found (WVC_SHARED_DATA/colon-model)";
    vtkNew<vtkPolyDataReader> reader;
    reader->SetFileName((dir + "/large_intestine_20k.vtk").c_str());
    reader->Update();
    ASSERT_GT(reader->GetOutput()->GetNumberOfPolys(), 1000);
    const Phantom p = voxelizeColonSurface(reader->GetOutput(), 1.5);
    const Grid g(p.ct);
    EXPECT_LE(g.nx, 256);
    EXPECT_LE(g.ny, 256);
    EXPECT_LE(g.nz, 256);
    EXPECT_GE(g.sp[0], 1.5);
    EXPECT_EQ(p.ct->GetScalarType(), VTK_SHORT);
    EXPECT_TRUE(p.truth.centerlineMm.empty());
    EXPECT_GT(p.truth.lumenVoxels, 10000);

    std::ifstream in(dir + "/large_intestine_path.jsn");
    const nlohmann::json path = nlohmann::json::parse(in);
    const auto points = path.at("points").get<std::vector<std::array<double, 3>>>();
    ASSERT_GT(points.size(), 1000u);
    const std::int16_t* ct = test::shorts(p.ct);
    const std::uint8_t* lumen = test::bytes(p.truth.trueLumen);
    std::size_t inAir = 0, inLumen = 0;
    for (const auto& q : points) {
        int ijk[3];
        if (!g.nearest(q, ijk))
            continue;
        const std::size_t v = g.index(ijk[0], ijk[1], ijk[2]);
        inAir += ct[v] < -500;
        inLumen += lumen[v];
    }
    std::printf("voxelized %dx%dx%d at %.2f mm: %zu of %zu expert path points in air, %zu in "
                "the lumen mask\n",
                g.nx, g.ny, g.nz, g.sp[0], inAir, points.size(), inLumen);
    EXPECT_GE(static_cast<double>(inAir) / points.size(), 0.95);
    EXPECT_GE(static_cast<double>(inLumen) / points.size(), 0.95);
}

TEST(PhantomVoxelize, ColonAirIsEnclosedByTheBody) {
    const std::string dir = colonModelDir();
    if (dir.empty() || !std::filesystem::exists(dir + "/large_intestine_20k.vtk"))
        GTEST_SKIP() << "shared colon model not found (WVC_SHARED_DATA/colon-model)";
    vtkNew<vtkPolyDataReader> reader;
    reader->SetFileName((dir + "/large_intestine_20k.vtk").c_str());
    reader->Update();
    const Phantom p = voxelizeColonSurface(reader->GetOutput(), 2.0);
    const Grid g(p.ct);
    const std::int16_t* ct = test::shorts(p.ct);
    const std::uint8_t* lumen = test::bytes(p.truth.trueLumen);
    std::vector<std::uint8_t> air(g.count());
    for (std::size_t v = 0; v < g.count(); ++v)
        air[v] = ct[v] < -500;
    const std::vector<int> label = test::labelComponents(g, air);
    const int outside = label[0];
    ASSERT_GT(outside, 0) << "the grid corner is air outside the body";
    long long lumenAir = 0, joined = 0;
    for (std::size_t v = 0; v < g.count(); ++v) {
        if (lumen[v] && air[v]) {
            ++lumenAir;
            joined += label[v] == outside;
        }
        if (!lumen[v] && ct[v] < -500) {
            ASSERT_EQ(label[v], outside) << "air outside the colon is outside the body";
        }
    }
    EXPECT_GT(lumenAir, 10000);
    EXPECT_EQ(joined, 0);
}

namespace {

/// Lumen volume (mm^3) and centroid of a voxelized surface.
void lumenVolumeAndCentroid(const Phantom& p, double& volume, double centroid[3]) {
    const Grid g(p.truth.trueLumen);
    const std::uint8_t* lumen = test::bytes(p.truth.trueLumen);
    long long n = 0;
    double sum[3] = {0, 0, 0};
    for (int k = 0; k < g.nz; ++k)
        for (int j = 0; j < g.ny; ++j)
            for (int i = 0; i < g.nx; ++i)
                if (lumen[g.index(i, j, k)]) {
                    const auto q = g.point(i, j, k);
                    for (int a = 0; a < 3; ++a)
                        sum[a] += q[a];
                    ++n;
                }
    volume = n * g.sp[0] * g.sp[1] * g.sp[2];
    for (int a = 0; a < 3; ++a)
        centroid[a] = n ? sum[a] / n : 0.0;
}

vtkSmartPointer<vtkPolyData> sphere(double radius, const double center[3]) {
    vtkNew<vtkSphereSource> source;
    source->SetRadius(radius);
    source->SetCenter(center[0], center[1], center[2]);
    source->SetThetaResolution(48);
    source->SetPhiResolution(48);
    source->Update();
    return source->GetOutput();
}

} // namespace

TEST(PhantomVoxelize, ClosedSphereKeepsItsVolumeAndPlace) {
    const double center[3] = {31, -12, 140};
    const Phantom p = voxelizeColonSurface(sphere(20, center), 1.0);
    double volume = 0, centroid[3];
    lumenVolumeAndCentroid(p, volume, centroid);
    const double expected = 4.0 / 3.0 * 3.141592653589793 * 20 * 20 * 20;
    EXPECT_NEAR(volume / expected, 1.0, 0.05);
    for (int a = 0; a < 3; ++a)
        EXPECT_NEAR(centroid[a], center[a], 0.5);
    int c[3];
    const Grid g(p.ct);
    ASSERT_TRUE(g.nearest({center[0], center[1], center[2]}, c));
    EXPECT_LT(test::shorts(p.ct)[g.index(c[0], c[1], c[2])], -900);
    ASSERT_TRUE(g.nearest({center[0] + 30, center[1], center[2]}, c));
    EXPECT_NEAR(test::shorts(p.ct)[g.index(c[0], c[1], c[2])], 40, 60) << "body tissue";
}

TEST(PhantomVoxelize, OpenSurfaceStillGivesAClosedLumen) {
    const double center[3] = {0, 0, 0};
    vtkSmartPointer<vtkPolyData> open = sphere(15, center);
    // Cut a wide hole: drop the triangles above z = 8 (the cap of height 7).
    vtkNew<vtkPolyData> holed;
    vtkNew<vtkCellArray> polys;
    vtkIdType npts;
    const vtkIdType* ids;
    open->GetPolys()->InitTraversal();
    while (open->GetPolys()->GetNextCell(npts, ids)) {
        bool nearPole = false;
        for (vtkIdType q = 0; q < npts; ++q)
            nearPole = nearPole || open->GetPoint(ids[q])[2] > 8.0;
        if (!nearPole)
            polys->InsertNextCell(npts, ids);
    }
    holed->SetPoints(open->GetPoints());
    holed->SetPolys(polys);
    const Phantom p = voxelizeColonSurface(holed, 1.0);
    double volume = 0, centroid[3];
    lumenVolumeAndCentroid(p, volume, centroid);
    // The lumen is what the rim of the hole encloses: the sphere without the cap above the
    // hole (the last ring of triangles reaches up to z = 8 at most).
    const double pi = 3.141592653589793, h = 15.0 - 8.0;
    const double expected = 4.0 / 3.0 * pi * 15 * 15 * 15 - pi * h * h * (3 * 15 - h) / 3;
    EXPECT_NEAR(volume / expected, 1.0, 0.06);
    EXPECT_LT(centroid[2], 0.0) << "the cap is missing, so the lumen sits low";
}

TEST(PhantomVoxelize, RefusesEmptyInput) {
    vtkNew<vtkPolyData> empty;
    EXPECT_THROW(voxelizeColonSurface(empty, 1.5), InputError);
    EXPECT_THROW(voxelizeColonSurface(nullptr, 1.5), InputError);
}
