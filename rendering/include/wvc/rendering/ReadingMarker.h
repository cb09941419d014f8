#pragma once
/// @file ReadingMarker.h
/// @brief Marks the colon wall a rendered endoscopic view shows as seen: the view's camera
/// and the depth buffer the distance-field mapper wrote, handed to the study's reading.

#include "wvc/core/NavigationState.h"
#include "wvc/reading/StudyReading.h"

#include <vector>

class vtkCamera;
class vtkRenderWindow;
class vtkRenderer;

namespace wvc {

/// @brief From a rendered endoscopic frame to seen marks (StudyReading::markView). Only the
/// wvc mapper writes the depth of the wall it shows; frames of VTK's stock mapper mark
/// nothing.
class ReadingMarker {
public:
    /// Marks the view `camera` rendered into a `width` x `height` viewport with window
    /// `depths` (rows top to bottom, as ViewCanvas::readDepths gives them) for the pass of
    /// `state`.
    static ViewMarker::Result mark(StudyReading& reading, vtkCamera* camera, int width, int height,
                                   const std::vector<float>& depths, const NavigationState& state);
    /// Reads the depth buffer of `renderer`'s viewport in `window` (just rendered, its
    /// context current or makeable current) and marks it as above; nothing when the window
    /// cannot give its depths.
    static ViewMarker::Result markRendered(StudyReading& reading, vtkRenderWindow* window,
                                           vtkRenderer* renderer, const NavigationState& state);
};

} // namespace wvc
