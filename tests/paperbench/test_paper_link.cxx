/// @file test_paper_link.cxx
/// @brief The benchmark's link simulator: bytes arrive intact and in order in both
/// directions, and the pacer's own accounting never releases more than rate*t + burst.

#include "PaperBenchLink.h"

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QTcpServer>
#include <QTcpSocket>

#include <gtest/gtest.h>

#include <memory>

namespace {

using wvc::bench::LinkProfile;
using wvc::bench::LinkRelay;
using wvc::bench::TokenPacer;

QByteArray patternBytes(int n) {
    QByteArray b(n, '\0');
    for (int i = 0; i < n; ++i)
        b[i] = static_cast<char>((i * 131 + i / 251) & 0xff);
    return b;
}

/// An echo server on 127.0.0.1 (main thread).
class EchoServer {
public:
    EchoServer() {
        QObject::connect(&server_, &QTcpServer::newConnection, &server_, [this] {
            while (QTcpSocket* s = server_.nextPendingConnection())
                QObject::connect(s, &QTcpSocket::readyRead, s, [s] { s->write(s->readAll()); });
        });
        server_.listen(QHostAddress::LocalHost, 0);
    }
    quint16 port() const { return server_.serverPort(); }

private:
    QTcpServer server_;
};

TEST(PaperLink, PacerNeverExceedsRateTimesTimePlusBurst) {
    TokenPacer pacer(1000.0, 100.0);
    double t = 10.0;
    std::size_t total = 0;
    for (int i = 0; i < 1000; ++i, t += 0.0037)
        total += pacer.grant(t, 50);
    EXPECT_EQ(total, pacer.releasedBytes());
    EXPECT_LE(pacer.maxExcessBytes(), 0.0);
    // Over 3.7 s at 1000 B/s with a 100 B bucket: at most 3800 bytes, and it keeps up.
    EXPECT_LE(total, 3800u);
    EXPECT_GE(total, 3500u);
}

TEST(PaperLink, RelayDeliversIntactInOrderAndPaced) {
    EchoServer echo;
    ASSERT_NE(echo.port(), 0);
    const LinkProfile paper = *wvc::bench::linkProfile("paper");
    EXPECT_DOUBLE_EQ(paper.bytesPerSecond, 1.0e6);
    auto relay = std::make_unique<LinkRelay>(paper, "127.0.0.1", echo.port());
    QTcpSocket client;
    client.connectToHost(QHostAddress::LocalHost, relay->port());
    ASSERT_TRUE(client.waitForConnected(5000));
    const QByteArray sent = patternBytes(200 * 1000);
    client.write(sent);
    QByteArray received;
    QElapsedTimer clock;
    clock.start();
    while (received.size() < sent.size() && clock.elapsed() < 20000) {
        // processEvents may already have read the last bytes into the client's buffer, and
        // waitForReadyRead waits for more: read what is there whatever it returns.
        QCoreApplication::processEvents(QEventLoop::AllEvents, 5);
        client.waitForReadyRead(5);
        received.append(client.readAll());
    }
    ASSERT_EQ(received.size(), sent.size());
    EXPECT_TRUE(received == sent) << "bytes changed or reordered";
    const auto stats = relay->stats();
    EXPECT_EQ(stats.bytesToServer, static_cast<std::uint64_t>(sent.size()));
    EXPECT_EQ(stats.bytesToClient, static_cast<std::uint64_t>(sent.size()));
    EXPECT_EQ(stats.connections, 1);
    EXPECT_LE(stats.maxExcessBytes, 0.0) << "the pacer released more than rate*t + burst";
}

/// Milliseconds for `bytes` bytes to go through the relay to the echo server and back.
double echoRoundTripMs(QTcpSocket& client, int bytes) {
    QElapsedTimer clock;
    clock.start();
    client.write(patternBytes(bytes));
    int received = 0;
    while (received < bytes && clock.elapsed() < 10000) {
        QCoreApplication::processEvents(QEventLoop::AllEvents, 1);
        client.waitForReadyRead(1); // as above: the bytes may be in the buffer already
        received += static_cast<int>(client.readAll().size());
    }
    return received == bytes ? clock.nsecsElapsed() / 1e6 : 1e9;
}

TEST(PaperLink, SetDelayChangesTheRoundTrip) {
    EchoServer echo;
    LinkProfile fast = *wvc::bench::linkProfile("paper");
    fast.oneWayDelayS = 0.0;
    auto relay = std::make_unique<LinkRelay>(fast, "127.0.0.1", echo.port());
    QTcpSocket client;
    client.connectToHost(QHostAddress::LocalHost, relay->port());
    ASSERT_TRUE(client.waitForConnected(5000));
    const double before = echoRoundTripMs(client, 100);
    relay->setDelay(0.040, 0.0); // 40 ms on the way to the echo server and 40 ms back
    const double after = echoRoundTripMs(client, 100);
    EXPECT_LT(before, 40.0);
    EXPECT_GE(after, 80.0) << "the delay set did not take effect";
    EXPECT_LT(after, 1000.0);
    EXPECT_DOUBLE_EQ(relay->profile().oneWayDelayS, 0.0) << "profile() keeps the run's profile";
}

TEST(PaperLink, ProfilesAreKnown) {
    for (const char* name : {"paper", "80211b", "80211n"})
        EXPECT_TRUE(wvc::bench::linkProfile(name).has_value()) << name;
    EXPECT_FALSE(wvc::bench::linkProfile("carrier-pigeon").has_value());
    EXPECT_NEAR(wvc::bench::linkProfile("80211b")->bytesPerSecond, 625000.0, 1.0);
}

} // namespace

int main(int argc, char** argv) {
    QCoreApplication app(argc, argv);
    ::testing::InitGoogleTest(&argc, argv);
    return RUN_ALL_TESTS();
}
