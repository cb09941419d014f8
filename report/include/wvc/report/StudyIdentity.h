#pragma once
/// @file StudyIdentity.h
/// @brief Who and what a report and its DICOM export are about: the source DICOM's patient
/// and study identifiers, or, for a study from another format, identifiers generated from
/// the study folder (stable: every export of the same study joins the same DICOM study).

#include "wvc/study/Study.h"

#include <string>

namespace wvc {

/// @brief The identifiers an export carries.
struct StudyIdentity {
    bool fromDicom = false; ///< the source was DICOM; otherwise the fields are generated
    DicomSource ids;        ///< patient and study identifiers (source's or generated)
    std::string source;     ///< what the study was prepared from (study.json "source")

    /// From the study's study.json "dicom" when present; otherwise Patient ID "WVC-" and a
    /// hash of study.json, Patient Name "WVC^STUDY", and a Study Instance UID under the
    /// UUID-derived root 2.25 from a 128-bit hash of study.json (the same for every export
    /// of the study, never one that a DICOM source has).
    static StudyIdentity of(const StudyInfo& info, const std::string& studyJsonText);
};

/// A UID 2.25.<decimal> from 16 bytes (ISO/IEC 9834-8, as DICOM PS3.5 B.2 allows).
std::string uidFromBytes(const unsigned char (&bytes)[16]);

} // namespace wvc
