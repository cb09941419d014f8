#include "PayloadDecoder.h"

#include "FieldChecks.h"

namespace wvc::protocol {

namespace {

void require(bool ok, const std::string& what) {
    if (!ok)
        throw DecodeFailure{ParseErrorCode::BadField, what};
}

void requireNoProblem(const std::string& problem) {
    require(problem.empty(), problem);
}

ViewType readView(ByteReader& r) {
    const std::uint8_t v = r.u8();
    require(validView(v), "bad view type");
    return static_cast<ViewType>(v);
}

FrameSizeMode readSizeMode(ByteReader& r) {
    const std::uint8_t v = r.u8();
    require(validSizeMode(v), "bad size mode");
    return static_cast<FrameSizeMode>(v);
}

bool readBool(ByteReader& r) {
    const std::uint8_t v = r.u8();
    require(v <= 1, "boolean not 0 or 1");
    return v == 1;
}

Secret readSecret(ByteReader& r) {
    Secret s{};
    r.bytes(s.data(), s.size());
    return s;
}

Hello readHello(ByteReader& r) {
    Hello h;
    h.protocolVersion = r.u16();
    h.token = r.string(kMaxTokenBytes, "token");
    h.sizeMode = readSizeMode(r);
    h.codec = r.u8();
    h.quality = r.u8();
    h.mainView = readView(r);
    h.seriesLength = r.u16();
    h.clientName = r.string(kMaxTextBytes, "client name");
    if (r.remaining() > 0) // the optional features byte; unknown bits are ignored
        h.features = r.u8();
    requireNoProblem(helloProblem(h));
    return h;
}

Welcome readWelcome(ByteReader& r) {
    Welcome m;
    m.clientId = r.u32();
    m.secret = readSecret(r);
    m.cameraCount = r.u32();
    m.cameraIndex = r.i32();
    m.studyName = r.string(kMaxTextBytes, "study name");
    for (std::int32_t& d : m.dims)
        d = r.i32();
    for (float& s : m.spacingMm)
        s = r.f32();
    m.centerlineLengthMm = r.f32();
    m.serverName = r.string(kMaxTextBytes, "server name");
    return m;
}

Refusal readRefusal(ByteReader& r) {
    Refusal m;
    const std::uint16_t reason = r.u16();
    require(reason >= 1 && reason <= static_cast<std::uint16_t>(RefusalReason::ShuttingDown),
            "bad refusal reason");
    m.reason = static_cast<RefusalReason>(reason);
    m.text = r.string(kMaxTextBytes, "refusal text");
    return m;
}

void readDragFields(ByteReader& r, Command& c) {
    const std::uint8_t flags = r.u8();
    require((flags & ~(kDragPenUp | kDragNoIntermediate)) == 0, "unknown drag flags");
    c.penUp = (flags & kDragPenUp) != 0;
    c.intermediate = (flags & kDragNoIntermediate) == 0;
    const std::size_t count = r.u16();
    require(count >= 2 && count <= kMaxPenPositions, "drag needs 2..64 pen positions");
    c.pen.resize(count);
    for (PenPosition& p : c.pen) {
        p.x = r.i16();
        p.y = r.i16();
    }
}

void readCommandFields(ByteReader& r, Command& c) {
    switch (c.kind) {
    case CommandKind::Play:
        c.direction = r.i8();
        c.seriesLength = r.u16();
        break;
    case CommandKind::Pause:
        c.frameIndex = r.u32();
        break;
    case CommandKind::Step:
        c.cameraIndex = r.i32();
        break;
    case CommandKind::Direction:
        c.direction = r.i8();
        break;
    case CommandKind::MainView:
        c.mainView = readView(r);
        break;
    case CommandKind::RotateDrag:
    case CommandKind::ZoomDrag:
        readDragFields(r, c);
        break;
    case CommandKind::FrameSize:
        c.sizeMode = readSizeMode(r);
        break;
    case CommandKind::SeriesLength:
        c.seriesLength = r.u16();
        break;
    case CommandKind::Codec:
        c.codec = r.u8();
        c.quality = r.u8();
        break;
    case CommandKind::Flip:
    case CommandKind::Refresh:
    case CommandKind::Goodbye:
    case CommandKind::NextMissed:
        break;
    case CommandKind::Bookmark:
        c.frameIndex = r.u32();
        c.note = r.string(kMaxTextBytes, "bookmark note");
        break;
    }
}

Command readCommand(ByteReader& r) {
    Command c;
    const std::uint8_t kind = r.u8();
    require(kind >= kFirstCommandKind && kind <= kLastCommandKind, "unknown command kind");
    c.kind = static_cast<CommandKind>(kind);
    c.seq = r.u32();
    readCommandFields(r, c);
    requireNoProblem(commandProblem(c));
    return c;
}

Frame readFrame(ByteReader& r) {
    Frame f;
    f.frameIndex = r.u32();
    f.stateId = r.u32();
    f.commandSeq = r.u32();
    f.seriesId = r.u32();
    f.seriesPos = r.u16();
    f.seriesCount = r.u16();
    f.flags = r.u8();
    f.mainView = readView(r);
    const std::uint8_t size = r.u8();
    require(size <= 1, "bad frame size");
    f.size = static_cast<FrameSize>(size);
    f.codec = r.u8();
    f.quality = r.u8();
    f.width = r.u16();
    f.height = r.u16();
    f.cameraIndex = r.i32();
    f.direction = r.i8();
    f.flipped = readBool(r);
    for (float* v : {&f.penX, &f.penY, &f.renderMs, &f.composeMs, &f.encodeMs})
        *v = r.f32();
    f.image = r.blob(kMaxFramePayload, "image payload");
    f.vector = r.blob(kMaxVectorPayload, "vector payload");
    requireNoProblem(frameProblem(f));
    return f;
}

CommandDone readCommandDone(ByteReader& r) {
    CommandDone d;
    d.seq = r.u32();
    const std::uint8_t kind = r.u8();
    require(kind >= kFirstCommandKind && kind <= kLastCommandKind, "unknown command kind");
    d.kind = static_cast<CommandKind>(kind);
    const std::uint8_t status = r.u8();
    require(status <= static_cast<std::uint8_t>(CommandStatus::Cancelled), "bad status");
    d.status = static_cast<CommandStatus>(status);
    d.framesSent = r.u32();
    d.lastFrameIndex = r.u32();
    d.cameraIndex = r.i32();
    d.direction = r.i8();
    d.flipped = readBool(r);
    d.atEnd = readBool(r);
    d.mainView = readView(r);
    d.sizeMode = readSizeMode(r);
    d.codec = r.u8();
    require(d.codec < kCodecCount, "bad codec");
    d.quality = r.u8();
    d.seriesLength = r.u16();
    return d;
}

ErrorReport readErrorReport(ByteReader& r) {
    ErrorReport e;
    const std::uint16_t code = r.u16();
    require(code >= 1 && code <= static_cast<std::uint16_t>(ErrorCode::EncodeFailed),
            "bad error code");
    e.code = static_cast<ErrorCode>(code);
    e.seq = r.u32();
    e.text = r.string(kMaxTextBytes, "error text");
    return e;
}

} // namespace

Message decodeMessagePayload(MessageType type, ByteReader& r) {
    switch (type) {
    case MessageType::Hello:
        return readHello(r);
    case MessageType::Welcome:
        return readWelcome(r);
    case MessageType::Refusal:
        return readRefusal(r);
    case MessageType::CommandHello: {
        CommandHello m;
        m.clientId = r.u32();
        m.secret = readSecret(r);
        return m;
    }
    case MessageType::CommandWelcome:
        return CommandWelcome{r.u32()};
    case MessageType::Command:
        return readCommand(r);
    case MessageType::Frame:
        return readFrame(r);
    case MessageType::CommandDone:
        return readCommandDone(r);
    case MessageType::ErrorReport:
        return readErrorReport(r);
    case MessageType::KeepAlive:
        return KeepAlive{};
    case MessageType::ReadingStatus: {
        ReadingStatus s;
        s.seen = r.f32();
        s.forward = r.f32();
        s.backward = r.f32();
        requireNoProblem(readingStatusProblem(s));
        return s;
    }
    }
    throw DecodeFailure{ParseErrorCode::UnknownType, "unknown message type"};
}

} // namespace wvc::protocol
