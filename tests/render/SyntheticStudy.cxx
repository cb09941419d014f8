#include "SyntheticStudy.h"

#include <vtkCellArray.h>
#include <vtkFlyingEdges3D.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

namespace wvc::test {

namespace {
constexpr double kPi = 3.14159265358979323846;
constexpr double kOrigin[3] = {-54.0, -45.0, -60.0};

/// The tube axis: an S in the x-z plane, from z = -48 (rectum) to z = +48 (cecum).
glm::dvec3 axisPoint(double s) {
    return {14.0 * std::sin(2.0 * kPi * s), -6.0, -48.0 + 96.0 * s};
}

std::vector<glm::dvec3> denseAxis() {
    std::vector<glm::dvec3> pts;
    for (int i = 0; i <= 2000; ++i)
        pts.push_back(axisPoint(i / 2000.0));
    return pts;
}

double distanceToAxis(const glm::dvec3& p, const std::vector<glm::dvec3>& axis, double* sOut) {
    double best = 1e300;
    size_t bestI = 0;
    for (size_t i = 0; i < axis.size(); i += 4) {
        const double d = glm::length(p - axis[i]);
        if (d < best)
            best = d, bestI = i;
    }
    const size_t lo = bestI >= 4 ? bestI - 4 : 0, hi = std::min(axis.size() - 1, bestI + 4);
    for (size_t i = lo; i <= hi; ++i) {
        const double d = glm::length(p - axis[i]);
        if (d < best)
            best = d, bestI = i;
    }
    if (sOut)
        *sOut = static_cast<double>(bestI) / (axis.size() - 1);
    return best;
}

/// Lumen radius at axis parameter s: a ring fold narrows the tube around s = 0.5.
double lumenRadius(double s) {
    const double fold = std::exp(-std::pow((s - 0.5) / 0.012, 2.0));
    return SyntheticStudy::kTubeRadiusMm * (1.0 - 0.55 * fold);
}

vtkSmartPointer<vtkImageData> makeVolume(int type) {
    auto img = vtkSmartPointer<vtkImageData>::New();
    img->SetDimensions(SyntheticStudy::kDims[0], SyntheticStudy::kDims[1],
                       SyntheticStudy::kDims[2]);
    img->SetSpacing(SyntheticStudy::kSpacingMm, SyntheticStudy::kSpacingMm,
                    SyntheticStudy::kSpacingMm);
    img->SetOrigin(kOrigin[0], kOrigin[1], kOrigin[2]);
    img->AllocateScalars(type, 1);
    return img;
}

short tissueHu(const glm::dvec3& p) {
    const double body = std::pow(p.x / 50.0, 2.0) + std::pow((p.y + 2.0) / 40.0, 2.0);
    if (body > 1.0)
        return -1000;
    if (std::hypot(p.x, p.y - SyntheticStudy::spineYmm()) < 8.0)
        return 700;
    if (std::hypot(p.x - SyntheticStudy::leftRodXmm(), p.y + 4.0) < 3.0)
        return 400;
    return static_cast<short>(40.0 + 15.0 * std::sin(p.x * 0.4) * std::cos(p.z * 0.3));
}
} // namespace

double SyntheticStudy::spineYmm() {
    return 26.0;
}
double SyntheticStudy::leftRodXmm() {
    return 38.0;
}

Study SyntheticStudy::make() {
    Study study;
    study.ct = makeVolume(VTK_SHORT);
    study.lumen = makeVolume(VTK_UNSIGNED_CHAR);
    study.distance = makeVolume(VTK_UNSIGNED_CHAR);
    auto* ct = static_cast<short*>(study.ct->GetScalarPointer());
    auto* lumen = static_cast<unsigned char*>(study.lumen->GetScalarPointer());
    auto* dist = static_cast<unsigned char*>(study.distance->GetScalarPointer());
    const auto axis = denseAxis();
    size_t n = 0;
    for (int k = 0; k < kDims[2]; ++k)
        for (int j = 0; j < kDims[1]; ++j)
            for (int i = 0; i < kDims[0]; ++i, ++n) {
                const glm::dvec3 p{kOrigin[0] + i * kSpacingMm, kOrigin[1] + j * kSpacingMm,
                                   kOrigin[2] + k * kSpacingMm};
                double s = 0.0;
                const double d = distanceToAxis(p, axis, &s);
                const bool inTube = s > 0.0 && s < 1.0 && d < lumenRadius(s);
                ct[n] = inTube ? -1000 : tissueHu(p);
                lumen[n] = inTube ? 1 : 0;
                dist[n] = inTube ? static_cast<unsigned char>(std::clamp(
                                       std::floor((lumenRadius(s) - d) / kSpacingMm), 0.0, 255.0))
                                 : 0;
            }
    vtkNew<vtkFlyingEdges3D> surface;
    surface->SetInputData(study.lumen);
    surface->SetValue(0, 0.5);
    surface->ComputeNormalsOn();
    surface->Update();
    study.surface = surface->GetOutput();

    vtkNew<vtkPoints> pts;
    vtkNew<vtkCellArray> line;
    const double lengthStep = 1.0;
    double arc = 0.0;
    glm::dvec3 last = axisPoint(0.02);
    for (size_t i = 0; i < axis.size(); ++i) {
        const double s = static_cast<double>(i) / (axis.size() - 1);
        if (s < 0.02 || s > 0.98)
            continue;
        arc += glm::length(axis[i] - last);
        last = axis[i];
        if (!study.path.empty() && arc < lengthStep)
            continue;
        arc = 0.0;
        CenterlinePoint cp;
        cp.xyzMm = {axis[i].x, axis[i].y, axis[i].z};
        for (int c = 0; c < 3; ++c)
            cp.ijk[c] = (cp.xyzMm[c] - kOrigin[c]) / kSpacingMm;
        cp.radiusMm = lumenRadius(s);
        study.path.push_back(cp);
    }
    line->InsertNextCell(static_cast<vtkIdType>(study.path.size()));
    for (const auto& cp : study.path)
        line->InsertCellPoint(pts->InsertNextPoint(cp.xyzMm.data()));
    study.centerline = vtkSmartPointer<vtkPolyData>::New();
    study.centerline->SetPoints(pts);
    study.centerline->SetLines(line);

    study.info.dims = {kDims[0], kDims[1], kDims[2]};
    study.info.spacingMm = {kSpacingMm, kSpacingMm, kSpacingMm};
    study.info.originMm = {kOrigin[0], kOrigin[1], kOrigin[2]};
    study.info.cameraCount = static_cast<int>(study.path.size());
    study.info.centerlineLengthMm = static_cast<double>(study.path.size() - 1);
    study.info.segments = 1;
    study.info.source = "synthetic S-tube";
    return study;
}

} // namespace wvc::test
