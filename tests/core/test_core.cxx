#include "wvc/core/AtomicFile.h"
#include "wvc/core/Error.h"
#include "wvc/core/FrameLayout.h"
#include "wvc/core/NavigationState.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace fs = std::filesystem;

TEST(FrameLayout, FullFrameMatchesPaperSizes) {
    wvc::FrameLayout l(wvc::FrameSize::Full, wvc::ViewType::Endoscopic);
    EXPECT_EQ(l.width(), 480);
    EXPECT_EQ(l.height(), 576);
    const auto main = l.tile(wvc::ViewType::Endoscopic);
    EXPECT_EQ(main.width, 480);
    EXPECT_EQ(main.height, 480);
    const auto last = l.tile(wvc::ViewType::Overview);
    EXPECT_EQ(last.x, 4 * 96);
    EXPECT_EQ(last.y, 480);
    EXPECT_EQ(last.width, 96);
}

TEST(FrameLayout, HalfFrameAndTapping) {
    wvc::FrameLayout l(wvc::FrameSize::Half, wvc::ViewType::Axial);
    EXPECT_EQ(l.width(), 240);
    EXPECT_EQ(l.height(), 288);
    const auto smalls = l.smallViews();
    EXPECT_EQ(smalls[0], wvc::ViewType::Endoscopic);
    EXPECT_EQ(smalls[1], wvc::ViewType::Cross);
    EXPECT_EQ(smalls[2], wvc::ViewType::Coronal);
    EXPECT_EQ(*l.viewAt(10, 10), wvc::ViewType::Axial);
    EXPECT_EQ(*l.viewAt(48 * 2 + 5, 250), wvc::ViewType::Coronal);
    EXPECT_FALSE(l.viewAt(240, 10).has_value());
    EXPECT_EQ(wvc::parseViewType("sagittal"), wvc::ViewType::Sagittal);
    EXPECT_FALSE(wvc::parseViewType("bogus"));
}

TEST(NavigationState, StepsClampAtEnds) {
    wvc::NavigationState s;
    EXPECT_TRUE(wvc::stepAlongCenterline(s, wvc::CenterlineStops(3)));
    EXPECT_TRUE(wvc::stepAlongCenterline(s, wvc::CenterlineStops(3)));
    EXPECT_FALSE(wvc::stepAlongCenterline(s, wvc::CenterlineStops(3)));
    EXPECT_EQ(s.cameraIndex, 2);
    s.direction = -1;
    EXPECT_TRUE(wvc::stepAlongCenterline(s, wvc::CenterlineStops(3)));
    EXPECT_EQ(s.cameraIndex, 1);
}

TEST(NavigationState, DragsRotateAndZoomWithinLimits) {
    wvc::NavigationState s;
    wvc::applyRotateDrag(s, false, -240, 0, 480);
    EXPECT_FLOAT_EQ(s.yawDeg, 90.0f);
    wvc::applyRotateDrag(s, false, 0, -100000, 480);
    EXPECT_FLOAT_EQ(s.pitchDeg, wvc::kMaxPitchDeg);
    const float before = s.viewAngleDeg;
    wvc::applyZoomDrag(s, false, -120, 480);
    EXPECT_LT(s.viewAngleDeg, before);
    wvc::NavigationState copy = s;
    EXPECT_EQ(copy, s);
}

TEST(AtomicFile, ReplacesWholeFileAndLeavesNoTemporary) {
    const fs::path dir = fs::temp_directory_path() / ("wvc-core-" + std::to_string(::getpid()));
    fs::create_directories(dir);
    const std::string path = (dir / "a.txt").string();
    wvc::writeFileAtomically(path, std::string("first"));
    wvc::writeFileAtomically(path, std::string("second"));
    std::ifstream in(path);
    std::stringstream ss;
    ss << in.rdbuf();
    EXPECT_EQ(ss.str(), "second");
    int entries = 0;
    for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir))
        ++entries;
    EXPECT_EQ(entries, 1);
    EXPECT_THROW(wvc::writeFileAtomically((dir / "no/such/dir/x").string(), std::string("x")),
                 wvc::IoError);
    fs::remove_all(dir);
}

TEST(CenterlineStops, NextStopPassesOverBridgeCameras) {
    wvc::CenterlineStops stops({true, true, false, false, true, false});
    EXPECT_EQ(stops.cameraCount(), 6);
    EXPECT_EQ(stops.skippedCount(), 3);
    EXPECT_EQ(stops.nextStop(1, 1), 4);
    EXPECT_EQ(stops.nextStop(4, -1), 1);
    EXPECT_EQ(stops.nextStop(4, 1), -1) << "camera 5 is no stop: the path ends at 4";
    EXPECT_EQ(stops.nextStop(0, -1), -1);
    EXPECT_FALSE(stops.isStop(2));
    EXPECT_FALSE(stops.isStop(6)) << "out of range";
    wvc::NavigationState s;
    s.cameraIndex = 1;
    EXPECT_TRUE(wvc::stepAlongCenterline(s, stops));
    EXPECT_EQ(s.cameraIndex, 4);
    EXPECT_FALSE(wvc::stepAlongCenterline(s, stops));
    EXPECT_EQ(s.cameraIndex, 4) << "unchanged at the end";
    s.direction = -1;
    EXPECT_TRUE(wvc::stepAlongCenterline(s, stops));
    EXPECT_EQ(s.cameraIndex, 1);
}

TEST(CenterlineStops, EveryCameraIsAStopByDefaultOrWhenNoneIs) {
    const wvc::CenterlineStops all(4);
    EXPECT_EQ(all.skippedCount(), 0);
    EXPECT_EQ(all.nextStop(0, 1), 1);
    const wvc::CenterlineStops none({false, false, false});
    EXPECT_EQ(none.skippedCount(), 0) << "a path wholly outside the lumen is still flown";
    EXPECT_EQ(none.nextStop(0, 1), 1);
}
