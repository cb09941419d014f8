#pragma once
/// @file TransferFunctionPreset.h
/// @brief The looks a radiologist can pick for the endoscopic view: the classic colon wall,
/// a mucosa-detail look and a translucency look, all transparent through the lumen.

#include <optional>
#include <string>

class vtkVolumeProperty;

namespace wvc {

/// @brief Which transfer function the endoscopic view uses. ColonWall is the default and is
/// exactly ColonTransferFunction::makeProperty().
///
/// Every preset keeps opacity exactly 0 at and below ColonTransferFunction::kTransparentBelowHu,
/// so the distance-field mapper's skipping through the lumen never changes the image.
enum class TransferFunctionPreset {
    ColonWall,   ///< opaque pinkish wall, the classic virtual colonoscopy view (default)
    Mucosa,      ///< steeper opacity ramp and stronger highlights: folds and small bumps
    Translucent, ///< translucency rendering: the wall half see-through, coloured by density
                 ///< (fat green, soft tissue red, contrast and bone white)
};
constexpr int kTransferFunctionPresetCount = 3;

/// Settings and command-line name: "colon-wall", "mucosa", "translucent".
const char* transferFunctionPresetName(TransferFunctionPreset preset);
/// Menu text, e.g. "Colon wall (opaque)".
const char* transferFunctionPresetTitle(TransferFunctionPreset preset);
/// Parses a name written by transferFunctionPresetName; empty when unknown.
std::optional<TransferFunctionPreset> parseTransferFunctionPreset(const std::string& name);

/// Rewrites `property`'s colour and opacity functions in place and sets the preset's shading,
/// so every mapper sharing the property (or its functions) shows the preset on its next render;
/// the distance-field mapper re-uploads its transfer texture when their MTime changes.
void applyTransferFunctionPreset(vtkVolumeProperty& property, TransferFunctionPreset preset);

} // namespace wvc
