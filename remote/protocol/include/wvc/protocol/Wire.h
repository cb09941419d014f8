#pragma once
/// @file Wire.h
/// @brief The wire format of the wvc remote protocol (docs/PROTOCOL.md): the 12-byte message
/// header, the message type numbers, the hard size limits and the small enumerations that
/// travel as single bytes. Plain C++17, no Qt, no VTK.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>

namespace wvc::protocol {

/// The four bytes every message starts with: 'W' 'V' 'C' 'P'.
constexpr std::uint8_t kMagic[4] = {'W', 'V', 'C', 'P'};
/// Framing/protocol version carried in every header and in Hello.
constexpr std::uint16_t kProtocolVersion = 1;
/// magic(4) + version(u16) + type(u16) + payload length(u32), little-endian.
constexpr std::size_t kHeaderSize = 12;

/// @brief Message type numbers (u16 in the header). Which side may send which type and on
/// which channel is listed in docs/PROTOCOL.md.
enum class MessageType : std::uint16_t {
    Hello = 1,          ///< client -> server, rendering channel, first message
    Welcome = 2,        ///< server -> client, rendering channel, answer to Hello
    Refusal = 3,        ///< server -> client, either channel, then the server closes it
    CommandHello = 4,   ///< client -> server, command channel, first message
    CommandWelcome = 5, ///< server -> client, command channel, answer to CommandHello
    Command = 6,        ///< client -> server, command channel
    Frame = 7,          ///< server -> client, rendering channel
    CommandDone = 8,    ///< server -> client, rendering channel, after a command's frames
    ErrorReport = 9,    ///< server -> client, rendering channel, a non-fatal error
    KeepAlive = 10,     ///< either side, either channel, empty payload
    ReadingStatus = 11  ///< server -> client, rendering channel, to clients that asked for it
};
constexpr std::uint16_t kFirstMessageType = 1;
constexpr std::uint16_t kLastMessageType = 11;
/// Lower-case name of a message type ("hello", "frame", ...), "unknown" otherwise.
const char* messageTypeName(std::uint16_t type);

/// Hard payload limits (bytes after the header), per type. A header announcing more is a
/// protocol error before any payload byte is buffered.
constexpr std::uint32_t kMaxFramePayload = 4u * 1024u * 1024u; ///< Frame: 4 MiB
constexpr std::uint32_t kMaxCommandPayload = 64u * 1024u;      ///< Command: 64 KiB
constexpr std::uint32_t kMaxHandshakePayload = 4u * 1024u;     ///< Hello, Welcome, ...: 4 KiB
constexpr std::uint32_t kMaxVectorPayload = 1024u * 1024u;     ///< Frame's overlay bytes
/// Limits inside payloads.
constexpr std::size_t kMaxTokenBytes = 256;  ///< Hello.token
constexpr std::size_t kMaxTextBytes = 1024;  ///< any other string
constexpr std::size_t kMaxPenPositions = 64; ///< positions in one drag command
constexpr std::uint16_t kMaxSeriesLength = 64;
constexpr std::uint16_t kDefaultSeriesLength = 5;
constexpr std::size_t kSecretBytes = 16;
/// Hello.features bits: what a client understands beyond protocol 1's first messages.
/// `kFeatureReading`: ReadingStatus messages and the NextMissed command (docs/PROTOCOL.md).
constexpr std::uint8_t kFeatureReading = 1;
/// Largest payload allowed for a message type (0 for an unknown type).
std::uint32_t maxPayloadFor(std::uint16_t type);

/// @brief Frame size requested by a client: always full, always half, or the paper's
/// automatic mode (half while moving, full for a paused or final frame).
enum class FrameSizeMode : std::uint8_t { Full = 0, Half = 1, Auto = 2 };
const char* frameSizeModeName(FrameSizeMode m); ///< "full", "half", "auto"
std::optional<FrameSizeMode> parseFrameSizeMode(const std::string& name);

/// Image codec ids, one byte on the wire, numbered as wvc::CodecId in remote/codecs:
/// 0 raw, 1 zlib, 2 png, 3 jpeg, 4 fs, 5 fs-png, 6 ccc, 7 ccc-zlib.
constexpr std::uint8_t kCodecCount = 8;
const char* codecWireName(std::uint8_t codec); ///< "raw" ... "ccc-zlib", "unknown"
std::optional<std::uint8_t> parseCodecWireName(const std::string& name);

/// @brief Why the server refused a connection (Refusal.reason).
enum class RefusalReason : std::uint16_t {
    BadToken = 1,          ///< Hello.token does not match the server's access token
    VersionMismatch = 2,   ///< unsupported protocol version
    BadHello = 3,          ///< a Hello/CommandHello field is out of range
    UnknownClient = 4,     ///< CommandHello names no waiting client, or the secret is wrong
    ProtocolViolation = 5, ///< malformed message, wrong type for the channel or state
    Timeout = 6,           ///< no (complete) hello in time
    Flood = 7,             ///< too many messages or queued commands
    ServerFull = 8,        ///< too many clients
    ShuttingDown = 9       ///< the server is stopping
};
const char* refusalReasonName(RefusalReason r);

/// @brief Non-fatal error codes (ErrorReport.code); the connection stays open.
enum class ErrorCode : std::uint16_t {
    UnknownFrameIndex = 1,    ///< Pause named a frame index the server does not remember
    TooManyPendingFrames = 2, ///< the command would exceed the per-client frame budget
    RenderFailed = 3,         ///< the renderer threw; the frame was skipped
    EncodeFailed = 4          ///< the codec threw; the frame was skipped
};

} // namespace wvc::protocol
