#include "wvc/rendering/ReadingMarker.h"

#include <vtkCamera.h>
#include <vtkFloatArray.h>
#include <vtkNew.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>

#include <glm/geometric.hpp>

#include <cstring>

namespace wvc {

ViewMarker::Result ReadingMarker::mark(StudyReading& reading, vtkCamera* camera, int width,
                                       int height, const std::vector<float>& depths,
                                       const NavigationState& state) {
    if (!camera || width <= 0 || height <= 0 ||
        depths.size() != static_cast<std::size_t>(width) * height)
        return {};
    double pos[3], dop[3], up[3], range[2];
    camera->GetPosition(pos);
    camera->GetDirectionOfProjection(dop);
    camera->GetViewUp(up);
    camera->GetClippingRange(range);
    RenderedView view;
    view.eye = {pos[0], pos[1], pos[2]};
    view.forward = glm::normalize(glm::dvec3(dop[0], dop[1], dop[2]));
    const glm::dvec3 u(up[0], up[1], up[2]);
    view.up = glm::normalize(u - glm::dot(u, view.forward) * view.forward);
    view.viewAngleDeg = camera->GetViewAngle();
    view.nearMm = range[0];
    view.farMm = range[1];
    view.width = width;
    view.height = height;
    view.depths = depths.data();
    return reading.markView(view, readingPassOf(state));
}

ViewMarker::Result ReadingMarker::markRendered(StudyReading& reading, vtkRenderWindow* window,
                                               vtkRenderer* renderer,
                                               const NavigationState& state) {
    if (!window || !renderer)
        return {};
    int width = 0, height = 0, x = 0, y = 0;
    renderer->GetTiledSizeAndOrigin(&width, &height, &x, &y);
    if (width <= 0 || height <= 0)
        return {};
    vtkNew<vtkFloatArray> raw;
    if (window->GetZbufferData(x, y, x + width - 1, y + height - 1, raw) != 1 ||
        raw->GetNumberOfValues() != static_cast<vtkIdType>(width) * height)
        return {};
    std::vector<float> depths(static_cast<std::size_t>(width) * height);
    const float* src = raw->GetPointer(0);
    for (int row = 0; row < height; ++row) // OpenGL rows run bottom to top
        std::memcpy(depths.data() + static_cast<std::size_t>(height - 1 - row) * width,
                    src + static_cast<std::size_t>(row) * width, sizeof(float) * width);
    return mark(reading, renderer->GetActiveCamera(), width, height, depths, state);
}

} // namespace wvc
