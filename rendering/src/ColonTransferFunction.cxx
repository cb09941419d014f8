#include "wvc/rendering/ColonTransferFunction.h"

#include <vtkColorTransferFunction.h>
#include <vtkPiecewiseFunction.h>
#include <vtkVolumeProperty.h>

namespace wvc {

vtkSmartPointer<vtkColorTransferFunction> ColonTransferFunction::makeColor() {
    auto color = vtkSmartPointer<vtkColorTransferFunction>::New();
    color->AddRGBPoint(-1024.0, 0.55, 0.20, 0.15);
    color->AddRGBPoint(kTransparentBelowHu, 0.70, 0.30, 0.22);
    color->AddRGBPoint(-400.0, 0.90, 0.52, 0.40);
    color->AddRGBPoint(-100.0, 0.98, 0.70, 0.55);
    color->AddRGBPoint(200.0, 1.00, 0.82, 0.70);
    color->AddRGBPoint(3071.0, 1.00, 0.90, 0.80);
    return color;
}

vtkSmartPointer<vtkPiecewiseFunction> ColonTransferFunction::makeOpacity() {
    auto opacity = vtkSmartPointer<vtkPiecewiseFunction>::New();
    opacity->AddPoint(-1024.0, 0.0);
    opacity->AddPoint(kTransparentBelowHu, 0.0);
    opacity->AddPoint(-450.0, 0.35);
    opacity->AddPoint(kOpaqueAboveHu, 1.0);
    opacity->AddPoint(3071.0, 1.0);
    return opacity;
}

vtkSmartPointer<vtkVolumeProperty> ColonTransferFunction::makeProperty() {
    auto property = vtkSmartPointer<vtkVolumeProperty>::New();
    property->SetColor(makeColor());
    property->SetScalarOpacity(makeOpacity());
    property->SetInterpolationTypeToLinear();
    property->ShadeOn();
    property->SetAmbient(kAmbient);
    property->SetDiffuse(kDiffuse);
    property->SetSpecular(kSpecular);
    property->SetSpecularPower(kSpecularPower);
    property->SetScalarOpacityUnitDistance(kOpacityUnitDistanceMm);
    return property;
}

} // namespace wvc
