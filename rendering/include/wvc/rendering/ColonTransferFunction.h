#pragma once
/// @file ColonTransferFunction.h
/// @brief The transfer function preset of the endoscopic view (CT colonography), shared by the
/// distance-field mapper and VTK's stock mappers so that they show exactly the same scene.

#include <vtkSmartPointer.h>

class vtkColorTransferFunction;
class vtkPiecewiseFunction;
class vtkVolumeProperty;

namespace wvc {

/// @brief The classic virtual colonoscopy look: air transparent, the colon wall (from about
/// -500 HU up) opaque and pinkish orange, shaded with a headlight.
///
/// Opacity is exactly zero up to kTransparentBelowHu, so that every lumen voxel (the
/// segmentation's lumen edge lies at -450 HU) is transparent and empty-space skipping through
/// the lumen changes nothing in the image.
class ColonTransferFunction {
public:
    static constexpr double kTransparentBelowHu = -600.0; ///< opacity 0 at and below
    static constexpr double kOpaqueAboveHu = -250.0;      ///< opacity 1 at and above
    static constexpr double kOpacityUnitDistanceMm = 1.0; ///< scalar opacity unit distance

    /// Colour by HU: dark red at the lumen edge to light pinkish orange in tissue.
    static vtkSmartPointer<vtkColorTransferFunction> makeColor();
    /// Opacity by HU: 0 below kTransparentBelowHu, a ramp to 1 at kOpaqueAboveHu.
    static vtkSmartPointer<vtkPiecewiseFunction> makeOpacity();
    /// Both functions, linear interpolation, shading on (ambient, diffuse, specular below).
    static vtkSmartPointer<vtkVolumeProperty> makeProperty();

    static constexpr double kAmbient = 0.25;
    static constexpr double kDiffuse = 0.75;
    static constexpr double kSpecular = 0.25;
    static constexpr double kSpecularPower = 20.0;
};

} // namespace wvc
