#pragma once
/// @file OrthancRest.h
/// @brief A small blocking HTTP/1.1 client for Orthanc's REST API on 127.0.0.1 (one
/// kept-alive connection; Content-Length and chunked bodies).

#include <string>

namespace wvc::pacs {

/// @brief One HTTP answer.
struct HttpAnswer {
    int status = 0;
    std::string body;
};

/// @brief Talks HTTP to one local port. Throws wvc::IoError when the connection fails.
class OrthancRest {
public:
    explicit OrthancRest(int port, int timeoutS = 60);
    ~OrthancRest();
    OrthancRest(const OrthancRest&) = delete;
    OrthancRest& operator=(const OrthancRest&) = delete;

    HttpAnswer get(const std::string& path);
    HttpAnswer post(const std::string& path, const std::string& body,
                    const std::string& contentType = "application/octet-stream");
    HttpAnswer remove(const std::string& path);

private:
    HttpAnswer request(const std::string& method, const std::string& path, const std::string& body,
                       const std::string& contentType);
    void connectNow();
    void sendAll(const std::string& bytes);
    void fill(); ///< one more receive into buffer_
    std::string readLine();
    std::string readBytes(std::size_t n);
    std::string readChunked();
    void closeNow();

    int port_;
    int timeoutS_;
    int fd_ = -1;
    std::string buffer_; ///< received, not yet consumed
};

} // namespace wvc::pacs
