// StudyFrameSource, second part: the reader's marks in every view, wall picking, slices
// centred on a point.
#include "wvc/rendering/StudyFrameSource.h"

#include "RenderCleansing.h"
#include "ViewCanvas.h"
#include "wvc/core/Error.h"
#include "wvc/rendering/OverviewScene.h"

#include <vtkCamera.h>
#include <vtkImageData.h>
#include <vtkMatrix4x4.h>
#include <vtkNew.h>
#include <vtkRenderer.h>
#include <vtkVolume.h>
#include <vtkVolumeMapper.h>

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

namespace wvc {

namespace {
/// How far behind the wall's depth a mark may lie and still count as visible, beyond its
/// radius (a mark on the wall is at the depth the mapper wrote, give or take a sample).
constexpr double kMarkToleranceMm = 1.5;

double markEyeDistanceOfDepth(double depth, double nearMm, double farMm) {
    depth = std::clamp(depth, 0.0, 1.0);
    return nearMm * farMm / (farMm - depth * (farMm - nearMm));
}

/// Tile pixels of a world point seen by `camera` in a `width` x `height` viewport.
std::optional<glm::dvec2> projectWith(vtkCamera* camera, int width, int height,
                                      const glm::dvec3& p) {
    vtkMatrix4x4* m =
        camera->GetCompositeProjectionTransformMatrix(double(width) / height, -1.0, 1.0);
    const double in[4] = {p.x, p.y, p.z, 1.0};
    double clip[4];
    m->MultiplyPoint(in, clip);
    if (clip[3] <= 1e-9)
        return std::nullopt;
    return glm::dvec2{(clip[0] / clip[3] + 1.0) * 0.5 * width,
                      (1.0 - clip[1] / clip[3]) * 0.5 * height};
}

/// The world point at tile pixel `pixel` and window depth `depth` (0 near .. 1 far).
glm::dvec3 unproject(vtkCamera* camera, int width, int height, const glm::dvec2& pixel,
                     double depth) {
    vtkNew<vtkMatrix4x4> inverse;
    inverse->DeepCopy(
        camera->GetCompositeProjectionTransformMatrix(double(width) / height, -1.0, 1.0));
    inverse->Invert();
    const double ndc[4] = {2.0 * pixel.x / width - 1.0, 1.0 - 2.0 * pixel.y / height,
                           2.0 * depth - 1.0, 1.0};
    double world[4];
    inverse->MultiplyPoint(ndc, world);
    return glm::dvec3{world[0], world[1], world[2]} / world[3];
}

bool markInLumen(vtkImageData* lumen, const glm::dvec3& p) {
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
/// The CT (int16 HU) at a world point, trilinear; -1024 outside.
double sampleHu(vtkImageData* ct, const glm::dvec3& p) {
    double origin[3], spacing[3];
    int dims[3];
    ct->GetOrigin(origin);
    ct->GetSpacing(spacing);
    ct->GetDimensions(dims);
    double f[3];
    int i0[3];
    for (int c = 0; c < 3; ++c) {
        const double u = (p[c] - origin[c]) / spacing[c];
        if (u < 0.0 || u > dims[c] - 1.0)
            return -1024.0;
        i0[c] = std::min(int(u), dims[c] - 2);
        f[c] = u - i0[c];
    }
    const auto* v = static_cast<const short*>(ct->GetScalarPointer());
    const auto at = [&](int di, int dj, int dk) {
        return double(v[(std::size_t(i0[2] + dk) * dims[1] + (i0[1] + dj)) * dims[0] + i0[0] + di]);
    };
    double sum = 0.0;
    for (int corner = 0; corner < 8; ++corner) {
        const int di = corner & 1, dj = (corner >> 1) & 1, dk = (corner >> 2) & 1;
        sum += at(di, dj, dk) * (di ? f[0] : 1 - f[0]) * (dj ? f[1] : 1 - f[1]) *
               (dk ? f[2] : 1 - f[2]);
    }
    return sum;
}

/// The wall where the study's CT along the ray crosses half way between the gas before it and
/// the tissue behind it (the edge of a partial-volume blurred surface), searched in 0.1 mm
/// steps around the mapper's hit: its depth is that of the first opaque sample, up to a sample
/// or two behind the edge, and a small polyp's peak stays below soft tissue. The CT as
/// scanned, not the display copy: near tagged fluid the cleansing turns the air-fluid rim,
/// and with it a polyp's outer voxels, into air.
glm::dvec3 refineToEdge(vtkImageData* ct, const glm::dvec3& eye, const glm::dvec3& hit) {
    const double len = glm::length(hit - eye);
    if (!ct || ct->GetScalarType() != VTK_SHORT || len < 1e-6)
        return hit;
    const glm::dvec3 ray = (hit - eye) / len;
    const double t0 = std::max(0.0, len - 4.0), t1 = len + 3.0, step = 0.1;
    std::vector<double> hu;
    for (double t = t0; t <= t1; t += step)
        hu.push_back(sampleHu(ct, eye + t * ray));
    const std::size_t hitAt = std::size_t((len - t0) / step);
    const auto gas = std::min_element(hu.begin(), hu.begin() + std::min(hitAt + 1, hu.size()));
    const auto tissue = std::max_element(gas, hu.end());
    const double edge = 0.5 * (*gas + *tissue);
    if (!(*tissue - *gas > 200.0)) // no clear edge: keep the mapper's depth
        return hit;
    for (auto it = gas; it != tissue; ++it)
        if (*it >= edge) {
            const std::size_t i = std::size_t(it - hu.begin());
            const double before = i > 0 ? hu[i - 1] : *it;
            const double frac = *it > before ? (edge - before) / (*it - before) : 1.0;
            return eye + (t0 + (double(i) - 1.0 + frac) * step) * ray;
        }
    return hit;
}
} // namespace

void StudyFrameSource::setMarks(const SceneMarks& marks) {
    marks_ = marks;
    marks_.focusMm.reset(); // each viewer's slices follow its own camera
}

void StudyFrameSource::addEndoscopicMarks(const Tile& tile, ComposedFrame& frame) {
    if (marks_.marks.empty() && marks_.rulers.empty())
        return;
    vtkCamera* cam = endoscopic_->renderer()->GetActiveCamera();
    const int w = tile.rect.width, h = tile.rect.height;
    const std::vector<float> depths = endoscopic_->mapperKind() == MapperKind::Wvc
                                          ? canvas_->readDepths(tile.rect)
                                          : std::vector<float>();
    double range[2], pos[3], dop[3];
    cam->GetClippingRange(range);
    cam->GetPosition(pos);
    cam->GetDirectionOfProjection(dop);
    const glm::dvec3 eye{pos[0], pos[1], pos[2]}, dir{dop[0], dop[1], dop[2]};
    const auto project = [&](const glm::dvec3& p) -> std::optional<glm::dvec2> {
        if (glm::dot(p - eye, dir) <= range[0])
            return std::nullopt;
        return projectWith(cam, w, h, p);
    };
    const auto visible = [&](const SceneMark& m) {
        const glm::dvec3& p = m.positionMm;
        const auto px = projectWith(cam, w, h, p);
        if (!px || px->x < 0 || px->y < 0 || px->x >= w || px->y >= h)
            return false;
        const double radius = m.radiusMm;
        const double along = glm::dot(p - eye, dir);
        if (depths.empty()) { // the stock mapper writes no depth: the lumen mask decides
            const double len = glm::length(p - eye);
            for (double t = 0.5; t < len - radius - kMarkToleranceMm; t += 0.5)
                if (!markInLumen(study_.lumen, eye + (p - eye) * (t / len)))
                    return false;
            return true;
        }
        const std::size_t at = std::size_t(int(px->y)) * w + std::size_t(int(px->x));
        const double wall = markEyeDistanceOfDepth(depths[at], range[0], range[1]);
        return along <= wall + radius + kMarkToleranceMm;
    };
    MarkOverlays::addToView(marks_, project, visible, tile.rect, frame.overlays);
}

void StudyFrameSource::addOverviewMarks(const Tile& tile, ComposedFrame& frame) const {
    if (marks_.marks.empty() && marks_.rulers.empty())
        return;
    const int w = tile.rect.width, h = tile.rect.height;
    const auto project = [&](const glm::dvec3& p) -> std::optional<glm::dvec2> {
        return overview_->project(p, w, h);
    };
    MarkOverlays::addToView(
        marks_, project, [](const SceneMark&) { return true; }, tile.rect, frame.overlays);
}

std::optional<glm::dvec3> StudyFrameSource::pickWall(const NavigationState& state, int width,
                                                     int height, const glm::dvec2& pixel) {
    if (pixel.x < 0 || pixel.y < 0 || pixel.x >= width || pixel.y >= height)
        return std::nullopt;
    renderView(state, ViewType::Endoscopic, width, height);
    vtkCamera* cam = endoscopic_->renderer()->GetActiveCamera();
    if (endoscopic_->mapperKind() == MapperKind::Wvc) {
        const std::vector<float> depths = canvas_->readDepths({0, 0, width, height});
        const float depth = depths[std::size_t(int(pixel.y)) * width + std::size_t(int(pixel.x))];
        if (!(depth < 1.0f))
            return std::nullopt;
        double pos[3];
        cam->GetPosition(pos);
        return refineToEdge(study_.ct, {pos[0], pos[1], pos[2]},
                            unproject(cam, width, height, pixel, depth));
    }
    double pos[3];
    cam->GetPosition(pos);
    const glm::dvec3 eye{pos[0], pos[1], pos[2]};
    const glm::dvec3 ray = glm::normalize(unproject(cam, width, height, pixel, 1.0) - eye);
    double range[2];
    cam->GetClippingRange(range);
    for (double t = range[0]; t < range[1]; t += 0.25)
        if (!markInLumen(study_.lumen, eye + t * ray))
            return eye + t * ray;
    return std::nullopt;
}

ComposedFrame StudyFrameSource::renderSliceThrough(SliceKind kind, const glm::dvec3& centreMm,
                                                   double fovMm, int side,
                                                   const SceneMarks& marks) {
    if (side <= 0 || side > 4096)
        throw InputError("slice size must be between 1 and 4096 pixels");
    if (kind == SliceKind::Cross)
        throw InputError("renderSliceThrough takes an axial, coronal or sagittal slice");
    ComposedFrame frame;
    const SlicePlane plane = slices_.planeThrough(kind, centreMm, fovMm, side, side);
    frame.image = slices_.render(plane);
    MarkOverlays::addToSlice(marks, plane, {0, 0, side, side}, frame.overlays);
    return frame;
}

} // namespace wvc
