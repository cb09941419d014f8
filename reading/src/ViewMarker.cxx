#include "wvc/reading/ViewMarker.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>

namespace wvc {

ViewMarker::Result ViewMarker::mark(const RenderedView& view, const SurfaceElements& elements,
                                    SeenMarks& marks, std::uint8_t bits,
                                    const ViewingRules& rules) {
    Result result;
    if (!view.depths || view.width <= 0 || view.height <= 0 || !(view.farMm > view.nearMm))
        return result;
    const int stride =
        std::max(1, static_cast<int>(std::lround(double(std::max(view.width, view.height)) /
                                                 std::max(1, rules.samplesAcross))));
    const double pi = 3.14159265358979323846;
    const double tanV = std::tan(0.5 * view.viewAngleDeg * pi / 180.0);
    const double tanH = tanV * double(view.width) / double(view.height);
    const glm::dvec3 forward = glm::normalize(view.forward);
    const glm::dvec3 right = glm::normalize(glm::cross(forward, view.up));
    const glm::dvec3 up = glm::cross(right, forward);
    const double n = view.nearMm, f = view.farMm;
    const double minCos = std::cos(rules.maxGrazingDeg * pi / 180.0);
    int last = -1;
    for (int y = stride / 2; y < view.height; y += stride) {
        const double ndcY = 1.0 - 2.0 * (y + 0.5) / view.height;
        const float* row = view.depths + static_cast<std::size_t>(y) * view.width;
        for (int x = stride / 2; x < view.width; x += stride) {
            ++result.samples;
            const double d = row[x];
            if (!(d < 1.0) || d < 0.0)
                continue; // nothing hit
            const double ndcX = 2.0 * (x + 0.5) / view.width - 1.0;
            const glm::dvec3 ray = glm::normalize(forward + ndcX * tanH * right + ndcY * tanV * up);
            const double eyeZ = n * f / (f - d * (f - n)); // along the view axis
            const double t = eyeZ / glm::dot(ray, forward);
            if (t > rules.viewingDistanceMm)
                continue;
            const int e = elements.elementAtHit(view.eye + t * ray, ray);
            if (e < 0)
                continue;
            const glm::vec3 normal = elements.normal(e);
            const bool facing = normal == glm::vec3(0.0f) || // a sliver: no side to face
                                -glm::dot(glm::dvec3(normal), ray) >= minCos;
            if (!facing)
                continue;
            ++result.wallHits;
            if (e != last && marks.mark(e, bits))
                ++result.newMarks;
            last = e;
        }
    }
    return result;
}

} // namespace wvc
