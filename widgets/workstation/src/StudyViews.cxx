#include "wvc/workstation/StudyViews.h"

#include "wvc/widgets/QtImageConversion.h"

#include <glm/geometric.hpp>

#include <limits>

namespace wvc {

StudyViews::StudyViews(std::shared_ptr<const Study> study)
    : study_(std::move(study)), endoscopic_(*study_), overview_(*study_), slices_(*study_) {
    endoscopic_.setCenterlineVisible(true);
    overview_.setPolydataOverlaysVisible(true);
    overview_.setOpacity(0.45); // the centerline and the camera marker show through
}

void StudyViews::apply(const NavigationState& state) {
    endoscopic_.setNavigation(state);
    overview_.setNavigation(state);
}

QImage StudyViews::renderSlice(SliceKind kind, const NavigationState& state, int side,
                               QPointF& marker) {
    const CameraPose pose = endoscopic_.pose(state);
    SlicePlane plane;
    if (kind == SliceKind::Cross) {
        const glm::dvec3 tangent = centerlineTangent(*study_, state.cameraIndex);
        plane = slices_.crossPlane(pose.eye, tangent, glm::normalize(pose.focal - pose.eye),
                                   pose.up, side, side);
    } else if (focus_) {
        plane = slices_.planeThrough(kind, *focus_, kFocusFovMm, side, side);
    } else {
        plane = slices_.orthogonalPlane(kind, pose.eye, side, side);
    }
    const double offset = offsets_[static_cast<int>(kind)];
    if (offset != 0.0)
        plane.origin += offset * plane.normal();
    planes_[static_cast<int>(kind)] = plane;
    const glm::dvec2 p = plane.toPixel(pose.eye);
    marker = QPointF(p.x, p.y);
    return toQImage(slices_.render(plane));
}

int StudyViews::nearestCamera(const glm::dvec3& worldMm) const {
    int best = 0;
    double bestD = std::numeric_limits<double>::max();
    for (size_t i = 0; i < study_->path.size(); ++i) {
        const auto& p = study_->path[i].xyzMm;
        const double d = glm::distance(worldMm, glm::dvec3(p[0], p[1], p[2]));
        if (d < bestD) {
            bestD = d;
            best = static_cast<int>(i);
        }
    }
    return best;
}

} // namespace wvc
