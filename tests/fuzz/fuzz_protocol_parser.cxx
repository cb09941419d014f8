// libFuzzer target for the protocol parser (docs/PROTOCOL.md). The first input byte picks the
// sender and a chunk size, so both the one-shot and the incremental paths are exercised.
// Every message the parser accepts must re-encode, and re-parse to the same bytes.
#include "wvc/protocol/MessageEncoder.h"
#include "wvc/protocol/MessageParser.h"

#include <cstddef>
#include <cstdint>
#include <cstdlib>

using namespace wvc::protocol;

namespace {

void checkRoundTrip(const Message& message, Sender sender) {
    const std::vector<std::uint8_t> bytes = MessageEncoder::encode(message);
    MessageParser again(sender);
    const ParseResult r = again.feed(bytes);
    if (r.error || r.messages.size() != 1)
        std::abort();
    if (MessageEncoder::encode(r.messages.front()) != bytes)
        std::abort();
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    if (size < 1)
        return 0;
    const Sender sender = (data[0] & 1) ? Sender::Server : Sender::Client;
    const std::size_t chunk = 1 + (data[0] >> 1) * 37; // 1 .. 4700 bytes per feed
    ++data;
    --size;
    MessageParser parser(sender);
    for (std::size_t at = 0; at < size; at += chunk) {
        const std::size_t n = size - at < chunk ? size - at : chunk;
        const ParseResult r = parser.feed(data + at, n);
        for (const Message& m : r.messages)
            checkRoundTrip(m, sender);
        if (r.error) {
            if (!parser.failed() || parser.bufferedBytes() != 0)
                std::abort();
            break;
        }
        if (parser.bufferedBytes() > kHeaderSize + kMaxFramePayload)
            std::abort();
    }
    return 0;
}
