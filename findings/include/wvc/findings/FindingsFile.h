#pragma once
/// @file FindingsFile.h
/// @brief The text of STUDY/findings.json (format "wvc-findings", version 1; docs/FINDINGS.md).

#include "wvc/findings/Finding.h"

#include <string>
#include <vector>

namespace wvc {

/// @brief The findings of a study as findings.json holds them.
struct FindingsDocument {
    std::vector<Finding> findings; ///< in the order they were added
    int nextId = 1;                ///< the id the next finding gets (ids are never reused)
    bool operator==(const FindingsDocument& o) const {
        return findings == o.findings && nextId == o.nextId;
    }
};

/// @brief Formats and parses findings.json. Each finding also carries its suggested C-RADS
/// category ("c_rads") for other tools; it is recomputed from the size, never read back.
class FindingsFile {
public:
    static constexpr const char* kFileName = "findings.json";
    static constexpr int kVersion = 1;

    static std::string format(const FindingsDocument& document);
    /// Throws InputError with one sentence naming `name` and the fault: not JSON, another
    /// format or version, a field missing or of the wrong type, an unknown type or segment,
    /// a duplicate id, more than kMaxFindings findings.
    static FindingsDocument parse(const std::string& text, const std::string& name);

    static constexpr std::size_t kMaxFindings = 10000;
    static constexpr std::size_t kMaxNoteBytes = 4096;
};

} // namespace wvc
