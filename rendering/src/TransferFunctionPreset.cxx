#include "wvc/rendering/TransferFunctionPreset.h"

#include "wvc/rendering/ColonTransferFunction.h"

#include <vtkColorTransferFunction.h>
#include <vtkPiecewiseFunction.h>
#include <vtkVolumeProperty.h>

namespace wvc {

namespace {
constexpr double kLowestHu = -1024.0;
constexpr double kHighestHu = 3071.0;
constexpr double kLumenHu = ColonTransferFunction::kTransparentBelowHu;

struct Shading {
    double ambient, diffuse, specular, power;
};

/// Mucosa detail: the wall becomes opaque over a narrower HU range just above the lumen edge,
/// so the surface follows the -450 HU iso-line closely; deeper red, glossier highlights.
void mucosa(vtkColorTransferFunction& color, vtkPiecewiseFunction& opacity, Shading& shading) {
    color.AddRGBPoint(kLowestHu, 0.50, 0.12, 0.10);
    color.AddRGBPoint(kLumenHu, 0.62, 0.18, 0.14);
    color.AddRGBPoint(-450.0, 0.85, 0.38, 0.30);
    color.AddRGBPoint(-200.0, 0.95, 0.58, 0.48);
    color.AddRGBPoint(200.0, 1.00, 0.78, 0.68);
    color.AddRGBPoint(kHighestHu, 1.00, 0.88, 0.80);
    opacity.AddPoint(kLowestHu, 0.0);
    opacity.AddPoint(kLumenHu, 0.0);
    opacity.AddPoint(-500.0, 0.6);
    opacity.AddPoint(-400.0, 1.0);
    opacity.AddPoint(kHighestHu, 1.0);
    shading = {0.20, 0.80, 0.45, 30.0};
}

/// Translucency: low opacity through the wall, colour by density so that what lies under the
/// surface shows: fat green, soft tissue (polyps) red, contrast-tagged stool and bone white.
void translucent(vtkColorTransferFunction& color, vtkPiecewiseFunction& opacity, Shading& shading) {
    color.AddRGBPoint(kLowestHu, 0.20, 0.55, 0.30);
    color.AddRGBPoint(kLumenHu, 0.20, 0.55, 0.30);
    color.AddRGBPoint(-100.0, 0.25, 0.80, 0.35);
    color.AddRGBPoint(40.0, 0.90, 0.20, 0.15);
    color.AddRGBPoint(200.0, 0.95, 0.60, 0.50);
    color.AddRGBPoint(500.0, 1.00, 1.00, 1.00);
    color.AddRGBPoint(kHighestHu, 1.00, 1.00, 1.00);
    opacity.AddPoint(kLowestHu, 0.0);
    opacity.AddPoint(kLumenHu, 0.0);
    opacity.AddPoint(-450.0, 0.04);
    opacity.AddPoint(-100.0, 0.06);
    opacity.AddPoint(40.0, 0.12);
    opacity.AddPoint(500.0, 0.5);
    opacity.AddPoint(kHighestHu, 0.8);
    shading = {0.45, 0.55, 0.10, 10.0};
}
} // namespace

const char* transferFunctionPresetName(TransferFunctionPreset preset) {
    switch (preset) {
    case TransferFunctionPreset::Mucosa:
        return "mucosa";
    case TransferFunctionPreset::Translucent:
        return "translucent";
    case TransferFunctionPreset::ColonWall:
        break;
    }
    return "colon-wall";
}

const char* transferFunctionPresetTitle(TransferFunctionPreset preset) {
    switch (preset) {
    case TransferFunctionPreset::Mucosa:
        return "Mucosa detail (sharp surface)";
    case TransferFunctionPreset::Translucent:
        return "Translucency (density colours)";
    case TransferFunctionPreset::ColonWall:
        break;
    }
    return "Colon wall (opaque)";
}

std::optional<TransferFunctionPreset> parseTransferFunctionPreset(const std::string& name) {
    for (int i = 0; i < kTransferFunctionPresetCount; ++i) {
        const auto preset = static_cast<TransferFunctionPreset>(i);
        if (name == transferFunctionPresetName(preset))
            return preset;
    }
    return std::nullopt;
}

void applyTransferFunctionPreset(vtkVolumeProperty& property, TransferFunctionPreset preset) {
    vtkColorTransferFunction* color = property.GetRGBTransferFunction(0);
    vtkPiecewiseFunction* opacity = property.GetScalarOpacity(0);
    Shading shading{ColonTransferFunction::kAmbient, ColonTransferFunction::kDiffuse,
                    ColonTransferFunction::kSpecular, ColonTransferFunction::kSpecularPower};
    auto newColor = vtkSmartPointer<vtkColorTransferFunction>::New();
    auto newOpacity = vtkSmartPointer<vtkPiecewiseFunction>::New();
    if (preset == TransferFunctionPreset::Mucosa) {
        mucosa(*newColor, *newOpacity, shading);
    } else if (preset == TransferFunctionPreset::Translucent) {
        translucent(*newColor, *newOpacity, shading);
    } else {
        newColor = ColonTransferFunction::makeColor();
        newOpacity = ColonTransferFunction::makeOpacity();
    }
    // In place: mappers and properties that share these function objects follow.
    color->DeepCopy(newColor);
    color->Modified();
    opacity->DeepCopy(newOpacity);
    opacity->Modified();
    property.SetAmbient(shading.ambient);
    property.SetDiffuse(shading.diffuse);
    property.SetSpecular(shading.specular);
    property.SetSpecularPower(shading.power);
    property.Modified();
}

} // namespace wvc
