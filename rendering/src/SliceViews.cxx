#include "wvc/rendering/SliceViews.h"

#include "wvc/core/Error.h"

#include <vtkImageData.h>
#include <vtkImageMapToColors.h>
#include <vtkImageReslice.h>
#include <vtkLookupTable.h>

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>

namespace wvc {

namespace {
/// Values outside the volume: below every window, so they show black.
constexpr double kBackgroundHu = -3024.0;

glm::dvec3 orthogonalUnit(const glm::dvec3& v, const glm::dvec3& n, const glm::dvec3& fallback) {
    glm::dvec3 u = v - glm::dot(v, n) * n;
    if (glm::length(u) < 1e-6)
        u = fallback - glm::dot(fallback, n) * n;
    return glm::normalize(u);
}
} // namespace

WindowLevel windowLevelOf(WindowLevelPreset preset) {
    switch (preset) {
    case WindowLevelPreset::Abdomen:
        return {400.0, 40.0};
    case WindowLevelPreset::Bone:
        return {2000.0, 500.0};
    default:
        return {1500.0, -600.0};
    }
}

glm::dvec3 SlicePlane::normal() const {
    return glm::cross(xAxis, yAxis);
}

glm::dvec2 SlicePlane::toPixel(const glm::dvec3& worldMm) const {
    const glm::dvec3 d = worldMm - origin;
    const double u = glm::dot(d, xAxis) / pixelMm;
    const double v = glm::dot(d, yAxis) / pixelMm;
    return {u + 0.5, static_cast<double>(height) - 0.5 - v};
}

glm::dvec3 SlicePlane::toWorld(const glm::dvec2& pixel) const {
    const double u = pixel.x - 0.5;
    const double v = static_cast<double>(height) - 0.5 - pixel.y;
    return origin + (u * pixelMm) * xAxis + (v * pixelMm) * yAxis;
}

SliceViews::SliceViews(const Study& study)
    : study_(study), axes_(PatientAxes::fromStudy(study.info)),
      windowLevel_(windowLevelOf(WindowLevelPreset::Colon)),
      reslice_(vtkSmartPointer<vtkImageReslice>::New()),
      greys_(vtkSmartPointer<vtkLookupTable>::New()),
      colors_(vtkSmartPointer<vtkImageMapToColors>::New()) {
    if (!study.ct || study.ct->GetNumberOfPoints() == 0)
        throw InputError("slice views: the study has no CT volume");
    double b[6];
    study.ct->GetBounds(b);
    boundsMin_ = {b[0], b[2], b[4]};
    boundsMax_ = {b[1], b[3], b[5]};
    reslice_->SetInputData(study.ct);
    reslice_->SetInterpolationModeToLinear();
    reslice_->SetBackgroundLevel(kBackgroundHu);
    reslice_->SetOutputDimensionality(2);
    reslice_->AutoCropOutputOff();
    greys_->SetNumberOfTableValues(256);
    greys_->SetHueRange(0.0, 0.0);
    greys_->SetSaturationRange(0.0, 0.0);
    greys_->SetValueRange(0.0, 1.0);
    greys_->SetRampToLinear();
    colors_->SetLookupTable(greys_);
    colors_->SetInputConnection(reslice_->GetOutputPort());
    colors_->SetOutputFormatToRGB();
    setWindowLevel(windowLevel_);
}

SliceViews::~SliceViews() = default;

void SliceViews::setPreset(WindowLevelPreset preset) {
    setWindowLevel(windowLevelOf(preset));
}

void SliceViews::setWindowLevel(const WindowLevel& wl) {
    windowLevel_ = wl;
    const double half = 0.5 * std::max(1.0, wl.window);
    greys_->SetTableRange(wl.level - half, wl.level + half); // clamps outside: black, white
    greys_->ForceBuild();
}

void SliceViews::setCrossFieldOfViewMm(double mm) {
    crossFovMm_ = std::max(1.0, mm);
}

SlicePlane SliceViews::orthogonalPlane(SliceKind kind, const glm::dvec3& cameraMm, int width,
                                       int height) const {
    SlicePlane p;
    p.width = std::max(1, width);
    p.height = std::max(1, height);
    switch (kind) {
    case SliceKind::Axial: // from the feet: right = patient left, up = anterior
        p.xAxis = axes_.left;
        p.yAxis = axes_.anterior();
        break;
    case SliceKind::Coronal: // from the front: right = patient left, up = superior
        p.xAxis = axes_.left;
        p.yAxis = axes_.superior;
        break;
    default: // sagittal, from the patient's left: right = posterior, up = superior
        p.xAxis = axes_.posterior;
        p.yAxis = axes_.superior;
        break;
    }
    // In-plane extent of the volume's bounding box, as a square-pixel field of view.
    double lo[2] = {1e300, 1e300}, hi[2] = {-1e300, -1e300};
    for (int c = 0; c < 8; ++c) {
        const glm::dvec3 corner{(c & 1) ? boundsMax_.x : boundsMin_.x,
                                (c & 2) ? boundsMax_.y : boundsMin_.y,
                                (c & 4) ? boundsMax_.z : boundsMin_.z};
        const double u = glm::dot(corner, p.xAxis), v = glm::dot(corner, p.yAxis);
        lo[0] = std::min(lo[0], u), hi[0] = std::max(hi[0], u);
        lo[1] = std::min(lo[1], v), hi[1] = std::max(hi[1], v);
    }
    p.pixelMm = std::max((hi[0] - lo[0]) / p.width, (hi[1] - lo[1]) / p.height);
    p.pixelMm = std::max(p.pixelMm, 1e-3);
    const glm::dvec3 n = p.normal();
    const glm::dvec3 volumeCentre = 0.5 * (boundsMin_ + boundsMax_);
    const glm::dvec3 centre = volumeCentre + glm::dot(cameraMm - volumeCentre, n) * n;
    p.origin = centre - (0.5 * (p.width - 1) * p.pixelMm) * p.xAxis -
               (0.5 * (p.height - 1) * p.pixelMm) * p.yAxis;
    return p;
}

SlicePlane SliceViews::planeThrough(SliceKind kind, const glm::dvec3& centreMm, double fovMm,
                                    int width, int height) const {
    SlicePlane p = orthogonalPlane(kind, centreMm, width, height);
    const glm::dvec3 extent = boundsMax_ - boundsMin_;
    const double fov = std::clamp(fovMm, 1.0, std::max({extent.x, extent.y, extent.z}));
    p.pixelMm = std::max(fov / std::max(p.width, p.height), 1e-3);
    p.origin = centreMm - (0.5 * (p.width - 1) * p.pixelMm) * p.xAxis -
               (0.5 * (p.height - 1) * p.pixelMm) * p.yAxis;
    return p;
}

SlicePlane SliceViews::crossPlane(const glm::dvec3& cameraMm, const glm::dvec3& tangent,
                                  const glm::dvec3& viewDirection, const glm::dvec3& up, int width,
                                  int height) const {
    SlicePlane p;
    p.width = std::max(1, width);
    p.height = std::max(1, height);
    glm::dvec3 t = glm::length(tangent) > 1e-9 ? glm::normalize(tangent) : axes_.superior;
    if (glm::dot(t, viewDirection) < 0.0)
        t = -t;
    // Looking along t: image up follows `up`, image right = t x up (a camera's right).
    p.yAxis = orthogonalUnit(up, t, std::abs(t.z) < 0.9 ? axes_.superior : axes_.anterior());
    p.xAxis = glm::normalize(glm::cross(t, p.yAxis));
    const glm::dvec3 extent = boundsMax_ - boundsMin_;
    const double fov = std::min(crossFovMm_, std::max({extent.x, extent.y, extent.z}));
    p.pixelMm = std::max(fov / std::max(p.width, p.height), 1e-3);
    p.origin = cameraMm - (0.5 * (p.width - 1) * p.pixelMm) * p.xAxis -
               (0.5 * (p.height - 1) * p.pixelMm) * p.yAxis;
    return p;
}

vtkImageReslice* SliceViews::resliceFor(const SlicePlane& plane) {
    const glm::dvec3 n = plane.normal();
    reslice_->SetResliceAxesDirectionCosines(plane.xAxis.x, plane.xAxis.y, plane.xAxis.z,
                                             plane.yAxis.x, plane.yAxis.y, plane.yAxis.z, n.x, n.y,
                                             n.z);
    reslice_->SetResliceAxesOrigin(plane.origin.x, plane.origin.y, plane.origin.z);
    reslice_->SetOutputOrigin(0.0, 0.0, 0.0);
    reslice_->SetOutputSpacing(plane.pixelMm, plane.pixelMm, 1.0);
    reslice_->SetOutputExtent(0, plane.width - 1, 0, plane.height - 1, 0, 0);
    return reslice_;
}

RgbImage SliceViews::render(const SlicePlane& plane) {
    resliceFor(plane);
    colors_->Update();
    vtkImageData* rgb = colors_->GetOutput();
    int dims[3];
    rgb->GetDimensions(dims);
    if (dims[0] != plane.width || dims[1] != plane.height ||
        rgb->GetNumberOfScalarComponents() != 3)
        throw RenderingError("slice views: reslicing gave an image of unexpected size");
    RgbImage out(plane.width, plane.height);
    const auto* src = static_cast<const std::uint8_t*>(rgb->GetScalarPointer());
    const size_t rowBytes = static_cast<size_t>(plane.width) * 3;
    for (int y = 0; y < plane.height; ++y) // VTK rows run bottom-up
        std::memcpy(out.row(plane.height - 1 - y), src + y * rowBytes, rowBytes);
    return out;
}

glm::dvec3 centerlineTangent(const Study& study, int index, double spanMm) {
    const auto& path = study.path;
    const int n = static_cast<int>(path.size());
    if (n < 2)
        return {0, 0, 1};
    index = std::clamp(index, 0, n - 1);
    auto at = [&](int i) {
        const auto& p = path[static_cast<size_t>(i)].xyzMm;
        return glm::dvec3{p[0], p[1], p[2]};
    };
    const glm::dvec3 here = at(index);
    int a = index, b = index;
    while (a > 0 && glm::length(at(a) - here) < spanMm)
        --a;
    while (b < n - 1 && glm::length(at(b) - here) < spanMm)
        ++b;
    const glm::dvec3 d = at(b) - at(a);
    return glm::length(d) > 1e-9 ? glm::normalize(d) : glm::dvec3{0, 0, 1};
}

} // namespace wvc
