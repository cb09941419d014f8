/// @file test_headless_options.cxx
/// @brief `wvc-client --headless`'s command line: every option, and each mistake in its own
/// words.

#include "HeadlessOptions.h"
#include "ParseError.h"

#include <gtest/gtest.h>

namespace {

using wvc::HeadlessOptions;

std::string headlessErrorOf(const std::vector<std::string>& args) {
    return wvc::test::parseError(wvc::parseHeadlessOptions, args);
}

TEST(HeadlessOptions, EveryOptionIsParsed) {
    const HeadlessOptions o = wvc::parseHeadlessOptions({"--headless",
                                                         "[::1]:4242",
                                                         "--token",
                                                         "T",
                                                         "--play",
                                                         "30",
                                                         "--series",
                                                         "5",
                                                         "--codec",
                                                         "png",
                                                         "--quality",
                                                         "60",
                                                         "--size",
                                                         "half",
                                                         "--main-view",
                                                         "axial",
                                                         "--drag",
                                                         "-10,20;30,-40",
                                                         "--zoom-drag",
                                                         "--pause-after",
                                                         "7",
                                                         "--pipelined",
                                                         "--display-ms",
                                                         "40",
                                                         "--save-frames",
                                                         "f",
                                                         "--save-plain-frames",
                                                         "p",
                                                         "--save-payloads",
                                                         "y",
                                                         "--stats",
                                                         "s.json",
                                                         "--timeout",
                                                         "9",
                                                         "--tls-ca",
                                                         "ca.pem",
                                                         "--tls-pin",
                                                         "AB:CD",
                                                         "--name",
                                                         "tester"});
    EXPECT_EQ(o.settings.host, "::1");
    EXPECT_EQ(o.settings.port, 4242);
    EXPECT_EQ(o.settings.token, "T");
    EXPECT_EQ(o.playFrames, 30);
    EXPECT_EQ(o.settings.seriesLength, 5);
    EXPECT_EQ(o.settings.codec, wvc::CodecId::Png);
    EXPECT_EQ(o.settings.quality, 60);
    EXPECT_EQ(o.settings.sizeMode, wvc::protocol::FrameSizeMode::Half);
    EXPECT_EQ(o.settings.mainView, wvc::ViewType::Axial);
    ASSERT_EQ(o.drag.size(), 2u);
    EXPECT_EQ(o.drag[0], (wvc::protocol::PenPosition{-10, 20}));
    EXPECT_EQ(o.drag[1], (wvc::protocol::PenPosition{30, -40}));
    EXPECT_TRUE(o.zoomDrag);
    EXPECT_EQ(o.pauseAfter, 7);
    EXPECT_TRUE(o.settings.pipelined);
    EXPECT_EQ(o.settings.displayIntervalMs, 40);
    EXPECT_EQ(o.saveFramesDir, "f");
    EXPECT_EQ(o.savePlainDir, "p");
    EXPECT_EQ(o.savePayloadsDir, "y");
    EXPECT_EQ(o.statsPath, "s.json");
    EXPECT_EQ(o.settings.replyTimeoutMs, 9000);
    EXPECT_EQ(o.settings.tls.caFile, "ca.pem");
    EXPECT_EQ(o.settings.tls.pinnedSha256, "AB:CD");
    EXPECT_TRUE(o.settings.tls.enabled);
    EXPECT_EQ(o.settings.clientName, "tester");
    EXPECT_FALSE(o.help);
}

TEST(HeadlessOptions, Defaults) {
    const HeadlessOptions o = wvc::parseHeadlessOptions({"--token", "T", "--headless", "h:1"});
    EXPECT_EQ(o.settings.host, "h");
    EXPECT_EQ(o.playFrames, 0);
    EXPECT_EQ(o.pauseAfter, -1);
    EXPECT_EQ(o.settings.displayIntervalMs, 0);
    EXPECT_EQ(o.settings.replyTimeoutMs, 120000);
    EXPECT_FALSE(o.settings.pipelined);
    EXPECT_FALSE(o.settings.tls.enabled);
    EXPECT_FALSE(o.zoomDrag);
    EXPECT_TRUE(o.drag.empty());
    EXPECT_TRUE(wvc::parseHeadlessOptions({"--headless", "h:1", "--token", "T", "--tls"})
                    .settings.tls.enabled);
}

TEST(HeadlessOptions, HelpPrintsTheUsage) {
    testing::internal::CaptureStdout();
    EXPECT_TRUE(wvc::parseHeadlessOptions({"--headless", "h:1", "--help"}).help);
    EXPECT_EQ(testing::internal::GetCapturedStdout(), wvc::headlessUsage());
}

TEST(HeadlessOptions, MistakesInItsOwnWords) {
    EXPECT_EQ(headlessErrorOf({"--headless", "h:1", "--token"}),
              "option --token is unknown or lacks its value");
    EXPECT_EQ(headlessErrorOf({"--headless", "h:1", "--bogus"}),
              "option --bogus is unknown or lacks its value");
    EXPECT_EQ(headlessErrorOf({"--bogus", "1", "--headless", "h:1"}), "unknown option --bogus");
    EXPECT_EQ(headlessErrorOf({"stray", "1", "--headless", "h:1"}), "unknown option stray");
    EXPECT_EQ(headlessErrorOf({"--token", "T"}), "--headless ADDR:PORT is required");
    EXPECT_EQ(headlessErrorOf({"--headless", "h:1"}), "--token is required");
    EXPECT_EQ(headlessErrorOf({"--headless", "h", "--token", "T"}),
              "--headless wants ADDR:PORT, not 'h'");
    EXPECT_EQ(headlessErrorOf({"--headless", "h:0", "--token", "T"}),
              "port wants a whole number in [1, 65535], not '0'");
    EXPECT_EQ(headlessErrorOf({"--headless", "h:1", "--token", "T", "--quality", "x"}),
              "--quality wants a whole number in [1, 100], not 'x'");
    EXPECT_EQ(headlessErrorOf({"--headless", "h:1", "--token", "T", "--codec", "gif"}),
              "unknown codec 'gif' (raw zlib png jpeg fs fs-png ccc ccc-zlib)");
    EXPECT_EQ(headlessErrorOf({"--headless", "h:1", "--token", "T", "--size", "big"}),
              "--size wants full, half or auto, not 'big'");
    EXPECT_EQ(headlessErrorOf({"--headless", "h:1", "--token", "T", "--main-view", "x"}),
              "unknown view 'x'");
    EXPECT_EQ(headlessErrorOf({"--headless", "h:1", "--token", "T", "--drag", "1,2"}),
              "--drag wants 2 to 64 positions");
}

} // namespace
