#pragma once
/// @file SecondaryCaptureExport.h
/// @brief Each snapshot of a report as a DICOM Secondary Capture image (vtk-dicom), in one
/// new series of the source's study, ready to be sent to PACS.

#include "wvc/report/ReportData.h"

#include <string>
#include <vector>

namespace wvc {

/// @brief Writes `DIR/SC0001.dcm` ... : Secondary Capture Image Storage, RGB, one file per
/// snapshot (per finding: endoscopic, axial, coronal, sagittal). Patient (name, ID, birth
/// date, sex) and study (Study Instance UID, ID, date, time, description, accession number,
/// referring physician) are the source's (StudyIdentity); the series is new (a new Series
/// Instance UID, number 900, "wvc CTC findings"), each image has a new SOP Instance UID, its
/// instance number, and image comments naming the finding and view.
class SecondaryCaptureExport {
public:
    static constexpr int kSeriesNumber = 900;
    static constexpr const char* kSeriesDescription = "wvc CTC findings";

    /// Writes into `dir` (created; into a temporary folder renamed onto it, so a failure
    /// leaves no partial series; an existing `dir` is replaced). Returns the file paths.
    /// Throws IoError.
    static std::vector<std::string> write(const ReportData& report, const std::string& dir);
};

} // namespace wvc
