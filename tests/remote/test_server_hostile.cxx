// Hostile and careless clients: each closes only its own connection (with a logged reason)
// while a well-behaved client keeps getting frames; a stalled client does not hold others up.
#include "HostilePeers.h"
#include "ServerTestSupport.h"

#include "wvc/protocol/MessageEncoder.h"

#include <gtest/gtest.h>

#include <QElapsedTimer>

#include <functional>
#include <thread>

using namespace wvc;
using namespace wvc::protocol;
using namespace wvc::test;

namespace {

std::vector<std::uint8_t> header(std::uint16_t type, std::uint32_t length) {
    std::vector<std::uint8_t> h(kMagic, kMagic + 4);
    for (std::uint8_t b :
         {std::uint8_t{1}, std::uint8_t{0}, static_cast<std::uint8_t>(type), std::uint8_t{0}})
        h.push_back(b);
    for (int i = 0; i < 4; ++i)
        h.push_back(static_cast<std::uint8_t>((length >> (8 * i)) & 0xff));
    return h;
}

/// The good client still gets a complete series.
void expectStillServed(TestClient& good) {
    const std::vector<Frame> frames = good.collect(good.send(play(2)));
    EXPECT_EQ(frames.size(), 2u);
}

/// Runs `attack` on a fresh connection and expects it closed with `reason`.
void expectRefused(ServerFixture& server, TestClient& good, RefusalReason reason,
                   const std::function<void(RawChannel&)>& attack, const std::string& logText) {
    SCOPED_TRACE(refusalReasonName(reason));
    RawChannel bad;
    ASSERT_TRUE(bad.connectTo(server.port()));
    attack(bad);
    std::optional<Message> last;
    EXPECT_TRUE(bad.waitClosed(4000, &last));
    ASSERT_TRUE(last && std::holds_alternative<Refusal>(*last));
    EXPECT_EQ(std::get<Refusal>(*last).reason, reason);
    EXPECT_TRUE(server.logged(logText)) << logText;
    expectStillServed(good);
}

} // namespace

TEST(ServerHostile, WrongTokenIsRefusedAndLogged) {
    ServerFixture server;
    TestClient good;
    good.connect(server.port(), server.token());
    expectRefused(
        server, good, RefusalReason::BadToken,
        [](RawChannel& bad) {
            Hello hello;
            hello.token = "guess";
            bad.send(hello);
        },
        "wrong access token");
    EXPECT_EQ(server.clientCount(), 1);
}

TEST(ServerHostile, MalformedInputClosesOnlyThatConnection) {
    ServerFixture server;
    TestClient good;
    good.connect(server.port(), server.token());
    const auto raw = [](std::vector<std::uint8_t> bytes) {
        return [bytes](RawChannel& bad) { bad.sendRaw(bytes); };
    };
    expectRefused(server, good, RefusalReason::ProtocolViolation,
                  raw(header(static_cast<std::uint16_t>(MessageType::Command), 0x7fffffff)),
                  "oversized message");
    expectRefused(server, good, RefusalReason::ProtocolViolation, raw(header(77, 4)),
                  "unknown message type");
    expectRefused(server, good, RefusalReason::ProtocolViolation,
                  raw(header(static_cast<std::uint16_t>(MessageType::Frame), 10)),
                  "unexpected message type");
    expectRefused(server, good, RefusalReason::ProtocolViolation,
                  raw(std::vector<std::uint8_t>(64, 'A')), "bad magic");
    Command early = play();
    expectRefused(server, good, RefusalReason::ProtocolViolation,
                  raw(MessageEncoder::encode(early)), "expected a hello, got command");
}

TEST(ServerHostile, CommandChannelNeedsAKnownIdAndItsSecret) {
    ServerFixture server;
    TestClient good;
    const Welcome w = good.connect(server.port(), server.token());
    expectRefused(
        server, good, RefusalReason::UnknownClient,
        [](RawChannel& bad) {
            bad.send(CommandHello{4242, Secret{}});
        },
        "unknown client id");
    expectRefused(
        server, good, RefusalReason::UnknownClient,
        [&w](RawChannel& bad) {
            bad.send(CommandHello{w.clientId, Secret{}});
        },
        "wrong secret");
    expectRefused(
        server, good, RefusalReason::UnknownClient,
        [&w](RawChannel& bad) {
            bad.send(CommandHello{w.clientId, w.secret});
        },
        "already has a command channel");
}

TEST(ServerHostile, SlowLorisAndFloodsAreCut) {
    ServerFixture server;
    TestClient good;
    good.connect(server.port(), server.token());
    // Half a hello, then nothing: the handshake timeout (1.5 s in tests) closes it.
    expectRefused(
        server, good, RefusalReason::Timeout,
        [](RawChannel& bad) {
            Hello hello;
            hello.token = "x";
            std::vector<std::uint8_t> bytes = MessageEncoder::encode(hello);
            bytes.resize(bytes.size() / 2);
            bad.sendRaw(bytes);
        },
        "no hello within the handshake timeout");
    // Thousands of keep-alives in one go.
    expectRefused(
        server, good, RefusalReason::Flood,
        [](RawChannel& bad) {
            std::vector<std::uint8_t> bytes;
            for (int i = 0; i < 3000; ++i)
                MessageEncoder::encodeInto(KeepAlive{}, bytes);
            bad.sendRaw(bytes);
        },
        "messages per second");
}

TEST(ServerHostile, HelloWithoutCommandChannelTimesOut) {
    ServerFixture server;
    RawChannel lonely;
    ASSERT_TRUE(lonely.connectTo(server.port()));
    Hello hello;
    hello.token = server.token();
    lonely.send(hello);
    std::optional<Message> last;
    EXPECT_TRUE(lonely.waitClosed(4000, &last));
    ASSERT_TRUE(last && std::holds_alternative<Refusal>(*last));
    EXPECT_EQ(std::get<Refusal>(*last).reason, RefusalReason::Timeout);
    EXPECT_EQ(server.clientCount(), 0);
}

TEST(ServerHostile, StalledClientDoesNotSlowAnother) {
    ServerFixture server(400);
    TestClient stalled, busy;
    stalled.connect(server.port(), server.token(), 0, FrameSizeMode::Full); // raw: 829 KB/frame
    busy.connect(server.port(), server.token(), 0, FrameSizeMode::Half);
    stalled.rendering.socket().setReadBufferSize(1); // stop reading the rendering channel
    for (int i = 0; i < 40; ++i)
        stalled.send(play(5));
    std::vector<Frame> got;
    for (int i = 0; i < 30; ++i) {
        const std::vector<Frame> series = busy.collect(busy.send(play(5)));
        got.insert(got.end(), series.begin(), series.end());
    }
    ASSERT_EQ(got.size(), 150u);
    for (std::size_t i = 0; i < got.size(); ++i)
        EXPECT_EQ(got[i].cameraIndex, static_cast<int>(i) + 1);
    // The stalled client asked for 200 full frames; rendering for it stopped once its
    // unsent frames reached the limit of 3 (plus what the kernel buffers took).
    const int stalledFrames = server.stats()->fullRenders.load();
    RecordProperty("stalled_frames_rendered", stalledFrames);
    EXPECT_LE(stalledFrames, 6); // a few frames, whatever their size
    EXPECT_GT(stalledFrames, 0);
    EXPECT_EQ(server.clientCount(), 2);
}

TEST(ServerHostile, ConnectionFloodIsBounded) {
    ServerLimits limits = ServerFixture::testLimits();
    limits.maxPendingConnections = 4;
    ServerFixture server(60, limits);
    TestClient good;
    good.connect(server.port(), server.token());
    std::vector<std::unique_ptr<RawChannel>> idle;
    for (int i = 0; i < 4; ++i) {
        idle.push_back(std::make_unique<RawChannel>());
        ASSERT_TRUE(idle.back()->connectTo(server.port()));
    }
    RawChannel extra;
    ASSERT_TRUE(extra.connectTo(server.port()));
    std::optional<Message> last;
    EXPECT_TRUE(extra.waitClosed(1000, &last)); // at once, well before the handshake timeout
    ASSERT_TRUE(last && std::holds_alternative<Refusal>(*last));
    EXPECT_EQ(std::get<Refusal>(*last).reason, RefusalReason::ServerFull);
    expectStillServed(good);
}

TEST(ServerHostile, ClientThatSendsButNeverReadsIsCut) {
    ServerLimits limits = ServerFixture::testLimits();
    limits.sendQueueBytes = 1 << 20;
    limits.maxPendingFrames = 20;
    limits.maxQueuedCommands = 50; // so at most 70 results may wait
    ServerFixture server(400, limits);
    TestClient good, greedy;
    good.connect(server.port(), server.token());
    greedy.connect(server.port(), server.token(), 0, FrameSizeMode::Full);
    greedy.rendering.socket().setReadBufferSize(1); // never reads its frames
    for (int i = 0; i < 4; ++i)
        greedy.send(play(5));
    // Small batches, so the command queue itself never fills: the results do.
    for (int i = 0; i < 100 && greedy.command.socket().state() == QAbstractSocket::ConnectedState;
         ++i) {
        Command codec = simple(CommandKind::Codec);
        codec.codec = 1;
        codec.quality = 50;
        greedy.send(codec);
        if (i % 10 == 9)
            QThread::msleep(30);
    }
    std::optional<Message> last;
    EXPECT_TRUE(greedy.command.waitClosed(5000, &last));
    // The Refusal may be lost: data the client still sends after the close makes the server's
    // TCP stack reset the connection. The server's log says why it closed.
    if (last && std::holds_alternative<Refusal>(*last)) {
        EXPECT_EQ(std::get<Refusal>(*last).reason, RefusalReason::Flood);
    }
    EXPECT_TRUE(server.logged("results waiting for a client that does not read"));
    expectStillServed(good);
    EXPECT_EQ(server.clientCount(), 1);
}

TEST(ServerHostile, ConnectionsPerAddressAreCapped) {
    ServerLimits limits = ServerFixture::testLimits();
    limits.admission = {0, 3};
    ServerFixture server(60, limits);
    TestClient good; // two connections from 127.0.0.1
    good.connect(server.port(), server.token());
    auto third = std::make_unique<RawChannel>();
    ASSERT_TRUE(third->connectTo(server.port()));
    RawChannel fourth;
    ASSERT_TRUE(fourth.connectTo(server.port()));
    std::optional<Message> last;
    EXPECT_TRUE(fourth.waitClosed(1000, &last)); // at once
    ASSERT_TRUE(last && std::holds_alternative<Refusal>(*last));
    EXPECT_EQ(std::get<Refusal>(*last).reason, RefusalReason::ServerFull);
    EXPECT_EQ(std::get<Refusal>(*last).text, "more than 3 connections from 127.0.0.1");
    EXPECT_TRUE(server.logged("over the caps"));
    // Another address is not held up by this one's connections.
    RawSession other;
    EXPECT_TRUE(other.open("127.0.0.2", server.port(), server.token()));
    other.close();
    expectStillServed(good);
    // A connection that goes away gives its place back.
    third.reset();
    QThread::msleep(300);
    RawChannel again;
    ASSERT_TRUE(again.connectTo(server.port()));
    Hello hello;
    hello.token = server.token();
    again.send(hello);
    const std::optional<Message> answer = again.next(3000);
    EXPECT_TRUE(answer && std::holds_alternative<Welcome>(*answer));
}

TEST(ServerHostile, RepeatedWrongTokensAreSlowedDownAndLoggedSparingly) {
    ServerLimits limits = ServerFixture::testLimits();
    limits.authThrottle = {1, 300, 1200, 60000, 100};
    ServerFixture server(60, limits);
    std::vector<double> answeredAfterS;
    for (int i = 0; i < 7; ++i) {
        RawChannel bad;
        ASSERT_TRUE(bad.connectTo(server.port()));
        Hello hello;
        hello.token = "guess-" + std::to_string(i);
        QElapsedTimer t;
        t.start();
        bad.send(hello);
        const std::optional<Message> m = bad.next(5000);
        ASSERT_TRUE(m && std::holds_alternative<Refusal>(*m));
        EXPECT_EQ(std::get<Refusal>(*m).reason, RefusalReason::BadToken);
        answeredAfterS.push_back(t.elapsed() / 1000.0);
    }
    EXPECT_LT(answeredAfterS[0], 0.25);
    EXPECT_GE(answeredAfterS[1], 0.28); // then 0.3, 0.6, 1.2, 1.2 ... s
    EXPECT_GE(answeredAfterS[2], 0.58);
    EXPECT_GE(answeredAfterS[3], 1.15);
    EXPECT_GE(answeredAfterS[6], 1.15);
    EXPECT_LT(answeredAfterS[6], 2.5);
    // Failures 1, 2 and 4 are logged, the others not: a loop cannot flood the log.
    EXPECT_EQ(server.loggedCount("wrong access token from 127.0.0.1"), 3);
    EXPECT_TRUE(server.logged("(failure 4; answered after 1200 ms)"));
    // The right token is answered at once, and ends the run.
    QElapsedTimer t;
    t.start();
    TestClient good;
    good.connect(server.port(), server.token());
    EXPECT_LT(t.elapsed(), 1000);
    expectStillServed(good);
}

TEST(ServerHostile, AViewerThatStopsReadingIsClosedAfterTheStallTimeout) {
    ServerLimits limits = ServerFixture::testLimits();
    limits.stalledSendTimeoutMs = 1500;
    ServerFixture server(400, limits);
    TestClient good;
    good.connect(server.port(), server.token());
    RawSession greedy; // raw full frames, never read
    ASSERT_TRUE(greedy.open("127.0.0.2", server.port(), server.token()));
    greedy.send(play(20));
    QElapsedTimer t;
    t.start();
    while (server.clientCount() > 1 && t.elapsed() < 8000) {
        sendAll(greedy.command, MessageEncoder::encode(KeepAlive{})); // it does talk
        QThread::msleep(100);
    }
    EXPECT_EQ(server.clientCount(), 1);
    EXPECT_TRUE(server.logged("unsent bytes for 1 s (not reading, or gone)"));
    expectStillServed(good);
}
