#pragma once
/// @file ServerTestSupport.h
/// @brief Test helpers for the server library: a small FrameSource double, a fixture that
/// runs a StreamServer on its own thread, and a blocking raw-socket client speaking the
/// protocol.

#include "wvc/core/FrameSource.h"
#include "wvc/protocol/MessageParser.h"
#include "wvc/server/RenderWorker.h"
#include "wvc/server/StreamServer.h"

#include <QSslCertificate>
#include <QSslSocket>
#include <QThread>

#include <atomic>
#include <deque>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

namespace wvc::test {

/// @brief Counters shared between a FakeFrameSource and the test.
struct FakeStats {
    std::atomic<int> renders{0};
    std::atomic<int> fullRenders{0};
    std::atomic<bool> wrongThread{false};
    std::atomic<int> delayMs{0};
    std::atomic<QThread*> renderThread{nullptr}; ///< where the last frame was rendered
    /// A fake reading: when on, every frame adds 1 % to "seen" (half of it forward), and
    /// `missedLeft` missed regions are shown at camera `missedCamera`, yaw 30 degrees.
    std::atomic<bool> reading{false};
    std::atomic<int> missedLeft{0};
    std::atomic<int> missedCamera{0};
    std::atomic<int> missedAsked{0};
};

/// @brief FrameSource double: the image encodes the state (red = camera index, green = 255
/// for full size, blue = 40 * main view), one marker overlay at the camera index.
class FakeFrameSource : public FrameSource {
public:
    FakeFrameSource(int cameraCount, std::shared_ptr<FakeStats> stats,
                    std::vector<bool> stops = {});
    int cameraCount() const override { return cameraCount_; }
    std::vector<bool> cameraStops() const override { return stops_; }
    ComposedFrame render(const NavigationState& state, FrameSize size, ViewType mainView) override;
    std::optional<ReadingSummary> readingSummary() const override;
    std::optional<NavigationState> missedRegionView(const NavigationState& from) override;

private:
    int cameraCount_;
    std::shared_ptr<FakeStats> stats_;
    std::vector<bool> stops_;
    QThread* thread_;
};

/// @brief A StreamServer on its own network thread, with a RenderWorker of its own.
class ServerFixture {
public:
    /// `shareNetworkThread`: the RenderWorker runs on the server's own thread (the
    /// workstation's mode) instead of a render thread of its own.
    /// `stops`: the source's cameraStops() (empty: every camera).
    explicit ServerFixture(int cameraCount = 60, ServerLimits limits = testLimits(),
                           bool shareNetworkThread = false, std::vector<bool> stops = {});
    QThread* networkThread() { return &networkThread_; }
    ~ServerFixture();
    static ServerLimits testLimits();

    std::uint16_t port() const { return port_; }
    const std::string& token() const { return token_; }
    std::shared_ptr<FakeStats> stats() const { return stats_; }
    /// True when some logged line contains `text`.
    bool logged(const std::string& text) const;
    /// How many logged lines contain `text`.
    int loggedCount(const std::string& text) const;
    int clientCount();

private:
    std::shared_ptr<FakeStats> stats_ = std::make_shared<FakeStats>();
    std::unique_ptr<RenderWorker> worker_;
    QThread networkThread_;
    QObject* anchor_ = nullptr;
    StreamServer* server_ = nullptr;
    std::uint16_t port_ = 0;
    std::string token_;
    mutable std::mutex logMutex_;
    std::vector<std::string> log_;
};

/// @brief One blocking socket with a protocol parser.
class RawChannel {
public:
    /// Plain TCP, or TLS verifying the server against `ca` when it is not empty.
    bool connectTo(std::uint16_t port, const QList<QSslCertificate>& ca = {});
    void send(const protocol::Message& message);
    void sendRaw(const std::vector<std::uint8_t>& bytes);
    /// Next message, or nothing after `timeoutMs` or when the server closed the socket.
    std::optional<protocol::Message> next(int timeoutMs = 5000);
    /// Waits until the server closes the connection; returns the last message seen before.
    bool waitClosed(int timeoutMs, std::optional<protocol::Message>* last = nullptr);
    QSslSocket& socket() { return socket_; }

private:
    QSslSocket socket_;
    protocol::MessageParser parser_{protocol::Sender::Server};
    std::deque<protocol::Message> inbox_;
};

/// @brief A protocol client with both channels.
class TestClient {
public:
    /// Hello + CommandHello; returns the Welcome (asserts inside on failure).
    protocol::Welcome connect(std::uint16_t port, const std::string& token, std::uint8_t codec = 0,
                              protocol::FrameSizeMode size = protocol::FrameSizeMode::Auto,
                              const QList<QSslCertificate>& ca = {}, std::uint8_t features = 0);
    /// Sends a command with the next sequence number; returns that number.
    std::uint32_t send(protocol::Command command);
    /// Frames until the CommandDone of `seq` (ErrorReports are collected in errors).
    std::vector<protocol::Frame> collect(std::uint32_t seq, protocol::CommandDone* done = nullptr,
                                         int timeoutMs = 10000);
    std::vector<protocol::ErrorReport> errors;
    /// ReadingStatus messages collect() met, and the frame index each followed.
    std::vector<std::pair<std::uint32_t, protocol::ReadingStatus>> readings;
    RawChannel rendering;
    RawChannel command;

private:
    std::uint32_t nextSeq_ = 1;
};

/// Convenience constructors for commands.
protocol::Command play(std::uint16_t length = 0, std::int8_t direction = 0);
protocol::Command pause(std::uint32_t frameIndex);
protocol::Command simple(protocol::CommandKind kind);
protocol::Command drag(protocol::CommandKind kind, std::vector<protocol::PenPosition> pen,
                       bool penUp = true);
/// The red channel of the top-left pixel of a raw-coded frame (the camera index % 256).
int rawRed(const protocol::Frame& frame);

} // namespace wvc::test
