// Protocol round trips and every hard limit of the parser (docs/PROTOCOL.md).
#include "wvc/core/Error.h"
#include "wvc/protocol/MessageEncoder.h"
#include "wvc/protocol/MessageParser.h"

#include <gtest/gtest.h>

#include <cstring>
#include <limits>

using namespace wvc::protocol;

namespace {

std::vector<std::uint8_t> header(std::uint16_t type, std::uint32_t length,
                                 std::uint16_t version = kProtocolVersion) {
    std::vector<std::uint8_t> h(kMagic, kMagic + 4);
    h.push_back(static_cast<std::uint8_t>(version & 0xff));
    h.push_back(static_cast<std::uint8_t>(version >> 8));
    h.push_back(static_cast<std::uint8_t>(type & 0xff));
    h.push_back(static_cast<std::uint8_t>(type >> 8));
    for (int i = 0; i < 4; ++i)
        h.push_back(static_cast<std::uint8_t>((length >> (8 * i)) & 0xff));
    return h;
}

Message roundTrip(const Message& m, Sender sender) {
    MessageParser parser(sender);
    ParseResult r = parser.feed(MessageEncoder::encode(m));
    EXPECT_FALSE(r.error) << (r.error ? r.error->detail : "");
    EXPECT_EQ(r.messages.size(), 1u);
    return r.messages.empty() ? Message{} : r.messages.front();
}

Frame sampleFrame() {
    Frame f;
    f.frameIndex = 42;
    f.stateId = 7;
    f.commandSeq = 9;
    f.seriesId = 3;
    f.seriesPos = 2;
    f.seriesCount = 5;
    f.flags = kFrameHasPen | kFrameLastOfCommand;
    f.mainView = wvc::ViewType::Overview;
    f.size = wvc::FrameSize::Half;
    f.codec = 6;
    f.quality = 80;
    f.width = 240;
    f.height = 288;
    f.cameraIndex = -3;
    f.direction = -1;
    f.flipped = true;
    f.penX = 110.5f;
    f.penY = 280.25f;
    f.renderMs = 12.5f;
    f.composeMs = 1.25f;
    f.encodeMs = 3.0f;
    f.image = {1, 2, 3, 4, 5};
    f.vector = {9, 8, 7};
    return f;
}

Command dragCommand() {
    Command c;
    c.kind = CommandKind::RotateDrag;
    c.seq = 11;
    c.penUp = false;
    c.pen = {{85, 415}, {110, 280}, {247, 130}, {383, 115}};
    return c;
}

} // namespace

TEST(Protocol, EveryMessageRoundTrips) {
    Hello h;
    h.token = "secret-token";
    h.sizeMode = FrameSizeMode::Half;
    h.codec = 7;
    h.quality = 33;
    h.mainView = wvc::ViewType::Sagittal;
    h.seriesLength = 20;
    h.clientName = "test";
    EXPECT_EQ(std::get<Hello>(roundTrip(h, Sender::Client)), h);

    Welcome w;
    w.clientId = 17;
    w.secret[0] = 0xab;
    w.secret[15] = 0xcd;
    w.cameraCount = 500;
    w.cameraIndex = 4;
    w.studyName = "phantom";
    w.dims = {256, 256, 300};
    w.spacingMm = {0.7f, 0.7f, 1.0f};
    w.centerlineLengthMm = 1234.5f;
    w.serverName = "wvc-server";
    EXPECT_EQ(std::get<Welcome>(roundTrip(w, Sender::Server)), w);

    Refusal ref{RefusalReason::BadToken, "wrong token"};
    EXPECT_EQ(std::get<Refusal>(roundTrip(ref, Sender::Server)), ref);
    CommandHello ch{17, w.secret};
    EXPECT_EQ(std::get<CommandHello>(roundTrip(ch, Sender::Client)), ch);
    CommandWelcome cw{17};
    EXPECT_EQ(std::get<CommandWelcome>(roundTrip(cw, Sender::Server)), cw);
    const Frame f = sampleFrame();
    EXPECT_EQ(std::get<Frame>(roundTrip(f, Sender::Server)), f);

    CommandDone d;
    d.seq = 5;
    d.kind = CommandKind::Pause;
    d.status = CommandStatus::Cancelled;
    d.framesSent = 3;
    d.lastFrameIndex = 99;
    d.cameraIndex = 12;
    d.direction = -1;
    d.flipped = true;
    d.atEnd = true;
    d.mainView = wvc::ViewType::Axial;
    d.sizeMode = FrameSizeMode::Full;
    d.codec = 2;
    d.quality = 90;
    d.seriesLength = 10;
    EXPECT_EQ(std::get<CommandDone>(roundTrip(d, Sender::Server)), d);
    ErrorReport e{ErrorCode::UnknownFrameIndex, 4, "no frame 77"};
    EXPECT_EQ(std::get<ErrorReport>(roundTrip(e, Sender::Server)), e);
    EXPECT_TRUE(std::holds_alternative<KeepAlive>(roundTrip(KeepAlive{}, Sender::Client)));
}

TEST(Protocol, EveryCommandKindRoundTrips) {
    std::vector<Command> commands;
    for (std::uint8_t k = kFirstCommandKind; k <= kLastCommandKind; ++k) {
        Command c;
        c.kind = static_cast<CommandKind>(k);
        c.seq = 1000u + k;
        if (std::string(commandKindName(c.kind)) != "unknown") // a number kept for another use
            commands.push_back(c);
    }
    commands[0].direction = -1;
    commands[0].seriesLength = 10;
    commands[1].frameIndex = 123456;
    commands[2].cameraIndex = 77;
    commands[3].direction = 1;
    commands[5].mainView = wvc::ViewType::Coronal;
    commands[6] = dragCommand();
    commands[7] = dragCommand();
    commands[7].kind = CommandKind::ZoomDrag;
    commands[7].penUp = true;
    commands[7].intermediate = false;
    commands[8].sizeMode = FrameSizeMode::Half;
    commands[9].seriesLength = 30;
    commands[10].codec = 4;
    commands[10].quality = 12;
    ASSERT_EQ(commands.back().kind, CommandKind::Bookmark);
    commands.back().frameIndex = 4242;
    commands.back().note = "flat lesion? \xc3\xa9";
    for (const Command& c : commands) {
        SCOPED_TRACE(commandKindName(c.kind));
        EXPECT_EQ(std::get<Command>(roundTrip(c, Sender::Client)), c);
    }
}

TEST(Protocol, ByteAtATimeAndManyPerFeed) {
    std::vector<std::uint8_t> stream;
    MessageEncoder::encodeInto(sampleFrame(), stream);
    MessageEncoder::encodeInto(KeepAlive{}, stream);
    MessageEncoder::encodeInto(CommandDone{}, stream);
    MessageParser slow(Sender::Server);
    std::vector<Message> got;
    for (std::uint8_t b : stream) {
        ParseResult r = slow.feed(&b, 1);
        ASSERT_FALSE(r.error);
        got.insert(got.end(), r.messages.begin(), r.messages.end());
    }
    ASSERT_EQ(got.size(), 3u);
    EXPECT_EQ(std::get<Frame>(got[0]), sampleFrame());
    EXPECT_TRUE(std::holds_alternative<KeepAlive>(got[1]));
    EXPECT_EQ(slow.bufferedBytes(), 0u);
    MessageParser fast(Sender::Server);
    EXPECT_EQ(fast.feed(stream).messages.size(), 3u);
}

namespace {
ParseError parseError(const std::vector<std::uint8_t>& bytes, Sender sender) {
    MessageParser parser(sender);
    ParseResult r = parser.feed(bytes);
    EXPECT_TRUE(r.error.has_value());
    EXPECT_TRUE(parser.failed());
    return r.error.value_or(ParseError{});
}
} // namespace

TEST(Protocol, HeaderLimitsAreCheckedBeforeThePayload) {
    std::vector<std::uint8_t> bad = header(1, 10);
    bad[0] = 'X';
    EXPECT_EQ(parseError(bad, Sender::Client).code, ParseErrorCode::BadMagic);
    EXPECT_EQ(parseError(header(1, 10, 2), Sender::Client).code, ParseErrorCode::BadVersion);
    EXPECT_EQ(parseError(header(0, 0), Sender::Client).code, ParseErrorCode::UnknownType);
    EXPECT_EQ(parseError(header(12, 0), Sender::Client).code, ParseErrorCode::UnknownType);
    EXPECT_EQ(parseError(header(11, 12), Sender::Client).code, ParseErrorCode::UnexpectedType);
    EXPECT_EQ(parseError(header(0xffff, 0), Sender::Server).code, ParseErrorCode::UnknownType);
    // Each limit: the largest allowed length is pending, one more is refused at once.
    const std::pair<MessageType, std::uint32_t> limits[] = {
        {MessageType::Command, kMaxCommandPayload},
        {MessageType::Hello, kMaxHandshakePayload},
        {MessageType::CommandHello, kMaxHandshakePayload},
        {MessageType::KeepAlive, 0}};
    for (const auto& [type, limit] : limits) {
        SCOPED_TRACE(messageTypeName(static_cast<std::uint16_t>(type)));
        MessageParser ok(Sender::Client);
        if (limit > 0) {
            EXPECT_FALSE(ok.feed(header(static_cast<std::uint16_t>(type), limit)).error);
            EXPECT_TRUE(ok.midMessage());
        }
        EXPECT_EQ(
            parseError(header(static_cast<std::uint16_t>(type), limit + 1), Sender::Client).code,
            ParseErrorCode::Oversized);
    }
    const std::uint16_t frame = static_cast<std::uint16_t>(MessageType::Frame);
    EXPECT_EQ(parseError(header(frame, kMaxFramePayload + 1), Sender::Server).code,
              ParseErrorCode::Oversized);
    EXPECT_EQ(parseError(header(frame, 0xffffffffu), Sender::Server).code,
              ParseErrorCode::Oversized);
    MessageParser frameOk(Sender::Server);
    EXPECT_FALSE(frameOk.feed(header(frame, kMaxFramePayload)).error);
}

TEST(Protocol, SendersMaySendOnlyTheirTypes) {
    const std::uint16_t frame = static_cast<std::uint16_t>(MessageType::Frame);
    EXPECT_EQ(parseError(header(frame, 10), Sender::Client).code, ParseErrorCode::UnexpectedType);
    Hello hello;
    hello.token = "t";
    EXPECT_EQ(parseError(MessageEncoder::encode(hello), Sender::Server).code,
              ParseErrorCode::UnexpectedType);
    EXPECT_EQ(parseError(MessageEncoder::encode(Welcome{}), Sender::Client).code,
              ParseErrorCode::UnexpectedType);
}

TEST(Protocol, PayloadErrorsAreTyped) {
    std::vector<std::uint8_t> trailing = MessageEncoder::encode(CommandWelcome{3});
    trailing[8] = 5; // length 5, one byte more than the u32
    trailing.push_back(0);
    EXPECT_EQ(parseError(trailing, Sender::Server).code, ParseErrorCode::TrailingBytes);
    std::vector<std::uint8_t> truncated = header(static_cast<std::uint16_t>(MessageType::Hello), 3);
    truncated.insert(truncated.end(), {1, 0, 200});
    EXPECT_EQ(parseError(truncated, Sender::Client).code, ParseErrorCode::Truncated);
    // Command with an unknown kind, and a drag with one pen position.
    std::vector<std::uint8_t> cmd = header(static_cast<std::uint16_t>(MessageType::Command), 5);
    cmd.insert(cmd.end(), {99, 0, 0, 0, 0});
    EXPECT_EQ(parseError(cmd, Sender::Client).code, ParseErrorCode::BadField);
    std::vector<std::uint8_t> drag = MessageEncoder::encode(dragCommand());
    drag[12 + 6] = 1; // pen count low byte: 4 -> 1
    EXPECT_EQ(parseError(drag, Sender::Client).code, ParseErrorCode::BadField);
}

TEST(Protocol, FieldLimitsOnBothSides) {
    Hello h;
    h.token = std::string(kMaxTokenBytes + 1, 'x');
    EXPECT_THROW(MessageEncoder::encode(h), wvc::ProtocolError);
    h.token = std::string(kMaxTokenBytes, 'x');
    EXPECT_NO_THROW(MessageEncoder::encode(h));
    h.codec = kCodecCount;
    EXPECT_THROW(MessageEncoder::encode(h), wvc::ProtocolError);
    h.codec = 0;
    h.seriesLength = kMaxSeriesLength + 1;
    EXPECT_THROW(MessageEncoder::encode(h), wvc::ProtocolError);
    // A hand-made hello whose token length says 257 is refused by the parser.
    std::vector<std::uint8_t> raw = header(static_cast<std::uint16_t>(MessageType::Hello), 4);
    raw.insert(raw.end(), {1, 0, 1, 1});
    EXPECT_EQ(parseError(raw, Sender::Client).code, ParseErrorCode::BadField);
    Command c = dragCommand();
    c.pen.assign(kMaxPenPositions + 1, PenPosition{});
    EXPECT_THROW(MessageEncoder::encode(c), wvc::ProtocolError);
    c.pen.resize(kMaxPenPositions);
    EXPECT_NO_THROW(MessageEncoder::encode(c));
    Frame f = sampleFrame();
    f.image.assign(kMaxFramePayload, 0);
    EXPECT_THROW(MessageEncoder::encode(f), wvc::ProtocolError);
    f.image.assign(kMaxFramePayload - 200, 0);
    EXPECT_NO_THROW(MessageEncoder::encode(f));
    f.vector.assign(kMaxVectorPayload + 1, 0);
    EXPECT_THROW(MessageEncoder::encode(f), wvc::ProtocolError);
}

TEST(Protocol, FailedParserStaysFailed) {
    MessageParser parser(Sender::Client);
    std::vector<std::uint8_t> junk(40, 0x55);
    EXPECT_TRUE(parser.feed(junk).error);
    ParseResult again = parser.feed(MessageEncoder::encode(KeepAlive{}));
    EXPECT_TRUE(again.error);
    EXPECT_TRUE(again.messages.empty());
    EXPECT_EQ(parser.bufferedBytes(), 0u);
}

TEST(Protocol, NamesAndIds) {
    EXPECT_STREQ(codecWireName(0), "raw");
    EXPECT_STREQ(codecWireName(7), "ccc-zlib");
    EXPECT_EQ(parseCodecWireName("fs-png"), std::optional<std::uint8_t>(5));
    EXPECT_FALSE(parseCodecWireName("gif"));
    EXPECT_EQ(parseFrameSizeMode("auto"), FrameSizeMode::Auto);
    EXPECT_STREQ(messageTypeName(7), "frame");
    EXPECT_STREQ(commandKindName(CommandKind::Goodbye), "goodbye");
    EXPECT_STREQ(commandKindName(CommandKind::Bookmark), "bookmark");
}

TEST(Protocol, TheReadingExtensionIsCompatible) {
    // A Hello without features is byte for byte the first protocol's: no trailing byte.
    Hello plain;
    plain.token = "t";
    plain.clientName = "old";
    Hello asking = plain;
    asking.features = kFeatureReading;
    const auto plainBytes = MessageEncoder::encode(plain);
    const auto askingBytes = MessageEncoder::encode(asking);
    EXPECT_EQ(askingBytes.size(), plainBytes.size() + 1);
    EXPECT_EQ(std::vector<std::uint8_t>(askingBytes.begin() + 12, askingBytes.end() - 1),
              std::vector<std::uint8_t>(plainBytes.begin() + 12, plainBytes.end()));
    EXPECT_EQ(std::get<Hello>(roundTrip(plain, Sender::Client)).features, 0);
    EXPECT_EQ(std::get<Hello>(roundTrip(asking, Sender::Client)), asking);
    Hello future = plain; // bits this server does not know are taken and ignored
    future.features = 0x81;
    EXPECT_EQ(std::get<Hello>(roundTrip(future, Sender::Client)).features, 0x81);
    // More than the one optional byte is still a trailing-bytes error.
    std::vector<std::uint8_t> two = askingBytes;
    two.push_back(0);
    two[8] = static_cast<std::uint8_t>(two[8] + 1);
    EXPECT_EQ(parseError(two, Sender::Client).code, ParseErrorCode::TrailingBytes);

    const ReadingStatus status{0.941f, 0.766f, 0.5f};
    EXPECT_EQ(std::get<ReadingStatus>(roundTrip(status, Sender::Server)), status);
    EXPECT_STREQ(messageTypeName(11), "reading-status");
    for (float bad : {-0.01f, 1.01f, std::numeric_limits<float>::quiet_NaN()}) {
        ReadingStatus wrong = status;
        wrong.backward = bad;
        EXPECT_THROW(MessageEncoder::encode(wrong), wvc::ProtocolError);
        std::vector<std::uint8_t> raw = MessageEncoder::encode(status);
        std::memcpy(raw.data() + 12 + 8, &bad, 4);
        EXPECT_EQ(parseError(raw, Sender::Server).code, ParseErrorCode::BadField);
    }
    Command next;
    next.kind = CommandKind::NextMissed;
    next.seq = 8;
    EXPECT_EQ(std::get<Command>(roundTrip(next, Sender::Client)), next);
    EXPECT_STREQ(commandKindName(CommandKind::NextMissed), "next-missed");
}
