#pragma once
/// @file NiftiHeaderCheck.h
/// @brief Private: the NIfTI header checked before VTK's reader sees it. VTK 9.1's
/// vtkNIFTIImageReader takes a header without the NIfTI magic for an ANALYZE one and
/// crashes on nonsense dimensions (fuzz_volume_files found it).

#include <string>

namespace wvc {

/// Throws InputError ("cannot read NAME: why") unless `path` (.nii, or .nii.gz) starts with
/// a NIfTI-1 or NIfTI-2 single-file header: its size and magic ("n+1" / "n+2"), 1 to 7
/// dimensions of at least one voxel each, a known scalar data type with its bit count, and
/// the voxel data starting after the header.
void checkNiftiHeader(const std::string& path, const std::string& name);

} // namespace wvc
