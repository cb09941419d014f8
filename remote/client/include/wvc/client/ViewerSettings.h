#pragma once
/// @file ViewerSettings.h
/// @brief How a handheld or headless viewer connects: server, token, what it asks for in its
/// Hello, TLS, timeouts and display pacing.

#include "wvc/codecs/CodecId.h"
#include "wvc/core/FrameLayout.h"
#include "wvc/protocol/Wire.h"

#include <cstdint>
#include <string>

namespace wvc {

/// @brief TLS on both channels. The server's certificate is verified against the system
/// CAs plus `caFile`, or, when `pinnedSha256` is set, must have exactly that SHA-256
/// fingerprint (hex, colons optional) instead.
struct ViewerTlsSettings {
    bool enabled = false;
    std::string caFile;       ///< PEM with extra trusted CA certificates
    std::string pinnedSha256; ///< fingerprint of the server certificate (DER), hex
};

/// @brief Everything a RemoteSession needs to connect and behave.
struct ViewerSettings {
    std::string host = "127.0.0.1";
    std::uint16_t port = 0;
    std::string token;
    protocol::FrameSizeMode sizeMode = protocol::FrameSizeMode::Auto;
    CodecId codec = CodecId::Jpeg;
    int quality = 75; ///< 1..100 (jpeg)
    ViewType mainView = ViewType::Endoscopic;
    int seriesLength = protocol::kDefaultSeriesLength; ///< 1..kMaxSeriesLength
    std::string clientName = "wvc-client";
    /// The local address to connect from (both channels); empty: the system's choice. The
    /// load benchmark gives each simulated handheld an address of its own (127.0.0.x).
    std::string localAddress;
    ViewerTlsSettings tls;
    int connectTimeoutMs = 10000; ///< TCP + TLS + handshake of both channels
    /// Longest silence from the server while a command is outstanding (renders are slow
    /// without a GPU, so this is generous).
    int replyTimeoutMs = 120000;
    int keepAliveMs = 15000;
    /// Minimum time between two displayed frames (0: show each as soon as it is decoded).
    int displayIntervalMs = 0;
    /// Time a slower device would spend decoding and showing each frame, simulated on the
    /// decode thread (frames queue behind it as on that device); 0 for none. Benchmarks only:
    /// `wvc-bench paper --profile pda` models the paper's PDA with it.
    int deviceFrameMs = 0;
    /// Ask for the next series as soon as the first frame of the current one has arrived
    /// (pipelined: the server renders the next one right after), instead of after it has been
    /// shown (the paper's client).
    bool pipelined = false;
    /// Ask the server for its reading status (coverage) and allow "next missed region"
    /// (protocol::kFeatureReading). A server from before that extension refuses such a
    /// Hello; the connection then tries once more without it.
    bool reading = true;
};

} // namespace wvc
