// The real wvc-server (real rendering of the small phantom study) under hostile and faulty
// clients. Each attack comes from a loopback address of its own (127.0.0.2 ...), so the
// server tells it apart from the good clients on 127.0.0.1, as on a ward network. Each test
// asserts that the good clients keep at least 80 % of their frame rate (measured before and
// after the attack) and that the server's memory stays bounded.
#include "HostilePeers.h"
#include "ServerProcess.h"
#include "ServerTestSupport.h"

#include "wvc/protocol/MessageEncoder.h"

#include <gtest/gtest.h>

#include <chrono>
#include <poll.h>
#include <sys/socket.h>
#include <thread>
#include <unistd.h>

using namespace wvc;
using namespace wvc::protocol;
using namespace wvc::test;
using namespace std::chrono_literals;

namespace {

constexpr double kKept = 0.8;            ///< of the good clients' frame rate
constexpr long kSlackKiB = 48 * 1024;    ///< RSS growth allowed during an attack
constexpr long kSendQueueKiB = 2 * 1024; ///< the server's per-client send queue (2 MiB)

double nowS() {
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch())
        .count();
}

int countLines(const std::string& log, const std::string& text) {
    int n = 0;
    for (std::size_t at = log.find(text); at != std::string::npos; at = log.find(text, at + 1))
        ++n;
    return n;
}

void expectHeldUp(const UnderAttack& r, long extraKiB = 0) {
    ::testing::Test::RecordProperty("fps_without", std::to_string(r.baseline()));
    ::testing::Test::RecordProperty("fps_with", std::to_string(r.during()));
    ::testing::Test::RecordProperty("rss_growth_kib", std::to_string(r.rssMaxKiB - r.rssBeforeKiB));
    EXPECT_GT(r.baseline(), 0.0) << r.describe();
    EXPECT_GE(r.kept(), kKept) << r.describe();
    EXPECT_LE(r.rssMaxKiB - r.rssBeforeKiB, kSlackKiB + extraKiB) << r.describe();
    std::cerr << r.describe() << "\n";
}

Hello helloWith(const std::string& token) {
    Hello hello;
    hello.token = token;
    hello.clientName = "hostile";
    return hello;
}

} // namespace

class ServerUnderAttack : public ::testing::Test {
protected:
    static void SetUpTestSuite() {
        if (!smallStudyDir().empty())
            server_ = std::make_unique<ServerProcess>(
                smallStudyDir(), std::vector<std::string>{"--port", "0"}, scratchDir("attack"));
    }
    static void TearDownTestSuite() {
        if (server_) {
            EXPECT_EQ(server_->terminate(), 0) << server_->log();
        }
        server_.reset();
    }
    void SetUp() override {
        if (smallStudyDir().empty())
            GTEST_SKIP() << "the small_study fixture (test-data/small-study) is missing";
        ASSERT_TRUE(server_ && server_->ok()) << (server_ ? server_->log() : "");
        if (fullFrameS_ == 0) {
            fullFrameS_ = frameSeconds(FrameSizeMode::Full, 0);
            halfFrameS_ = frameSeconds(FrameSizeMode::Half, 3);
        }
        good_ = std::make_unique<GoodClients>(server_->port(), server_->token());
    }
    void TearDown() override {
        good_.reset();
        EXPECT_TRUE(server_->running()) << server_->log();
    }
    /// Two rounds of 2.5 s windows (see runAfterBurst).
    UnderAttack run(const std::function<void(const std::atomic<bool>&)>& attack) {
        return measureUnderAttack(*good_, server_->pid(), attack, 2.5, 0.75);
    }
    /// For attackers that ask for frames and then never read them. They first get their
    /// fair share of the renderer, as any new viewer would, until their unsent frames reach
    /// the send queue's limit (3 frames, plus what the kernel buffers take); what is measured
    /// is what holds after that. The settling time is that burst at this machine's render
    /// speed: `frames` full frames in all, with the good clients' frames in between.
    /// Two rounds of 3 s windows: a stall of the machine itself (a shared CI host) then
    /// weighs on a sixth of what is measured with the attack, not on all of it.
    UnderAttack runAfterBurst(const std::function<void(const std::atomic<bool>&)>& attack,
                              int frames) {
        const double settle = 1.5 * (frames * fullFrameS_ + frames * halfFrameS_) + 0.5;
        ::testing::Test::RecordProperty("settle_s", std::to_string(settle));
        return measureUnderAttack(*good_, server_->pid(), attack, 3.0, settle, 2);
    }
    /// Render + compose + encode time of one frame as the server reports it.
    static double frameSeconds(FrameSizeMode size, std::uint8_t codec) {
        TestClient probe;
        probe.connect(server_->port(), server_->token(), codec, size);
        const std::vector<Frame> f = probe.collect(probe.send(simple(CommandKind::Refresh)));
        return f.empty() ? 1.0 : (f[0].renderMs + f[0].composeMs + f[0].encodeMs) / 1000.0;
    }
    static double fullFrameS_, halfFrameS_;
    static std::unique_ptr<ServerProcess> server_;
    std::unique_ptr<GoodClients> good_;
};

std::unique_ptr<ServerProcess> ServerUnderAttack::server_;
double ServerUnderAttack::fullFrameS_ = 0, ServerUnderAttack::halfFrameS_ = 0;

TEST_F(ServerUnderAttack, ClientsThatNeverRead) {
    constexpr int kGreedy = 3;
    const UnderAttack r = runAfterBurst(
        [port = server_->port(), token = server_->token()](const std::atomic<bool>& stop) {
            std::vector<std::unique_ptr<RawSession>> greedy;
            for (int i = 0; i < kGreedy; ++i) {
                greedy.push_back(std::make_unique<RawSession>());
                ASSERT_TRUE(greedy.back()->open("127.0.0.2", port, token));
                for (int k = 0; k < 3; ++k) // 192 raw full frames of 829 KB each, never read
                    greedy.back()->send(play(64));
            }
            while (!stop) {
                for (auto& g : greedy) // alive and talking, just not reading
                    sendAll(g->command, MessageEncoder::encode(KeepAlive{}));
                std::this_thread::sleep_for(200ms);
            }
        },
        kGreedy * 4);
    expectHeldUp(r, kGreedy * (kSendQueueKiB + 2 * 1024)); // each may fill its queue
}

TEST_F(ServerUnderAttack, SlowLoris) {
    const UnderAttack r = run([port = server_->port()](const std::atomic<bool>& stop) {
        std::vector<int> silent, dribbling;
        for (int i = 0; i < 20; ++i) {
            silent.push_back(connectFrom("127.0.0.3", port));
            dribbling.push_back(connectFrom("127.0.0.3", port));
        }
        const std::vector<std::uint8_t> hello = MessageEncoder::encode(helloWith("x"));
        for (std::size_t at = 0; !stop && at < hello.size(); ++at) {
            for (int fd : dribbling) // one byte a second
                ::send(fd, &hello[at], 1, MSG_NOSIGNAL);
            for (int i = 0; i < 10 && !stop; ++i)
                std::this_thread::sleep_for(100ms);
        }
        for (int fd : silent)
            ::close(fd);
        for (int fd : dribbling)
            ::close(fd);
    });
    expectHeldUp(r);
    // The handshake times out after about 10 s, however slowly the bytes keep coming.
    const double start = nowS();
    const int silent = connectFrom("127.0.0.3", server_->port());
    const int dribbling = connectFrom("127.0.0.3", server_->port());
    ASSERT_GE(silent, 0);
    ASSERT_GE(dribbling, 0);
    const std::vector<std::uint8_t> hello = MessageEncoder::encode(helloWith("x"));
    double silentClosedS = -1, dribblingClosedS = -1;
    for (std::size_t at = 0; nowS() - start < 15 && (silentClosedS < 0 || dribblingClosedS < 0);
         ++at) {
        ::send(dribbling, &hello[at % hello.size()], 1, MSG_NOSIGNAL);
        if (silentClosedS < 0 && closedByPeer(silent, 500))
            silentClosedS = nowS() - start;
        if (dribblingClosedS < 0 && closedByPeer(dribbling, 500))
            dribblingClosedS = nowS() - start;
    }
    ::close(silent);
    ::close(dribbling);
    EXPECT_GE(silentClosedS, 9.0);
    EXPECT_LE(silentClosedS, 12.0);
    EXPECT_GE(dribblingClosedS, 9.0);
    EXPECT_LE(dribblingClosedS, 12.0);
    EXPECT_NE(server_->log().find("no hello within the handshake timeout"), std::string::npos);
}

TEST_F(ServerUnderAttack, HalfOpenConnections) {
    std::atomic<int> halfClosedEnded{0}, halfClosed{0};
    const UnderAttack r = runAfterBurst(
        [&, port = server_->port(), token = server_->token()](const std::atomic<bool>& stop) {
            // Gone without a word: handshake done, a series asked for, then nothing at all.
            std::vector<std::unique_ptr<RawSession>> vanished, halfClosedSessions;
            for (int i = 0; i < 4; ++i) {
                vanished.push_back(std::make_unique<RawSession>());
                ASSERT_TRUE(vanished.back()->open("127.0.0.4", port, token));
                vanished.back()->send(play(64));
            }
            // Half-closed: the client's side sends its FIN and reads no more.
            for (int i = 0; i < 4; ++i) {
                auto& h = halfClosedSessions.emplace_back(std::make_unique<RawSession>());
                ASSERT_TRUE(h->open("127.0.0.4", port, token));
                h->send(play(64));
                ::shutdown(h->command, SHUT_WR);
                ::shutdown(h->rendering, SHUT_WR);
                ++halfClosed;
            }
            for (auto& h : halfClosedSessions)
                halfClosedEnded += closedByPeer(h->rendering, 3000) ? 1 : 0;
            while (!stop)
                std::this_thread::sleep_for(50ms);
        },
        4 * 4); // the half-closed ones are ended at once
    expectHeldUp(r, 4 * (kSendQueueKiB + 2 * 1024));
    EXPECT_GT(halfClosed.load(), 0);
    EXPECT_EQ(halfClosedEnded.load(), halfClosed.load()); // the server ends each such session
}

TEST_F(ServerUnderAttack, FiveHundredSimultaneousConnects) {
    std::atomic<int> opened{0};
    bool newcomerServed = false;
    const UnderAttack r = run([&, port = server_->port()](const std::atomic<bool>& stop) {
        std::vector<int> storm;
        for (int i = 0; i < 500; ++i) { // all at once: non-blocking connects
            const int fd = connectFrom("127.0.0.5", port, false);
            if (fd >= 0)
                storm.push_back(fd);
        }
        opened = static_cast<int>(storm.size());
        while (!stop)
            std::this_thread::sleep_for(50ms);
        for (int fd : storm)
            ::close(fd);
    });
    expectHeldUp(r);
    EXPECT_EQ(opened.load(), 500);
    // The caps refused most of them at once, and said so in a bounded number of lines.
    const std::string log = server_->log();
    EXPECT_NE(log.find("connections from 127.0.0.5"), std::string::npos) << log;
    EXPECT_LE(countLines(log, "over the caps so far"), 12);
    // A viewer from another address is served during a storm as well.
    Attack storm([port = server_->port()](const std::atomic<bool>& stop) {
        std::vector<int> fds;
        for (int i = 0; i < 500; ++i)
            fds.push_back(connectFrom("127.0.0.5", port, false));
        while (!stop)
            std::this_thread::sleep_for(50ms);
        for (int fd : fds)
            ::close(fd);
    });
    std::this_thread::sleep_for(300ms);
    TestClient newcomer;
    newcomer.connect(server_->port(), server_->token(), 3, FrameSizeMode::Half);
    newcomerServed = newcomer.collect(newcomer.send(play(2))).size() == 2;
    storm.stop();
    EXPECT_TRUE(newcomerServed);
}

TEST_F(ServerUnderAttack, WrongTokensInALoop) {
    std::atomic<int> attempts{0};
    std::atomic<double> slowestAnswerS{0};
    const UnderAttack r = run([&, port = server_->port()](const std::atomic<bool>& stop) {
        const std::vector<std::uint8_t> hello = MessageEncoder::encode(helloWith("guess"));
        std::vector<std::thread> guessers;
        for (int t = 0; t < 4; ++t)
            guessers.emplace_back([&, port] {
                while (!stop) {
                    const int fd = connectFrom("127.0.0.6", port);
                    if (fd < 0)
                        continue;
                    const double sent = nowS();
                    sendAll(fd, hello);
                    pollfd p{fd, POLLIN, 0};
                    while (!stop && ::poll(&p, 1, 100) == 0) {
                    }
                    MessageParser parser(Sender::Server);
                    const std::optional<Message> m =
                        stop ? std::nullopt : receive(fd, parser, 1000);
                    ::close(fd);
                    ++attempts;
                    if (m && std::holds_alternative<Refusal>(*m)) {
                        const double took = nowS() - sent;
                        if (took > slowestAnswerS)
                            slowestAnswerS = took;
                    }
                }
            });
        for (auto& g : guessers)
            g.join();
    });
    expectHeldUp(r);
    // Slowed down: after the first few, each wrong token waits longer for its answer.
    EXPECT_GE(slowestAnswerS.load(), 1.0) << attempts.load() << " attempts";
    // Logged, in a bounded number of lines (the 1st, 2nd, 4th, 8th ... failure).
    const std::string log = server_->log();
    const int lines = countLines(log, "wrong access token from 127.0.0.6");
    EXPECT_GE(lines, 1) << log;
    EXPECT_LE(lines, 8) << attempts.load() << " attempts";
    EXPECT_NE(log.find("answered after"), std::string::npos);
    // The right token from the same address is not held up.
    TestClient sameAddress;
    sameAddress.connect(server_->port(), server_->token(), 3, FrameSizeMode::Half);
    EXPECT_EQ(sameAddress.collect(sameAddress.send(play(2))).size(), 2u);
}

TEST_F(ServerUnderAttack, TruncatedAndOversizedMessagesMidFrame) {
    std::atomic<int> oversizedCut{0}, rounds{0};
    const UnderAttack r =
        run([&, port = server_->port(), token = server_->token()](const std::atomic<bool>& stop) {
            std::vector<std::unique_ptr<RawSession>> stuck;
            while (!stop) {
                // A session's command channel breaks off in the middle of a message.
                auto truncated = std::make_unique<RawSession>();
                if (!truncated->open("127.0.0.7", port, token))
                    continue;
                std::vector<std::uint8_t> bytes = MessageEncoder::encode(play(5));
                bytes.resize(bytes.size() / 2);
                sendAll(truncated->command, bytes);
                if (stuck.size() < 4)
                    stuck.push_back(std::move(truncated)); // some stay open, waiting forever
                // Another sends a header that announces far more than a command may be.
                RawSession oversized;
                if (!oversized.open("127.0.0.7", port, token))
                    continue;
                Command codec = simple(CommandKind::Codec); // a good message first
                codec.quality = 50;
                oversized.send(codec);
                std::vector<std::uint8_t> header = MessageEncoder::encode(KeepAlive{});
                header[6] = static_cast<std::uint8_t>(MessageType::Command);
                header[10] = 0xff; // 16 MiB
                sendAll(oversized.command, header);
                oversizedCut += closedByPeer(oversized.rendering, 3000) ? 1 : 0;
                ++rounds;
            }
        });
    expectHeldUp(r);
    EXPECT_GT(rounds.load(), 0);
    EXPECT_EQ(oversizedCut.load(), rounds.load());
    EXPECT_NE(server_->log().find("oversized message"), std::string::npos);
}
