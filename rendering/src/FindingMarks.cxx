#include "wvc/rendering/FindingMarks.h"

#include "wvc/findings/ColonSegmentEstimator.h"
#include "wvc/rendering/EndoscopicCamera.h"

#include <algorithm>

namespace wvc {

namespace {
std::array<double, 3> arr(const glm::dvec3& v) {
    return {v.x, v.y, v.z};
}
glm::dvec3 vec(const std::array<double, 3>& a) {
    return {a[0], a[1], a[2]};
}
} // namespace

SceneMarks FindingMarks::of(const std::vector<Finding>& findings, int selectedId) {
    SceneMarks marks;
    for (const Finding& f : findings) {
        marks.marks.push_back({vec(f.positionMm), 0.5 * f.sizeMm, f.id, f.id == selectedId});
        if (f.ruler)
            marks.rulers.push_back({vec(f.ruler->aMm), vec(f.ruler->bMm), true});
    }
    return marks;
}

FindingCamera FindingMarks::cameraOf(const Study& study, const NavigationState& state) {
    FindingCamera c;
    c.state = state;
    c.state.cameraIndex = std::clamp(state.cameraIndex, 0, std::max(0, int(study.path.size()) - 1));
    if (study.path.empty())
        return c;
    const CameraPose pose = EndoscopicCamera(study.path).pose(c.state);
    c.eyeMm = arr(pose.eye);
    c.focalMm = arr(pose.focal);
    c.up = arr(pose.up);
    return c;
}

Finding FindingMarks::bookmark(const Study& study, const NavigationState& state,
                               const std::string& source, const std::string& note) {
    Finding f;
    f.type = FindingType::Bookmark;
    f.camera = cameraOf(study, state);
    f.positionMm = f.camera->focalMm;
    std::vector<std::array<double, 3>> path;
    for (const CenterlinePoint& p : study.path)
        path.push_back(p.xyzMm);
    f.segment =
        ColonSegmentEstimator(path, study.info.axesLps).segmentAt(f.camera->state.cameraIndex);
    f.source = source;
    f.note = note;
    f.created = utcNow();
    return f;
}

} // namespace wvc
