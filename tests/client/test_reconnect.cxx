/// @file test_reconnect.cxx
/// @brief What a viewer does after losing its server: the backoff between tries, and the
/// state it takes over to the new connection.

#include "wvc/client/ReconnectBackoff.h"
#include "wvc/client/SessionResume.h"

#include <gtest/gtest.h>

#include <algorithm>

namespace wvc {
namespace {

TEST(ReconnectBackoff, DoublesUpToTheCapAndStartsAgainAfterASuccess) {
    ReconnectBackoff backoff({500, 4000, 0.0});
    std::vector<int> delays;
    for (int i = 0; i < 6; ++i)
        delays.push_back(backoff.nextDelayMs());
    EXPECT_EQ(delays, (std::vector<int>{500, 1000, 2000, 4000, 4000, 4000}));
    EXPECT_EQ(backoff.attempts(), 6);
    backoff.reset();
    EXPECT_EQ(backoff.nextDelayMs(), 500);
}

TEST(ReconnectBackoff, JitterSpreadsTheTriesOfManyViewers) {
    std::vector<int> firsts;
    for (std::uint32_t seed = 1; seed <= 20; ++seed) {
        ReconnectBackoff backoff({1000, 10000, 0.2}, seed);
        const int d = backoff.nextDelayMs();
        EXPECT_GE(d, 800);
        EXPECT_LE(d, 1200);
        firsts.push_back(d);
    }
    std::sort(firsts.begin(), firsts.end());
    EXPECT_GT(firsts.back() - firsts.front(), 100) << "all viewers would knock at once";
}

TEST(SessionResume, TakesOverTheConfirmedSettingsAndTheCameraOnScreen) {
    SessionResume resume;
    EXPECT_TRUE(resume.empty());
    ViewerSettings base;
    base.token = "t";
    EXPECT_EQ(resume.helloSettings(base).mainView, base.mainView); // nothing to take over
    protocol::CommandDone done;
    done.cameraIndex = 40;
    done.direction = -1;
    done.flipped = true;
    done.mainView = ViewType::Coronal;
    done.sizeMode = protocol::FrameSizeMode::Half;
    done.codec = 2; // png
    done.quality = 60;
    done.seriesLength = 3;
    resume.record(done);
    DecodedFrame shown;
    shown.info.cameraIndex = 37; // a series plays ahead of what the last CommandDone says
    shown.info.direction = -1;
    shown.info.flipped = true;
    resume.record(shown);
    EXPECT_FALSE(resume.empty());
    EXPECT_EQ(resume.cameraIndex(), 37);
    EXPECT_EQ(resume.direction(), -1);
    EXPECT_TRUE(resume.flipped());
    const ViewerSettings s = resume.helloSettings(base);
    EXPECT_EQ(s.mainView, ViewType::Coronal);
    EXPECT_EQ(s.sizeMode, protocol::FrameSizeMode::Half);
    EXPECT_EQ(s.codec, CodecId::Png);
    EXPECT_EQ(s.quality, 60);
    EXPECT_EQ(s.seriesLength, 3);
    EXPECT_EQ(s.token, "t");
    DecodedFrame broken;
    broken.info.cameraIndex = 99;
    broken.error = "bad payload";
    resume.record(broken); // a frame that could not be shown is not where the viewer is
    EXPECT_EQ(resume.cameraIndex(), 37);
}

} // namespace
} // namespace wvc
