#include "HttpRequestHead.h"

#include <algorithm>
#include <cctype>
#include <sstream>

namespace wvc {

namespace {

std::string lower(std::string text) {
    std::transform(text.begin(), text.end(), text.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return text;
}

std::string trimmed(const std::string& text) {
    const auto first = text.find_first_not_of(" \t");
    if (first == std::string::npos)
        return "";
    return text.substr(first, text.find_last_not_of(" \t\r") - first + 1);
}

bool printableAscii(const std::string& text) {
    return std::all_of(text.begin(), text.end(),
                       [](unsigned char c) { return c >= 0x20 && c < 0x7f; });
}

} // namespace

std::optional<std::size_t> HttpRequestHead::headLength(const std::string& bytes) {
    const auto end = bytes.find("\r\n\r\n");
    if (end == std::string::npos)
        return std::nullopt;
    return end + 4;
}

std::optional<HttpRequestHead> HttpRequestHead::parse(const std::string& head) {
    std::istringstream lines(head);
    std::string line;
    if (!std::getline(lines, line))
        return std::nullopt;
    line = trimmed(line);
    std::istringstream request(line);
    HttpRequestHead out;
    std::string target, version, rest;
    request >> out.method >> target >> version;
    if (out.method.empty() || target.empty() || target[0] != '/' ||
        version.rfind("HTTP/1.", 0) != 0 || (request >> rest) || !printableAscii(line))
        return std::nullopt;
    out.path = target.substr(0, target.find_first_of("?#"));
    while (std::getline(lines, line)) {
        line = trimmed(line);
        if (line.empty())
            break;
        const auto colon = line.find(':');
        if (colon == std::string::npos || colon == 0 || !printableAscii(line))
            return std::nullopt;
        out.headers[lower(trimmed(line.substr(0, colon)))] = trimmed(line.substr(colon + 1));
    }
    return out;
}

std::string HttpRequestHead::header(const std::string& lowerCaseName) const {
    const auto it = headers.find(lowerCaseName);
    return it == headers.end() ? std::string() : it->second;
}

bool HttpRequestHead::isWebSocketUpgrade() const {
    return lower(header("upgrade")) == "websocket" &&
           lower(header("connection")).find("upgrade") != std::string::npos;
}

bool HttpRequestHead::fromOwnPage() const {
    const std::string origin = header("origin");
    if (origin.empty())
        return true; // not a browser page (a native client or a test)
    const auto scheme = origin.find("://");
    return scheme != std::string::npos && lower(origin.substr(scheme + 3)) == lower(header("host"));
}

} // namespace wvc
