#include "ReadingTestMasks.h"

#include <vtkCellArray.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

#include <glm/geometric.hpp>

#include <cmath>

namespace wvc::test {

vtkSmartPointer<vtkImageData> makeMask(const std::array<int, 3>& dims,
                                       const std::array<double, 3>& spacing,
                                       const std::array<double, 3>& origin,
                                       const std::function<bool(double, double, double)>& inside) {
    auto mask = vtkSmartPointer<vtkImageData>::New();
    mask->SetDimensions(dims[0], dims[1], dims[2]);
    mask->SetSpacing(spacing[0], spacing[1], spacing[2]);
    mask->SetOrigin(origin[0], origin[1], origin[2]);
    mask->AllocateScalars(VTK_UNSIGNED_CHAR, 1);
    auto* v = static_cast<unsigned char*>(mask->GetScalarPointer());
    std::size_t n = 0;
    for (int k = 0; k < dims[2]; ++k)
        for (int j = 0; j < dims[1]; ++j)
            for (int i = 0; i < dims[0]; ++i, ++n)
                v[n] = inside(origin[0] + i * spacing[0], origin[1] + j * spacing[1],
                              origin[2] + k * spacing[2])
                           ? 1
                           : 0;
    return mask;
}

Study flatWallStudy(double wallX) {
    Study s;
    s.lumen = makeMask({40, 40, 60}, {1, 1, 1}, {0, 0, 0},
                       [wallX](double x, double, double) { return x < wallX; });
    auto points = vtkSmartPointer<vtkPoints>::New();
    for (int z = 5; z <= 55; ++z) {
        CenterlinePoint p;
        p.xyzMm = {10.0, 20.0, double(z)};
        p.ijk = p.xyzMm;
        p.radiusMm = 10.0;
        s.path.push_back(p);
        points->InsertNextPoint(p.xyzMm.data());
    }
    s.info.dims = {40, 40, 60};
    s.info.spacingMm = {1, 1, 1};
    s.info.cameraCount = static_cast<int>(s.path.size());
    return s;
}

RenderedView viewFrom(const glm::dvec3& eye, const glm::dvec3& forward, int side) {
    RenderedView v;
    v.eye = eye;
    v.forward = glm::normalize(forward);
    const glm::dvec3 up = std::abs(v.forward.z) > 0.9 ? glm::dvec3(0, 1, 0) : glm::dvec3(0, 0, 1);
    v.up = glm::normalize(up - glm::dot(up, v.forward) * v.forward);
    v.width = v.height = side;
    return v;
}

std::vector<float> planeDepths(const RenderedView& view, double planeX) {
    std::vector<float> depths(static_cast<std::size_t>(view.width) * view.height, 1.0f);
    const double pi = 3.14159265358979323846;
    const double tanV = std::tan(0.5 * view.viewAngleDeg * pi / 180.0);
    const double tanH = tanV * view.width / view.height;
    const glm::dvec3 right = glm::normalize(glm::cross(view.forward, view.up));
    const double n = view.nearMm, f = view.farMm;
    for (int y = 0; y < view.height; ++y)
        for (int x = 0; x < view.width; ++x) {
            const double ndcX = 2.0 * (x + 0.5) / view.width - 1.0;
            const double ndcY = 1.0 - 2.0 * (y + 0.5) / view.height;
            const glm::dvec3 ray =
                glm::normalize(view.forward + ndcX * tanH * right + ndcY * tanV * view.up);
            if (std::abs(ray.x) < 1e-9)
                continue;
            const double t = (planeX - view.eye.x) / ray.x;
            if (t <= 0.0)
                continue;
            const double z = t * glm::dot(ray, view.forward);
            if (z <= n || z >= f)
                continue;
            depths[static_cast<std::size_t>(y) * view.width + x] =
                static_cast<float>((f - n * f / z) / (f - n));
        }
    return depths;
}

} // namespace wvc::test
