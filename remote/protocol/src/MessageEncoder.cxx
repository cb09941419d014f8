#include "wvc/protocol/MessageEncoder.h"

#include "ByteWriter.h"
#include "FieldChecks.h"

#include "wvc/core/Error.h"

namespace wvc::protocol {

namespace {

void check(const std::string& problem, const char* what) {
    if (!problem.empty())
        throw ProtocolError(std::string("protocol: cannot encode ") + what + ": " + problem);
}

void writeSecret(ByteWriter& w, const Secret& s) {
    w.bytes(s.data(), s.size());
}

void writeView(ByteWriter& w, ViewType v) {
    w.u8(static_cast<std::uint8_t>(v));
}

void writeBody(ByteWriter& w, const Hello& h) {
    check(helloProblem(h), "hello");
    w.u16(h.protocolVersion);
    w.string(h.token, kMaxTokenBytes);
    w.u8(static_cast<std::uint8_t>(h.sizeMode));
    w.u8(h.codec);
    w.u8(h.quality);
    writeView(w, h.mainView);
    w.u16(h.seriesLength);
    w.string(h.clientName, kMaxTextBytes);
    if (h.features != 0) // optional: a Hello without features is byte for byte protocol 1's
        w.u8(h.features);
}

void writeBody(ByteWriter& w, const Welcome& m) {
    w.u32(m.clientId);
    writeSecret(w, m.secret);
    w.u32(m.cameraCount);
    w.i32(m.cameraIndex);
    w.string(m.studyName, kMaxTextBytes);
    for (std::int32_t d : m.dims)
        w.i32(d);
    for (float s : m.spacingMm)
        w.f32(s);
    w.f32(m.centerlineLengthMm);
    w.string(m.serverName, kMaxTextBytes);
}

void writeBody(ByteWriter& w, const Refusal& m) {
    w.u16(static_cast<std::uint16_t>(m.reason));
    w.string(m.text, kMaxTextBytes);
}

void writeBody(ByteWriter& w, const CommandHello& m) {
    w.u32(m.clientId);
    writeSecret(w, m.secret);
}

void writeBody(ByteWriter& w, const CommandWelcome& m) {
    w.u32(m.clientId);
}

void writeCommandFields(ByteWriter& w, const Command& c) {
    switch (c.kind) {
    case CommandKind::Play:
        w.i8(c.direction);
        w.u16(c.seriesLength);
        break;
    case CommandKind::Pause:
        w.u32(c.frameIndex);
        break;
    case CommandKind::Step:
        w.i32(c.cameraIndex);
        break;
    case CommandKind::Direction:
        w.i8(c.direction);
        break;
    case CommandKind::MainView:
        writeView(w, c.mainView);
        break;
    case CommandKind::RotateDrag:
    case CommandKind::ZoomDrag:
        w.u8(static_cast<std::uint8_t>((c.penUp ? kDragPenUp : 0) |
                                       (c.intermediate ? 0 : kDragNoIntermediate)));
        w.u16(static_cast<std::uint16_t>(c.pen.size()));
        for (const PenPosition& p : c.pen) {
            w.i16(p.x);
            w.i16(p.y);
        }
        break;
    case CommandKind::FrameSize:
        w.u8(static_cast<std::uint8_t>(c.sizeMode));
        break;
    case CommandKind::SeriesLength:
        w.u16(c.seriesLength);
        break;
    case CommandKind::Codec:
        w.u8(c.codec);
        w.u8(c.quality);
        break;
    case CommandKind::Flip:
    case CommandKind::Refresh:
    case CommandKind::Goodbye:
    case CommandKind::NextMissed:
        break;
    case CommandKind::Bookmark:
        w.u32(c.frameIndex);
        w.string(c.note, kMaxTextBytes);
        break;
    }
}

void writeBody(ByteWriter& w, const Command& c) {
    check(commandProblem(c), "command");
    w.u8(static_cast<std::uint8_t>(c.kind));
    w.u32(c.seq);
    writeCommandFields(w, c);
}

void writeBody(ByteWriter& w, const Frame& f) {
    check(frameProblem(f), "frame");
    w.u32(f.frameIndex);
    w.u32(f.stateId);
    w.u32(f.commandSeq);
    w.u32(f.seriesId);
    w.u16(f.seriesPos);
    w.u16(f.seriesCount);
    w.u8(f.flags);
    writeView(w, f.mainView);
    w.u8(static_cast<std::uint8_t>(f.size));
    w.u8(f.codec);
    w.u8(f.quality);
    w.u16(f.width);
    w.u16(f.height);
    w.i32(f.cameraIndex);
    w.i8(f.direction);
    w.u8(f.flipped ? 1 : 0);
    for (float v : {f.penX, f.penY, f.renderMs, f.composeMs, f.encodeMs})
        w.f32(v);
    w.blob(f.image, kMaxFramePayload);
    w.blob(f.vector, kMaxVectorPayload);
}

void writeBody(ByteWriter& w, const CommandDone& d) {
    w.u32(d.seq);
    w.u8(static_cast<std::uint8_t>(d.kind));
    w.u8(static_cast<std::uint8_t>(d.status));
    w.u32(d.framesSent);
    w.u32(d.lastFrameIndex);
    w.i32(d.cameraIndex);
    w.i8(d.direction);
    w.u8(d.flipped ? 1 : 0);
    w.u8(d.atEnd ? 1 : 0);
    writeView(w, d.mainView);
    w.u8(static_cast<std::uint8_t>(d.sizeMode));
    w.u8(d.codec);
    w.u8(d.quality);
    w.u16(d.seriesLength);
}

void writeBody(ByteWriter& w, const ErrorReport& e) {
    w.u16(static_cast<std::uint16_t>(e.code));
    w.u32(e.seq);
    w.string(e.text, kMaxTextBytes);
}

void writeBody(ByteWriter&, const KeepAlive&) {}

void writeBody(ByteWriter& w, const ReadingStatus& s) {
    check(readingStatusProblem(s), "reading status");
    w.f32(s.seen);
    w.f32(s.forward);
    w.f32(s.backward);
}

void patchLength(std::vector<std::uint8_t>& out, std::size_t headerAt, std::size_t size) {
    for (int i = 0; i < 4; ++i)
        out[headerAt + 8 + static_cast<std::size_t>(i)] =
            static_cast<std::uint8_t>((size >> (8 * i)) & 0xff);
}

} // namespace

void MessageEncoder::encodeInto(const Message& message, std::vector<std::uint8_t>& out) {
    const std::size_t headerAt = out.size();
    ByteWriter w(out);
    w.bytes(kMagic, sizeof kMagic);
    w.u16(kProtocolVersion);
    const auto type = static_cast<std::uint16_t>(messageTypeOf(message));
    w.u16(type);
    w.u32(0); // patched below
    try {
        std::visit([&w](const auto& m) { writeBody(w, m); }, message);
    } catch (...) {
        out.resize(headerAt);
        throw;
    }
    const std::size_t size = out.size() - headerAt - kHeaderSize;
    if (size > maxPayloadFor(type)) {
        out.resize(headerAt);
        throw ProtocolError(std::string("protocol: ") + messageTypeName(type) + " payload of " +
                            std::to_string(size) + " bytes exceeds its limit");
    }
    patchLength(out, headerAt, size);
}

std::vector<std::uint8_t> MessageEncoder::encode(const Message& message) {
    std::vector<std::uint8_t> out;
    encodeInto(message, out);
    return out;
}

} // namespace wvc::protocol
