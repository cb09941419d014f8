// The phantom as a DICOM CT series: written atomically, read back by readCtVolume with the
// same HU values and geometry, and through wvc-phantom --dicom.
#include "PhantomTestUtil.h"

#include "wvc/core/Error.h"
#include "wvc/phantom/Phantom.h"
#include "wvc/study/VolumeReader.h"

#include <gtest/gtest.h>
#include <vtkDICOMMetaData.h>
#include <vtkDICOMParser.h>
#include <vtkNew.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

using namespace wvc;
namespace fs = std::filesystem;
using wvc::test::listDir;

namespace {

const Phantom& smallPhantom() {
    static const Phantom phantom = generatePhantom({PhantomSize::Small, 7});
    return phantom;
}

/// The header of one DICOM file, read with vtk-dicom.
vtkSmartPointer<vtkDICOMMetaData> header(const std::string& file) {
    auto meta = vtkSmartPointer<vtkDICOMMetaData>::New();
    vtkNew<vtkDICOMParser> parser;
    parser->SetFileName(file.c_str());
    parser->SetMetaData(meta);
    parser->Update();
    EXPECT_EQ(parser->GetErrorCode(), 0u) << file;
    return meta;
}

std::string tag(vtkDICOMMetaData* meta, DC::EnumType t) {
    return meta->Get(t).AsString();
}

} // namespace

TEST(PhantomDicom, ReadsBackToTheSameHounsfieldUnitsAndGeometry) {
    const std::string dir = test::scratchDir("phantom-dicom");
    const Phantom& p = smallPhantom();
    const std::string series = dir + "/series";
    writePhantomDicom(p, series);
    EXPECT_EQ(listDir(dir), std::vector<std::string>{"series"}) << "no temporary folder is left";
    const std::vector<std::string> files = listDir(series);
    ASSERT_EQ(files.size(), 90u) << "one file per slice";
    EXPECT_EQ(files.front(), "CT0001.dcm");
    EXPECT_EQ(files.back(), "CT0090.dcm");

    const LoadedVolume back = readCtVolume(series);
    ASSERT_TRUE(back.ct);
    EXPECT_NE(back.description.find("CT, 90 slices"), std::string::npos) << back.description;
    EXPECT_TRUE(back.notes.empty()) << back.notes.front();
    const test::Grid want(p.ct), got(back.ct);
    ASSERT_EQ((std::array<int, 3>{got.nx, got.ny, got.nz}), (std::array<int, 3>{128, 128, 90}));
    for (int a = 0; a < 3; ++a) {
        EXPECT_NEAR(got.sp[a], want.sp[a], 1e-4) << "spacing axis " << a;
        EXPECT_NEAR(got.org[a], want.org[a], 1e-3) << "origin axis " << a;
    }
    const std::array<double, 9> identity{1, 0, 0, 0, 1, 0, 0, 0, 1};
    for (int v = 0; v < 9; ++v)
        EXPECT_NEAR(back.axesLps[size_t(v)], identity[size_t(v)], 1e-6) << "axes element " << v;
    ASSERT_EQ(back.ct->GetScalarType(), VTK_SHORT);
    const auto* a = static_cast<const short*>(p.ct->GetScalarPointer());
    const auto* b = static_cast<const short*>(back.ct->GetScalarPointer());
    std::size_t differing = 0, firstDiffering = want.count();
    for (std::size_t i = 0; i < want.count(); ++i)
        if (a[i] != b[i] && differing++ == 0)
            firstDiffering = i;
    EXPECT_EQ(differing, 0u) << "first at voxel " << firstDiffering << ": wrote "
                             << a[firstDiffering] << " HU, read " << b[firstDiffering];
    EXPECT_LT(*std::min_element(a, a + want.count()), -900) << "the phantom has air";
    EXPECT_GT(*std::max_element(a, a + want.count()), 200) << "and tagged fluid or bone";
}

TEST(PhantomDicom, RefusesAFolderThatHoldsFiles) {
    const std::string dir = test::scratchDir("phantom-dicom-busy");
    const Phantom& p = smallPhantom();
    fs::create_directories(dir + "/busy");
    { std::ofstream(dir + "/busy/keep.txt") << "mine"; }
    EXPECT_THROW(writePhantomDicom(p, dir + "/busy"), IoError);
    EXPECT_EQ(listDir(dir + "/busy"), std::vector<std::string>{"keep.txt"});
    EXPECT_EQ(listDir(dir), std::vector<std::string>{"busy"}) << "no temporary folder is left";
    EXPECT_THROW(writePhantomDicom(p, dir + "/missing/series"), IoError);
    fs::create_directories(dir + "/empty");
    writePhantomDicom(p, dir + "/empty");
    EXPECT_EQ(listDir(dir + "/empty").size(), 90u) << "an empty folder is filled";
}

TEST(PhantomDicom, WvcPhantomWritesASeriesFolder) {
    const char* bin = std::getenv("WVC_BIN_DIR");
    if (!bin)
        GTEST_SKIP() << "WVC_BIN_DIR not set (run through ctest)";
    const std::string dir = test::scratchDir("phantom-dicom-tool");
    const std::string cmd = std::string(bin) + "/wvc-phantom --dicom " + dir +
                            "/scan/ --size small --seed 2 >" + dir + "/out.txt 2>&1";
    const int status = std::system(cmd.c_str());
    ASSERT_TRUE(WIFEXITED(status));
    EXPECT_EQ(WEXITSTATUS(status), 0);
    EXPECT_EQ(listDir(dir + "/scan").size(), 90u);
    const LoadedVolume back = readCtVolume(dir + "/scan");
    EXPECT_EQ(back.ct->GetDimensions()[2], 90);
    const std::string again =
        std::string(bin) + "/wvc-phantom --dicom " + dir + "/scan --size small >/dev/null 2>&1";
    const int busy = std::system(again.c_str());
    ASSERT_TRUE(WIFEXITED(busy));
    EXPECT_EQ(WEXITSTATUS(busy), 4) << "an existing series is an I/O error, not replaced";
}

TEST(PhantomDicom, ASecondSeriesJoinsThePatientAndStudyOfTheFirst) {
    const std::string dir = test::scratchDir("phantom-dicom-study");
    writePhantomDicom(smallPhantom(), dir + "/first");
    const Phantom second = generatePhantom({PhantomSize::Small, 8});
    PhantomDicomOptions options;
    options.sameStudyAs = dir + "/first";
    writePhantomDicom(second, dir + "/second", options);
    const auto a = header(dir + "/first/CT0001.dcm");
    const auto b = header(dir + "/second/CT0045.dcm");
    EXPECT_EQ(tag(a, DC::PatientName), "WVC^PHANTOM");
    EXPECT_EQ(tag(a, DC::PatientID), "WVC-PHANTOM-7");
    EXPECT_EQ(tag(a, DC::SeriesNumber), "1");
    EXPECT_EQ(tag(a, DC::StudyDate).size(), 8u) << "a new study is dated";
    for (DC::EnumType t : {DC::PatientName, DC::PatientID, DC::PatientSex, DC::StudyInstanceUID,
                           DC::StudyDate, DC::StudyTime, DC::StudyDescription})
        EXPECT_EQ(tag(b, t), tag(a, t)) << "shared tag " << vtkDICOMTag(t);
    EXPECT_FALSE(tag(a, DC::StudyInstanceUID).empty());
    EXPECT_NE(tag(b, DC::SeriesInstanceUID), tag(a, DC::SeriesInstanceUID)) << "a new series";
    EXPECT_NE(tag(b, DC::SOPInstanceUID), tag(a, DC::SOPInstanceUID));
    EXPECT_EQ(tag(b, DC::SeriesNumber), "2");
    EXPECT_EQ(tag(b, DC::SeriesDescription), "wvc phantom small seed 8");
    const std::vector<DicomSeriesInfo> both = [&] {
        fs::create_directories(dir + "/both");
        fs::copy(dir + "/first", dir + "/both/first");
        fs::copy(dir + "/second", dir + "/both/second");
        return listDicomSeries(dir + "/both");
    }();
    EXPECT_EQ(both.size(), 2u) << "two series of one study";

    options.sameStudyAs = dir + "/missing";
    EXPECT_THROW(writePhantomDicom(second, dir + "/third", options), InputError);
    EXPECT_FALSE(fs::exists(dir + "/third"));
}
