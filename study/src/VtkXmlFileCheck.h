#pragma once
/// @file VtkXmlFileCheck.h
/// @brief Private: a VTK XML file (.vti, .vtp) checked before VTK's reader sees it. VTK 9.1's
/// XML readers allocate what a file announces (the extent, the point and cell counts, the
/// block headers of compressed arrays) before they look at the data, so a 700-byte file could
/// make them take gigabytes (fuzz_volume_files found it).

#include <string>

namespace wvc {

/// Throws InputError ("NAME has ...") when the file announces more data than its bytes can
/// carry: an image extent, a Piece's point or cell count, or a compressed array's block
/// header that needs more values than the file, uncompressed or expanded by its codec's
/// largest ratio, can hold; when a block header announces more compressed bytes than the
/// file holds; or when an image's Piece lies outside its WholeExtent. The file is read as VTK
/// reads it (see XmlStartTag), every array of it, in bounded memory. (A piece within the
/// image but narrower than it is left to VTK: the readers read such pieces a row at a time,
/// since VTK 9.1's whole-slice copy loses the output volume when a slice's data is short.)
void checkVtkXmlFile(const std::string& path, const std::string& name);

} // namespace wvc
