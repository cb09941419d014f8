#pragma once
/// @file VolumeFileHeader.h
/// @brief What VTK's MetaImage and NRRD readers ignore in those text headers: whether the
/// voxel data is complete, and the axis directions.

#include <array>
#include <set>
#include <string>

namespace wvc {

/// @brief Parses the text header of a MetaImage (.mha/.mhd) or NRRD (.nrrd/.nhdr) file (at
/// most 64 KiB). Knows where uncompressed voxel data lies, so that truncated files can be
/// refused (VTK's readers pad them silently), and the axis directions and origin in patient
/// LPS: MetaImage TransformMatrix/Offset (LPS by convention), NRRD space directions/space
/// origin in an LPS or RAS space.
class VolumeFileHeader {
public:
    VolumeFileHeader(const std::string& path, bool metaImage);

    /// NRRD: throws InputError unless the header is one VTK's reader handles safely: the
    /// magic line NRRD0001 to NRRD0005, the fields type, dimension, sizes and encoding (raw or
    /// ascii or gzip), a dimension of 1 to 16 followed by as many positive sizes, header lines of
    /// text (no control bytes), and voxel data that exists.
    /// (VTK 9.1 reads from a null stream, or loops forever, otherwise.)
    void checkNrrdStructure(const std::string& name) const;
    /// MetaImage: throws InputError unless every header line is "Key = value" with a key of
    /// letters, digits and underscores, no line is longer than 255 bytes or holds a control
    /// byte, and
    /// NDims, DimSize, ElementType and ElementDataFile are there. (VTK 9.1's MetaIO copies
    /// field names into fixed buffers without checking their length.)
    void checkMetaImageStructure(const std::string& name) const;

    /// Throws InputError when uncompressed voxel data holds fewer bytes than `dims` voxels of
    /// `bytesPerVoxel` need. Compressed data, skipped headers and file lists are not checked.
    void checkDataComplete(const std::array<int, 3>& dims, int bytesPerVoxel,
                           const std::string& name) const;

    bool hasAxes() const { return hasAxes_; }
    /// Unit vectors of the i, j, k axes in LPS (valid when hasAxes()).
    const std::array<double, 9>& axesLps() const { return axesLps_; }
    bool hasOrigin() const { return hasOrigin_; }
    const std::array<double, 3>& originLps() const { return originLps_; }

private:
    void parseField(const std::string& key, const std::string& value, std::streamoff next);
    void checkMetaImageLine(const std::string& line);
    void finishGeometry();
    bool sizesMatchDimension() const;

    std::string path_;
    bool metaImage_;
    bool checkable_ = true;
    std::string magic_;                 ///< the first line
    std::set<std::string> fields_;      ///< keys seen
    std::string encoding_;              ///< NRRD encoding, lower case
    std::string dimension_;             ///< NRRD dimension, lower case
    std::string sizes_;                 ///< NRRD sizes, lower case
    std::string ndims_;                 ///< MetaImage NDims, lower case
    std::string channels_;              ///< MetaImage ElementNumberOfChannels, lower case
    bool sizesBeforeDimension_ = false; ///< NRRD: VTK reads sizes as long as dimension says
    std::string badLine_;               ///< MetaImage: why the first malformed line is
    bool controlByte_ = false;          ///< NRRD: a header line holds a control byte
    std::string dataFile_;
    bool dataFileList_ = false; ///< the voxels are in several files (LIST, a pattern)
    std::streamoff dataOffset_ = -1;
    bool rasSpace_ = false;
    bool hasAxes_ = false;
    bool hasOrigin_ = false;
    std::array<double, 9> axesLps_{1, 0, 0, 0, 1, 0, 0, 0, 1};
    std::array<double, 3> originLps_{0, 0, 0};
};

} // namespace wvc
