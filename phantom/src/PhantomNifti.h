#pragma once
/// @file PhantomNifti.h
/// @brief NIfTI files of phantom volumes with their LPS geometry as an RAS qform/sform.

#include <string>

#include <vtkImageData.h>
#include <vtkSmartPointer.h>

namespace wvc {

/// @brief Writes and reads phantom volumes as NIfTI (.nii or .nii.gz). The image's LPS
/// origin and spacing with identity axes are stored as qform = sform = RAS
/// `diag(-1, -1, 1)` with offset `(-ox, -oy, oz)` (see Phantom.h).
class PhantomNifti {
public:
    /// Writes `image` atomically to `path` (.nii or .nii.gz). Throws InputError for another
    /// extension, IoError when writing fails.
    static void write(vtkImageData* image, const std::string& path);
    /// Reads a file written by write(): the image gets back its LPS origin and spacing.
    /// Throws IoError when unreadable, InputError when its axes are not the phantom's.
    static vtkSmartPointer<vtkImageData> read(const std::string& path);
    /// True when `path` ends in .nii or .nii.gz.
    static bool hasNiftiExtension(const std::string& path);
    /// `path` without its .nii / .nii.gz extension.
    static std::string stem(const std::string& path);
};

} // namespace wvc
