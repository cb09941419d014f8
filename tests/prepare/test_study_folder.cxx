/// @file test_study_folder.cxx
/// @brief StudyFolder round trip and refusals, atomic writes, the preparation pipeline's
/// stages and cancellation, on a small synthetic scan.

#include "PrepareTestSupport.h"
#include "SyntheticCt.h"

#include "wvc/core/Error.h"
#include "wvc/study/StudyFolder.h"
#include "wvc/study/StudyPreparation.h"

#include <gtest/gtest.h>
#include <vtkDataArray.h>
#include <vtkPointData.h>
#include <vtkXMLImageDataWriter.h>

#include <nlohmann/json.hpp>

#include <atomic>
#include <csignal>
#include <cstring>
#include <fstream>
#include <sys/resource.h>
#include <unistd.h>

using namespace wvc::test;

namespace {

/// A straight gas tube in a body: something the whole pipeline can prepare.
wvc::LoadedVolume tubeScan() {
    SyntheticCt ct(48, 48, 40, 2.0); // 2 mm voxels: about 15 mL of gas
    ct.paint(
        [](int i, int j, int k) {
            const double di = i - 24.0, dj = j - 22.0;
            return k >= 4 && k <= 35 && di * di + dj * dj <= 36.0;
        },
        -1000);
    ct.blur();
    wvc::LoadedVolume v;
    v.ct = ct.image();
    v.description = "synthetic tube";
    return v;
}

const wvc::Study& preparedTube() {
    static const wvc::Study study = [] {
        wvc::Study s = wvc::prepareLoadedStudy(tubeScan(), wvc::PreparationOptions{});
        s.info.source = "synthetic tube";
        return s;
    }();
    return study;
}

const std::vector<std::string> kStudyFiles = {"centerline.csv", "centerline.vtp", "colon.vtp",
                                              "ct.vti",         "distance.vti",   "lumen.vti",
                                              "regions.vti",    "study.json"};

std::string writtenStudy(const std::string& tag) {
    const std::string dir = makeScratchDir(tag) + "/study";
    wvc::StudyFolder::write(dir, preparedTube());
    return dir;
}

void replaceInFile(const std::string& path, const std::string& from, const std::string& to) {
    std::string text = readText(path);
    const auto at = text.find(from);
    ASSERT_NE(at, std::string::npos) << from;
    text.replace(at, from.size(), to);
    std::ofstream(path, std::ios::binary | std::ios::trunc) << text;
}

/// read() must refuse the folder with an InputError whose message holds `needle`.
void expectRefused(const std::string& dir, const std::string& needle) {
    try {
        wvc::StudyFolder::read(dir);
        ADD_FAILURE() << "read accepted a broken study (" << needle << ")";
    } catch (const wvc::InputError& e) {
        EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
        EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << "one line";
    }
}

/// Rewrites study.json without its "files" key, as studies written before it look.
void dropFileChecks(const std::string& dir) {
    nlohmann::json j = nlohmann::json::parse(readText(dir + "/study.json"));
    ASSERT_TRUE(j.contains("files"));
    j.erase("files");
    std::ofstream(dir + "/study.json", std::ios::trunc) << j.dump(2) << "\n";
}

/// Files larger than `bytes` cannot be written by this process while it lives (EFBIG):
/// a disk that fills up during a write, without a mount.
class FileSizeLimit {
public:
    explicit FileSizeLimit(rlim_t bytes) {
        ::getrlimit(RLIMIT_FSIZE, &saved_);
        previous_ = std::signal(SIGXFSZ, SIG_IGN);
        rlimit limit = saved_;
        limit.rlim_cur = bytes;
        ::setrlimit(RLIMIT_FSIZE, &limit);
    }
    ~FileSizeLimit() {
        ::setrlimit(RLIMIT_FSIZE, &saved_);
        std::signal(SIGXFSZ, previous_);
    }

private:
    rlimit saved_{};
    void (*previous_)(int) = nullptr;
};

} // namespace

TEST(StudyPreparation, RunsTheFiveStagesInOrderAndTimesThem) {
    std::vector<std::string> stages;
    wvc::PreparationOptions options;
    options.onStageDone = [&](const wvc::PreparationStageReport& r) {
        EXPECT_EQ(r.index, int(stages.size()) + 1);
        EXPECT_GE(r.seconds, 0.0);
        stages.push_back(r.stage);
    };
    const wvc::Study s = wvc::prepareLoadedStudy(tubeScan(), options);
    EXPECT_EQ(stages,
              (std::vector<std::string>{"load", "segment", "distance", "centerline", "surface"}));
    for (const auto& stage : stages)
        EXPECT_EQ(s.info.timingsS.count(stage), 1u) << stage;
    EXPECT_GT(s.info.lumenVoxels, 2000);
    EXPECT_GT(s.info.cameraCount, 20);
    EXPECT_EQ(s.info.cameraCount, int(s.path.size()));
    EXPECT_EQ(s.centerline->GetNumberOfPoints(), vtkIdType(s.path.size()));
    EXPECT_GT(s.surface->GetNumberOfPolys(), 100);
    EXPECT_EQ(s.info.dims, (std::array<int, 3>{48, 48, 40}));
}

TEST(StudyPreparation, CancelsInsideAStage) {
    std::atomic<bool> cancel{false};
    wvc::Progress progress;
    progress.cancel = &cancel;
    std::string stageWhenCancelled;
    progress.report = [&](const std::string& stage, double) {
        if (stage == "distance" && !cancel) {
            stageWhenCancelled = stage;
            cancel = true;
        }
    };
    EXPECT_THROW(wvc::prepareLoadedStudy(tubeScan(), wvc::PreparationOptions{}, progress),
                 wvc::CancelledError);
    EXPECT_EQ(stageWhenCancelled, "distance");
}

TEST(StudyFolder, RoundTripKeepsEverything) {
    const std::string dir = writtenStudy("roundtrip");
    EXPECT_EQ(listDir(dir), kStudyFiles) << "exactly the study files, no temporaries";
    EXPECT_TRUE(wvc::StudyFolder::exists(dir));
    const wvc::Study& a = preparedTube();
    const wvc::Study b = wvc::StudyFolder::read(dir);
    EXPECT_EQ(b.info.dims, a.info.dims);
    EXPECT_EQ(b.info.spacingMm, a.info.spacingMm);
    EXPECT_EQ(b.info.originMm, a.info.originMm);
    EXPECT_EQ(b.info.cameraCount, a.info.cameraCount);
    EXPECT_EQ(b.info.lumenVoxels, a.info.lumenVoxels);
    EXPECT_EQ(b.info.segments, a.info.segments);
    EXPECT_EQ(b.info.source, a.info.source);
    EXPECT_EQ(b.info.notes, a.info.notes);
    EXPECT_EQ(b.info.timingsS, a.info.timingsS);
    EXPECT_DOUBLE_EQ(b.info.centerlineLengthMm, a.info.centerlineLengthMm);
    ASSERT_EQ(b.ct->GetScalarType(), VTK_SHORT);
    const std::size_t n = 48 * 48 * 40;
    EXPECT_EQ(0, std::memcmp(b.ct->GetScalarPointer(), a.ct->GetScalarPointer(), n * 2));
    EXPECT_EQ(0, std::memcmp(b.lumen->GetScalarPointer(), a.lumen->GetScalarPointer(), n));
    EXPECT_EQ(0, std::memcmp(b.distance->GetScalarPointer(), a.distance->GetScalarPointer(), n));
    EXPECT_EQ(b.surface->GetNumberOfPolys(), a.surface->GetNumberOfPolys());
    ASSERT_EQ(b.path.size(), a.path.size());
    for (std::size_t p = 0; p < a.path.size(); ++p)
        for (int c = 0; c < 3; ++c) {
            EXPECT_NEAR(b.path[p].ijk[c], a.path[p].ijk[c], 1e-4);
            EXPECT_NEAR(b.path[p].xyzMm[c],
                        a.info.originMm[c] + a.path[p].ijk[c] * a.info.spacingMm[c], 1e-3);
        }
    const auto csv = splitLines(readText(dir + "/centerline.csv"));
    ASSERT_FALSE(csv.empty());
    EXPECT_EQ(csv[0], "i,j,k,x_mm,y_mm,z_mm,radius_mm");
    EXPECT_EQ(csv.size(), a.path.size() + 1);
}

TEST(StudyFolder, RewriteLeavesNoTemporaries) {
    const std::string dir = writtenStudy("rewrite");
    wvc::StudyFolder::write(dir, preparedTube());
    EXPECT_EQ(listDir(dir), kStudyFiles);
}

TEST(StudyFolder, WriteIntoAFileIsAnIoError) {
    const std::string file = makeScratchDir("iofail") + "/plain-file";
    std::ofstream(file) << "x";
    EXPECT_THROW(wvc::StudyFolder::write(file + "/study", preparedTube()), wvc::IoError);
    EXPECT_THROW(wvc::StudyFolder::write(file, preparedTube()), wvc::IoError);
}

TEST(StudyFolder, RefusesMissingFiles) {
    for (const auto& name : kStudyFiles) {
        const std::string dir = writtenStudy("missing");
        ASSERT_EQ(::unlink((dir + "/" + name).c_str()), 0);
        // regions.vti is optional (studies from before it have none), so the cheap check
        // passes; study.json lists it, so reading refuses.
        EXPECT_EQ(wvc::StudyFolder::exists(dir), name == "regions.vti") << name;
        expectRefused(dir, name == "study.json" ? "study.json is missing" : name);
    }
}

TEST(StudyFolder, RefusesWrongFormatVersionAndGarbage) {
    std::string dir = writtenStudy("format");
    replaceInFile(dir + "/study.json", "\"wvc-study\"", "\"other\"");
    EXPECT_FALSE(wvc::StudyFolder::exists(dir));
    expectRefused(dir, "format");
    dir = writtenStudy("version");
    replaceInFile(dir + "/study.json", "\"version\": 1", "\"version\": 99");
    expectRefused(dir, "version");
    dir = writtenStudy("garbage");
    std::ofstream(dir + "/study.json", std::ios::trunc) << "{ not json";
    expectRefused(dir, "not valid JSON");
    dir = writtenStudy("nokey");
    replaceInFile(dir + "/study.json", "\"camera_count\"", "\"cameras\"");
    expectRefused(dir, "camera_count");
}

TEST(StudyFolder, RefusesDimensionMismatchAndWrongScalarType) {
    std::string dir = writtenStudy("dims");
    replaceInFile(dir + "/study.json", "48,\n    48,\n    40", "48,\n    48,\n    41");
    expectRefused(dir, "dimensions");
    dir = writtenStudy("type");
    dropFileChecks(dir); // else the replaced ct.vti is refused for its size first
    auto floatCt = vtkSmartPointer<vtkImageData>::New();
    floatCt->SetDimensions(48, 48, 40);
    floatCt->AllocateScalars(VTK_FLOAT, 1);
    auto writer = vtkSmartPointer<vtkXMLImageDataWriter>::New();
    writer->SetInputData(floatCt);
    writer->SetFileName((dir + "/ct.vti").c_str());
    ASSERT_TRUE(writer->Write());
    expectRefused(dir, "ct.vti has voxels of type float");
}

TEST(StudyFolder, RefusesTruncatedAndCorruptFiles) {
    for (const char* name : {"ct.vti", "lumen.vti", "colon.vtp", "centerline.vtp"}) {
        for (const bool checked : {true, false}) { // also a study written before "files"
            const std::string dir = writtenStudy("truncated");
            if (!checked)
                dropFileChecks(dir);
            const std::string path = dir + "/" + name;
            const std::string text = readText(path);
            std::ofstream(path, std::ios::binary | std::ios::trunc)
                << text.substr(0, text.size() / 2);
            expectRefused(dir, checked ? std::string(name) + " is truncated" : name);
        }
    }
    // The CSV's own checks, on studies written before the checksums (which refuse these first).
    std::string dir = writtenStudy("csvheader");
    dropFileChecks(dir);
    replaceInFile(dir + "/centerline.csv", "radius_mm", "r");
    expectRefused(dir, "header");
    dir = writtenStudy("csvrow");
    dropFileChecks(dir);
    replaceInFile(dir + "/centerline.csv", "\n", "\nnot,a,row\n");
    expectRefused(dir, "line 2");
    dir = writtenStudy("csvcount");
    dropFileChecks(dir);
    std::ofstream(dir + "/centerline.csv", std::ios::app) << "1,2,3,4,5,6,7\n";
    expectRefused(dir, "camera_count");
}

TEST(StudyFolder, StudyJsonRecordsSizeAndChecksumOfEveryFile) {
    const std::string dir = writtenStudy("manifest");
    const nlohmann::json j = nlohmann::json::parse(readText(dir + "/study.json"));
    ASSERT_TRUE(j.contains("files"));
    for (const std::string& name : kStudyFiles) {
        if (name == "study.json")
            continue;
        ASSERT_TRUE(j["files"].contains(name)) << name;
        EXPECT_EQ(j["files"][name]["bytes"].get<std::size_t>(), readText(dir + "/" + name).size());
        EXPECT_EQ(j["files"][name]["crc32"].get<std::string>().size(), 8u);
    }
}

TEST(StudyFolder, RefusesAVolumeWithOneByteChangedOrCutNamingTheFile) {
    for (const char* name : {"ct.vti", "lumen.vti", "distance.vti"}) {
        std::string dir = writtenStudy("altered");
        std::string text = readText(dir + "/" + name);
        text[text.size() / 2] = static_cast<char>(text[text.size() / 2] ^ 0x01); // same size
        std::ofstream(dir + "/" + name, std::ios::binary | std::ios::trunc) << text;
        expectRefused(dir, std::string("study file ") + name + " is damaged or altered");
        dir = writtenStudy("cut");
        text = readText(dir + "/" + name);
        std::ofstream(dir + "/" + name, std::ios::binary | std::ios::trunc)
            << text.substr(0, text.size() - 1);
        expectRefused(dir, std::string("study file ") + name + " is truncated: ");
    }
    const std::string dir = writtenStudy("outside");
    replaceInFile(dir + "/study.json", "\"ct.vti\": {", "\"../ct.vti\": {");
    expectRefused(dir, "outside the folder");
}

TEST(StudyFolder, AStudyWrittenBeforeTheChecksumsStillOpens) {
    const std::string dir = writtenStudy("legacy");
    dropFileChecks(dir);
    const wvc::Study s = wvc::StudyFolder::read(dir);
    EXPECT_EQ(s.info.cameraCount, preparedTube().info.cameraCount);
}

TEST(StudyFolder, AWriteThatFailsLeavesTheEarlierStudyAndNoTemporaries) {
    const std::string dir = writtenStudy("fullwrite");
    const std::string before = readText(dir + "/study.json");
    std::string message;
    {
        FileSizeLimit limit(16 * 1024); // ct.vti is larger: the disk "fills up" while writing
        try {
            wvc::StudyFolder::write(dir, preparedTube());
        } catch (const wvc::IoError& e) {
            message = e.what();
        }
    }
    EXPECT_NE(message.find("cannot write"), std::string::npos) << message;
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
    EXPECT_EQ(listDir(dir), kStudyFiles);             // no temporaries left
    EXPECT_EQ(readText(dir + "/study.json"), before); // the earlier study, untouched
    EXPECT_NO_THROW(wvc::StudyFolder::read(dir));
    // Into a new folder: nothing at all is left.
    const std::string root = makeScratchDir("fullwrite-new");
    {
        FileSizeLimit limit(16 * 1024);
        EXPECT_THROW(wvc::StudyFolder::write(root + "/a/b/study", preparedTube()), wvc::IoError);
    }
    EXPECT_FALSE(isDirectory(root + "/a"));
}

TEST(StudyFolder, LeftoverTemporariesOfAnInterruptedWriteAreRemoved) {
    const std::string dir = writtenStudy("leftover");
    std::ofstream(dir + "/ct.vti.tmp-999999-3") << "half a volume";
    std::ofstream(dir + "/notes.txt") << "the user's own file stays";
    wvc::StudyFolder::write(dir, preparedTube());
    std::vector<std::string> expected = kStudyFiles;
    expected.insert(expected.begin() + 6, "notes.txt");
    EXPECT_EQ(listDir(dir), expected);
}
