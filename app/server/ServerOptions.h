#pragma once
/// @file ServerOptions.h
/// @brief The command line of wvc-server.

#include "wvc/rendering/WallSmoothing.h"

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace wvc {

/// @brief Parsed `wvc-server` arguments; parse() throws InputError with one sentence.
struct ServerOptions {
    std::string studyDir;
    std::string listen = "127.0.0.1";
    std::uint16_t port = 0;
    std::optional<std::uint16_t> webPort; ///< --web-port: the browser viewer's port
    std::string token;                    ///< empty: random per start
    std::string tlsCert;
    std::string tlsKey;
    std::optional<std::uint8_t> viewerCodec;     ///< codec wire value every new viewer gets
    std::optional<std::uint8_t> viewerSize;      ///< frame size mode every new viewer gets
    std::optional<int> maxConnections;           ///< open connections in all (0: no cap)
    std::optional<int> maxConnectionsPerAddress; ///< open connections from one address (0: none)
    /// --wall-smoothing: the endoscopic frames' wall smoothing (default standard).
    WallSmoothingPreset wallSmoothing = WallSmoothingPreset::Standard;
    bool help = false; ///< -h/--help: parse() printed the usage

    static ServerOptions parse(const std::vector<std::string>& args);
    static const char* usage();
};

} // namespace wvc
