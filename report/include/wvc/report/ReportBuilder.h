#pragma once
/// @file ReportBuilder.h
/// @brief Gathers a report's content from a study folder: identifiers, findings, coverage,
/// and the snapshots rendered with the study's own views.

#include "wvc/report/ReportData.h"
#include "wvc/study/Study.h"

#include <string>

namespace wvc {

class StudyFrameSource;

/// @brief Renders each finding's snapshots with a StudyFrameSource (call it on the thread
/// that owns that source's OpenGL context).
class ReportBuilder {
public:
    static constexpr int kEndoscopicSide = 480; ///< pixels of the endoscopic snapshot
    static constexpr int kSliceSide = 320;      ///< pixels of each slice
    static constexpr double kSliceFovMm = 90.0; ///< field of view of the slices

    /// `studyDir` holds `study` (for study.json's text and reading.json). The findings are
    /// the given ones (the workstation's list), ordered lesions first, bookmarks last.
    /// Throws InputError (an unreadable reading.json), RenderingError.
    static ReportData build(const Study& study, const std::string& studyDir,
                            std::vector<Finding> findings, StudyFrameSource& views);

    /// The endoscopic camera for a finding: the one it was marked with, or else a
    /// centerline position 10 to 30 mm away with a clear line through the lumen to it,
    /// turned to face it.
    static NavigationState viewOf(const Study& study, const Finding& finding);
};

} // namespace wvc
