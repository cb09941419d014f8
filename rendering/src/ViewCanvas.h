#pragma once
/// @file ViewCanvas.h
/// @brief One offscreen render window that renders several vtkRenderers side by side, each
/// in its own tile (a viewport), and reads back colours and depths per tile. Private to
/// wvc_rendering.

#include "wvc/core/Overlay.h"
#include "wvc/core/RgbImage.h"

#include <vtkSmartPointer.h>

#include <vector>

class vtkRenderWindow;
class vtkRenderer;

namespace wvc {

/// @brief An offscreen vtkRenderWindow used as a canvas: tiles are given in canvas pixels
/// (origin top-left, y down) and mapped to VTK viewports (origin bottom-left). The window
/// is created once and only grows, so frames of several sizes share one OpenGL context and
/// the GPU keeps one copy of the volumes.
class ViewCanvas {
public:
    ViewCanvas();
    ~ViewCanvas();
    ViewCanvas(const ViewCanvas&) = delete;
    ViewCanvas& operator=(const ViewCanvas&) = delete;

    /// Makes the window at least `width` x `height` (never shrinks it).
    void reserve(int width, int height);
    /// Adds `renderer` to the window (once) and places it on `tile`, drawing it.
    void place(vtkRenderer* renderer, const OverlayClip& tile);
    /// Stops drawing `renderer` (if it was placed) until it is placed again.
    void hide(vtkRenderer* renderer);
    /// Renders every placed renderer. Throws RenderingError without an OpenGL context.
    void render();
    /// Colours of `tile` after render(), rows top to bottom.
    RgbImage readColors(const OverlayClip& tile);
    /// Window depths (0 near .. 1 far) of `tile` after render(), rows top to bottom.
    std::vector<float> readDepths(const OverlayClip& tile);

    vtkRenderWindow* window() const;

private:
    vtkSmartPointer<vtkRenderWindow> window_;
    std::vector<vtkRenderer*> renderers_;
    int width_ = 0;
    int height_ = 0;
};

} // namespace wvc
