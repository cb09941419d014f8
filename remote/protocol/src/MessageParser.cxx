#include "wvc/protocol/MessageParser.h"

#include "PayloadDecoder.h"

#include <algorithm>
#include <cstring>

namespace wvc::protocol {

const char* parseErrorName(ParseErrorCode c) {
    switch (c) {
    case ParseErrorCode::BadMagic:
        return "bad magic";
    case ParseErrorCode::BadVersion:
        return "unsupported version";
    case ParseErrorCode::UnknownType:
        return "unknown message type";
    case ParseErrorCode::UnexpectedType:
        return "unexpected message type";
    case ParseErrorCode::Oversized:
        return "oversized message";
    case ParseErrorCode::Truncated:
        return "truncated payload";
    case ParseErrorCode::TrailingBytes:
        return "trailing bytes";
    case ParseErrorCode::BadField:
        return "bad field";
    }
    return "unknown error";
}

namespace {

bool senderMaySend(Sender sender, MessageType type) {
    switch (type) {
    case MessageType::Hello:
    case MessageType::CommandHello:
    case MessageType::Command:
        return sender == Sender::Client;
    case MessageType::KeepAlive:
        return true;
    default:
        return sender == Sender::Server;
    }
}

std::uint32_t readLe32(const std::uint8_t* p) {
    return static_cast<std::uint32_t>(p[0]) | (static_cast<std::uint32_t>(p[1]) << 8) |
           (static_cast<std::uint32_t>(p[2]) << 16) | (static_cast<std::uint32_t>(p[3]) << 24);
}

std::uint16_t readLe16(const std::uint8_t* p) {
    return static_cast<std::uint16_t>(p[0] | (p[1] << 8));
}

} // namespace

MessageParser::MessageParser(Sender sender) : sender_(sender) {}

bool MessageParser::checkHeader() {
    const std::uint8_t* h = buffer_.data();
    const auto fail = [this](ParseErrorCode code, std::string detail) {
        error_ = ParseError{code, std::move(detail)};
        return false;
    };
    if (std::memcmp(h, kMagic, sizeof kMagic) != 0)
        return fail(ParseErrorCode::BadMagic, "the message does not start with WVCP");
    const std::uint16_t version = readLe16(h + 4);
    if (version != kProtocolVersion)
        return fail(ParseErrorCode::BadVersion, "version " + std::to_string(version));
    type_ = readLe16(h + 6);
    payloadSize_ = readLe32(h + 8);
    if (type_ < kFirstMessageType || type_ > kLastMessageType)
        return fail(ParseErrorCode::UnknownType, "type " + std::to_string(type_));
    if (!senderMaySend(sender_, static_cast<MessageType>(type_)))
        return fail(ParseErrorCode::UnexpectedType,
                    std::string(messageTypeName(type_)) + " from the wrong side");
    if (payloadSize_ > maxPayloadFor(type_))
        return fail(ParseErrorCode::Oversized, std::string(messageTypeName(type_)) + " of " +
                                                   std::to_string(payloadSize_) + " bytes");
    haveHeader_ = true;
    return true;
}

ParseResult MessageParser::decodePayload(MessageType type, const std::uint8_t* payload,
                                         std::size_t size) {
    ParseResult result;
    try {
        ByteReader reader(payload, size);
        result.messages.push_back(decodeMessagePayload(type, reader));
        reader.finish();
    } catch (const DecodeFailure& f) {
        result.messages.clear();
        result.error =
            ParseError{f.code, std::string(messageTypeName(static_cast<std::uint16_t>(type))) +
                                   ": " + f.detail};
    }
    return result;
}

ParseResult MessageParser::feed(const std::uint8_t* data, std::size_t size) {
    ParseResult result;
    while (!error_ && size > 0) {
        const std::size_t wanted = haveHeader_ ? kHeaderSize + payloadSize_ - buffer_.size()
                                               : kHeaderSize - buffer_.size();
        const std::size_t take = std::min(wanted, size);
        buffer_.insert(buffer_.end(), data, data + take);
        data += take;
        size -= take;
        if (!haveHeader_ && buffer_.size() == kHeaderSize && !checkHeader())
            break;
        if (!haveHeader_ || buffer_.size() < kHeaderSize + payloadSize_)
            continue;
        ParseResult one = decodePayload(static_cast<MessageType>(type_),
                                        buffer_.data() + kHeaderSize, payloadSize_);
        buffer_.clear();
        haveHeader_ = false;
        if (one.error) {
            error_ = one.error;
            break;
        }
        result.messages.push_back(std::move(one.messages.front()));
    }
    if (error_) {
        buffer_.clear();
        buffer_.shrink_to_fit();
        result.error = error_;
    }
    return result;
}

} // namespace wvc::protocol
