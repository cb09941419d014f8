#pragma once
/// @file HttpRequestHead.h
/// @brief Private: the request line and headers of one HTTP/1.1 request to the web viewer's
/// port, parsed from at most kMaxBytes (a page request, or a WebSocket upgrade).

#include <map>
#include <optional>
#include <string>

namespace wvc {

/// @brief A parsed HTTP request head (method, path without query, lower-case header names).
struct HttpRequestHead {
    static constexpr std::size_t kMaxBytes = 8192; ///< a longer head is refused (431)

    std::string method;
    std::string path;                           ///< "/index.html"; the query is dropped
    std::map<std::string, std::string> headers; ///< names lower-case, values trimmed

    /// The length of the head in `bytes` (through the blank line), if it is all there.
    static std::optional<std::size_t> headLength(const std::string& bytes);
    /// Parses a complete head; empty when it is not a well-formed HTTP/1.x request.
    static std::optional<HttpRequestHead> parse(const std::string& head);
    /// The header's value, "" when absent.
    std::string header(const std::string& lowerCaseName) const;
    /// A WebSocket upgrade: `Upgrade: websocket` and `Connection: ... upgrade ...`.
    bool isWebSocketUpgrade() const;
    /// No Origin header, or one whose host:port is the Host header (the page itself).
    bool fromOwnPage() const;
};

} // namespace wvc
