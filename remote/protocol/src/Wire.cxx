#include "wvc/protocol/Wire.h"

#include <array>

namespace wvc::protocol {

namespace {
constexpr std::array<const char*, kCodecCount> kCodecNames = {"raw", "zlib",   "png", "jpeg",
                                                              "fs",  "fs-png", "ccc", "ccc-zlib"};
constexpr std::array<const char*, 11> kMessageNames = {
    "hello", "welcome",      "refusal",      "command-hello", "command-welcome", "command",
    "frame", "command-done", "error-report", "keep-alive",    "reading-status"};
} // namespace

const char* messageTypeName(std::uint16_t type) {
    if (type < kFirstMessageType || type > kLastMessageType)
        return "unknown";
    return kMessageNames[type - kFirstMessageType];
}

std::uint32_t maxPayloadFor(std::uint16_t type) {
    switch (static_cast<MessageType>(type)) {
    case MessageType::Frame:
        return kMaxFramePayload;
    case MessageType::Command:
        return kMaxCommandPayload;
    case MessageType::KeepAlive:
        return 0;
    case MessageType::Hello:
    case MessageType::Welcome:
    case MessageType::Refusal:
    case MessageType::CommandHello:
    case MessageType::CommandWelcome:
    case MessageType::CommandDone:
    case MessageType::ErrorReport:
    case MessageType::ReadingStatus:
        return kMaxHandshakePayload;
    }
    return 0;
}

const char* frameSizeModeName(FrameSizeMode m) {
    switch (m) {
    case FrameSizeMode::Full:
        return "full";
    case FrameSizeMode::Half:
        return "half";
    case FrameSizeMode::Auto:
        return "auto";
    }
    return "unknown";
}

std::optional<FrameSizeMode> parseFrameSizeMode(const std::string& name) {
    for (FrameSizeMode m : {FrameSizeMode::Full, FrameSizeMode::Half, FrameSizeMode::Auto})
        if (name == frameSizeModeName(m))
            return m;
    return std::nullopt;
}

const char* codecWireName(std::uint8_t codec) {
    return codec < kCodecCount ? kCodecNames[codec] : "unknown";
}

std::optional<std::uint8_t> parseCodecWireName(const std::string& name) {
    for (std::uint8_t i = 0; i < kCodecCount; ++i)
        if (name == kCodecNames[i])
            return i;
    return std::nullopt;
}

const char* refusalReasonName(RefusalReason r) {
    switch (r) {
    case RefusalReason::BadToken:
        return "bad token";
    case RefusalReason::VersionMismatch:
        return "version mismatch";
    case RefusalReason::BadHello:
        return "bad hello";
    case RefusalReason::UnknownClient:
        return "unknown client";
    case RefusalReason::ProtocolViolation:
        return "protocol violation";
    case RefusalReason::Timeout:
        return "timeout";
    case RefusalReason::Flood:
        return "flood";
    case RefusalReason::ServerFull:
        return "server full";
    case RefusalReason::ShuttingDown:
        return "shutting down";
    }
    return "unknown";
}

} // namespace wvc::protocol
