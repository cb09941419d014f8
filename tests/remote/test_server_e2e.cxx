// End to end: the real wvc-server process with real rendering of the small phantom study
// (ctest fixture small_study), driven over 127.0.0.1 by a protocol client.
#include "ServerProcess.h"
#include "ServerTestSupport.h"

#include "wvc/codecs/ImageCodec.h"
#include "wvc/protocol/DragPositions.h"
#include "wvc/protocol/MessageEncoder.h"

#include <QFile>
#include <QProcess>

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <memory>

using namespace wvc;
using namespace wvc::protocol;
using namespace wvc::test;

namespace {

/// Distinct grey values in a decoded frame: a real rendering has many.
std::size_t distinctValues(const RgbImage& image) {
    std::vector<bool> seen(256, false);
    for (std::uint8_t v : image.pixels)
        seen[v] = true;
    return static_cast<std::size_t>(std::count(seen.begin(), seen.end(), true));
}

RgbImage decodeFrame(const Frame& f) {
    return makeCodec(*codecIdFromWire(f.codec))->decode(f.image, f.width, f.height);
}

} // namespace

class ServerEndToEnd : public ::testing::Test {
protected:
    static void SetUpTestSuite() {
        const std::string study = smallStudyDir();
        if (study.empty())
            return;
        server_ = std::make_unique<ServerProcess>(study, std::vector<std::string>{"--port", "0"},
                                                  scratchDir("e2e"));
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
        ASSERT_TRUE(server_ && server_->ok())
            << "wvc-server did not print its ready line: '" << (server_ ? server_->readyLine() : "")
            << "' " << (server_ ? server_->log() : "");
    }
    static std::unique_ptr<ServerProcess> server_;
};

std::unique_ptr<ServerProcess> ServerEndToEnd::server_;

TEST_F(ServerEndToEnd, ReadyLineBindsLoopbackWithARandomToken) {
    EXPECT_EQ(server_->address(), "127.0.0.1");
    EXPECT_EQ(server_->token().size(), 32u);
}

TEST_F(ServerEndToEnd, SeriesInOrderAndPauseRollsBack) {
    TestClient c;
    const Welcome w = c.connect(server_->port(), server_->token(), 3 /* jpeg */);
    EXPECT_GT(w.cameraCount, 100u);
    EXPECT_EQ(w.studyName, "small-study");
    const std::vector<Frame> still = c.collect(c.send(simple(CommandKind::Refresh)));
    ASSERT_EQ(still.size(), 1u);
    EXPECT_EQ(still[0].size, FrameSize::Full);
    const RgbImage full = decodeFrame(still[0]);
    EXPECT_EQ(full.width, 480);
    EXPECT_EQ(full.height, 576);
    EXPECT_GT(distinctValues(full), 50u);
    EXPECT_GT(still[0].renderMs, 0.0f);
    const std::vector<Frame> series = c.collect(c.send(play()));
    ASSERT_EQ(series.size(), 5u);
    for (int k = 0; k < 5; ++k) {
        EXPECT_EQ(series[k].cameraIndex, k + 1);
        EXPECT_EQ(series[k].frameIndex, still[0].frameIndex + 1 + k);
        EXPECT_EQ(series[k].size, FrameSize::Half);
        EXPECT_EQ(decodeFrame(series[k]).width, 240);
        EXPECT_FALSE(series[k].vector.empty());
    }
    const std::vector<Frame> paused = c.collect(c.send(pause(series[1].frameIndex)));
    ASSERT_EQ(paused.size(), 1u);
    EXPECT_EQ(paused[0].cameraIndex, 2);
    EXPECT_EQ(paused[0].size, FrameSize::Full);
    const std::vector<Frame> next = c.collect(c.send(play(3)));
    ASSERT_EQ(next.size(), 3u);
    EXPECT_EQ(next[0].cameraIndex, 3);
    EXPECT_EQ(next[2].cameraIndex, 5);
}

TEST_F(ServerEndToEnd, FigureSevenDragRendersEveryIntermediatePosition) {
    TestClient c;
    c.connect(server_->port(), server_->token(), 0 /* raw */);
    const std::vector<DragPoint> expected =
        intermediatePath({{85, 415}, {110, 280}, {247, 130}, {383, 115}});
    const std::vector<Frame> frames = c.collect(
        c.send(drag(CommandKind::RotateDrag, {{85, 415}, {110, 280}, {247, 130}, {383, 115}})));
    ASSERT_EQ(frames.size(), expected.size());
    ASSERT_EQ(frames.size(), 21u);
    for (std::size_t i = 0; i < frames.size(); ++i) {
        EXPECT_FLOAT_EQ(frames[i].penX, static_cast<float>(expected[i].x));
        EXPECT_FLOAT_EQ(frames[i].penY, static_cast<float>(expected[i].y));
        EXPECT_EQ(frames[i].size, i + 1 < frames.size() ? FrameSize::Half : FrameSize::Full);
    }
    // Looking around changes the endoscopic image.
    EXPECT_NE(decodeFrame(frames[0]).pixels, decodeFrame(frames[19]).pixels);
}

TEST_F(ServerEndToEnd, TwoClientsWithDifferentCodecsAtOnce) {
    TestClient a, b;
    a.connect(server_->port(), server_->token(), 2 /* png */, FrameSizeMode::Half);
    b.connect(server_->port(), server_->token(), 7 /* ccc-zlib */, FrameSizeMode::Half);
    const std::uint32_t sa = a.send(play(3));
    const std::uint32_t sb = b.send(play(3));
    const std::vector<Frame> fa = a.collect(sa);
    const std::vector<Frame> fb = b.collect(sb);
    ASSERT_EQ(fa.size(), 3u);
    ASSERT_EQ(fb.size(), 3u);
    for (int k = 0; k < 3; ++k) {
        EXPECT_EQ(fa[k].codec, 2);
        EXPECT_EQ(fb[k].codec, 7);
        EXPECT_EQ(fa[k].cameraIndex, fb[k].cameraIndex);
        EXPECT_GT(distinctValues(decodeFrame(fa[k])), 50u);
        EXPECT_EQ(decodeFrame(fb[k]).width, 240);
    }
}

TEST_F(ServerEndToEnd, WrongTokenAndHostileInputCloseOnlyTheirConnection) {
    TestClient good;
    good.connect(server_->port(), server_->token(), 3, FrameSizeMode::Half);
    RawChannel wrong;
    ASSERT_TRUE(wrong.connectTo(server_->port()));
    Hello hello;
    hello.token = "not-the-token";
    wrong.send(hello);
    std::optional<Message> last;
    EXPECT_TRUE(wrong.waitClosed(5000, &last));
    ASSERT_TRUE(last && std::holds_alternative<Refusal>(*last));
    EXPECT_EQ(std::get<Refusal>(*last).reason, RefusalReason::BadToken);
    RawChannel oversized;
    ASSERT_TRUE(oversized.connectTo(server_->port()));
    std::vector<std::uint8_t> header = MessageEncoder::encode(KeepAlive{});
    header[6] = static_cast<std::uint8_t>(MessageType::Command);
    header[10] = 0xff; // 16 MiB
    oversized.sendRaw(header);
    EXPECT_TRUE(oversized.waitClosed(5000));
    EXPECT_EQ(good.collect(good.send(play(2))).size(), 2u);
    const std::string log = server_->log();
    EXPECT_NE(log.find("wrong access token"), std::string::npos) << log;
    EXPECT_NE(log.find("oversized message"), std::string::npos) << log;
}

TEST(ServerEndToEndTls, BothChannelsOverTls) {
    if (smallStudyDir().empty())
        GTEST_SKIP() << "the small_study fixture (test-data/small-study) is missing";
    const std::string dir = scratchDir("tls");
    const std::string cert = dir + "/cert.pem", key = dir + "/key.pem";
    QProcess openssl;
    openssl.start("openssl",
                  {"req", "-x509", "-newkey", "rsa:2048", "-nodes", "-days", "1", "-subj",
                   "/CN=127.0.0.1", "-addext", "subjectAltName=IP:127.0.0.1", "-keyout",
                   QString::fromStdString(key), "-out", QString::fromStdString(cert)});
    if (!openssl.waitForFinished(30000) || openssl.exitCode() != 0)
        GTEST_SKIP() << "openssl could not make a test certificate";
    ServerProcess server(
        smallStudyDir(),
        {"--port", "0", "--token", "tls-token", "--tls-cert", cert, "--tls-key", key}, dir);
    ASSERT_TRUE(server.ok()) << server.log();
    QFile pem(QString::fromStdString(cert));
    ASSERT_TRUE(pem.open(QIODevice::ReadOnly));
    const QList<QSslCertificate> ca = QSslCertificate::fromData(pem.readAll());
    TestClient c;
    c.connect(server.port(), "tls-token", 3, FrameSizeMode::Half, ca);
    EXPECT_TRUE(c.rendering.socket().isEncrypted());
    EXPECT_TRUE(c.command.socket().isEncrypted());
    // More frames than the send limit of 3: TLS reports what it has written, too.
    EXPECT_EQ(c.collect(c.send(play(12))).size(), 12u);
    // A plain-text client gets nothing from a TLS server.
    RawChannel plain;
    ASSERT_TRUE(plain.connectTo(server.port()));
    Hello hello;
    hello.token = "tls-token";
    plain.send(hello);
    EXPECT_FALSE(plain.next(1500).has_value());
    EXPECT_EQ(server.terminate(), 0);
    EXPECT_NE(server.log().find("stopped"), std::string::npos);
}
