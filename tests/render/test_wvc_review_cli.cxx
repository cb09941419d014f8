// wvc-review on the small phantom study as a user runs it: the passes it was asked for, the
// exact keys of coverage.json, coverage growing pass by pass, the overview with the unseen
// wall, the study folder untouched, and one clear stderr line for bad arguments.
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
using nlohmann::json;
using wvc::test::RenderTestSupport;

namespace {

/// Pixels in the unseen wall's magenta (red and blue well above green; the colon's pink has
/// blue below green), whatever the shading.
int unseenPixels(const wvc::RgbImage& image) {
    int n = 0;
    for (std::size_t i = 0; i + 2 < image.pixels.size(); i += 3)
        n += image.pixels[i] > image.pixels[i + 1] + 60 &&
             image.pixels[i + 2] > image.pixels[i + 1] + 60;
    return n;
}

std::string reviewExe() {
    const char* bin = std::getenv("WVC_BIN_DIR");
    return (fs::path(bin ? bin : ".") / "wvc-review").string();
}

struct RunResult {
    int exitCode = -1;
    std::vector<std::string> stdoutLines, stderrLines;
};

std::vector<std::string> lines(const std::string& path) {
    std::vector<std::string> out;
    std::ifstream in(path);
    for (std::string line; std::getline(in, line);)
        out.push_back(line);
    return out;
}

RunResult runReview(const std::string& args, const std::string& scratch,
                    const std::string& env = "") {
    const std::string out = (fs::path(scratch) / "stdout.txt").string();
    const std::string err = (fs::path(scratch) / "stderr.txt").string();
    const int status =
        std::system((env + reviewExe() + " " + args + " > " + out + " 2> " + err).c_str());
    RunResult r;
    r.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    r.stdoutLines = lines(out);
    r.stderrLines = lines(err);
    return r;
}

json readJson(const std::string& path) {
    std::ifstream in(path);
    return json::parse(in, nullptr, false);
}

std::set<std::string> keysOf(const json& j) {
    std::set<std::string> keys;
    for (const auto& [k, v] : j.items())
        keys.insert(k);
    return keys;
}

class WvcReviewCli : public ::testing::Test {
protected:
    void SetUp() override {
        if (!fs::exists(reviewExe()))
            GTEST_SKIP() << "wvc-review not built";
        if (!RenderTestSupport::smallStudy())
            GTEST_SKIP() << "small phantom study missing (" << RenderTestSupport::smallStudyDir()
                         << "): run the small_study fixture";
        scratch_ = RenderTestSupport::scratchDir(
            "review-" +
            std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
        // A copy, to see that the review leaves the study folder as it was.
        study_ = scratch_ + "/study";
        fs::create_directories(study_);
        for (const auto& e : fs::directory_iterator(RenderTestSupport::smallStudyDir()))
            if (e.path().filename().string().rfind("reading.", 0) != 0)
                fs::copy(e.path(), study_ / e.path().filename());
    }
    std::string scratch_;
    fs::path study_;
};

} // namespace

// 48 x 48: 48 sample rays across (every pixel): the review of a 936-camera study in seconds.
TEST_F(WvcReviewCli, BothPassesAndTheMissedRegionsCoverMoreAndMore) {
    const std::string out = scratch_ + "/both";
    const RunResult r =
        runReview(study_.string() + " --directions both --missed --size 48x48 -o " + out, scratch_);
    ASSERT_EQ(r.exitCode, 0) << (r.stderrLines.empty() ? "" : r.stderrLines[0]);
    const json j = readJson(out + "/coverage.json");
    ASSERT_TRUE(j.is_object());
    EXPECT_EQ(keysOf(j), (std::set<std::string>{"surface_area_mm2", "seen_forward", "seen_both",
                                                "seen_after_missed", "frames", "patches"}));
    const double forward = j["seen_forward"], both = j["seen_both"], after = j["seen_after_missed"];
    EXPECT_GT(forward, 0.5);
    EXPECT_LT(forward, both);
    EXPECT_LT(both, after);
    EXPECT_LE(after, 1.0);
    EXPECT_GT(j["surface_area_mm2"].get<double>(), 1e4);
    const wvc::CenterlineStops stops = wvc::centerlineStops(*RenderTestSupport::smallStudy());
    const int passes = 2 * (stops.cameraCount() - stops.skippedCount()); // every stop, twice
    EXPECT_GT(j["frames"].get<int>(), passes);
    EXPECT_LE(j["frames"].get<int>(), passes + passes / 5); // the missed regions: <= 20 % more
    ASSERT_TRUE(j["patches"].is_array());
    ASSERT_FALSE(j["patches"].empty()); // the two passes leave some 5 mm patches
    double lastArea = 1e300;
    for (const json& p : j["patches"]) {
        EXPECT_EQ(keysOf(p),
                  (std::set<std::string>{"area_mm2", "min_diameter_mm", "max_diameter_mm",
                                         "center_mm", "seen_after_missed"}));
        EXPECT_GE(p["min_diameter_mm"].get<double>(), 5.0);
        EXPECT_GE(p["max_diameter_mm"].get<double>(), p["min_diameter_mm"].get<double>());
        EXPECT_LE(p["area_mm2"].get<double>(), lastArea); // largest first
        lastArea = p["area_mm2"];
        EXPECT_EQ(p["center_mm"].size(), 3u);
        EXPECT_GT(p["seen_after_missed"].get<double>(), 0.0); // each was looked at
    }
    const wvc::RgbImage overview = wvc::RgbImagePng::read(out + "/overview_unseen.png");
    EXPECT_EQ(overview.width, 48);
    EXPECT_EQ(overview.height, 48);
    EXPECT_FALSE(fs::exists(study_ / "reading.json")); // the study's own reading is untouched
    EXPECT_FALSE(fs::exists(study_ / "reading.marks"));
    EXPECT_GE(r.stdoutLines.size(), 4u);
}

TEST_F(WvcReviewCli, OneDirectionWritesOnlyWhatItFlew) {
    const std::string out = scratch_ + "/forward";
    const RunResult r = runReview(
        study_.string() + " --directions forward --size 40x40 --fov 90 -o " + out, scratch_);
    ASSERT_EQ(r.exitCode, 0) << (r.stderrLines.empty() ? "" : r.stderrLines[0]);
    const json j = readJson(out + "/coverage.json");
    EXPECT_EQ(keysOf(j),
              (std::set<std::string>{"surface_area_mm2", "seen_forward", "frames", "patches"}));
    for (const json& p : j["patches"])
        EXPECT_FALSE(p.contains("seen_after_missed"));
    // One pass leaves wall unseen, and the overview shows it in the unseen colour.
    EXPECT_LT(j["seen_forward"].get<double>(), 0.97);
    const wvc::RgbImage overview = wvc::RgbImagePng::read(out + "/overview_unseen.png");
    ASSERT_EQ(overview.width, 40);
    EXPECT_GT(unseenPixels(overview), 10);
}

TEST_F(WvcReviewCli, RefusesBadArgumentsWithOneLine) {
    const std::string out = scratch_ + "/bad";
    const std::vector<std::string> bad = {
        study_.string() + " --directions sideways -o " + out,
        study_.string() + " --size 480 -o " + out,
        study_.string() + " --size 8x8 -o " + out,
        study_.string() + " --fov 5 -o " + out,
        study_.string() + " --fov wide -o " + out,
        study_.string() + " --bogus -o " + out,
        study_.string(),
        "-o " + out,
        scratch_ + "/no-such-study -o " + out,
    };
    for (const std::string& args : bad) {
        const RunResult r = runReview(args, scratch_);
        EXPECT_EQ(r.exitCode, 2) << args;
        ASSERT_EQ(r.stderrLines.size(), 1u) << args;
        EXPECT_EQ(r.stderrLines[0].rfind("wvc-review: ", 0), 0u) << r.stderrLines[0];
    }
    EXPECT_FALSE(fs::exists(out + "/coverage.json"));
    // Without a display: one line, the rendering error's exit code.
    const RunResult r = runReview(study_.string() + " -o " + out, scratch_, "DISPLAY= ");
    EXPECT_EQ(r.exitCode, 6);
    ASSERT_EQ(r.stderrLines.size(), 1u);
    EXPECT_NE(r.stderrLines[0].find("display"), std::string::npos) << r.stderrLines[0];
}
