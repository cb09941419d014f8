#pragma once
/// @file DicomSourceTags.h
/// @brief Private: the patient, study and series identifiers of a DICOM series' header.

#include "wvc/study/Study.h"

class vtkDICOMMetaData;

namespace wvc {

/// The identifiers of the first file of `meta` (each a named tag, trimmed of DICOM padding).
DicomSource readDicomSource(vtkDICOMMetaData* meta);

} // namespace wvc
