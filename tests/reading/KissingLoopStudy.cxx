#include "KissingLoopStudy.h"

#include "wvc/study/DistanceField.h"

#include <vtkCellArray.h>
#include <vtkPoints.h>

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

namespace wvc::test {

namespace {

using L = KissingLoop;
constexpr double kPi = 3.14159265358979323846;
constexpr int kDims[3] = {72, 32, 230};
constexpr double kOrigin[3] = {-21.0, -15.5, 0.0};

/// How far each leg bows towards the other at height z: 8 mm at the waist, a smooth bump
/// 60 mm long, so the walls meet over 25 mm.
double bow(double z) {
    const double u = (z - L::kWaistZ) / 30.0;
    return std::abs(u) >= 1.0 ? 0.0 : 8.0 * 0.5 * (1.0 + std::cos(kPi * u));
}

double legAxisX(int leg, double z) {
    return leg == 0 ? L::kLegX[0] + bow(z) : L::kLegX[1] - bow(z);
}

/// Distance from the colon's axis (the two legs and the bend), mm.
double axisDistance(double x, double y, double z) {
    double d = 1e9;
    for (int leg : {0, 1}) {
        const double zc = std::clamp(z, L::kBottomZ, L::kTopZ);
        d = std::min(d,
                     std::sqrt(std::pow(x - legAxisX(leg, zc), 2) + y * y + std::pow(z - zc, 2)));
    }
    const double cx = 0.5 * (L::kLegX[0] + L::kLegX[1]), bend = 0.5 * (L::kLegX[1] - L::kLegX[0]);
    if (z >= L::kTopZ) { // the half circle over the top
        const double r = std::hypot(x - cx, z - L::kTopZ);
        d = std::min(d, std::hypot(r - bend, y));
    }
    return d;
}

vtkSmartPointer<vtkImageData> newVolume(int type) {
    auto image = vtkSmartPointer<vtkImageData>::New();
    image->SetDimensions(kDims[0], kDims[1], kDims[2]);
    image->SetSpacing(1.0, 1.0, 1.0);
    image->SetOrigin(kOrigin[0], kOrigin[1], kOrigin[2]);
    image->AllocateScalars(type, 1);
    return image;
}

std::vector<glm::dvec3> forcedPath() {
    std::vector<glm::dvec3> corners = {{legAxisX(0, 12.0), 0, 12.0},
                                       {legAxisX(0, L::kWaistZ), 0, L::kWaistZ},
                                       {legAxisX(1, L::kWaistZ), 0, L::kWaistZ},
                                       {legAxisX(1, 12.0), 0, 12.0}};
    std::vector<glm::dvec3> path;
    for (std::size_t c = 0; c + 1 < corners.size(); ++c) {
        const double length = glm::distance(corners[c], corners[c + 1]);
        const int steps = std::max(1, static_cast<int>(std::lround(length)));
        for (int s = 0; s < steps; ++s) {
            const double t = double(s) / steps;
            glm::dvec3 p = corners[c] + t * (corners[c + 1] - corners[c]);
            if (c != 1) // on a leg: follow its axis
                p.x = legAxisX(c == 0 ? 0 : 1, p.z);
            path.push_back(p);
        }
    }
    path.push_back(corners.back());
    return path;
}

} // namespace

Study makeKissingLoopStudy() {
    Study study;
    study.ct = newVolume(VTK_SHORT);
    study.lumen = newVolume(VTK_UNSIGNED_CHAR);
    short* hu = static_cast<short*>(study.ct->GetScalarPointer());
    unsigned char* mask = static_cast<unsigned char*>(study.lumen->GetScalarPointer());
    std::size_t n = 0;
    for (int k = 0; k < kDims[2]; ++k)
        for (int j = 0; j < kDims[1]; ++j)
            for (int i = 0; i < kDims[0]; ++i, ++n) {
                const double d =
                    L::kRadius - axisDistance(kOrigin[0] + i, kOrigin[1] + j, kOrigin[2] + k);
                const double tissue = std::clamp(0.5 - d / 1.5, 0.0, 1.0);
                hu[n] = static_cast<short>(std::lround(-1000.0 + 1040.0 * tissue));
                mask[n] = hu[n] < -450 ? 1 : 0;
            }
    study.distance = DistanceField::compute(study.lumen);
    auto points = vtkSmartPointer<vtkPoints>::New();
    for (const glm::dvec3& p : forcedPath()) {
        CenterlinePoint c;
        c.xyzMm = {p.x, p.y, p.z};
        for (int a = 0; a < 3; ++a)
            c.ijk[a] = c.xyzMm[a] - kOrigin[a];
        c.radiusMm = L::kRadius - 4.0; // inside the lumen everywhere, the merge included
        study.path.push_back(c);
        points->InsertNextPoint(p.x, p.y, p.z);
    }
    auto line = vtkSmartPointer<vtkCellArray>::New();
    line->InsertNextCell(points->GetNumberOfPoints());
    for (vtkIdType i = 0; i < points->GetNumberOfPoints(); ++i)
        line->InsertCellPoint(i);
    study.centerline = vtkSmartPointer<vtkPolyData>::New();
    study.centerline->SetPoints(points);
    study.centerline->SetLines(line);
    for (int a = 0; a < 3; ++a) {
        study.info.dims[a] = kDims[a];
        study.info.spacingMm[a] = 1.0;
        study.info.originMm[a] = kOrigin[a];
    }
    study.info.cameraCount = static_cast<int>(study.path.size());
    study.info.centerlineLengthMm = study.path.size() - 1.0;
    study.info.source = "synthetic kissing loop";
    return study;
}

} // namespace wvc::test
