#include "StudyFileChecks.h"

#include "wvc/core/Error.h"

#include <zlib.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <unistd.h>
#include <vector>

namespace wvc {

namespace {

struct FileSum {
    std::uint64_t bytes = 0;
    std::uint32_t crc = 0;
};

/// Size and CRC-32 of a file, or false with errno set.
bool sumFile(const std::string& path, FileSum& out) {
    const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0)
        return false;
    std::vector<unsigned char> buffer(1 << 20);
    uLong crc = crc32(0L, Z_NULL, 0);
    for (;;) {
        const ssize_t n = ::read(fd, buffer.data(), buffer.size());
        if (n < 0 && errno == EINTR)
            continue;
        if (n < 0) {
            const int saved = errno;
            ::close(fd);
            errno = saved;
            return false;
        }
        if (n == 0)
            break;
        crc = crc32(crc, buffer.data(), static_cast<uInt>(n));
        out.bytes += static_cast<std::uint64_t>(n);
    }
    ::close(fd);
    out.crc = static_cast<std::uint32_t>(crc);
    return true;
}

std::string hex8(std::uint32_t v) {
    char text[9];
    std::snprintf(text, sizeof text, "%08x", v);
    return text;
}

} // namespace

nlohmann::json StudyFileChecks::describe(const std::string& path) {
    FileSum sum;
    if (!sumFile(path, sum))
        throw IoError("cannot read back " + path + ": " + std::strerror(errno));
    return {{"bytes", sum.bytes}, {"crc32", hex8(sum.crc)}};
}

void StudyFileChecks::verify(const std::string& dir, const std::string& name,
                             const nlohmann::json& entry) {
    if (!entry.is_object() || !entry.contains("bytes") || !entry["bytes"].is_number_unsigned() ||
        !entry.contains("crc32") || !entry["crc32"].is_string())
        throw InputError("study.json: \"files\" entry of " + name +
                         " needs \"bytes\" and \"crc32\"");
    FileSum sum;
    const std::string path = dir.empty() || dir.back() == '/' ? dir + name : dir + "/" + name;
    if (!sumFile(path, sum))
        throw InputError("study file " + name + " is unreadable: " + std::strerror(errno));
    const std::uint64_t expected = entry["bytes"].get<std::uint64_t>();
    if (sum.bytes != expected)
        throw InputError("study file " + name + " is " +
                         (sum.bytes < expected ? "truncated" : "altered") + ": " +
                         std::to_string(sum.bytes) + " bytes, study.json says " +
                         std::to_string(expected));
    if (hex8(sum.crc) != entry["crc32"].get<std::string>())
        throw InputError("study file " + name + " is damaged or altered: its CRC-32 is " +
                         hex8(sum.crc) + ", study.json says " + entry["crc32"].get<std::string>());
}

void StudyFileChecks::verifyAll(const std::string& dir, const nlohmann::json& studyJson) {
    if (!studyJson.contains("files"))
        return;
    const nlohmann::json& files = studyJson["files"];
    if (!files.is_object())
        throw InputError("study.json: \"files\" must be an object");
    for (const auto& [name, entry] : files.items()) {
        if (name.empty() || name.find('/') != std::string::npos || name[0] == '.')
            throw InputError("study.json: \"files\" names a file outside the folder: " + name);
        verify(dir, name, entry);
    }
}

} // namespace wvc
