#pragma once
/// @file VtiCompressionCheck.h
/// @brief Private: the block headers of a compressed VTK image (.vti) checked before VTK's
/// reader sees them. VTK 9.1's XML reader allocates what a block header announces before it
/// looks at the data, so a 700-byte file could make it take gigabytes (fuzz_volume_files
/// found it).

#include <string>

namespace wvc {

/// Throws InputError ("NAME has ...") when a compressed .vti file (a `compressor` on its
/// VTKFile element) holds a DataArray, appended or inline binary, raw or base64, whose block
/// header announces more compressed bytes than the file holds, or more uncompressed bytes
/// than its WholeExtent of that array's type and components can hold. Uncompressed files
/// pass unchecked (their sizes follow from the extent, which is checked later).
void checkVtiCompression(const std::string& path, const std::string& name);

} // namespace wvc
