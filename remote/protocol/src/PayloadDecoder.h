#pragma once
/// @file PayloadDecoder.h
/// @brief Private: decodes one payload into its message, throwing DecodeFailure.

#include "ByteReader.h"

namespace wvc::protocol {

/// Decodes a complete payload of `type`; throws DecodeFailure on any problem.
Message decodeMessagePayload(MessageType type, ByteReader& r);

} // namespace wvc::protocol
