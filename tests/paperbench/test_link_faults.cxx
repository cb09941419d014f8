/// @file test_link_faults.cxx
/// @brief Link faults through the bench's relay between the real wvc-server and a viewer
/// session (the handheld's ReconnectingSession): a 5 s stall and a collapse to 64 kbit/s
/// are ridden out on the same connection; a drop is survived by reconnecting and resuming
/// where the viewer was. Nothing is restarted: the same server process and relay go on.

#include "PaperBenchLink.h"
#include "ServerProcess.h"

#include "wvc/client/ReconnectingSession.h"

#include <QCoreApplication>
#include <QElapsedTimer>

#include <gtest/gtest.h>

#include <functional>
#include <memory>
#include <vector>

using namespace wvc;
using namespace wvc::bench;
using namespace wvc::test;

namespace {

double nowS() {
    static QElapsedTimer clock = [] {
        QElapsedTimer t;
        t.start();
        return t;
    }();
    return clock.nsecsElapsed() / 1e9;
}

/// Runs the event loop until `done` or `timeoutMs`; returns `done()`.
bool waitFor(const std::function<bool()>& done, int timeoutMs) {
    const double end = nowS() + timeoutMs / 1000.0;
    while (!done() && nowS() < end)
        QCoreApplication::processEvents(QEventLoop::AllEvents, 20);
    return done();
}

void pumpFor(double seconds) {
    waitFor([] { return false; }, static_cast<int>(seconds * 1000));
}

} // namespace

class LinkFaults : public ::testing::Test {
protected:
    static void SetUpTestSuite() {
        if (!smallStudyDir().empty())
            server_ = std::make_unique<ServerProcess>(
                smallStudyDir(), std::vector<std::string>{"--port", "0"}, scratchDir("links"));
    }
    static void TearDownTestSuite() {
        if (server_) {
            EXPECT_EQ(server_->terminate(), 0);
        }
        server_.reset();
    }
    void SetUp() override {
        if (smallStudyDir().empty())
            GTEST_SKIP() << "the small_study fixture (test-data/small-study) is missing";
        ASSERT_TRUE(server_ && server_->ok()) << (server_ ? server_->log() : "");
        pid_ = server_->pid();
        relay_ = std::make_unique<LinkRelay>(*linkProfile("80211b"), "127.0.0.1", server_->port());
        viewer_ = std::make_unique<ReconnectingSession>();
        QObject::connect(viewer_.get(), &ReconnectingSession::sessionStarted, viewer_.get(),
                         [this](RemoteSession* s) {
                             ++sessions_;
                             QObject::connect(s, &RemoteSession::frameShown, viewer_.get(),
                                              [this](const DecodedFramePtr& f) {
                                                  shown_.push_back({nowS(), f});
                                              });
                         });
        QObject::connect(viewer_.get(), &ReconnectingSession::reconnecting, viewer_.get(),
                         [this](int, int, const QString& why) {
                             ++drops_;
                             lastWhy_ = why.toStdString();
                         });
        QObject::connect(viewer_.get(), &ReconnectingSession::ready, viewer_.get(),
                         [this](bool resumed) { resumedReady_ += resumed ? 1 : 0; });
        QObject::connect(viewer_.get(), &ReconnectingSession::failed, viewer_.get(),
                         [this](ViewerErrorKind, const QString& m) { failure_ = m.toStdString(); });
        ViewerSettings s;
        s.host = "127.0.0.1";
        s.port = relay_->port();
        s.token = server_->token();
        s.sizeMode = protocol::FrameSizeMode::Half;
        s.codec = CodecId::Jpeg;
        s.replyTimeoutMs = 30000; // a 5 s stall is well inside it
        viewer_->connectTo(s);
        ASSERT_TRUE(
            waitFor([this] { return !shown_.empty() && viewer_->session()->isIdle(); }, 60000))
            << failure_;
    }
    void TearDown() override {
        if (viewer_)
            viewer_->stop();
        pumpFor(0.2);
        viewer_.reset();
        relay_.reset();
        if (server_) {
            EXPECT_TRUE(server_->running());
            EXPECT_EQ(server_->pid(), pid_) << "the server was restarted";
        }
    }
    /// Frames shown in [fromS, toS).
    int shownBetween(double fromS, double toS) const {
        int n = 0;
        for (const auto& [at, f] : shown_)
            n += at >= fromS && at < toS ? 1 : 0;
        return n;
    }
    void playUntil(std::size_t frames) {
        viewer_->session()->play();
        ASSERT_TRUE(waitFor([&] { return shown_.size() >= frames; }, 60000)) << failure_;
    }

    static std::unique_ptr<ServerProcess> server_;
    qint64 pid_ = 0;
    std::unique_ptr<LinkRelay> relay_;
    std::unique_ptr<ReconnectingSession> viewer_;
    std::vector<std::pair<double, DecodedFramePtr>> shown_;
    int sessions_ = 0, drops_ = 0, resumedReady_ = 0;
    std::string lastWhy_, failure_;
};

std::unique_ptr<ServerProcess> LinkFaults::server_;

TEST_F(LinkFaults, AFiveSecondStallIsRiddenOutOnTheSameConnection) {
    playUntil(shown_.size() + 10);
    const double t0 = nowS();
    relay_->stall(5.0);
    pumpFor(9.0);
    const int during = shownBetween(t0 + 1.0, t0 + 4.9); // a frame in decoding may still show
    const int afterwards = shownBetween(t0 + 5.0, t0 + 9.0);
    RecordProperty("frames_during_stall", during);
    RecordProperty("frames_after_stall", afterwards);
    EXPECT_LE(during, 2);
    EXPECT_GE(afterwards, 5) << "playing did not go on after the stall";
    EXPECT_EQ(drops_, 0) << lastWhy_;
    EXPECT_EQ(sessions_, 1);
    EXPECT_TRUE(failure_.empty()) << failure_;
    EXPECT_TRUE(viewer_->session()->isPlaying());
}

TEST_F(LinkFaults, ACollapseTo64KbitPerSecondSlowsButKeepsTheSession) {
    playUntil(shown_.size() + 10);
    const double t0 = nowS();
    relay_->setRate(64000.0 / 8);
    pumpFor(8.0);
    relay_->restoreRate();
    const double t1 = nowS();
    pumpFor(5.0);
    const int slow = shownBetween(t0 + 2.0, t1);
    const int recovered = shownBetween(t1 + 2.0, t1 + 5.0);
    RecordProperty("frames_while_collapsed", slow);
    RecordProperty("frames_after_recovery", recovered);
    EXPECT_GE(slow, 1) << "nothing got through at 64 kbit/s";
    EXPECT_GT(recovered, slow) << "the rate did not recover";
    EXPECT_EQ(drops_, 0) << lastWhy_;
    EXPECT_EQ(sessions_, 1);
    EXPECT_TRUE(failure_.empty()) << failure_;
}

TEST_F(LinkFaults, ADropReconnectsAndResumesWhereTheViewerWas) {
    playUntil(shown_.size() + 8);
    viewer_->session()->pause();
    ASSERT_TRUE(waitFor([this] { return viewer_->session()->isIdle(); }, 30000));
    const int camera = shown_.back().second->info.cameraIndex;
    ASSERT_GT(camera, 0);
    const std::size_t before = shown_.size();
    relay_->drop(1.0); // every connection cut, and the link down for a second
    ASSERT_TRUE(waitFor([this] { return resumedReady_ > 0; }, 30000)) << failure_;
    ASSERT_TRUE(waitFor([&] { return shown_.size() > before; }, 30000));
    EXPECT_EQ(shown_.back().second->info.cameraIndex, camera); // resumed at the same camera
    EXPECT_GE(drops_, 1);
    EXPECT_EQ(viewer_->reconnects(), 1);
    EXPECT_GE(relay_->stats().dropped, 2); // both channels
    EXPECT_TRUE(failure_.empty()) << failure_;
    // And playing goes on from there.
    ASSERT_TRUE(waitFor([this] { return viewer_->session()->isIdle(); }, 30000));
    playUntil(shown_.size() + 5);
    EXPECT_GT(shown_.back().second->info.cameraIndex, camera);
}

int main(int argc, char** argv) {
    QCoreApplication app(argc, argv);
    ::testing::InitGoogleTest(&argc, argv);
    return RUN_ALL_TESTS();
}
