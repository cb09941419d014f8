#pragma once
/// @file WebFiles.h
/// @brief Private: the browser viewer's static files (resources/web, embedded with Qt
/// resources) and the HTTP responses that carry them.

#include <optional>
#include <string>

namespace wvc {

/// @brief Looks up the page's files by request path and writes whole HTTP responses.
class WebFiles {
public:
    /// @brief One file of the page.
    struct File {
        std::string contentType;
        std::string body;
    };

    /// The file for `path` ("/" is index.html); empty for anything else. Only plain names
    /// of the embedded folder are served (no sub-folders, no dots but the extension's).
    static std::optional<File> find(const std::string& path);
    /// A complete response with `Connection: close` and the page's security headers;
    /// `withBody` false for HEAD.
    static std::string response(int status, const std::string& reason,
                                const std::string& contentType, const std::string& body,
                                bool withBody = true);
    /// A short plain-text error response.
    static std::string error(int status, const std::string& reason, const std::string& text);
};

} // namespace wvc
