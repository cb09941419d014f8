#include "wvc/core/AtomicFile.h"

#include "wvc/core/Error.h"

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <unistd.h>

namespace wvc {

namespace {
std::atomic<unsigned> gCounter{0};

std::string errnoText() {
    return std::strerror(errno);
}

void syncAndClose(int fd, const std::string& tmpPath) {
    const bool ok = ::fsync(fd) == 0;
    const std::string why = ok ? std::string() : errnoText();
    if (::close(fd) != 0 || !ok) {
        ::unlink(tmpPath.c_str());
        throw IoError("cannot flush " + tmpPath + ": " + why);
    }
}
} // namespace

std::string temporaryPathBeside(const std::string& path) {
    return path + ".tmp-" + std::to_string(::getpid()) + "-" + std::to_string(gCounter++);
}

void writeFileAtomically(const std::string& path, const void* bytes, std::size_t size) {
    const std::string tmp = temporaryPathBeside(path);
    const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (fd < 0)
        throw IoError("cannot write " + path + ": " + errnoText());
    const auto* p = static_cast<const char*>(bytes);
    std::size_t left = size;
    while (left > 0) {
        const ssize_t n = ::write(fd, p, left);
        if (n < 0 && errno == EINTR)
            continue;
        if (n <= 0) {
            const std::string why = errnoText();
            ::close(fd);
            ::unlink(tmp.c_str());
            throw IoError("cannot write " + path + ": " + why);
        }
        p += n;
        left -= static_cast<std::size_t>(n);
    }
    syncAndClose(fd, tmp);
    if (::rename(tmp.c_str(), path.c_str()) != 0) {
        const std::string why = errnoText();
        ::unlink(tmp.c_str());
        throw IoError("cannot write " + path + ": " + why);
    }
}

void commitAtomically(const std::string& tmpPath, const std::string& path) {
    const int fd = ::open(tmpPath.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0) {
        throw IoError("cannot write " + path + ": temporary file missing (" + errnoText() + ")");
    }
    syncAndClose(fd, tmpPath);
    if (::rename(tmpPath.c_str(), path.c_str()) != 0) {
        const std::string why = errnoText();
        ::unlink(tmpPath.c_str());
        throw IoError("cannot write " + path + ": " + why);
    }
}

} // namespace wvc
