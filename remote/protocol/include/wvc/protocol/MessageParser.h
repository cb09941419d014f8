#pragma once
/// @file MessageParser.h
/// @brief Incremental parser for one direction of one connection: feed it bytes as they
/// arrive, get complete messages or a typed error. Memory is bounded by the largest message
/// the sender may send (never more than one header plus kMaxFramePayload).

#include "wvc/protocol/Messages.h"

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace wvc::protocol {

/// @brief Who sent the bytes being parsed: decides which message types are accepted.
enum class Sender : std::uint8_t { Client = 0, Server = 1 };

/// @brief What went wrong; after an error the parser stays failed.
enum class ParseErrorCode : std::uint8_t {
    BadMagic = 1,       ///< the first four bytes are not "WVCP"
    BadVersion = 2,     ///< header version != kProtocolVersion
    UnknownType = 3,    ///< type number not in the protocol
    UnexpectedType = 4, ///< a type this sender never sends (e.g. Frame from a client)
    Oversized = 5,      ///< payload length above the type's limit
    Truncated = 6,      ///< the payload ends inside a field
    TrailingBytes = 7,  ///< bytes left after the last field
    BadField = 8        ///< a field out of range (enum, string length, count, ...)
};
const char* parseErrorName(ParseErrorCode c);

/// @brief A typed parse error with a human-readable detail.
struct ParseError {
    ParseErrorCode code = ParseErrorCode::BadMagic;
    std::string detail;
};

/// @brief Result of one feed: the messages completed by these bytes, in order, and the
/// error that stopped parsing (messages before it are still returned).
struct ParseResult {
    std::vector<Message> messages;
    std::optional<ParseError> error;
};

/// @brief The incremental parser. Not thread-safe; one per connection direction.
class MessageParser {
public:
    explicit MessageParser(Sender sender);

    /// Appends bytes and returns every message they complete. After an error every later
    /// call returns that error again and no messages.
    ParseResult feed(const std::uint8_t* data, std::size_t size);
    ParseResult feed(const std::vector<std::uint8_t>& bytes) {
        return feed(bytes.data(), bytes.size());
    }

    /// Decodes one complete payload of a known type (used by feed; public for tests): one
    /// message, or the error.
    static ParseResult decodePayload(MessageType type, const std::uint8_t* payload,
                                     std::size_t size);

    bool failed() const { return error_.has_value(); }
    /// Bytes of an incomplete message held right now.
    std::size_t bufferedBytes() const { return buffer_.size(); }
    /// True while a message has started but is not complete (slow-loris detection).
    bool midMessage() const { return !buffer_.empty(); }

private:
    bool checkHeader();
    Sender sender_;
    std::vector<std::uint8_t> buffer_; ///< header, then payload of the current message
    std::uint16_t type_ = 0;
    std::uint32_t payloadSize_ = 0;
    bool haveHeader_ = false;
    std::optional<ParseError> error_;
};

} // namespace wvc::protocol
