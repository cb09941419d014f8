// Phantom files: NIfTI geometry, truth JSON round trip, atomic writes, wvc-phantom.
#include "PhantomTestUtil.h"

#include "wvc/core/Error.h"
#include "wvc/phantom/Phantom.h"

#include <gtest/gtest.h>

#include <vtkMatrix4x4.h>
#include <vtkNIFTIImageReader.h>
#include <vtkNew.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <sys/wait.h>

using namespace wvc;
using wvc::test::Grid;
namespace fs = std::filesystem;
using wvc::test::listDir;

namespace {

const Phantom& smallPhantom() {
    static const Phantom phantom = generatePhantom({PhantomSize::Small, 11});
    return phantom;
}

struct ToolRun {
    int rc = -1;
    std::string out, err;
};

std::string slurp(const std::string& path) {
    std::ifstream in(path);
    return std::string(std::istreambuf_iterator<char>(in), {});
}

ToolRun runPhantomTool(const std::string& args, const std::string& dir) {
    const char* bin = std::getenv("WVC_BIN_DIR");
    ToolRun r;
    if (!bin)
        return r;
    const std::string cmd =
        std::string(bin) + "/wvc-phantom " + args + " >" + dir + "/out.txt 2>" + dir + "/err.txt";
    const int status = std::system(cmd.c_str());
    r.rc = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    r.out = slurp(dir + "/out.txt");
    r.err = slurp(dir + "/err.txt");
    fs::remove(dir + "/out.txt");
    fs::remove(dir + "/err.txt");
    return r;
}

} // namespace

TEST(PhantomFiles, NiftiCarriesLpsGeometryAsRasQform) {
    const std::string dir = test::scratchDir("phantom-nifti");
    const Phantom& p = smallPhantom();
    writePhantom(p, dir + "/ct.nii.gz");
    EXPECT_EQ(listDir(dir),
              (std::vector<std::string>{"ct.lumen.nii.gz", "ct.nii.gz", "ct.truth.json"}))
        << "no temporary file is left behind";
    vtkNew<vtkNIFTIImageReader> reader;
    reader->SetFileName((dir + "/ct.nii.gz").c_str());
    reader->Update();
    vtkImageData* back = reader->GetOutput();
    const Grid g(p.ct), b(back);
    ASSERT_EQ(b.nx, g.nx);
    ASSERT_EQ(b.ny, g.ny);
    ASSERT_EQ(b.nz, g.nz);
    ASSERT_EQ(back->GetScalarType(), VTK_SHORT);
    vtkMatrix4x4* q = reader->GetQFormMatrix();
    ASSERT_NE(q, nullptr);
    const double sign[3] = {-1, -1, 1}; // RAS of LPS axes
    for (int r = 0; r < 3; ++r) {
        EXPECT_NEAR(b.sp[r], g.sp[r], 1e-5);
        for (int c = 0; c < 3; ++c)
            EXPECT_NEAR(q->GetElement(r, c), r == c ? sign[r] : 0.0, 1e-6);
        // LPS origin = diag(-1, -1, 1) * RAS offset.
        EXPECT_NEAR(sign[r] * q->GetElement(r, 3), g.org[r], 1e-3);
    }
    EXPECT_EQ(std::memcmp(back->GetScalarPointer(), p.ct->GetScalarPointer(), g.count() * 2), 0);
}

TEST(PhantomFiles, TruthRoundTrip) {
    const std::string dir = test::scratchDir("phantom-truth");
    const Phantom& p = smallPhantom();
    writePhantom(p, dir + "/study-ct.nii");
    ASSERT_TRUE(fs::exists(dir + "/study-ct.nii"));
    EXPECT_EQ(phantomTruthPath(dir + "/study-ct.nii"), dir + "/study-ct.truth.json");
    const PhantomTruth t = readPhantomTruth(dir + "/study-ct.truth.json");
    const PhantomTruth& e = p.truth;
    EXPECT_EQ(t.dims, e.dims);
    EXPECT_EQ(t.spacingMm, e.spacingMm);
    EXPECT_EQ(t.originMm, e.originMm);
    EXPECT_EQ(t.centerlineMm, e.centerlineMm);
    EXPECT_EQ(t.centerlineIjk, e.centerlineIjk);
    EXPECT_EQ(t.radiiMm, e.radiiMm);
    EXPECT_EQ(t.lumenVoxels, e.lumenVoxels);
    EXPECT_EQ(t.size, "small");
    EXPECT_EQ(t.seed, 11u);
    ASSERT_EQ(t.polyps.size(), e.polyps.size());
    for (std::size_t i = 0; i < t.polyps.size(); ++i) {
        EXPECT_EQ(t.polyps[i].segment, e.polyps[i].segment);
        EXPECT_EQ(t.polyps[i].centerMm, e.polyps[i].centerMm);
        EXPECT_EQ(t.polyps[i].centerIjk, e.polyps[i].centerIjk);
        EXPECT_EQ(t.polyps[i].diameterMm, e.polyps[i].diameterMm);
    }
    EXPECT_EQ(t.segments.size(), e.segments.size());
    EXPECT_EQ(t.fluidPools.size(), e.fluidPools.size());
    EXPECT_EQ(t.smallBowelPockets.size(), e.smallBowelPockets.size());
    ASSERT_TRUE(t.trueLumen);
    const Grid g(t.trueLumen);
    for (int a = 0; a < 3; ++a)
        EXPECT_NEAR(g.org[a], e.originMm[a], 1e-3);
    EXPECT_EQ(std::memcmp(test::bytes(t.trueLumen), test::bytes(e.trueLumen), g.count()), 0);
}

TEST(PhantomFiles, BadPathsAndFilesAreRefused) {
    const std::string dir = test::scratchDir("phantom-bad");
    const Phantom& p = smallPhantom();
    EXPECT_THROW(writePhantom(p, dir + "/ct.mha"), InputError);
    EXPECT_THROW(writePhantom(p, dir + "/no/such/dir/ct.nii.gz"), IoError);
    EXPECT_TRUE(listDir(dir).empty());
    EXPECT_THROW(readPhantomTruth(dir + "/missing.truth.json"), IoError);
    std::ofstream(dir + "/broken.truth.json") << "{ \"format\": ";
    EXPECT_THROW(readPhantomTruth(dir + "/broken.truth.json"), InputError);
    std::ofstream(dir + "/other.truth.json") << "{ \"format\": \"something\" }";
    EXPECT_THROW(readPhantomTruth(dir + "/other.truth.json"), InputError);
    std::ofstream(dir + "/nolumen.truth.json")
        << R"({"format": "wvc-phantom-truth", "dims": [2,2,2], "spacing_mm": [1,1,1],
              "origin_mm": [0,0,0], "lumen_voxels": 0, "centerline_mm": [],
              "centerline_ijk": [], "radii_mm": [], "lumen_file": "gone.nii.gz"})";
    EXPECT_THROW(readPhantomTruth(dir + "/nolumen.truth.json"), IoError);
    // A truncated lumen mask is refused, not half read.
    writePhantom(p, dir + "/cut.nii.gz");
    const fs::path lumen = dir + "/cut.lumen.nii.gz";
    fs::resize_file(lumen, fs::file_size(lumen) / 2);
    EXPECT_THROW(readPhantomTruth(dir + "/cut.truth.json"), Error);
}

TEST(PhantomFiles, ToolWritesSmallPhantomAndRefusesBadArguments) {
    if (!std::getenv("WVC_BIN_DIR"))
        GTEST_SKIP() << "WVC_BIN_DIR not set (run through ctest)";
    const std::string dir = test::scratchDir("phantom-tool");
    const ToolRun ok = runPhantomTool("-o " + dir + "/p.nii.gz --size small --seed 5", dir);
    ASSERT_EQ(ok.rc, 0) << ok.err;
    EXPECT_NE(ok.out.find("p.nii.gz"), std::string::npos);
    EXPECT_NE(ok.out.find("p.truth.json"), std::string::npos);
    const PhantomTruth t = readPhantomTruth(dir + "/p.truth.json");
    EXPECT_EQ(t.dims, (std::array<int, 3>{128, 128, 90}));
    EXPECT_EQ(t.seed, 5u);
    const char* bad[] = {"",
                         "-o",
                         "-o x.nii.gz --size huge",
                         "-o x.nii.gz --seed -3",
                         "-o x.nii.gz --seed 12abc",
                         "-o x.mha",
                         "-o x.nii.gz --bogus",
                         "-o x.nii.gz --noise loud",
                         "-o x.nii.gz --noise -5",
                         "-o x.nii.gz --slice-mm 40",
                         "-o x.nii.gz --quantize 0.5x",
                         "-o x.nii.gz --size small --slice-mm 2"}; // thinner than the grid
    for (const char* args : bad) {
        SCOPED_TRACE(args);
        const ToolRun r = runPhantomTool(std::string(args), dir);
        EXPECT_EQ(r.rc, 2);
        EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    }
    const ToolRun noFolder = runPhantomTool("-o " + dir + "/missing/p.nii.gz --size small", dir);
    EXPECT_EQ(noFolder.rc, 4) << "an unwritable output is an I/O error";
    EXPECT_EQ(std::count(noFolder.err.begin(), noFolder.err.end(), '\n'), 1) << noFolder.err;
}
