#pragma once
/// @file ReadingFiles.h
/// @brief A study's reading on disk: `reading.json` (what was read, in words and figures) and
/// `reading.marks` (the seen marks), both in the study folder, each written atomically.

#include "wvc/reading/SeenMarks.h"
#include "wvc/reading/SurfaceElements.h"
#include "wvc/reading/ViewingRules.h"

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace wvc {

/// @brief What a reading keeps between sessions.
struct ReadingRecord {
    std::vector<std::uint8_t> marks;   ///< one byte of mark bits per surface element
    std::uint64_t readingId = 0;       ///< new at every start or reset
    std::array<long long, 3> frames{}; ///< frames marked per ReadingPass
    std::string started;               ///< UTC, ISO 8601
    std::string updated;
};

/// @brief Reads and writes the reading files.
///
/// `reading.marks`: little-endian binary, "WVCR", u32 version 1, u32 element count, u64 the
/// elements' signature, u64 reading id, u32 byte count, then that many bytes of zlib data
/// inflating to one byte of mark bits per element (SeenMarks bits). It is the authority.
/// `reading.json`: format "wvc-reading", version 1, the marks file's name, element count,
/// signature and reading id (hex), wall area, the seen fractions, frames per pass, the
/// viewing rules, started and updated times. The marks are written first, the JSON last.
class ReadingFiles {
public:
    static constexpr const char* kJsonName = "reading.json";
    static constexpr const char* kMarksName = "reading.marks";
    static constexpr int kVersion = 1;

    /// The reading in `folder`, or nothing when it holds no reading.marks. Throws
    /// InputError naming the file and the fault when a file is corrupt or belongs to another
    /// lumen mask (element count or signature differ), IoError when it cannot be read.
    static std::optional<ReadingRecord> load(const std::string& folder,
                                             const SurfaceElements& elements);
    /// Writes both files atomically. Throws IoError.
    static void save(const std::string& folder, const SurfaceElements& elements,
                     const ReadingRecord& record, const Coverage& coverage,
                     const ViewingRules& rules);
    /// Renames reading.json and reading.marks to *.old (replacing older ones), so a reading
    /// that cannot be used is kept; returns what it did in words.
    static std::string moveAside(const std::string& folder);
    /// `folder`/`name`.
    static std::string path(const std::string& folder, const char* name);
};

} // namespace wvc
