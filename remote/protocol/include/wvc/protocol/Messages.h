#pragma once
/// @file Messages.h
/// @brief The messages of the wvc remote protocol as plain structs; docs/PROTOCOL.md gives
/// the byte layout of each. All positions are in FULL-frame pixels (480 x 576 space).

#include "wvc/core/FrameLayout.h"
#include "wvc/protocol/Wire.h"

#include <array>
#include <cstdint>
#include <string>
#include <variant>
#include <vector>

namespace wvc::protocol {

using Secret = std::array<std::uint8_t, kSecretBytes>;

/// @brief Client -> server, first message on the rendering channel.
struct Hello {
    std::uint16_t protocolVersion = kProtocolVersion;
    std::string token; ///< the server's access token, <= kMaxTokenBytes
    FrameSizeMode sizeMode = FrameSizeMode::Auto;
    std::uint8_t codec = 3;    ///< jpeg
    std::uint8_t quality = 75; ///< 1..100, used by lossy codecs
    ViewType mainView = ViewType::Endoscopic;
    std::uint16_t seriesLength = kDefaultSeriesLength; ///< 1..kMaxSeriesLength
    std::string clientName;                            ///< free text for logs, <= kMaxTextBytes
    /// kFeature* bits; 0 leaves the byte off the wire (a Hello as before the extension).
    std::uint8_t features = 0;
    bool operator==(const Hello& o) const;
};

/// @brief Server -> client on the rendering channel: the study is attached.
struct Welcome {
    std::uint32_t clientId = 0;
    Secret secret{}; ///< random per client; the command channel must present it
    std::uint32_t cameraCount = 0;
    std::int32_t cameraIndex = 0; ///< where the client's navigation starts
    std::string studyName;
    std::array<std::int32_t, 3> dims{};
    std::array<float, 3> spacingMm{};
    float centerlineLengthMm = 0.0f;
    std::string serverName;
    bool operator==(const Welcome& o) const;
};

/// @brief Server -> client, either channel; the server closes the channel after it.
struct Refusal {
    RefusalReason reason = RefusalReason::ProtocolViolation;
    std::string text;
    bool operator==(const Refusal& o) const;
};

/// @brief Client -> server, first message on the command channel.
struct CommandHello {
    std::uint32_t clientId = 0;
    Secret secret{};
    bool operator==(const CommandHello& o) const;
};

/// @brief Server -> client on the command channel: both channels are up.
struct CommandWelcome {
    std::uint32_t clientId = 0;
    bool operator==(const CommandWelcome& o) const;
};

/// @brief What a Command asks for.
enum class CommandKind : std::uint8_t {
    Play = 1,          ///< render the next series (direction, seriesLength)
    Pause = 2,         ///< roll back to frameIndex (the frame on screen), answer one still
    Step = 3,          ///< jump to cameraIndex, answer one still
    Direction = 4,     ///< set the navigation direction (+1 / -1); no frame
    Flip = 5,          ///< turn the view by 180 degrees; answer one still
    MainView = 6,      ///< set the main view; answer one still
    RotateDrag = 7,    ///< pen positions; intermediate frames (paper section 5)
    ZoomDrag = 8,      ///< pen positions; intermediate frames
    FrameSize = 9,     ///< set sizeMode; no frame
    SeriesLength = 10, ///< set the default series length; no frame
    Codec = 11,        ///< set codec and quality; no frame
    Refresh = 12,      ///< render the current state once (the first rendering request)
    Goodbye = 13,      ///< the client leaves; the server closes both channels
    NextMissed = 14,   ///< look at the next missed region of the reading; answer one still
    /// the frame on screen (frameIndex) is a view to review: the server hands its state to the
    /// reader's findings list (a bookmark); no frame.
    Bookmark = 15
};
constexpr std::uint8_t kFirstCommandKind = 1;
constexpr std::uint8_t kLastCommandKind = 15;
const char* commandKindName(CommandKind k); ///< "play", "pause", ...

/// @brief A pen position in full-frame pixels.
struct PenPosition {
    std::int16_t x = 0;
    std::int16_t y = 0;
    bool operator==(const PenPosition& o) const { return x == o.x && y == o.y; }
};

/// @brief Client -> server on the command channel. Only the fields of its kind travel;
/// the others keep their defaults after parsing.
struct Command {
    CommandKind kind = CommandKind::Refresh;
    std::uint32_t seq = 0;                        ///< client sequence number, echoed in frames/done
    std::int8_t direction = 0;                    ///< Play: +1/-1, 0 keeps; Direction: +1/-1
    std::uint16_t seriesLength = 0;               ///< Play: 0 = session's; SeriesLength: 1..64
    std::uint32_t frameIndex = 0;                 ///< Pause, Bookmark
    std::int32_t cameraIndex = 0;                 ///< Step
    ViewType mainView = ViewType::Endoscopic;     ///< MainView
    FrameSizeMode sizeMode = FrameSizeMode::Auto; ///< FrameSize
    std::uint8_t codec = 3;                       ///< Codec
    std::uint8_t quality = 75;                    ///< Codec, 1..100
    std::vector<PenPosition> pen;                 ///< drags: p0..pm, 2..kMaxPenPositions
    bool penUp = true; ///< drags: the drag ends here, so its last frame is a still
    /// drags: intermediate positions between pen events (paper section 5); false renders
    /// one frame per pen position after the first (the paper's baseline)
    bool intermediate = true;
    std::string note; ///< Bookmark: the viewer's words, <= kMaxTextBytes (may be empty)
    bool operator==(const Command& o) const;
};

/// Drag flag bits (the first field of a drag command).
constexpr std::uint8_t kDragPenUp = 1;
constexpr std::uint8_t kDragNoIntermediate = 2;

/// Frame.flags bits.
constexpr std::uint8_t kFrameStill = 1;         ///< paused/final frame (full size in auto mode)
constexpr std::uint8_t kFrameLastOfCommand = 2; ///< no more frames for this command
constexpr std::uint8_t kFrameEndOfPath = 4;     ///< the camera reached the end of the centerline
constexpr std::uint8_t kFrameHasPen = 8;        ///< penX/penY hold the drag position rendered

/// @brief Server -> client on the rendering channel: one composed, encoded frame.
struct Frame {
    std::uint32_t frameIndex = 0;  ///< per client, increasing; Pause names it
    std::uint32_t stateId = 0;     ///< per client; changes whenever the navigation state does
    std::uint32_t commandSeq = 0;  ///< the Command that produced it
    std::uint32_t seriesId = 0;    ///< per client, one per frame-producing command
    std::uint16_t seriesPos = 1;   ///< k of ...
    std::uint16_t seriesCount = 1; ///< ... N frames planned for this command
    std::uint8_t flags = 0;        ///< kFrame* bits
    ViewType mainView = ViewType::Endoscopic;
    FrameSize size = FrameSize::Full;
    std::uint8_t codec = 0;
    std::uint8_t quality = 0;
    std::uint16_t width = 0;
    std::uint16_t height = 0;
    std::int32_t cameraIndex = 0;
    std::int8_t direction = 1;
    bool flipped = false;
    float penX = 0.0f, penY = 0.0f; ///< with kFrameHasPen: the (intermediate) pen position
    float renderMs = 0.0f, composeMs = 0.0f, encodeMs = 0.0f;
    std::vector<std::uint8_t> image;  ///< codec payload (remote/codecs)
    std::vector<std::uint8_t> vector; ///< encodeOverlays payload (remote/codecs)
    bool operator==(const Frame& o) const;
};

/// @brief Command outcome (CommandDone.status).
enum class CommandStatus : std::uint8_t { Ok = 0, Rejected = 1, Cancelled = 2 };

/// @brief Server -> client on the rendering channel, after the last frame of a command (or
/// at once for a command without frames): the series-end marker and the session's state.
struct CommandDone {
    std::uint32_t seq = 0;
    CommandKind kind = CommandKind::Refresh;
    CommandStatus status = CommandStatus::Ok;
    std::uint32_t framesSent = 0;     ///< frames sent for this command
    std::uint32_t lastFrameIndex = 0; ///< index of the last frame sent to this client so far
    std::int32_t cameraIndex = 0;     ///< navigation state after the command
    std::int8_t direction = 1;
    bool flipped = false;
    bool atEnd = false; ///< the next Play in this direction would produce no frame
    ViewType mainView = ViewType::Endoscopic;
    FrameSizeMode sizeMode = FrameSizeMode::Auto;
    std::uint8_t codec = 0;
    std::uint8_t quality = 0;
    std::uint16_t seriesLength = kDefaultSeriesLength;
    bool operator==(const CommandDone& o) const;
};

/// @brief Server -> client on the rendering channel: something failed but the session goes on.
struct ErrorReport {
    ErrorCode code = ErrorCode::RenderFailed;
    std::uint32_t seq = 0; ///< the command concerned, 0 if none
    std::string text;
    bool operator==(const ErrorReport& o) const;
};

/// @brief Either side, either channel; keeps idle connections open (empty payload).
struct KeepAlive {
    bool operator==(const KeepAlive&) const { return true; }
};

/// @brief Server -> client on the rendering channel, only to clients whose Hello had
/// kFeatureReading: how much of the colon wall the study's reading has seen (fractions 0..1),
/// sent before the first frame and after every frame that changed it.
struct ReadingStatus {
    float seen = 0.0f;     ///< by any frame
    float forward = 0.0f;  ///< by the forward pass
    float backward = 0.0f; ///< by the backward pass
    bool operator==(const ReadingStatus& o) const;
};

/// @brief Any one message.
using Message = std::variant<Hello, Welcome, Refusal, CommandHello, CommandWelcome, Command, Frame,
                             CommandDone, ErrorReport, KeepAlive, ReadingStatus>;
/// The header type number of a message.
MessageType messageTypeOf(const Message& m);

} // namespace wvc::protocol
