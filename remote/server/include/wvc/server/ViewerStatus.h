#pragma once
/// @file ViewerStatus.h
/// @brief What a StreamServer reports about one connected viewer (the workstation's viewer
/// table): who it is, what it asked for, and how many frames it gets.

#include <cstdint>
#include <string>

namespace wvc {

/// @brief A snapshot of one connected viewer, taken by StreamServer::viewers().
struct ViewerStatus {
    std::uint32_t clientId = 0;
    std::string peer;       ///< "ADDR:PORT" of its rendering channel
    std::string name;       ///< the client name from its Hello (printable, may be empty)
    std::uint8_t codec = 0; ///< its codec now (wire value, docs/PROTOCOL.md)
    std::string codecName;  ///< "raw" ... "ccc-zlib"
    std::string sizeMode;   ///< its frame size mode now: "full", "half" or "auto"
    int frameWidth = 0;     ///< of the last frame sent (0 before the first)
    int frameHeight = 0;    ///< of the last frame sent (0 before the first)
    std::uint64_t framesSent = 0;
    double framesPerSecond = 0.0; ///< frames sent in the last kRateWindowSeconds
    double bytesPerFrame = 0.0;   ///< mean Frame message size over the last kRecentFrames

    static constexpr double kRateWindowSeconds = 3.0;
    static constexpr int kRecentFrames = 30;
};

} // namespace wvc
