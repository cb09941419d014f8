#pragma once
/// @file MaskBytes.h
/// @brief A lumen mask's voxels as bytes, without a copy when they already are uint8.

#include <cstdint>
#include <vector>

class vtkImageData;

namespace wvc {

/// The mask's single-component scalars as bytes: the array itself when it is uint8, else a
/// 0/1 copy in `copy`. Throws InputError when the mask has no single-component scalars;
/// `who` names the caller in the message.
const std::uint8_t* maskBytes(vtkImageData* mask, std::vector<std::uint8_t>& copy, const char* who);

} // namespace wvc
