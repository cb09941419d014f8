#pragma once
/// @file ReportPdf.h
/// @brief The report as a PDF (Qt's QPdfWriter), written atomically.

#include "wvc/report/ReportData.h"

#include <string>

namespace wvc {

/// @brief Lays a report out on A4 pages: page 1 the header (patient and study from the
/// source DICOM, or "not from DICOM"), the study's C-RADS category, the findings table
/// (number, segment, type, size, C-RADS, note) and the coverage of the reading; then one
/// page per finding with its endoscopic snapshot and its three slices (four images), the
/// marker drawn in each. Needs a QGuiApplication (the offscreen platform will do).
class ReportPdf {
public:
    /// Writes `path` (a temporary beside it, renamed into place). Throws IoError.
    static void write(const ReportData& report, const std::string& path);
    /// Pages write() produces for `report`: 1 + one per finding.
    static int pageCount(const ReportData& report) { return 1 + int(report.findings.size()); }
};

} // namespace wvc
