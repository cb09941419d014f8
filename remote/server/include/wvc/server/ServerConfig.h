#pragma once
/// @file ServerConfig.h
/// @brief Everything a StreamServer is started with: address, token, TLS files, the study's
/// summary sent in Welcome, and the hard limits that keep hostile clients bounded.

#include "wvc/server/AuthFailureThrottle.h"
#include "wvc/server/ConnectionAdmission.h"
#include "wvc/server/ViewerBookmark.h"

#include <array>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>

namespace wvc {

/// @brief The study facts a Welcome carries (the server itself only sees a FrameSource).
struct StudySummary {
    std::string name;
    std::array<std::int32_t, 3> dims{};
    std::array<float, 3> spacingMm{};
    float centerlineLengthMm = 0.0f;
};

/// @brief Hard limits per connection and per client (docs/PROTOCOL.md, "Limits").
struct ServerLimits {
    int handshakeTimeoutMs = 10000; ///< hello, and the command channel after Welcome
    int idleTimeoutMs = 120000;     ///< a connection silent this long is closed
    /// A connection whose unsent bytes make no progress this long is closed (a viewer that
    /// stopped reading, or one that is gone without a word: a half-open connection).
    int stalledSendTimeoutMs = 30000;
    /// TCP_USER_TIMEOUT and keep-alive probing of accepted sockets: the kernel gives up on a
    /// peer that acknowledges nothing for this long (0 leaves the system's defaults).
    int tcpDeadPeerMs = 30000;
    AdmissionLimits admission;             ///< open connections, in total and per address
    AuthThrottleLimits authThrottle;       ///< wrong tokens from one address
    int maxClients = 64;                   ///< sessions at once
    int maxPendingConnections = 128;       ///< connections that have not finished their hello
    int maxQueuedCommands = 256;           ///< commands waiting for the command thread, per client
    int maxMessagesPerSecond = 1000;       ///< per connection
    std::int64_t sendQueueBytes = 2 << 20; ///< unsent bytes above which rendering pauses
    /// Frames waiting in the send queue (rendered, not yet taken by the kernel) above which
    /// rendering for that viewer pauses: a viewer that stops reading, or a slow link, costs
    /// the renderer a few frames, whatever their size.
    int maxUnsentFrames = 3;
    /// SO_SNDBUF of accepted sockets: what the kernel holds beyond sendQueueBytes for a
    /// viewer that does not read (0 leaves the system's autotuning, several MiB on loopback).
    int socketSendBufferBytes = 256 << 10;
    int maxPendingFrames = 2048; ///< planned, unrendered frames per client
    int historyFrames = 4096;    ///< frame states remembered for Pause, per client
};

/// @brief Codec and frame size a server gives every new viewer (the workstation's serve panel).
///
/// A Hello always names a codec and a size mode, so "no preference" cannot be told apart on the
/// wire: a field that is set replaces what the Hello asked for when the viewer connects; an empty
/// field leaves the Hello's choice. Afterwards the viewer's own codec and frame-size commands
/// change its session as usual.
struct ViewerDefaults {
    std::optional<std::uint8_t> codec;    ///< wire value 0..7 (docs/PROTOCOL.md, codec)
    std::optional<std::uint8_t> sizeMode; ///< 0 full (480x576), 1 half (240x288), 2 auto
};

/// @brief How to run a StreamServer.
struct ServerConfig {
    std::string listenAddress = "127.0.0.1"; ///< never 0.0.0.0 unless asked for
    std::uint16_t port = 0;                  ///< 0 picks a free port
    /// The browser viewer's port (the page over HTTP, the protocol over WebSockets; https
    /// and wss with TLS), on the same address; empty: none. 0 picks a free port.
    std::optional<std::uint16_t> webPort;
    std::string token;       ///< empty: a random token per start
    std::string tlsCertPath; ///< PEM; with tlsKeyPath switches to TLS
    std::string tlsKeyPath;  ///< PEM private key (RSA or EC)
    std::string serverName = "wvc-server";
    StudySummary study;
    ServerLimits limits;
    ViewerDefaults viewerDefaults; ///< empty: every viewer's Hello decides
    /// One line per event (connections, refusals with reasons, closes). Default: stderr.
    std::function<void(const std::string&)> log;
    /// A viewer's bookmark (docs/PROTOCOL.md, Bookmark), called on the server's command
    /// thread in the order they arrive; none: bookmarks are acknowledged and dropped.
    std::function<void(const ViewerBookmark&)> onBookmark;
};

} // namespace wvc
