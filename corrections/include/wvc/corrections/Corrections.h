#pragma once
/// @file Corrections.h
/// @brief The radiologist's corrections of what preparation decided, and their file
/// STUDY/corrections.json (docs/CORRECTIONS.md).

#include <array>
#include <string>
#include <vector>

namespace wvc {

/// @brief Regions to take into the lumen or out of it (ids of study.json "regions") and
/// points the centerline must pass through (mm, the study grid's world), in the order given.
struct Corrections {
    std::vector<int> include;
    std::vector<int> exclude;
    std::vector<std::array<double, 3>> waypointsMm;
    bool empty() const { return include.empty() && exclude.empty() && waypointsMm.empty(); }
    bool operator==(const Corrections& o) const {
        return include == o.include && exclude == o.exclude && waypointsMm == o.waypointsMm;
    }
};

/// @brief Reads and writes corrections.json.
class CorrectionsFile {
public:
    /// STUDY/corrections.json.
    static std::string pathIn(const std::string& studyDir);
    /// Parses a corrections file. Throws IoError when it cannot be read, InputError naming
    /// the fault when it is not a corrections file (format "wvc-corrections", version 1).
    static Corrections read(const std::string& path);
    /// The file's text for `c`.
    static std::string format(const Corrections& c);
    /// Writes atomically (a reader sees the old file or the new one). Throws IoError.
    static void write(const std::string& path, const Corrections& c);
    static constexpr int kVersion = 1;
};

} // namespace wvc
