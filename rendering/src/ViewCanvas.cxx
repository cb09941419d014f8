#include "ViewCanvas.h"

#include "wvc/core/Error.h"

#include <vtkFloatArray.h>
#include <vtkNew.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkUnsignedCharArray.h>

#include <algorithm>
#include <cstdlib>
#include <cstring>

namespace wvc {

ViewCanvas::ViewCanvas() : window_(vtkSmartPointer<vtkRenderWindow>::New()) {
    window_->SetOffScreenRendering(1);
    window_->SetMultiSamples(0); // exact depths per pixel, deterministic images
    window_->SetWindowName("wvc views");
}

ViewCanvas::~ViewCanvas() {
    for (vtkRenderer* r : renderers_)
        window_->RemoveRenderer(r);
    window_->Finalize();
}

vtkRenderWindow* ViewCanvas::window() const {
    return window_;
}

void ViewCanvas::reserve(int width, int height) {
    if (width <= width_ && height <= height_)
        return;
    width_ = std::max(width_, width);
    height_ = std::max(height_, height);
    window_->SetSize(width_, height_);
}

void ViewCanvas::place(vtkRenderer* renderer, const OverlayClip& tile) {
    reserve(tile.x + tile.width, tile.y + tile.height);
    if (std::find(renderers_.begin(), renderers_.end(), renderer) == renderers_.end()) {
        renderers_.push_back(renderer);
        window_->AddRenderer(renderer);
    }
    const double w = width_, h = height_;
    renderer->SetViewport(tile.x / w, (h - tile.y - tile.height) / h, (tile.x + tile.width) / w,
                          (h - tile.y) / h);
    renderer->DrawOn();
}

void ViewCanvas::hide(vtkRenderer* renderer) {
    if (std::find(renderers_.begin(), renderers_.end(), renderer) != renderers_.end())
        renderer->DrawOff();
}

void ViewCanvas::render() {
    if (width_ <= 0 || height_ <= 0)
        throw RenderingError("view canvas: nothing to render");
    const char* display = std::getenv("DISPLAY");
    if (window_->IsA("vtkXOpenGLRenderWindow") && (!display || !*display))
        throw RenderingError("no X display for OpenGL rendering (set DISPLAY or run under "
                             "xvfb-run)");
    window_->Render();
}

RgbImage ViewCanvas::readColors(const OverlayClip& tile) {
    const int y0 = height_ - tile.y - tile.height; // bottom row in window coordinates
    vtkNew<vtkUnsignedCharArray> pixels;
    if (window_->GetPixelData(tile.x, y0, tile.x + tile.width - 1, y0 + tile.height - 1, 0, pixels,
                              0) != 1 ||
        pixels->GetNumberOfValues() != static_cast<vtkIdType>(tile.width) * tile.height * 3)
        throw RenderingError("view canvas: reading back the rendered pixels failed");
    RgbImage out(tile.width, tile.height);
    const size_t rowBytes = static_cast<size_t>(tile.width) * 3;
    const std::uint8_t* src = pixels->GetPointer(0);
    for (int y = 0; y < tile.height; ++y)
        std::memcpy(out.row(tile.height - 1 - y), src + y * rowBytes, rowBytes);
    return out;
}

std::vector<float> ViewCanvas::readDepths(const OverlayClip& tile) {
    const int y0 = height_ - tile.y - tile.height;
    vtkNew<vtkFloatArray> depths;
    if (window_->GetZbufferData(tile.x, y0, tile.x + tile.width - 1, y0 + tile.height - 1,
                                depths) != 1 ||
        depths->GetNumberOfValues() != static_cast<vtkIdType>(tile.width) * tile.height)
        throw RenderingError("view canvas: reading back the depth buffer failed");
    std::vector<float> out(static_cast<size_t>(tile.width) * tile.height);
    const float* src = depths->GetPointer(0);
    for (int y = 0; y < tile.height; ++y)
        std::memcpy(out.data() + static_cast<size_t>(tile.height - 1 - y) * tile.width,
                    src + static_cast<size_t>(y) * tile.width, sizeof(float) * tile.width);
    return out;
}

} // namespace wvc
