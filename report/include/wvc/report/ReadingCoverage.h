#pragma once
/// @file ReadingCoverage.h
/// @brief How much of the colon wall the reading showed, from STUDY/reading.json when the
/// study has one (written by the workstation's reading, issue 13: format "wvc-reading").

#include <optional>
#include <string>

namespace wvc {

/// @brief The seen fractions (0..1) of the wall's area and when they were last updated.
struct ReadingCoverage {
    double seen = 0.0;     ///< by any frame ("seen")
    double forward = 0.0;  ///< by the forward pass ("seen_forward")
    double backward = 0.0; ///< by the backward pass ("seen_backward")
    double both = 0.0;     ///< by both passes ("seen_both")
    double wallAreaMm2 = 0.0;
    std::string updated;

    /// The coverage of `studyDir`'s reading.json; nothing when the study has none. Throws
    /// InputError naming the file when it is not a readable wvc reading.
    static std::optional<ReadingCoverage> read(const std::string& studyDir);
};

} // namespace wvc
