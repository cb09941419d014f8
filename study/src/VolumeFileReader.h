#pragma once
/// @file VolumeFileReader.h
/// @brief Reads CT volumes stored as NIfTI, MetaImage, NRRD or VTK XML image files.

#include "VolumeReaderMessages.h"

#include "wvc/core/Progress.h"
#include "wvc/study/VolumeReader.h"

#include <vtkSmartPointer.h>

#include <array>
#include <string>

class vtkAlgorithm;
class vtkImageData;
class vtkNIFTIImageReader;

namespace wvc {

class VolumeFileHeader;

/// @brief Reads one volume file with the matching VTK reader, checks its size before the
/// voxels are allocated, converts it to int16 HU (rounded, clamped) and refuses values that
/// are not plausible Hounsfield units. NIfTI: data in the file's voxel order (a qfac of -1
/// is undone), scl_slope/scl_inter applied, origin and axes from the sform (else qform)
/// converted from RAS to LPS, spacing = pixdim. MetaImage and NRRD: spacing as VTK reads
/// it, axes and origin from the header (VolumeFileHeader), truncated raw data refused.
/// VTI: origin and spacing as stored, the direction matrix gives the axes.
class VolumeFileReader {
public:
    enum class Format { Nifti, MetaImage, Nrrd, Vti };
    /// The format of `path` by its extension; false when none matches.
    static bool formatOf(const std::string& path, Format* format);

    VolumeFileReader(const std::string& path, Format format, VolumeReaderMessages& messages);
    LoadedVolume read(const Progress& progress);

private:
    vtkSmartPointer<vtkAlgorithm> makeReader() const;
    vtkImageData* runReader(vtkAlgorithm* reader, const VolumeFileHeader* header,
                            const Progress& progress);
    void failOnErrors(vtkAlgorithm* reader, const std::string& doing);
    void applyNiftiGeometry(vtkNIFTIImageReader* reader, LoadedVolume& volume);

    std::string path_;
    Format format_;
    std::string name_;
    VolumeReaderMessages& messages_;
};

} // namespace wvc
