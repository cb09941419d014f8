#pragma once
/// @file HostilePeers.h
/// @brief Misbehaving clients for the tests against the real server, on plain POSIX sockets
/// bound to a loopback source address of their own (127.0.0.2, ...), so that the server
/// tells them apart from the good clients on 127.0.0.1; attacks on threads of their own;
/// and the measures the tests compare: the good clients' frame rate and the server's RSS.

#include "ServerTestSupport.h"

#include "wvc/protocol/Messages.h"

#include <atomic>
#include <cstdint>
#include <deque>
#include <functional>
#include <optional>
#include <string>
#include <thread>
#include <vector>

namespace wvc::test {

/// A TCP socket from `source` to 127.0.0.1:`port`; -1 on failure. Non-blocking sockets
/// return at once with the connect in progress.
int connectFrom(const std::string& source, std::uint16_t port, bool blocking = true);
/// Writes all of `bytes` (blocking socket); false on an error.
bool sendAll(int fd, const std::vector<std::uint8_t>& bytes);
/// The next message on a blocking socket within `timeoutMs`, or none (timeout, close, error).
std::optional<protocol::Message> receive(int fd, protocol::MessageParser& parser, int timeoutMs);
/// True when the peer closed `fd` (reads EOF or a reset) within `timeoutMs`.
bool closedByPeer(int fd, int timeoutMs);

/// @brief A raw session with both channels up (Hello, Welcome, CommandHello,
/// CommandWelcome), whose owner then misbehaves.
struct RawSession {
    int rendering = -1;
    int command = -1;
    protocol::Welcome welcome;
    /// Opens both channels from `source`; false when the server did not welcome it.
    bool open(const std::string& source, std::uint16_t port, const std::string& token,
              protocol::FrameSizeMode size = protocol::FrameSizeMode::Full);
    /// Sends a command on the command channel.
    bool send(const protocol::Command& command);
    void close();
    ~RawSession() { close(); }
};

/// @brief Runs `body(stop)` on a thread of its own until stop() or destruction.
class Attack {
public:
    explicit Attack(std::function<void(const std::atomic<bool>& stop)> body);
    ~Attack() { stop(); }
    void stop();

private:
    std::atomic<bool> stop_{false};
    std::thread thread_;
};

/// @brief Samples a process's RSS every 100 ms on a thread while it lives.
class RssWatch {
public:
    explicit RssWatch(qint64 pid);
    ~RssWatch();
    long maxKiB() const { return max_.load(); }

private:
    qint64 pid_;
    std::atomic<bool> stop_{false};
    std::atomic<long> max_{0};
    std::thread thread_;
};

/// @brief Good clients playing series of 2 half frames, each with the next series asked for
/// before the current one is in (so the renderer always has their work), turning at either
/// end of the path.
class GoodClients {
public:
    /// `count` clients on 127.0.0.1, JPEG half frames.
    GoodClients(std::uint16_t port, const std::string& token, int count = 2);
    /// Frames per second over about `seconds` (all clients together).
    double fps(double seconds);

private:
    void ask(std::size_t client);
    std::vector<std::unique_ptr<TestClient>> clients_;
    std::vector<int> direction_;
    std::vector<std::deque<std::uint32_t>> waiting_;
};

/// @brief The comparison every hostile-client test makes: the good clients' rate in windows
/// without and with the attack, interleaved (so that a change in the machine's other load
/// falls on both), and the server's memory while it runs.
struct UnderAttack {
    std::vector<double> without, with;
    long rssBeforeKiB = 0, rssMaxKiB = 0;
    double baseline() const;
    double during() const;
    /// during / baseline
    double kept() const { return baseline() > 0 ? during() / baseline() : 0.0; }
    std::string describe() const;
};

/// Windows of `windowS` seconds without and with the attack, `rounds` times, and one more
/// without. Each "with" starts `attack` afresh, lets it settle for `settleS`, measures, and
/// stops it.
UnderAttack measureUnderAttack(GoodClients& good, qint64 serverPid,
                               const std::function<void(const std::atomic<bool>&)>& attack,
                               double windowS = 2.0, double settleS = 1.0, int rounds = 2);

} // namespace wvc::test
