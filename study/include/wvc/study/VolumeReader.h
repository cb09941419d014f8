#pragma once
/// @file VolumeReader.h
/// @brief Reads a CT scan (DICOM series, NIfTI, MetaImage, NRRD or VTI) into memory as int16
/// Hounsfield units on the input's voxel grid.

#include "wvc/core/Progress.h"
#include "wvc/study/Study.h"

#include <vtkImageData.h>
#include <vtkSmartPointer.h>

#include <array>
#include <string>
#include <vector>

namespace wvc {

/// @brief A CT volume as loaded, on the input's voxel grid.
struct LoadedVolume {
    /// VTK_SHORT, Hounsfield units clamped to [-1024, 3071]; world = origin + index *
    /// spacing, no direction matrix. Voxel order of the file as stored (DICOM: columns = i,
    /// rows = j with the first stored row at j = 0, slices = k ascending along the normal).
    vtkSmartPointer<vtkImageData> ct;
    /// Unit vectors of the i, j, k axes in patient LPS (see Study.h StudyInfo::axesLps).
    std::array<double, 9> axesLps{1, 0, 0, 0, 1, 0, 0, 0, 1};
    /// What was read, e.g. "DICOM series 1.2.3 (CT, 20 slices)" or "NIfTI file x.nii.gz".
    std::string description;
    /// What was done on the way, e.g. "resampled gantry tilt of 18.5 degrees".
    std::vector<std::string> notes;
    /// The patient, study and series identifiers of a DICOM source (empty otherwise).
    DicomSource dicom;
};

/// @brief Choices for readCtVolume.
struct VolumeReadOptions {
    /// The DICOM series to read from a folder that holds several (supine and prone, say): its
    /// SeriesInstanceUID, SeriesNumber or SeriesDescription. Empty: the CT series with the
    /// most slices.
    std::string dicomSeries;
};

/// @brief One series of a DICOM folder, as listDicomSeries finds it.
struct DicomSeriesInfo {
    std::string selector; ///< what VolumeReadOptions::dicomSeries takes to pick this one
    std::string label;    ///< e.g. `#5 "Prone" (CT, 361 files, UID 1.2.3)`
    std::string modality; ///< "CT", "MR", ... (empty when the files do not say)
    long long files = 0;
};

/// The image series of a DICOM folder, from the headers only (unreadable files are
/// skipped); empty when it holds none. Throws InputError when the folder cannot be read.
std::vector<DicomSeriesInfo> listDicomSeries(const std::string& folder);

/// Reads a DICOM folder (or a single DICOM file of a multi-frame series), .nii/.nii.gz,
/// .mha/.mhd, .nrrd/.nhdr or .vti. Throws InputError with one clear sentence on any bad
/// input (missing, unreadable, truncated, not CT, colour, too few slices, missing slices,
/// absurd size, a series asked for that is not there), CancelledError when
/// progress.cancel is set. Reports stage "load".
LoadedVolume readCtVolume(const std::string& path, const Progress& progress = {},
                          const VolumeReadOptions& options = {});

} // namespace wvc
