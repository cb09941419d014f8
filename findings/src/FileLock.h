#pragma once
/// @file FileLock.h
/// @brief Private: an exclusive advisory lock (flock) on a lock file, held for a scope.

#include <string>

namespace wvc {

/// @brief Locks `path` (created if missing) exclusively until destroyed. Throws IoError when
/// the lock file cannot be opened. Processes that die release their locks.
class FileLock {
public:
    explicit FileLock(const std::string& path);
    ~FileLock();
    FileLock(const FileLock&) = delete;
    FileLock& operator=(const FileLock&) = delete;

private:
    int fd_ = -1;
};

} // namespace wvc
