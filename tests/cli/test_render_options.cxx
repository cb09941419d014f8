/// @file test_render_options.cxx
/// @brief wvc-render's command line: every option, and each mistake in its own words.

#include "ParseError.h"
#include "RenderOptions.h"

#include <gtest/gtest.h>

namespace {

using wvc::RenderOptions;

std::string renderErrorOf(const std::vector<std::string>& args) {
    return wvc::test::parseError(RenderOptions::parse, args);
}

TEST(RenderOptions, EveryOptionIsParsed) {
    const RenderOptions o = RenderOptions::parse(
        {"study", "--view", "axial", "--frames", "2:5", "--size", "64x32", "-o", "out",
         "--main-view", "overview", "--overlay", "--no-skip", "--mapper", "vtk", "--direction",
         "backward", "--wall-smoothing", "off"});
    EXPECT_EQ(o.studyDir, "study");
    EXPECT_FALSE(o.composed);
    EXPECT_EQ(o.view, wvc::ViewType::Axial);
    EXPECT_EQ(o.firstFrame, 2);
    EXPECT_EQ(o.endFrame, 5);
    EXPECT_EQ(o.width, 64);
    EXPECT_EQ(o.height, 32);
    EXPECT_EQ(o.outDir, "out");
    EXPECT_EQ(o.mainView, wvc::ViewType::Overview);
    EXPECT_TRUE(o.overlay);
    EXPECT_FALSE(o.skipping);
    EXPECT_TRUE(o.vtkMapper);
    EXPECT_EQ(o.direction, -1);
    EXPECT_EQ(o.wallSmoothing, wvc::WallSmoothingPreset::Off);
    EXPECT_FALSE(o.help);
}

TEST(RenderOptions, DefaultsAndTheComposedFrame) {
    const RenderOptions o =
        RenderOptions::parse({"--view", "composed", "--frames", "0:1", "--output", "out", "s"});
    EXPECT_TRUE(o.composed);
    EXPECT_EQ(o.frameSize, wvc::FrameSize::Full);
    EXPECT_EQ(o.width, 480);
    EXPECT_EQ(o.mainView, wvc::ViewType::Endoscopic);
    EXPECT_FALSE(o.overlay);
    EXPECT_TRUE(o.skipping);
    EXPECT_FALSE(o.vtkMapper);
    EXPECT_EQ(o.direction, 1);
    EXPECT_EQ(o.wallSmoothing, wvc::WallSmoothingPreset::Standard);
    EXPECT_EQ(RenderOptions::parse({"s", "--view", "composed", "--frames", "0:1", "-o", "o",
                                    "--size", "half", "--direction", "forward", "--mapper", "wvc"})
                  .frameSize,
              wvc::FrameSize::Half);
}

TEST(RenderOptions, HelpPrintsTheUsage) {
    testing::internal::CaptureStdout();
    EXPECT_TRUE(RenderOptions::parse({"study", "--help"}).help);
    EXPECT_EQ(testing::internal::GetCapturedStdout(), std::string(RenderOptions::usage()) + "\n");
}

TEST(RenderOptions, MistakesInItsOwnWords) {
    const std::vector<std::string> ok = {"s",      "--view", "axial", "--frames", "0:1",
                                         "--size", "8x8",    "-o",    "out"};
    auto with = [&ok](std::vector<std::string> more) {
        std::vector<std::string> all = ok;
        all.insert(all.end(), more.begin(), more.end());
        return renderErrorOf(all);
    };
    EXPECT_EQ(with({"--frames"}), "--frames needs a value");
    EXPECT_EQ(with({"-o"}), "-o needs a value");
    EXPECT_EQ(with({"--bogus"}), "unknown option '--bogus'");
    EXPECT_EQ(with({"other"}), "unexpected argument 'other'");
    EXPECT_EQ(with({"--view", "nonsense"}), "--view must be endoscopic, cross, axial, coronal, "
                                            "sagittal or overview, got 'nonsense'");
    EXPECT_EQ(with({"--main-view", "x"}), "--main-view must be endoscopic, cross, axial, "
                                          "coronal, sagittal or overview, got 'x'");
    EXPECT_EQ(with({"--frames", "5:2"}), "--frames A:B needs A < B, got '5:2'");
    EXPECT_EQ(with({"--frames", "5"}), "--frames must be A:B (camera positions A to B-1), got '5'");
    EXPECT_EQ(with({"--size", "64"}), "--size must be WxH (e.g. 480x480), got '64'");
    EXPECT_EQ(with({"--mapper", "foo"}), "--mapper must be wvc or vtk, got 'foo'");
    EXPECT_EQ(with({"--direction", "up"}), "--direction must be forward or backward, got 'up'");
    EXPECT_EQ(with({"--wall-smoothing", "max"}),
              "--wall-smoothing must be off, low, standard or high, got 'max'");
    EXPECT_EQ(renderErrorOf({"--view", "axial"}), "missing the STUDY folder argument");
    EXPECT_EQ(renderErrorOf({"s", "--frames", "0:1"}), "missing --view");
    EXPECT_EQ(renderErrorOf({"s", "--view", "axial"}), "missing --frames A:B");
    EXPECT_EQ(renderErrorOf({"s", "--view", "axial", "--frames", "0:1"}), "missing -o OUT_DIR");
    EXPECT_EQ(renderErrorOf({"s", "--view", "axial", "--frames", "0:1", "-o", "o"}),
              "missing --size WxH");
    EXPECT_EQ(
        renderErrorOf({"s", "--view", "composed", "--frames", "0:1", "-o", "o", "--size", "9x9"}),
        "--size of a composed frame must be 480x576 or 240x288");
}

} // namespace
