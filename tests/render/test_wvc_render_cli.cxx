// wvc-render on a copy of the small phantom study: the expected files for a small range, the
// endoscopic frames counted towards the study's reading, and one clear stderr line with exit
// code 2 for bad arguments.
#include "RenderTestSupport.h"

#include "wvc/rendering/RgbImagePng.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sys/wait.h>

namespace fs = std::filesystem;
using wvc::test::RenderTestSupport;

namespace {

std::string renderExe() {
    const char* bin = std::getenv("WVC_BIN_DIR");
    return (fs::path(bin ? bin : ".") / "wvc-render").string();
}

struct RunResult {
    int exitCode = -1;
    std::vector<std::string> stderrLines;
};

RunResult runRender(const std::string& args, const std::string& scratch) {
    const std::string errFile = (fs::path(scratch) / "stderr.txt").string();
    const std::string cmd = renderExe() + " " + args + " > /dev/null 2> " + errFile;
    const int status = std::system(cmd.c_str());
    RunResult r;
    r.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    std::ifstream in(errFile);
    for (std::string line; std::getline(in, line);)
        r.stderrLines.push_back(line);
    return r;
}

std::set<std::string> filesIn(const std::string& dir) {
    std::set<std::string> names;
    for (const auto& e : fs::directory_iterator(dir))
        names.insert(e.path().filename().string());
    return names;
}

class WvcRenderCli : public ::testing::Test {
protected:
    void SetUp() override {
        if (!fs::exists(renderExe()))
            GTEST_SKIP() << "wvc-render not built";
        if (!RenderTestSupport::smallStudy())
            GTEST_SKIP() << "small phantom study missing (" << RenderTestSupport::smallStudyDir()
                         << "): run the small_study fixture";
        scratch_ = RenderTestSupport::scratchDir(
            "cli-" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
        // A copy: the reading wvc-render keeps in the study folder is this test's alone.
        study_ = scratch_ + "/study";
        fs::create_directories(study_);
        for (const auto& e : fs::directory_iterator(RenderTestSupport::smallStudyDir()))
            if (e.path().filename().string().rfind("reading.", 0) != 0)
                fs::copy(e.path(), fs::path(study_) / e.path().filename());
    }
    std::string scratch_, study_;
};

} // namespace

TEST_F(WvcRenderCli, WritesOneFramePerCameraPosition) {
    const std::string out = scratch_ + "/axial";
    RunResult r = runRender(study_ + " --view axial --frames 3:6 --size 64x48 -o " + out, scratch_);
    ASSERT_EQ(r.exitCode, 0) << (r.stderrLines.empty() ? "" : r.stderrLines[0]);
    EXPECT_EQ(filesIn(out),
              (std::set<std::string>{"frame_00003.png", "frame_00004.png", "frame_00005.png"}));
    const wvc::RgbImage img = wvc::RgbImagePng::read(out + "/frame_00004.png");
    EXPECT_EQ(img.width, 64);
    EXPECT_EQ(img.height, 48);

    const std::string composed = scratch_ + "/composed";
    r = runRender(study_ +
                      " --view composed --frames 0:2 --size 240x288 --main-view overview "
                      "--overlay -o " +
                      composed,
                  scratch_);
    ASSERT_EQ(r.exitCode, 0) << (r.stderrLines.empty() ? "" : r.stderrLines[0]);
    EXPECT_EQ(filesIn(composed), (std::set<std::string>{"frame_00000.png", "frame_00001.png"}));
    const wvc::RgbImage frame = wvc::RgbImagePng::read(composed + "/frame_00001.png");
    EXPECT_EQ(frame.width, 240);
    EXPECT_EQ(frame.height, 288);
}

nlohmann::json readingOf(const std::string& study) {
    std::ifstream in(fs::path(study) / "reading.json");
    return nlohmann::json::parse(in, nullptr, false);
}

TEST_F(WvcRenderCli, EndoscopicFramesCountTowardsTheStudysReading) {
    const std::string out = scratch_ + "/endo";
    RunResult r = runRender(study_ + " --view axial --frames 0:2 --size 48x48 -o " + out, scratch_);
    ASSERT_EQ(r.exitCode, 0) << (r.stderrLines.empty() ? "" : r.stderrLines[0]);
    nlohmann::json j = readingOf(study_);
    ASSERT_TRUE(j.is_object()); // saved, but a slice shows no wall
    EXPECT_EQ(j["seen"].get<double>(), 0.0);
    r = runRender(study_ + " --view endoscopic --frames 0:3 --size 48x48 -o " + out, scratch_);
    ASSERT_EQ(r.exitCode, 0) << (r.stderrLines.empty() ? "" : r.stderrLines[0]);
    j = readingOf(study_);
    EXPECT_EQ(j["frames"]["forward"].get<int>(), 3);
    const double seen = j["seen"];
    EXPECT_GT(seen, 0.0);
    EXPECT_EQ(j["seen_forward"].get<double>(), seen);
    // A second run goes on with the reading the first one saved.
    r = runRender(study_ + " --view endoscopic --frames 40:42 --size 48x48 -o " + out, scratch_);
    ASSERT_EQ(r.exitCode, 0) << (r.stderrLines.empty() ? "" : r.stderrLines[0]);
    j = readingOf(study_);
    EXPECT_EQ(j["frames"]["forward"].get<int>(), 5);
    EXPECT_GT(j["seen"].get<double>(), seen);
    EXPECT_TRUE(fs::exists(fs::path(study_) / "reading.marks"));
}

TEST_F(WvcRenderCli, RefusesBadArgumentsWithOneLine) {
    const std::string out = scratch_ + "/bad";
    // A study whose CT file is cut short.
    const std::string broken = scratch_ + "/broken-study";
    fs::copy(study_, broken);
    fs::resize_file(broken + "/ct.vti", fs::file_size(broken + "/ct.vti") / 2);
    const std::vector<std::string> bad = {
        broken + " --view axial --frames 0:1 --size 64x64 -o " + out,
        study_ + " --view nonsense --frames 0:1 --size 64x64 -o " + out,
        study_ + " --view axial --frames 5:2 --size 64x64 -o " + out,
        study_ + " --view axial --frames 0:999999 --size 64x64 -o " + out,
        study_ + " --view composed --frames 0:1 --size 100x100 -o " + out,
        study_ + " --view axial --frames 0:1 --size 64 -o " + out,
        study_ + " --view axial --frames 0:1 --size 64x64 --mapper foo -o " + out,
        study_ + " --view axial --frames 0:1 --size 64x64 --bogus -o " + out,
        study_ + " --view axial --frames 0:1 --size 64x64",
        scratch_ + "/no-such-study --view axial --frames 0:1 --size 64x64 -o " + out,
    };
    for (const std::string& args : bad) {
        const RunResult r = runRender(args, scratch_);
        EXPECT_EQ(r.exitCode, 2) << args;
        ASSERT_EQ(r.stderrLines.size(), 1u) << args;
        EXPECT_EQ(r.stderrLines[0].rfind("wvc-render: ", 0), 0u) << r.stderrLines[0];
    }
    EXPECT_FALSE(fs::exists(out) && !fs::is_empty(out)) << "no frames for refused commands";
}
