#pragma once
/// @file AtomicFile.h
/// @brief Write a file so that readers see either the old content or the whole new one.

#include <cstdint>
#include <string>
#include <vector>

namespace wvc {

/// @brief Writes `bytes` to a temporary file beside `path`, flushes it to disk, then renames
/// it over `path`. Throws IoError; on failure `path` is untouched and no temporary remains.
void writeFileAtomically(const std::string& path, const void* bytes, std::size_t size);
inline void writeFileAtomically(const std::string& path, const std::string& text) {
    writeFileAtomically(path, text.data(), text.size());
}
inline void writeFileAtomically(const std::string& path, const std::vector<std::uint8_t>& b) {
    writeFileAtomically(path, b.data(), b.size());
}

/// @brief A temporary path beside `path` for writers that need a file name (e.g. VTK
/// writers): write there, then call commitAtomically(). Unique per process and call.
std::string temporaryPathBeside(const std::string& path);
/// @brief fsyncs `tmpPath` and renames it onto `path`; removes `tmpPath` and throws IoError
/// on failure.
void commitAtomically(const std::string& tmpPath, const std::string& path);

} // namespace wvc
