#pragma once
/// @file ReportData.h
/// @brief Everything a reading's report shows: who and what, the findings, the study's
/// C-RADS category, each finding's snapshots, and the reading's coverage.

#include "wvc/core/RgbImage.h"
#include "wvc/findings/CRads.h"
#include "wvc/findings/Finding.h"
#include "wvc/report/ReadingCoverage.h"
#include "wvc/report/StudyIdentity.h"

#include <optional>
#include <string>
#include <vector>

namespace wvc {

/// @brief One finding's pictures, its marker drawn in: the endoscopic view from the camera
/// that marked it, and the axial, coronal and sagittal slices centred on it.
struct FindingSnapshots {
    RgbImage endoscopic;
    RgbImage axial;
    RgbImage coronal;
    RgbImage sagittal;
    /// The four in report order with their names ("endoscopic", "axial", ...).
    std::vector<std::pair<const char*, const RgbImage*>> all() const {
        return {{"endoscopic", &endoscopic},
                {"axial", &axial},
                {"coronal", &coronal},
                {"sagittal", &sagittal}};
    }
};

/// @brief The content of a report, ready to be laid out (PDF) or exported (DICOM).
struct ReportData {
    std::string studyName; ///< the study folder's name
    StudyIdentity identity;
    std::vector<Finding> findings;        ///< lesions first by id, bookmarks last
    std::vector<FindingSnapshots> images; ///< one per finding, same order
    CRadsCategory category = CRadsCategory::C1;
    std::optional<ReadingCoverage> coverage;
    std::string created; ///< UTC, ISO 8601
};

} // namespace wvc
