#include "wvc/protocol/Messages.h"

#include <array>
#include <tuple>

namespace wvc::protocol {

namespace {
constexpr std::array<const char*, kLastCommandKind> kCommandNames = {
    "play",      "pause",       "step",      "direction",   "flip",
    "main-view", "rotate-drag", "zoom-drag", "frame-size",  "series-length",
    "codec",     "refresh",     "goodbye",   "next-missed", "bookmark"};
} // namespace

const char* commandKindName(CommandKind k) {
    const auto i = static_cast<std::uint8_t>(k);
    if (i < kFirstCommandKind || i > kLastCommandKind)
        return "unknown";
    return kCommandNames[i - kFirstCommandKind];
}

bool Hello::operator==(const Hello& o) const {
    return std::tie(protocolVersion, token, sizeMode, codec, quality, mainView, seriesLength,
                    clientName, features) == std::tie(o.protocolVersion, o.token, o.sizeMode,
                                                      o.codec, o.quality, o.mainView,
                                                      o.seriesLength, o.clientName, o.features);
}

bool Welcome::operator==(const Welcome& o) const {
    return std::tie(clientId, secret, cameraCount, cameraIndex, studyName, dims, spacingMm,
                    centerlineLengthMm, serverName) ==
           std::tie(o.clientId, o.secret, o.cameraCount, o.cameraIndex, o.studyName, o.dims,
                    o.spacingMm, o.centerlineLengthMm, o.serverName);
}

bool Refusal::operator==(const Refusal& o) const {
    return reason == o.reason && text == o.text;
}

bool CommandHello::operator==(const CommandHello& o) const {
    return clientId == o.clientId && secret == o.secret;
}

bool CommandWelcome::operator==(const CommandWelcome& o) const {
    return clientId == o.clientId;
}

bool Command::operator==(const Command& o) const {
    return std::tie(kind, seq, direction, seriesLength, frameIndex, cameraIndex, mainView, sizeMode,
                    codec, quality, pen, penUp, intermediate,
                    note) == std::tie(o.kind, o.seq, o.direction, o.seriesLength, o.frameIndex,
                                      o.cameraIndex, o.mainView, o.sizeMode, o.codec, o.quality,
                                      o.pen, o.penUp, o.intermediate, o.note);
}

bool Frame::operator==(const Frame& o) const {
    return std::tie(frameIndex, stateId, commandSeq, seriesId, seriesPos, seriesCount, flags,
                    mainView, size, codec, quality, width, height, cameraIndex, direction, flipped,
                    penX, penY, renderMs, composeMs, encodeMs, image, vector) ==
           std::tie(o.frameIndex, o.stateId, o.commandSeq, o.seriesId, o.seriesPos, o.seriesCount,
                    o.flags, o.mainView, o.size, o.codec, o.quality, o.width, o.height,
                    o.cameraIndex, o.direction, o.flipped, o.penX, o.penY, o.renderMs, o.composeMs,
                    o.encodeMs, o.image, o.vector);
}

bool CommandDone::operator==(const CommandDone& o) const {
    return std::tie(seq, kind, status, framesSent, lastFrameIndex, cameraIndex, direction, flipped,
                    atEnd, mainView, sizeMode, codec, quality, seriesLength) ==
           std::tie(o.seq, o.kind, o.status, o.framesSent, o.lastFrameIndex, o.cameraIndex,
                    o.direction, o.flipped, o.atEnd, o.mainView, o.sizeMode, o.codec, o.quality,
                    o.seriesLength);
}

bool ReadingStatus::operator==(const ReadingStatus& o) const {
    return seen == o.seen && forward == o.forward && backward == o.backward;
}

bool ErrorReport::operator==(const ErrorReport& o) const {
    return code == o.code && seq == o.seq && text == o.text;
}

MessageType messageTypeOf(const Message& m) {
    // The variant's alternatives are in type-number order, starting at Hello = 1.
    return static_cast<MessageType>(m.index() + 1);
}

} // namespace wvc::protocol
