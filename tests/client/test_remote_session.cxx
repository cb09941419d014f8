/// @file test_remote_session.cxx
/// @brief RemoteSession against a real StreamServer: handshake, refresh, series in order,
/// pause/rollback, the Fig. 7 drag, auto size, refusals.

#include "../remote/ServerTestSupport.h"

#include "wvc/client/RemoteSession.h"

#include "wvc/protocol/MessageEncoder.h"

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QTcpServer>
#include <QTcpSocket>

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

TEST(RemoteSession, ShowsTheServersReadingAndAsksForTheNextMissedRegion) {
    test::ServerFixture server;
    server.stats()->reading = true;
    server.stats()->missedLeft = 1;
    server.stats()->missedCamera = 33;
    Viewer v(server, rawSettings());
    std::vector<ReadingStatus> statuses;
    QObject::connect(&v.session, &RemoteSession::readingChanged,
                     [&statuses](const ReadingStatus& r) { statuses.push_back(r); });
    ASSERT_TRUE(v.waitReady()) << v.error.toStdString();
    EXPECT_TRUE(v.session.readingAvailable());
    EXPECT_FALSE(v.session.readingStatus().has_value()); // none before the first frame
    v.session.refresh();
    ASSERT_TRUE(v.waitIdle());
    v.session.play(4);
    ASSERT_TRUE(v.waitIdle());
    ASSERT_GE(statuses.size(), 5u);
    EXPECT_GT(statuses.back().seen, statuses.front().seen);
    ASSERT_TRUE(v.session.readingStatus().has_value());
    EXPECT_EQ(v.session.readingStatus()->seen, statuses.back().seen);
    v.session.nextMissedRegion();
    ASSERT_TRUE(v.waitIdle());
    EXPECT_EQ(v.shown.back()->info.cameraIndex, 33);
    EXPECT_EQ(v.session.lastDone().kind, CommandKind::NextMissed);
    EXPECT_EQ(v.session.lastDone().status, CommandStatus::Ok);
    v.session.nextMissedRegion(); // none left: rejected, nothing shown
    ASSERT_TRUE(v.waitIdle());
    EXPECT_EQ(v.session.lastDone().status, CommandStatus::Rejected);
    EXPECT_EQ(v.shown.back()->info.cameraIndex, 33);
}

TEST(RemoteSession, AClientThatDoesNotAskGetsNoReading) {
    test::ServerFixture server;
    server.stats()->reading = true;
    ViewerSettings s = rawSettings();
    s.reading = false; // what a viewer from before the extension sends
    Viewer v(server, s);
    int statuses = 0;
    QObject::connect(&v.session, &RemoteSession::readingChanged, [&statuses] { ++statuses; });
    ASSERT_TRUE(v.waitReady()) << v.error.toStdString();
    EXPECT_FALSE(v.session.readingAvailable());
    v.session.refresh();
    ASSERT_TRUE(v.waitIdle());
    v.session.play(3);
    ASSERT_TRUE(v.waitIdle());
    EXPECT_EQ(v.shown.size(), 4u);
    EXPECT_EQ(statuses, 0);
    EXPECT_FALSE(v.session.readingStatus().has_value());
}

/// @brief A server of the first protocol, as far as the handshake: it refuses a Hello with
/// the features byte (its parser finds a trailing byte) and welcomes one without.
class FirstProtocolServer {
public:
    FirstProtocolServer() {
        server_.listen(QHostAddress::LocalHost, 0);
        QObject::connect(&server_, &QTcpServer::newConnection, [this] {
            while (QTcpSocket* socket = server_.nextPendingConnection()) {
                auto parser = std::make_shared<MessageParser>(Sender::Client);
                QObject::connect(socket, &QTcpSocket::readyRead, [this, socket, parser] {
                    const QByteArray bytes = socket->readAll();
                    ParseResult r = parser->feed(
                        reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
                    for (const Message& m : r.messages)
                        answer(*socket, m);
                });
            }
        });
    }
    std::uint16_t port() const { return server_.serverPort(); }
    std::vector<std::uint8_t> hellosFeatures; ///< the features of each Hello seen

private:
    void send(QTcpSocket& socket, const Message& m) {
        const std::vector<std::uint8_t> bytes = MessageEncoder::encode(m);
        socket.write(reinterpret_cast<const char*>(bytes.data()),
                     static_cast<qint64>(bytes.size()));
    }
    void answer(QTcpSocket& socket, const Message& m) {
        if (const auto* hello = std::get_if<Hello>(&m)) {
            hellosFeatures.push_back(hello->features);
            if (hello->features != 0) {
                send(socket, Refusal{RefusalReason::ProtocolViolation,
                                     "trailing bytes: 1 bytes after the last field"});
                socket.disconnectFromHost();
                return;
            }
            Welcome w;
            w.clientId = 7;
            w.cameraCount = 10;
            send(socket, w);
        } else if (std::holds_alternative<CommandHello>(m)) {
            send(socket, CommandWelcome{7});
        }
    }
    QTcpServer server_;
};

TEST(RemoteSession, AnOlderServerIsAskedAgainWithoutTheFeaturesByte) {
    FirstProtocolServer old;
    ViewerSettings s = rawSettings();
    s.port = old.port();
    s.token = "t";
    RemoteSession session;
    bool failed = false;
    QObject::connect(&session, &RemoteSession::failed, [&failed] { failed = true; });
    session.start(s);
    ASSERT_TRUE(runUntil([&] { return session.isReady() || failed; }));
    EXPECT_FALSE(failed);
    EXPECT_EQ(old.hellosFeatures, (std::vector<std::uint8_t>{kFeatureReading, 0}));
    EXPECT_FALSE(session.readingAvailable());
    EXPECT_EQ(session.welcome().clientId, 7u);
}

} // namespace
} // namespace wvc
