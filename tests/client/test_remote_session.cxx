/// @file test_remote_session.cxx
/// @brief RemoteSession against a real StreamServer: handshake, refresh, series in order,
/// pause/rollback, the Fig. 7 drag, auto size, refusals.

#include "../remote/ServerTestSupport.h"

#include "wvc/client/RemoteSession.h"

#include <QCoreApplication>
#include <QElapsedTimer>

#include <gtest/gtest.h>

#include <functional>

namespace wvc {
namespace {

using namespace protocol;

/// Runs the event loop until `done` or `timeoutMs`; returns done().
bool runUntil(const std::function<bool()>& done, int timeoutMs = 15000) {
    QElapsedTimer t;
    t.start();
    while (!done() && t.elapsed() < timeoutMs)
        QCoreApplication::processEvents(QEventLoop::AllEvents, 20);
    return done();
}

/// @brief A RemoteSession connected to a fixture server, recording what it shows.
struct Viewer {
    RemoteSession session;
    std::vector<DecodedFramePtr> shown;
    int idleCount = 0;
    bool failed = false;
    ViewerErrorKind errorKind{};
    QString error;

    explicit Viewer(const test::ServerFixture& server, ViewerSettings s = {}) {
        s.port = server.port();
        if (s.token.empty())
            s.token = server.token();
        QObject::connect(&session, &RemoteSession::frameShown,
                         [this](DecodedFramePtr f) { shown.push_back(f); });
        QObject::connect(&session, &RemoteSession::idle, [this] { ++idleCount; });
        QObject::connect(&session, &RemoteSession::failed,
                         [this](ViewerErrorKind k, const QString& m) {
                             failed = true;
                             errorKind = k;
                             error = m;
                         });
        session.start(s);
    }
    bool waitReady() {
        return runUntil([this] { return session.isReady() || failed; }) && !failed;
    }
    bool waitIdle() {
        const int before = idleCount;
        return runUntil([this, before] { return idleCount > before || failed; }) && !failed;
    }
};

ViewerSettings rawSettings(FrameSizeMode mode = FrameSizeMode::Auto) {
    ViewerSettings s;
    s.codec = CodecId::Raw;
    s.sizeMode = mode;
    return s;
}

TEST(RemoteSession, RefreshShowsOneFullStill) {
    test::ServerFixture server;
    Viewer v(server, rawSettings());
    ASSERT_TRUE(v.waitReady()) << v.error.toStdString();
    EXPECT_GT(v.session.welcome().clientId, 0u);
    v.session.refresh();
    ASSERT_TRUE(v.waitIdle()) << v.error.toStdString();
    ASSERT_EQ(v.shown.size(), 1u);
    const DecodedFrame& f = *v.shown[0];
    EXPECT_TRUE(f.info.flags & kFrameStill);
    EXPECT_EQ(f.info.size, FrameSize::Full);
    EXPECT_EQ(f.image.width, 480);
    EXPECT_EQ(f.image.height, 576);
    EXPECT_EQ(f.image.pixels[1], 255); // the double marks full frames in green
    EXPECT_EQ(f.overlays.markers.size(), 1u);
    EXPECT_EQ(v.session.stats().framesReceived, 1u);
    EXPECT_GT(v.session.stats().bytesImage, 0u);
    EXPECT_GT(v.session.stats().bytesVector, 0u);
}

TEST(RemoteSession, PlayShowsConsecutiveSeriesFramesInOrder) {
    test::ServerFixture server;
    ViewerSettings s = rawSettings();
    s.seriesLength = 5;
    Viewer v(server, s);
    ASSERT_TRUE(v.waitReady()) << v.error.toStdString();
    v.session.refresh();
    ASSERT_TRUE(v.waitIdle());
    const int start = v.shown.back()->info.cameraIndex;
    v.session.play(12);
    ASSERT_TRUE(v.waitIdle()) << v.error.toStdString();
    ASSERT_EQ(v.shown.size(), 13u);
    for (size_t i = 1; i < v.shown.size(); ++i) {
        const auto& info = v.shown[i]->info;
        EXPECT_EQ(info.frameIndex, v.shown[i - 1]->info.frameIndex + 1);
        EXPECT_EQ(info.cameraIndex, start + static_cast<int>(i));
        EXPECT_EQ(v.shown[i]->image.pixels[0], (start + i) % 256); // decoded image agrees
        EXPECT_EQ(info.size, FrameSize::Half) << "auto size: moving frames are half";
    }
    // Three series (5, 5, 2), each with its wait recorded.
    EXPECT_EQ(v.session.stats().seriesWaitS.size(), 3u);
    EXPECT_EQ(v.session.playFramesShown(), 12u);
    EXPECT_GT(v.session.stats().meanWaitS(), 0.0);
}

TEST(RemoteSession, PauseDropsUnshownFramesAndPlayContinuesAfterTheShownOne) {
    test::ServerFixture server;
    server.stats()->delayMs = 20;
    ViewerSettings s = rawSettings(FrameSizeMode::Half);
    s.seriesLength = 10;
    s.displayIntervalMs = 60; // frames arrive faster than they are shown
    Viewer v(server, s);
    ASSERT_TRUE(v.waitReady());
    v.session.play(10);
    ASSERT_TRUE(runUntil([&] { return v.shown.size() >= 3 || v.failed; }));
    v.session.pause();
    const int pausedCamera = v.shown.back()->info.cameraIndex;
    const size_t shownAtPause = v.shown.size();
    ASSERT_TRUE(v.waitIdle()) << v.error.toStdString();
    // After the pause only the still answering it is shown, at the paused camera.
    ASSERT_EQ(v.shown.size(), shownAtPause + 1);
    EXPECT_EQ(v.shown.back()->info.cameraIndex, pausedCamera);
    EXPECT_TRUE(v.shown.back()->info.flags & kFrameStill);
    EXPECT_GT(v.session.stats().framesDropped, 0u);
    v.session.play(3);
    ASSERT_TRUE(v.waitIdle());
    ASSERT_EQ(v.shown.size(), shownAtPause + 4);
    EXPECT_EQ(v.shown[shownAtPause + 1]->info.cameraIndex, pausedCamera + 1);
}

TEST(RemoteSession, FigureSevenDragShowsTwentyOneFrames) {
    test::ServerFixture server;
    Viewer v(server, rawSettings());
    ASSERT_TRUE(v.waitReady());
    v.session.drag(false, {{85, 415}, {110, 280}, {247, 130}, {383, 115}}, true);
    ASSERT_TRUE(v.waitIdle()) << v.error.toStdString();
    ASSERT_EQ(v.shown.size(), 21u);
    EXPECT_EQ(v.shown.front()->info.size, FrameSize::Half);
    EXPECT_EQ(v.shown.back()->info.size, FrameSize::Full) << "pen up: the last frame is a still";
    EXPECT_FLOAT_EQ(v.shown.back()->info.penX, 383.0f);
    EXPECT_FLOAT_EQ(v.shown.back()->info.penY, 115.0f);
}

TEST(RemoteSession, PipelinedPlayAlsoKeepsOrder) {
    test::ServerFixture server;
    ViewerSettings s = rawSettings(FrameSizeMode::Half);
    s.seriesLength = 4;
    s.pipelined = true;
    Viewer v(server, s);
    ASSERT_TRUE(v.waitReady());
    v.session.play(14);
    ASSERT_TRUE(v.waitIdle()) << v.error.toStdString();
    ASSERT_EQ(v.shown.size(), 14u);
    for (size_t i = 1; i < v.shown.size(); ++i)
        EXPECT_EQ(v.shown[i]->info.cameraIndex, v.shown[i - 1]->info.cameraIndex + 1);
}

TEST(RemoteSession, WrongTokenIsRefusedWithAClearMessage) {
    test::ServerFixture server;
    ViewerSettings s = rawSettings();
    s.token = "not-the-token";
    Viewer v(server, s);
    ASSERT_TRUE(runUntil([&] { return v.failed; }));
    EXPECT_EQ(v.errorKind, ViewerErrorKind::Refused);
    EXPECT_TRUE(v.error.contains("refused")) << v.error.toStdString();
}

TEST(RemoteSession, NoServerFailsFast) {
    std::uint16_t freePort = 0;
    {
        test::ServerFixture server;
        freePort = server.port();
    } // the server is gone; its port refuses connections
    ViewerSettings s = rawSettings();
    s.port = freePort;
    s.token = "x";
    RemoteSession session;
    bool failed = false;
    ViewerErrorKind kind{};
    QObject::connect(&session, &RemoteSession::failed, [&](ViewerErrorKind k, const QString&) {
        failed = true;
        kind = k;
    });
    session.start(s);
    ASSERT_TRUE(runUntil([&] { return failed; }, 10000));
    EXPECT_EQ(kind, ViewerErrorKind::ServerGone);
}

} // namespace
} // namespace wvc
