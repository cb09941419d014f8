#pragma once
/// @file ViewMarker.h
/// @brief Turns one rendered perspective view and its depth buffer into seen marks.

#include "wvc/reading/SeenMarks.h"
#include "wvc/reading/SurfaceElements.h"
#include "wvc/reading/ViewingRules.h"

#include <glm/vec3.hpp>

namespace wvc {

/// @brief A rendered perspective view: the camera it was rendered with and its depth buffer.
struct RenderedView {
    glm::dvec3 eye{0.0};
    glm::dvec3 forward{0.0, 0.0, 1.0}; ///< unit view direction
    glm::dvec3 up{0.0, 1.0, 0.0};      ///< unit, perpendicular to forward
    double viewAngleDeg = 70.0;        ///< vertical field of view
    double nearMm = 0.5;               ///< the clipping range the frame was rendered with
    double farMm = 300.0;
    int width = 0;
    int height = 0;
    /// Window depths (0 near .. 1 far, 1 where nothing was hit), rows top to bottom,
    /// width * height values.
    const float* depths = nullptr;
};

/// @brief Marks the surface elements a view shows (ViewingRules). The cost is a fixed
/// number of rays per frame (about samplesAcross^2), each a few mask reads and one element
/// lookup, whatever the image size.
class ViewMarker {
public:
    /// @brief What one view did.
    struct Result {
        int samples = 0;  ///< rays looked at
        int wallHits = 0; ///< rays whose wall point counted (distance, angle, element)
        int newMarks = 0; ///< elements that gained the bits
    };
    static Result mark(const RenderedView& view, const SurfaceElements& elements, SeenMarks& marks,
                       std::uint8_t bits, const ViewingRules& rules = {});
};

} // namespace wvc
