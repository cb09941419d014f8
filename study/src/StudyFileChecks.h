#pragma once
/// @file StudyFileChecks.h
/// @brief Private: the size and CRC-32 of each data file of a study folder, as study.json's
/// "files" object records them, and checking a folder against it before anything is parsed.

#include <nlohmann/json.hpp>

#include <cstdint>
#include <string>

namespace wvc {

/// @brief Sizes and CRC-32s of study files. CRC-32 finds truncated, damaged and edited
/// files (disk faults, careless copies); it is no defence against deliberate forgery.
class StudyFileChecks {
public:
    /// {"bytes": N, "crc32": "8 hex digits"} of the file at `path`; throws IoError.
    static nlohmann::json describe(const std::string& path);
    /// Compares the file `name` in `dir` with its entry; throws InputError naming the file.
    static void verify(const std::string& dir, const std::string& name,
                       const nlohmann::json& entry);
    /// Verifies every file listed in study.json's "files" object (a study written before
    /// that key existed has none: nothing to check).
    static void verifyAll(const std::string& dir, const nlohmann::json& studyJson);
};

} // namespace wvc
