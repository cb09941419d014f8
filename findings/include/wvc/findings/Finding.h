#pragma once
/// @file Finding.h
/// @brief One finding of a CT colonography reading: what it is, where, how large, and the
/// camera that saw it. Plain data; STUDY/findings.json holds a list of them (docs/FINDINGS.md).

#include "wvc/core/NavigationState.h"

#include <array>
#include <optional>
#include <string>

namespace wvc {

/// @brief What a finding is. Bookmark: a view flagged for review (from a handheld), not a
/// lesion until its type is changed.
enum class FindingType { Polyp, Mass, Diverticulum, Other, Bookmark };
constexpr int kFindingTypeCount = 5;
/// "polyp", "mass", "diverticulum", "other", "bookmark".
const char* findingTypeName(FindingType type);
std::optional<FindingType> parseFindingType(const std::string& name);

/// @brief The colon segments of a report, rectum first (the order along the centerline).
enum class ColonSegment { Rectum, Sigmoid, Descending, Transverse, Ascending, Cecum };
constexpr int kColonSegmentCount = 6;
/// "rectum", "sigmoid", "descending", "transverse", "ascending", "cecum".
const char* colonSegmentName(ColonSegment segment);
std::optional<ColonSegment> parseColonSegment(const std::string& name);

/// @brief The camera when a finding was marked: the workstation's navigation state (to go
/// back to exactly that view) and the pose it gives, for tools that know no centerline.
struct FindingCamera {
    NavigationState state;
    std::array<double, 3> eyeMm{};
    std::array<double, 3> focalMm{};
    std::array<double, 3> up{};
    bool operator==(const FindingCamera& o) const {
        return state == o.state && eyeMm == o.eyeMm && focalMm == o.focalMm && up == o.up;
    }
};

/// @brief A measurement: two points on the wall, study world mm.
struct Ruler {
    std::array<double, 3> aMm{};
    std::array<double, 3> bMm{};
    double lengthMm() const;
    bool operator==(const Ruler& o) const { return aMm == o.aMm && bMm == o.bMm; }
};

/// @brief One finding. Positions are study world mm (the grid of study.json: origin + index
/// * spacing, as centerline.csv).
struct Finding {
    int id = 0; ///< unique in its study, assigned by FindingsStore, never reused
    FindingType type = FindingType::Polyp;
    std::array<double, 3> positionMm{};
    double sizeMm = 0.0; ///< largest diameter; 0 = not measured
    ColonSegment segment = ColonSegment::Rectum;
    bool segmentEdited = false; ///< false: estimated from the position along the centerline
    std::string note;
    std::optional<FindingCamera> camera; ///< absent for findings added without a view
    std::optional<Ruler> ruler;          ///< the measurement its size came from, if any
    std::string source;                  ///< "workstation", "handheld", "wvc-findings", ...
    std::string created;                 ///< UTC, ISO 8601

    bool operator==(const Finding& o) const;
    bool operator!=(const Finding& o) const { return !(*this == o); }
};

/// The current time as UTC ISO 8601 ("2026-12-16T16:30:00Z").
std::string utcNow();

} // namespace wvc
