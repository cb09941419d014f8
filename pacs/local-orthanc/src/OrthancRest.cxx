#include "wvc/pacs/OrthancRest.h"

#include "wvc/core/Error.h"

#include <arpa/inet.h>
#include <cctype>
#include <cerrno>
#include <cstring>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

namespace wvc::pacs {

namespace {
constexpr std::size_t kMaxHeaderLine = 64 * 1024;

std::string lower(std::string s) {
    for (char& c : s)
        c = char(std::tolower(static_cast<unsigned char>(c)));
    return s;
}
} // namespace

OrthancRest::OrthancRest(int port, int timeoutS) : port_(port), timeoutS_(timeoutS) {}

OrthancRest::~OrthancRest() {
    closeNow();
}

void OrthancRest::closeNow() {
    if (fd_ >= 0)
        ::close(fd_);
    fd_ = -1;
    buffer_.clear();
}

void OrthancRest::connectNow() {
    fd_ = ::socket(AF_INET, SOCK_STREAM, 0);
    sockaddr_in addr{};
    addr.sin_family = AF_INET;
    addr.sin_port = htons(uint16_t(port_));
    addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    if (fd_ < 0 || ::connect(fd_, reinterpret_cast<sockaddr*>(&addr), sizeof addr) != 0) {
        const std::string why = std::strerror(errno);
        closeNow();
        throw IoError("cannot connect to Orthanc's REST API on 127.0.0.1:" + std::to_string(port_) +
                      " (" + why + ")");
    }
    const int one = 1;
    ::setsockopt(fd_, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);
}

void OrthancRest::sendAll(const std::string& bytes) {
    std::size_t sent = 0;
    while (sent < bytes.size()) {
        const ssize_t n = ::send(fd_, bytes.data() + sent, bytes.size() - sent, MSG_NOSIGNAL);
        if (n <= 0)
            throw IoError("lost the connection to Orthanc's REST API while sending");
        sent += std::size_t(n);
    }
}

void OrthancRest::fill() {
    pollfd p{fd_, POLLIN, 0};
    if (::poll(&p, 1, timeoutS_ * 1000) <= 0)
        throw IoError("Orthanc's REST API did not answer within " + std::to_string(timeoutS_) +
                      " s");
    char chunk[65536];
    const ssize_t got = ::recv(fd_, chunk, sizeof chunk, 0);
    if (got <= 0)
        throw IoError("Orthanc's REST API closed the connection");
    buffer_.append(chunk, std::size_t(got));
}

std::string OrthancRest::readBytes(std::size_t n) {
    while (buffer_.size() < n)
        fill();
    std::string out = buffer_.substr(0, n);
    buffer_.erase(0, n);
    return out;
}

std::string OrthancRest::readLine() {
    for (;;) {
        const auto end = buffer_.find("\r\n");
        if (end != std::string::npos) {
            std::string line = buffer_.substr(0, end);
            buffer_.erase(0, end + 2);
            return line;
        }
        if (buffer_.size() > kMaxHeaderLine)
            throw IoError("Orthanc's REST API sent an over-long header line");
        fill();
    }
}

std::string OrthancRest::readChunked() {
    std::string body;
    for (;;) {
        const std::size_t size = std::stoul(readLine(), nullptr, 16);
        if (size == 0) {
            while (!readLine().empty()) { // trailers
            }
            return body;
        }
        body += readBytes(size);
        readLine();
    }
}

HttpAnswer OrthancRest::request(const std::string& method, const std::string& path,
                                const std::string& body, const std::string& contentType) {
    for (int attempt = 0; attempt < 2; ++attempt) {
        if (fd_ < 0)
            connectNow();
        try {
            std::string head = method + " " + path +
                               " HTTP/1.1\r\nHost: 127.0.0.1:" + std::to_string(port_) +
                               "\r\nConnection: keep-alive\r\n";
            if (!body.empty() || method == "POST")
                head += "Content-Type: " + contentType +
                        "\r\nContent-Length: " + std::to_string(body.size()) + "\r\n";
            sendAll(head + "\r\n" + body);
            HttpAnswer answer;
            const std::string status = readLine();
            if (status.size() < 12 || status.compare(0, 5, "HTTP/") != 0)
                throw IoError("Orthanc's REST API sent no HTTP status line");
            answer.status = std::atoi(status.c_str() + 9);
            long long length = -1;
            bool chunked = false, closes = false;
            for (std::string line = readLine(); !line.empty(); line = readLine()) {
                const std::string l = lower(line);
                if (l.rfind("content-length:", 0) == 0)
                    length = std::atoll(l.c_str() + 15);
                else if (l.rfind("transfer-encoding:", 0) == 0 && l.find("chunked") != l.npos)
                    chunked = true;
                else if (l.rfind("connection:", 0) == 0 && l.find("close") != l.npos)
                    closes = true;
            }
            answer.body = chunked       ? readChunked()
                          : length >= 0 ? readBytes(std::size_t(length))
                                        : std::string();
            if (closes)
                closeNow();
            return answer;
        } catch (const IoError&) {
            closeNow(); // a kept-alive connection the server dropped: try once more
            if (attempt == 1)
                throw;
        }
    }
    throw IoError("unreachable");
}

HttpAnswer OrthancRest::get(const std::string& path) {
    return request("GET", path, {}, {});
}

HttpAnswer OrthancRest::post(const std::string& path, const std::string& body,
                             const std::string& contentType) {
    return request("POST", path, body, contentType);
}

HttpAnswer OrthancRest::remove(const std::string& path) {
    return request("DELETE", path, {}, {});
}

} // namespace wvc::pacs
