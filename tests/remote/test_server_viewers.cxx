// StreamServer::viewers(): the per-viewer snapshot the workstation's table shows (id, peer,
// codec, frame size, frames sent, rate, bytes per frame), ServerConfig::viewerDefaults, and
// the frame-rate arithmetic of the private ViewerTraffic.
#include "ServerTestSupport.h"
#include "ViewerTraffic.h"

#include "wvc/core/Error.h"

#include <QThread>

#include <gtest/gtest.h>

#include <chrono>
#include <thread>

using namespace wvc;
using namespace wvc::protocol;
using namespace wvc::test;

namespace {

/// @brief A StreamServer with a chosen config on its own network thread; viewers() is read
/// from the test thread, as the workstation's timer would from another thread than the
/// renderer's.
class ConfiguredServer {
public:
    explicit ConfiguredServer(ViewerDefaults defaults) {
        auto stats = std::make_shared<FakeStats>();
        worker_ = std::make_unique<RenderWorker>(
            [stats] { return std::make_unique<FakeFrameSource>(60, stats); });
        thread_.start();
        anchor_ = new QObject;
        anchor_->moveToThread(&thread_);
        ServerConfig config;
        config.viewerDefaults = defaults;
        config.log = [](const std::string&) {};
        QMetaObject::invokeMethod(
            anchor_,
            [this, config] {
                server_ = new StreamServer(config, *worker_);
                server_->start();
            },
            Qt::BlockingQueuedConnection);
    }
    ~ConfiguredServer() {
        QMetaObject::invokeMethod(
            anchor_, [this] { delete server_; }, Qt::BlockingQueuedConnection);
        worker_.reset();
        QMetaObject::invokeMethod(
            anchor_, [this] { delete anchor_; }, Qt::BlockingQueuedConnection);
        thread_.quit();
        thread_.wait();
    }
    StreamServer& server() { return *server_; }

private:
    std::unique_ptr<RenderWorker> worker_;
    QThread thread_;
    QObject* anchor_ = nullptr;
    StreamServer* server_ = nullptr;
};

protocol::Command codecCommand(std::uint8_t codec) {
    protocol::Command c = simple(CommandKind::Codec);
    c.codec = codec;
    c.quality = 80;
    return c;
}

} // namespace

TEST(ServerViewers, SnapshotShowsEachViewerItsCodecAndAGrowingFrameCount) {
    ConfiguredServer fixture{ViewerDefaults{}};
    StreamServer& server = fixture.server();
    EXPECT_TRUE(server.viewers().empty());
    TestClient client;
    const Welcome welcome = client.connect(server.port(), server.token(), 2, FrameSizeMode::Full);
    std::vector<ViewerStatus> viewers = server.viewers();
    ASSERT_EQ(viewers.size(), 1u);
    EXPECT_EQ(viewers[0].clientId, welcome.clientId);
    EXPECT_EQ(viewers[0].peer.rfind("127.0.0.1:", 0), 0u) << viewers[0].peer;
    EXPECT_EQ(viewers[0].codec, 2);
    EXPECT_EQ(viewers[0].codecName, "png");
    EXPECT_EQ(viewers[0].sizeMode, "full");
    EXPECT_EQ(viewers[0].framesSent, 0u);
    EXPECT_EQ(viewers[0].framesPerSecond, 0.0);

    const std::vector<Frame> first = client.collect(client.send(play(5)));
    ASSERT_EQ(first.size(), 5u);
    viewers = server.viewers();
    ASSERT_EQ(viewers.size(), 1u);
    EXPECT_EQ(viewers[0].framesSent, 5u);
    EXPECT_EQ(viewers[0].frameWidth, 480);
    EXPECT_EQ(viewers[0].frameHeight, 576);
    EXPECT_GT(viewers[0].framesPerSecond, 0.0);
    std::size_t bytes = 0;
    for (const Frame& f : first)
        bytes += f.image.size() + f.vector.size();
    EXPECT_GT(viewers[0].bytesPerFrame, double(bytes) / 5.0) << "the whole Frame message";
    EXPECT_LT(viewers[0].bytesPerFrame, double(bytes) / 5.0 + 200.0) << "header and fields only";

    client.collect(client.send(codecCommand(3)));
    ASSERT_EQ(client.collect(client.send(play(7))).size(), 7u);
    viewers = server.viewers();
    ASSERT_EQ(viewers.size(), 1u);
    EXPECT_EQ(viewers[0].framesSent, 12u);
    EXPECT_EQ(viewers[0].codecName, "jpeg") << "the viewer's own codec command counts";

    TestClient second;
    const Welcome w2 = second.connect(server.port(), server.token(), 6, FrameSizeMode::Half);
    viewers = server.viewers();
    ASSERT_EQ(viewers.size(), 2u);
    EXPECT_EQ(viewers[1].clientId, w2.clientId);
    EXPECT_EQ(viewers[1].codecName, "ccc");
    EXPECT_EQ(viewers[1].sizeMode, "half");
    client.send(simple(CommandKind::Goodbye));
    EXPECT_TRUE(client.rendering.waitClosed(3000));
    for (int i = 0; i < 100 && server.viewers().size() != 1u; ++i)
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
    viewers = server.viewers();
    ASSERT_EQ(viewers.size(), 1u);
    EXPECT_EQ(viewers[0].clientId, w2.clientId);
}

TEST(ServerViewers, DefaultsReplaceWhatTheHelloAskedFor) {
    ViewerDefaults defaults;
    defaults.codec = 7;    // ccc-zlib
    defaults.sizeMode = 1; // half
    ConfiguredServer fixture{defaults};
    TestClient client;
    client.connect(fixture.server().port(), fixture.server().token(), 0, FrameSizeMode::Full);
    const std::vector<Frame> frames = client.collect(client.send(simple(CommandKind::Refresh)));
    ASSERT_EQ(frames.size(), 1u);
    EXPECT_EQ(frames[0].codec, 7);
    EXPECT_EQ(frames[0].width, 240);
    const std::vector<ViewerStatus> viewers = fixture.server().viewers();
    ASSERT_EQ(viewers.size(), 1u);
    EXPECT_EQ(viewers[0].codecName, "ccc-zlib");
    EXPECT_EQ(viewers[0].sizeMode, "half");
    EXPECT_EQ(viewers[0].frameWidth, 240);
    client.collect(client.send(codecCommand(2)));
    EXPECT_EQ(client.collect(client.send(simple(CommandKind::Refresh))).at(0).codec, 2)
        << "after connecting, the viewer's own choice wins";
}

TEST(ServerViewers, RefusesUnknownDefaults) {
    auto stats = std::make_shared<FakeStats>();
    RenderWorker worker([stats] { return std::make_unique<FakeFrameSource>(10, stats); });
    ServerConfig config;
    config.viewerDefaults.codec = 8;
    EXPECT_THROW({ StreamServer s(config, worker); }, InputError);
    config.viewerDefaults.codec.reset();
    config.viewerDefaults.sizeMode = 3;
    EXPECT_THROW({ StreamServer s(config, worker); }, InputError);
}

TEST(ViewerTraffic, RateCountsTheLastSecondsOnly) {
    using namespace std::chrono;
    ViewerTraffic traffic;
    const auto t0 = ViewerTraffic::Clock::now();
    EXPECT_EQ(traffic.summary(t0).framesPerSecond, 0.0);
    for (int i = 0; i < 40; ++i) // 10 frames per second for 4 s, 100 bytes each
        traffic.record(240, 288, 100, t0 + milliseconds(100 * i));
    const auto last = t0 + milliseconds(3900);
    const ViewerTraffic::Summary s = traffic.summary(last);
    EXPECT_EQ(s.frames, 40u);
    EXPECT_EQ(s.width, 240);
    EXPECT_EQ(s.height, 288);
    EXPECT_NEAR(s.framesPerSecond, 31.0 / 3.0, 1e-9); // frames 9..39 lie within 3 s
    EXPECT_DOUBLE_EQ(s.bytesPerFrame, 100.0);
    EXPECT_EQ(traffic.summary(last + seconds(4)).framesPerSecond, 0.0) << "a paused viewer";
    traffic.record(480, 576, 400, last + seconds(5));
    const ViewerTraffic::Summary after = traffic.summary(last + seconds(5));
    EXPECT_EQ(after.width, 480);
    EXPECT_DOUBLE_EQ(after.bytesPerFrame, (29 * 100.0 + 400.0) / 30.0) << "the last 30 frames";
}
