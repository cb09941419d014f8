#pragma once
/// @file PacsRecords.h
/// @brief What a query asks a PACS for and what it answers: studies and their series.

#include <string>
#include <vector>

namespace wvc::pacs {

/// @brief Matching keys of a study query; empty fields match everything.
struct FindQuery {
    std::string patientId;   ///< Patient ID, exact
    std::string patientName; ///< Patient's Name, DICOM wildcards * and ? allowed
    std::string dateRange;   ///< Study Date: "YYYYMMDD", "YYYYMMDD-YYYYMMDD", "-YYYYMMDD", ...
    std::string modality;    ///< studies with series of this modality, and only those series
};

/// @brief One series as the PACS lists it.
struct SeriesRecord {
    std::string seriesUid;       ///< Series Instance UID
    std::string studyUid;        ///< Study Instance UID
    std::string number;          ///< Series Number ("" when the PACS has none)
    std::string modality;        ///< e.g. "CT"
    std::string description;     ///< Series Description
    std::string patientPosition; ///< Patient Position, e.g. "HFS", "FFP"
    std::string bodyPart;        ///< Body Part Examined
    int imageCount = -1;         ///< Number of Series Related Instances (-1: not answered)
};

/// @brief One study with its series.
struct StudyRecord {
    std::string studyUid;    ///< Study Instance UID
    std::string patientName; ///< Patient's Name as the PACS holds it (UTF-8 when converted)
    std::string patientId;   ///< Patient ID
    std::string date;        ///< Study Date, YYYYMMDD
    std::string time;        ///< Study Time
    std::string description; ///< Study Description
    std::string accession;   ///< Accession Number
    std::vector<SeriesRecord> series;
};

/// @brief Whether a series was acquired "supine" or "prone" (or "decubitus left/right"):
/// the words of its description when they say so (what the technologist typed), else its
/// Patient Position (HFS/FFS supine, HFP/FFP prone, HFDL/FFDL, HFDR/FFDR decubitus). ""
/// when neither says.
std::string patientPositionLabel(const SeriesRecord& series);

} // namespace wvc::pacs
