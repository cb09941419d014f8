#include "CenterlineVisibility.h"

#include <vtkCamera.h>
#include <vtkImageData.h>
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
/// World depth along the view axis -> window depth, inverse of eyeDistanceOfDepth.
double depthOfEyeDistance(double d, double nearMm, double farMm) {
    d = std::clamp(d, nearMm, farMm);
    return (farMm - nearMm * farMm / d) / (farMm - nearMm);
}

bool inLumen(vtkImageData* lumen, const glm::dvec3& p) {
    double origin[3], spacing[3];
    int dims[3], ijk[3];
    lumen->GetOrigin(origin);
    lumen->GetSpacing(spacing);
    lumen->GetDimensions(dims);
    for (int c = 0; c < 3; ++c) {
        ijk[c] = static_cast<int>(std::lround((p[c] - origin[c]) / spacing[c]));
        if (ijk[c] < 0 || ijk[c] >= dims[c])
            return false;
    }
    return *static_cast<unsigned char*>(lumen->GetScalarPointer(ijk)) != 0;
}
} // namespace

std::vector<float> CenterlineVisibility::lumenDepths(const std::vector<glm::dvec3>& points,
                                                     vtkCamera* camera, int width, int height,
                                                     vtkImageData* lumen) {
    std::vector<float> depths(static_cast<size_t>(std::max(0, width)) * std::max(0, height), 1.0f);
    if (!lumen || width <= 0 || height <= 0)
        return depths;
    double range[2], pos[3], dop[3], spacing[3];
    camera->GetClippingRange(range);
    camera->GetPosition(pos);
    camera->GetDirectionOfProjection(dop);
    lumen->GetSpacing(spacing);
    const double step = 0.5 * std::min({spacing[0], spacing[1], spacing[2]});
    const glm::dvec3 eye{pos[0], pos[1], pos[2]}, dir{dop[0], dop[1], dop[2]};
    vtkMatrix4x4* m =
        camera->GetCompositeProjectionTransformMatrix(double(width) / height, -1.0, 1.0);
    for (const glm::dvec3& p : points) {
        const double in[4] = {p.x, p.y, p.z, 1.0};
        double clip[4];
        m->MultiplyPoint(in, clip);
        if (clip[3] <= range[0])
            continue;
        const int ix = static_cast<int>(std::floor((clip[0] / clip[3] + 1.0) * 0.5 * width));
        const int iy = static_cast<int>(std::floor((1.0 - clip[1] / clip[3]) * 0.5 * height));
        if (ix < 0 || iy < 0 || ix >= width || iy >= height)
            continue;
        const double len = glm::length(p - eye);
        for (double t = step; t < len; t += step) {
            const glm::dvec3 q = eye + (p - eye) * (t / len);
            if (!inLumen(lumen, q)) {
                depths[static_cast<size_t>(iy) * width + ix] = static_cast<float>(
                    depthOfEyeDistance(glm::dot(q - eye, dir), range[0], range[1]));
                break;
            }
        }
    }
    return depths;
}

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
