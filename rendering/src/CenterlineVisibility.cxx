#include "CenterlineVisibility.h"

#include <vtkCamera.h>
#include <vtkMatrix4x4.h>

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>

namespace wvc {

namespace {
/// Distance along the view axis of a window depth, for a perspective projection.
double eyeDistanceOfDepth(double depth, double nearMm, double farMm) {
    depth = std::clamp(depth, 0.0, 1.0);
    return nearMm * farMm / (farMm - depth * (farMm - nearMm));
}
} // namespace

std::vector<CenterlineVisibility::Run>
CenterlineVisibility::visibleRuns(const std::vector<glm::dvec3>& points, vtkCamera* camera,
                                  int width, int height, const std::vector<float>& depths,
                                  double toleranceMm) {
    std::vector<Run> runs;
    if (width <= 0 || height <= 0 || depths.size() != static_cast<size_t>(width) * height)
        return runs;
    double range[2];
    camera->GetClippingRange(range);
    double pos[3], dop[3];
    camera->GetPosition(pos);
    camera->GetDirectionOfProjection(dop);
    const glm::dvec3 eye{pos[0], pos[1], pos[2]}, dir{dop[0], dop[1], dop[2]};
    vtkMatrix4x4* m =
        camera->GetCompositeProjectionTransformMatrix(double(width) / height, -1.0, 1.0);
    Run current;
    auto endRun = [&]() {
        if (current.size() >= 2)
            runs.push_back(current);
        current.clear();
    };
    for (const glm::dvec3& p : points) {
        const double along = glm::dot(p - eye, dir);
        const double in[4] = {p.x, p.y, p.z, 1.0};
        double clip[4];
        m->MultiplyPoint(in, clip);
        if (along <= range[0] || along >= range[1] || clip[3] <= 0.0) {
            endRun();
            continue;
        }
        const double px = (clip[0] / clip[3] + 1.0) * 0.5 * width;
        const double py = (1.0 - clip[1] / clip[3]) * 0.5 * height;
        const int ix = static_cast<int>(std::floor(px)), iy = static_cast<int>(std::floor(py));
        if (ix < 0 || iy < 0 || ix >= width || iy >= height) {
            endRun();
            continue;
        }
        const double wall =
            eyeDistanceOfDepth(depths[static_cast<size_t>(iy) * width + ix], range[0], range[1]);
        if (along > wall + toleranceMm) {
            endRun();
            continue;
        }
        current.push_back({static_cast<float>(px), static_cast<float>(py)});
    }
    endRun();
    return runs;
}

} // namespace wvc
