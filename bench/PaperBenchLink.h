#pragma once
/// @file PaperBenchLink.h
/// @brief The link simulator of `wvc-bench paper`: a TCP relay on 127.0.0.1 that paces the
/// bytes of every connection in each direction (token bucket) and adds a one-way delay with
/// jitter, between real clients and the real server (both channels, one port). It can also
/// make the link fail: drop every connection, stall, or collapse to a low rate.

#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>

class QThread;
class QObject;

namespace wvc::bench {

/// @brief A link profile: rate, bucket depth and one-way delay (with uniform jitter).
struct LinkProfile {
    std::string name;
    double bytesPerSecond = 1e6;
    double burstBytes = 8192;  ///< token bucket depth
    double oneWayDelayS = 0.0; ///< fixed part of the one-way delay
    double jitterS = 0.0;      ///< uniform extra delay in [0, jitterS]
    /// Time the viewer device spends decoding and showing each frame (ViewerSettings::
    /// deviceFrameMs), for profiles that model a device as well as a link; 0 for a PC.
    double deviceFrameS = 0.0;
};

/// `paper` (1 MB/s, 0.5 ms), `80211b` (5 Mbit/s useful, 1.5-5 ms one way), `80211n`
/// (100 Mbit/s, 1 ms one way), `pda` (the paper's PDA over 802.11b: 5 Mbit/s, 71-74.5 ms one
/// way, 100 ms per frame on the device; about 285 ms a request at series 1); empty when
/// unknown.
std::optional<LinkProfile> linkProfile(const std::string& name);

/// @brief A token bucket with its own accounting: `grant` never releases more than burst plus
/// the integral of the rate over time in all; `maxExcessBytes` checks that independently.
class TokenPacer {
public:
    TokenPacer(double bytesPerSecond, double burstBytes);
    /// Bytes (<= wanted) that may leave at time `nowS` (seconds, any monotonic clock).
    std::size_t grant(double nowS, std::size_t wanted);
    /// The rate from `nowS` on (a bandwidth collapse, and its end).
    void setRate(double nowS, double bytesPerSecond);
    double rate() const { return rate_; }
    std::uint64_t releasedBytes() const { return released_; }
    /// max over grants of released - (burst + integral of the rate); <= 0 when paced.
    double maxExcessBytes() const { return maxExcess_; }

private:
    void advance(double nowS);
    double rate_, burst_, tokens_;
    double startS_ = -1, lastS_ = 0;
    double allowed_ = 0; ///< burst + integral of the rate since the start
    std::uint64_t released_ = 0;
    double maxExcess_ = -1e300;
};

/// @brief Totals of a relay, over all its connections so far.
struct LinkStats {
    std::uint64_t bytesToServer = 0, bytesToClient = 0;
    int connections = 0;
    int dropped = 0; ///< connections cut by drop(), and those refused while the link was down
    /// The largest pacer excess seen on any direction of any connection (<= 0 when paced).
    double maxExcessBytes = -1e300;
};

class LinkRelayCore;

/// @brief Listens on 127.0.0.1 and forwards each accepted connection to target:port
/// through a paced, delayed pipe per direction. Runs on its own thread.
class LinkRelay {
public:
    LinkRelay(LinkProfile profile, std::string targetHost, std::uint16_t targetPort);
    ~LinkRelay();
    LinkRelay(const LinkRelay&) = delete;
    LinkRelay& operator=(const LinkRelay&) = delete;

    /// The port clients connect to.
    std::uint16_t port() const { return port_; }
    const LinkProfile& profile() const { return profile_; }
    LinkStats stats() const;
    /// Changes the one-way delay and jitter for the bytes sent from now on (profile() keeps
    /// the relay's profile); used by the latency sweep.
    void setDelay(double oneWayDelayS, double jitterS);

    // Faults (thread-safe; each takes effect at once on every connection).
    /// Cuts every connection (both ends reset, bytes in flight lost), as when a handheld
    /// leaves the access point; for `downS` seconds new connections are cut as they come.
    void drop(double downS = 0.0);
    /// Forwards nothing in either direction for `seconds`; the bytes wait and then go on.
    void stall(double seconds);
    /// Every connection's rate in each direction from now on, e.g. 8000 B/s (64 kbit/s)
    /// for a bandwidth collapse; restoreRate() goes back to the profile's.
    void setRate(double bytesPerSecond);
    void restoreRate() { setRate(profile_.bytesPerSecond); }

private:
    void stop();
    LinkProfile profile_;
    std::unique_ptr<QThread> thread_;
    QObject* context_ = nullptr;
    LinkRelayCore* core_ = nullptr;
    std::uint16_t port_ = 0;
};

} // namespace wvc::bench
