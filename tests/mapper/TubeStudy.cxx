#include "TubeStudy.h"

#include "wvc/study/DistanceField.h"

#include <vtkCellArray.h>
#include <vtkPoints.h>

#include <algorithm>
#include <cmath>

namespace wvc::test {

namespace {

double axisLength(const TubeSpec& s) {
    return (s.dims[2] - 1) * s.spacing[2];
}

/// Signed distance-like value: > 0 in the lumen, < 0 in tissue, ~mm near the wall.
double lumenDistance(const TubeSpec& s, double x, double y, double z) {
    const auto a = tubeAxis(s, z);
    const double r = std::hypot(x - a[0], y - a[1]);
    double d = s.radius - r;
    for (double zf : s.ringFoldZ)
        d = std::min(d, std::max(std::abs(z - zf) - 0.5 * s.foldThickness, s.ringHoleRadius - r));
    for (double zf : s.halfMoonFoldZ)
        d = std::min(
            d, std::max(std::abs(z - zf) - 0.5 * s.foldThickness, s.halfMoonCutY - (y - a[1])));
    return d;
}

vtkSmartPointer<vtkImageData> newVolume(const TubeSpec& s, int type) {
    auto image = vtkSmartPointer<vtkImageData>::New();
    image->SetDimensions(s.dims);
    image->SetSpacing(s.spacing);
    image->SetOrigin(s.origin);
    image->AllocateScalars(type, 1);
    return image;
}

void fillCtAndLumen(const TubeSpec& s, vtkImageData* ct, vtkImageData* lumen) {
    short* hu = static_cast<short*>(ct->GetScalarPointer());
    unsigned char* mask = static_cast<unsigned char*>(lumen->GetScalarPointer());
    size_t n = 0;
    for (int k = 0; k < s.dims[2]; ++k)
        for (int j = 0; j < s.dims[1]; ++j)
            for (int i = 0; i < s.dims[0]; ++i, ++n) {
                const double d =
                    lumenDistance(s, s.origin[0] + i * s.spacing[0], s.origin[1] + j * s.spacing[1],
                                  s.origin[2] + k * s.spacing[2]);
                const double tissue = std::clamp(0.5 - d / 1.5, 0.0, 1.0);
                hu[n] = static_cast<short>(std::lround(-1000.0 + 1040.0 * tissue));
                mask[n] = hu[n] < -450 ? 1 : 0;
            }
}

} // namespace

std::array<double, 3> tubeAxis(const TubeSpec& s, double z) {
    const double pi = 3.14159265358979323846;
    const double t = (z - s.origin[2]) / axisLength(s);
    return {s.bendAmplitude * std::sin(2.0 * pi * t), 0.0, z};
}

Study makeTubeStudy(const TubeSpec& spec) {
    Study study;
    study.ct = newVolume(spec, VTK_SHORT);
    study.lumen = newVolume(spec, VTK_UNSIGNED_CHAR);
    fillCtAndLumen(spec, study.ct, study.lumen);
    study.distance = DistanceField::compute(study.lumen);

    auto points = vtkSmartPointer<vtkPoints>::New();
    const double z0 = spec.origin[2] + 8.0, z1 = spec.origin[2] + axisLength(spec) - 8.0;
    std::array<double, 3> last = tubeAxis(spec, z0);
    double travelled = 1.0;
    for (double z = z0; z <= z1; z += 0.01) {
        const auto p = tubeAxis(spec, z);
        travelled += std::sqrt(std::pow(p[0] - last[0], 2) + std::pow(p[1] - last[1], 2) +
                               std::pow(p[2] - last[2], 2));
        last = p;
        if (travelled < 1.0)
            continue;
        travelled = 0.0;
        CenterlinePoint c;
        c.xyzMm = p;
        for (int a = 0; a < 3; ++a)
            c.ijk[a] = (p[a] - spec.origin[a]) / spec.spacing[a];
        c.radiusMm = spec.radius;
        study.path.push_back(c);
        points->InsertNextPoint(p.data());
    }
    auto line = vtkSmartPointer<vtkCellArray>::New();
    line->InsertNextCell(points->GetNumberOfPoints());
    for (vtkIdType i = 0; i < points->GetNumberOfPoints(); ++i)
        line->InsertCellPoint(i);
    study.centerline = vtkSmartPointer<vtkPolyData>::New();
    study.centerline->SetPoints(points);
    study.centerline->SetLines(line);

    for (int a = 0; a < 3; ++a) {
        study.info.dims[a] = spec.dims[a];
        study.info.spacingMm[a] = spec.spacing[a];
        study.info.originMm[a] = spec.origin[a];
    }
    study.info.cameraCount = static_cast<int>(study.path.size());
    study.info.centerlineLengthMm = study.path.size() - 1.0;
    study.info.source = "synthetic tube";
    return study;
}

} // namespace wvc::test
