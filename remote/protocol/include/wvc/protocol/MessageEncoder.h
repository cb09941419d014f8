#pragma once
/// @file MessageEncoder.h
/// @brief Turns messages into wire bytes (header + payload, docs/PROTOCOL.md).

#include "wvc/protocol/Messages.h"

#include <cstdint>
#include <vector>

namespace wvc::protocol {

/// @brief Encodes messages. Stateless; throws wvc::ProtocolError when a message breaks a
/// limit (oversized payload, too long a string, out-of-range field), so a peer never gets
/// bytes its parser would reject.
class MessageEncoder {
public:
    /// The complete message: 12-byte header followed by the payload.
    static std::vector<std::uint8_t> encode(const Message& message);
    /// Appends the complete message to `out` (saves a copy for frames).
    static void encodeInto(const Message& message, std::vector<std::uint8_t>& out);
};

} // namespace wvc::protocol
