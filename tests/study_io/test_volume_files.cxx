/// Non-DICOM inputs: the real NIfTI abdomen, and synthetic NIfTI, MetaImage, NRRD and VTI
/// files written here that must come back with the same voxels and geometry.

#include "StudyIoTestSupport.h"
#include "VolumeTestImages.h"

#include "wvc/core/Error.h"
#include "wvc/study/VolumeReader.h"

#include <gtest/gtest.h>
#include <vtkMatrix3x3.h>
#include <vtkMatrix4x4.h>
#include <vtkMetaImageWriter.h>
#include <vtkNIFTIImageHeader.h>
#include <vtkNIFTIImageReader.h>
#include <vtkNIFTIImageWriter.h>
#include <vtkNew.h>
#include <vtkXMLImageDataWriter.h>

#include <cmath>
#include <fstream>

namespace {

using wvc::test::patternHu;
using wvc::test::patternImage;

short huAt(const wvc::LoadedVolume& v, int i, int j, int k) {
    return *static_cast<const short*>(v.ct->GetScalarPointer(i, j, k));
}

void expectDims(const wvc::LoadedVolume& v, int nx, int ny, int nz) {
    int dims[3];
    v.ct->GetDimensions(dims);
    EXPECT_EQ(dims[0], nx);
    EXPECT_EQ(dims[1], ny);
    EXPECT_EQ(dims[2], nz);
}

void expectVec(const double* got, std::array<double, 3> want, double tol, const char* what) {
    for (int a = 0; a < 3; ++a)
        EXPECT_NEAR(got[a], want[a], tol) << what << " component " << a;
}

/// Every voxel equals patternHu at (i, j, flipK ? nz-1-k : k).
void expectPattern(const wvc::LoadedVolume& v, bool flipK = false) {
    int dims[3];
    v.ct->GetDimensions(dims);
    long wrong = 0;
    for (int k = 0; k < dims[2]; ++k)
        for (int j = 0; j < dims[1]; ++j)
            for (int i = 0; i < dims[0]; ++i)
                wrong += huAt(v, i, j, k) != patternHu(i, j, flipK ? dims[2] - 1 - k : k);
    EXPECT_EQ(wrong, 0) << "voxels differing from the written pattern";
}

TEST(RealNifti, AbdomenLoadsAt3mmWithHounsfieldUnits) {
    WVC_REQUIRE_SHARED_DATA(data);
    const std::string path = data + "/abdomen-ct/example_ct.nii.gz";
    const wvc::LoadedVolume v = wvc::readCtVolume(path);
    ASSERT_EQ(v.ct->GetScalarType(), VTK_SHORT);
    expectDims(v, 122, 101, 112);
    expectVec(v.ct->GetSpacing(), {3, 3, 3}, 1e-4, "spacing");
    // Origin: the header's translation (sform if set, else qform) converted from RAS to LPS.
    vtkNew<vtkNIFTIImageReader> reader;
    reader->SetFileName(path.c_str());
    reader->UpdateInformation();
    vtkNIFTIImageHeader* h = reader->GetNIFTIHeader();
    double sx[4], sy[4], sz[4];
    h->GetSRowX(sx);
    h->GetSRowY(sy);
    h->GetSRowZ(sz);
    const std::array<double, 3> origin =
        h->GetSFormCode() > 0
            ? std::array<double, 3>{-sx[3], -sy[3], sz[3]}
            : std::array<double, 3>{-h->GetQOffsetX(), -h->GetQOffsetY(), h->GetQOffsetZ()};
    expectVec(v.ct->GetOrigin(), origin, 1e-3, "origin");
    for (int a = 0; a < 3; ++a) { // unit axes, pairwise orthogonal
        const double* u = &v.axesLps[a * 3];
        EXPECT_NEAR(u[0] * u[0] + u[1] * u[1] + u[2] * u[2], 1.0, 1e-6);
        const double* w = &v.axesLps[((a + 1) % 3) * 3];
        EXPECT_NEAR(u[0] * w[0] + u[1] * w[1] + u[2] * w[2], 0.0, 1e-6);
    }
    double range[2];
    v.ct->GetScalarRange(range);
    EXPECT_EQ(range[0], -1024);
    EXPECT_GT(range[1], 300); // bone
    EXPECT_LT(huAt(v, 2, 2, 56), -900);
    long soft = 0, total = 0;
    for (int j = 35; j < 65; ++j)
        for (int i = 45; i < 75; ++i, ++total)
            soft += std::abs(huAt(v, i, j, 56)) <= 100;
    EXPECT_GT(double(soft) / total, 0.5) << "soft tissue expected in the middle of the body";
}

TEST(SyntheticFiles, NiftiRoundTripConvertsRasToLps) {
    const std::string dir = wvc::test::scratchDir("nifti");
    const double origin[3] = {0, 0, 0}, spacing[3] = {0.8, 0.9, 2.5};
    auto image = patternImage(40, 30, 20, VTK_SHORT, origin, spacing);
    vtkNew<vtkMatrix4x4> qform; // identity rotation, offset (10, 20, 30) RAS
    qform->SetElement(0, 3, 10);
    qform->SetElement(1, 3, 20);
    qform->SetElement(2, 3, 30);
    vtkNew<vtkNIFTIImageWriter> writer;
    writer->SetInputData(image);
    writer->SetQFormMatrix(qform);
    writer->SetFileName((dir + "/ct.nii.gz").c_str());
    writer->Write();
    const wvc::LoadedVolume v = wvc::readCtVolume(dir + "/ct.nii.gz");
    expectDims(v, 40, 30, 20);
    expectVec(v.ct->GetSpacing(), {0.8, 0.9, 2.5}, 1e-5, "spacing");
    expectVec(v.ct->GetOrigin(), {-10, -20, 30}, 1e-4, "origin");
    const std::array<double, 9> axes{-1, 0, 0, 0, -1, 0, 0, 0, 1};
    for (int e = 0; e < 9; ++e)
        EXPECT_NEAR(v.axesLps[e], axes[e], 1e-6);
    expectPattern(v);
    EXPECT_NE(v.description.find("NIfTI file ct.nii.gz"), std::string::npos) << v.description;
}

TEST(SyntheticFiles, NiftiWithNegativeQfacKeepsTheFileSliceOrder) {
    const std::string dir = wvc::test::scratchDir("nifti-qfac");
    const double origin[3] = {0, 0, 0}, spacing[3] = {1, 1, 2};
    auto image = patternImage(24, 20, 10, VTK_SHORT, origin, spacing);
    vtkNew<vtkMatrix4x4> qform;         // identity rotation at the origin
    vtkNew<vtkNIFTIImageWriter> writer; // stores the slices last-first, qfac = -1
    writer->SetInputData(image);
    writer->SetQFormMatrix(qform);
    writer->SetQFac(-1.0);
    writer->SetFileName((dir + "/flipped.nii").c_str());
    writer->Write();
    const wvc::LoadedVolume v = wvc::readCtVolume(dir + "/flipped.nii");
    expectDims(v, 24, 20, 10);
    expectPattern(v, /*flipK=*/true); // file order: VTK's last slice first
    EXPECT_NEAR(v.axesLps[8], -1.0, 1e-6) << "k runs inferior in the file";
    // Physical position of loaded slice k is that of the written slice 9 - k (RAS z = 2K).
    const double zOfLoadedK3 = v.ct->GetOrigin()[2] + 3 * 2.0 * v.axesLps[8];
    EXPECT_NEAR(zOfLoadedK3, 2.0 * (9 - 3), 1e-4);
}

TEST(SyntheticFiles, FloatNiftiIsRoundedAndClamped) {
    const std::string dir = wvc::test::scratchDir("nifti-float");
    const double origin[3] = {0, 0, 0}, spacing[3] = {1, 1, 1};
    auto image = patternImage(20, 20, 10, VTK_FLOAT, origin, spacing);
    image->SetScalarComponentFromDouble(1, 1, 1, 0, 40.6);
    image->SetScalarComponentFromDouble(2, 1, 1, 0, -0.4);
    image->SetScalarComponentFromDouble(3, 1, 1, 0, 5000.0);
    image->SetScalarComponentFromDouble(4, 1, 1, 0, -3000.0);
    vtkNew<vtkNIFTIImageWriter> writer;
    writer->SetInputData(image);
    writer->SetFileName((dir + "/float.nii.gz").c_str());
    writer->Write();
    const wvc::LoadedVolume v = wvc::readCtVolume(dir + "/float.nii.gz");
    EXPECT_EQ(v.ct->GetScalarType(), VTK_SHORT);
    EXPECT_EQ(huAt(v, 1, 1, 1), 41);
    EXPECT_EQ(huAt(v, 2, 1, 1), 0);
    EXPECT_EQ(huAt(v, 3, 1, 1), 3071);
    EXPECT_EQ(huAt(v, 4, 1, 1), -1024);
    EXPECT_EQ(huAt(v, 5, 5, 5), patternHu(5, 5, 5));
    EXPECT_TRUE(v.notes.empty());
}

TEST(SyntheticFiles, NotANumberBecomesAirWithANote) {
    const std::string dir = wvc::test::scratchDir("nifti-nan");
    const double origin[3] = {0, 0, 0}, spacing[3] = {1, 1, 1};
    auto image = patternImage(20, 20, 10, VTK_FLOAT, origin, spacing);
    image->SetScalarComponentFromDouble(7, 8, 9, 0, std::nan(""));
    vtkNew<vtkNIFTIImageWriter> writer;
    writer->SetInputData(image);
    writer->SetFileName((dir + "/nan.nii").c_str());
    writer->Write();
    const wvc::LoadedVolume v = wvc::readCtVolume(dir + "/nan.nii");
    EXPECT_EQ(huAt(v, 7, 8, 9), -1024);
    ASSERT_EQ(v.notes.size(), 1u);
    EXPECT_NE(v.notes[0].find("1 voxel(s) without a finite value"), std::string::npos)
        << v.notes[0];
}

TEST(SyntheticFiles, MetaImageRoundTrip) {
    const std::string dir = wvc::test::scratchDir("mha");
    const double origin[3] = {-100, 50.5, -300}, spacing[3] = {0.7, 0.7, 1.25};
    vtkNew<vtkMetaImageWriter> writer;
    writer->SetInputData(patternImage(32, 28, 16, VTK_SHORT, origin, spacing));
    writer->SetFileName((dir + "/ct.mha").c_str());
    writer->Write();
    const wvc::LoadedVolume v = wvc::readCtVolume(dir + "/ct.mha");
    expectDims(v, 32, 28, 16);
    expectVec(v.ct->GetSpacing(), {0.7, 0.7, 1.25}, 1e-5, "spacing");
    expectVec(v.ct->GetOrigin(), {-100, 50.5, -300}, 1e-4, "origin");
    expectPattern(v);
}

/// Writes `header` then the pattern as little-endian int16 voxels.
void writeRawPattern(const std::string& path, const std::string& header, int nx, int ny, int nz) {
    std::ofstream out(path, std::ios::binary);
    out << header;
    for (int k = 0; k < nz; ++k)
        for (int j = 0; j < ny; ++j)
            for (int i = 0; i < nx; ++i) {
                const short hu = short(patternHu(i, j, k));
                out.put(char(hu & 0xff)).put(char((hu >> 8) & 0xff));
            }
}

TEST(SyntheticFiles, NrrdRoundTrip) {
    const std::string dir = wvc::test::scratchDir("nrrd");
    writeRawPattern(dir + "/ct.nrrd",
                    "NRRD0004\ntype: short\ndimension: 3\nsizes: 30 26 12\n"
                    "spacings: 0.6 0.65 3\nencoding: raw\nendian: little\n\n",
                    30, 26, 12);
    const wvc::LoadedVolume v = wvc::readCtVolume(dir + "/ct.nrrd");
    expectDims(v, 30, 26, 12);
    expectVec(v.ct->GetSpacing(), {0.6, 0.65, 3}, 1e-5, "spacing");
    expectPattern(v);
}

TEST(SyntheticFiles, NrrdSpaceDirectionsInRasBecomeLpsAxes) {
    const std::string dir = wvc::test::scratchDir("nrrd-ras");
    writeRawPattern(dir + "/ct.nrrd",
                    "NRRD0004\ntype: short\ndimension: 3\nspace: right-anterior-superior\n"
                    "sizes: 30 26 12\nspace directions: (-0.6,0,0) (0,0.65,0) (0,0,3)\n"
                    "space origin: (10,20,30)\nencoding: raw\nendian: little\n\n",
                    30, 26, 12);
    const wvc::LoadedVolume v = wvc::readCtVolume(dir + "/ct.nrrd");
    expectVec(v.ct->GetSpacing(), {0.6, 0.65, 3}, 1e-5, "spacing");
    expectVec(v.ct->GetOrigin(), {-10, -20, 30}, 1e-6, "origin");
    const std::array<double, 9> axes{1, 0, 0, 0, -1, 0, 0, 0, 1};
    for (int e = 0; e < 9; ++e)
        EXPECT_NEAR(v.axesLps[e], axes[e], 1e-6) << "element " << e;
    expectPattern(v);
}

TEST(SyntheticFiles, MetaImageTransformMatrixGivesAxes) {
    const std::string dir = wvc::test::scratchDir("mha-axes");
    writeRawPattern(dir + "/ct.mha",
                    "ObjectType = Image\nNDims = 3\nBinaryData = True\n"
                    "BinaryDataByteOrderMSB = False\nTransformMatrix = 0 1 0 -1 0 0 0 0 1\n"
                    "Offset = 5 6 7\nElementSpacing = 0.5 0.6 2\nDimSize = 20 18 10\n"
                    "ElementType = MET_SHORT\nElementDataFile = LOCAL\n",
                    20, 18, 10);
    const wvc::LoadedVolume v = wvc::readCtVolume(dir + "/ct.mha");
    expectVec(v.ct->GetSpacing(), {0.5, 0.6, 2}, 1e-6, "spacing");
    expectVec(v.ct->GetOrigin(), {5, 6, 7}, 1e-6, "origin");
    const std::array<double, 9> axes{0, 1, 0, -1, 0, 0, 0, 0, 1};
    for (int e = 0; e < 9; ++e)
        EXPECT_NEAR(v.axesLps[e], axes[e], 1e-6) << "element " << e;
    expectPattern(v);
}

TEST(SyntheticFiles, VtiRoundTripWithDirection) {
    const std::string dir = wvc::test::scratchDir("vti");
    const double origin[3] = {5, -6, 7}, spacing[3] = {1.5, 1.5, 2};
    auto image = patternImage(20, 18, 9, VTK_SHORT, origin, spacing);
    image->SetDirectionMatrix(0, -1, 0, 1, 0, 0, 0, 0, 1); // i along +y, j along -x
    vtkNew<vtkXMLImageDataWriter> writer;
    writer->SetInputData(image);
    writer->SetFileName((dir + "/ct.vti").c_str());
    writer->Write();
    const wvc::LoadedVolume v = wvc::readCtVolume(dir + "/ct.vti");
    expectDims(v, 20, 18, 9);
    expectVec(v.ct->GetSpacing(), {1.5, 1.5, 2}, 1e-6, "spacing");
    expectVec(v.ct->GetOrigin(), {5, -6, 7}, 1e-6, "origin");
    const std::array<double, 9> axes{0, 1, 0, -1, 0, 0, 0, 0, 1};
    for (int e = 0; e < 9; ++e)
        EXPECT_NEAR(v.axesLps[e], axes[e], 1e-6) << "element " << e;
    expectPattern(v);
    EXPECT_TRUE(v.ct->GetDirectionMatrix()->IsIdentity()) << "no direction matrix on output";
}

} // namespace
