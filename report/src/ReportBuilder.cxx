#include "wvc/report/ReportBuilder.h"

#include "wvc/rendering/EndoscopicCamera.h"
#include "wvc/rendering/OverlayPainter.h"
#include "wvc/rendering/StudyFrameSource.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

namespace wvc {

namespace {

glm::dvec3 vec(const std::array<double, 3>& a) {
    return {a[0], a[1], a[2]};
}

bool inLumen(const Study& s, const glm::dvec3& p) {
    int ijk[3];
    for (int c = 0; c < 3; ++c) {
        ijk[c] = int(std::lround((p[c] - s.info.originMm[c]) / s.info.spacingMm[c]));
        if (ijk[c] < 0 || ijk[c] >= s.info.dims[c])
            return false;
    }
    return s.lumen && *static_cast<unsigned char*>(s.lumen->GetScalarPointer(ijk)) != 0;
}

/// Whether the straight line from `eye` to within 3 mm of `target` stays in the lumen.
bool clearLine(const Study& s, const glm::dvec3& eye, const glm::dvec3& target) {
    const double len = glm::distance(eye, target);
    for (double t = 0.0; t < len - 3.0; t += 0.5)
        if (!inLumen(s, eye + (target - eye) * (t / len)))
            return false;
    return true;
}

std::string readText(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

std::string folderName(std::string dir) {
    while (dir.size() > 1 && dir.back() == '/')
        dir.pop_back();
    const auto slash = dir.find_last_of('/');
    return slash == std::string::npos ? dir : dir.substr(slash + 1);
}

RgbImage burnt(const ComposedFrame& frame) {
    RgbImage image = frame.image;
    OverlayPainter::paint(image, frame.overlays);
    return image;
}

} // namespace

NavigationState ReportBuilder::viewOf(const Study& study, const Finding& finding) {
    if (finding.camera)
        return finding.camera->state;
    const glm::dvec3 target = vec(finding.positionMm);
    int nearest = 0;
    for (int i = 1; i < int(study.path.size()); ++i)
        if (glm::distance(vec(study.path[i].xyzMm), target) <
            glm::distance(vec(study.path[nearest].xyzMm), target))
            nearest = i;
    const EndoscopicCamera camera(study.path);
    int best = nearest;
    for (int offset = 1; offset < int(study.path.size()); ++offset) {
        for (int sign : {-1, 1}) {
            const int i = nearest + sign * offset;
            if (i < 0 || i >= int(study.path.size()))
                continue;
            const glm::dvec3 eye = vec(study.path[i].xyzMm);
            const double d = glm::distance(eye, target);
            if (d > 30.0)
                continue;
            if (d >= 10.0 && clearLine(study, eye, target))
                return camera.aimAt(NavigationState{}, i, target);
        }
        if (glm::distance(vec(study.path[std::max(0, nearest - offset)].xyzMm), target) > 30.0 &&
            glm::distance(
                vec(study.path[std::min(int(study.path.size()) - 1, nearest + offset)].xyzMm),
                target) > 30.0)
            break;
    }
    return camera.aimAt(NavigationState{}, best, target);
}

ReportData ReportBuilder::build(const Study& study, const std::string& studyDir,
                                std::vector<Finding> findings, StudyFrameSource& views) {
    ReportData report;
    report.studyName = folderName(studyDir);
    report.identity = StudyIdentity::of(study.info, readText(studyDir + "/study.json"));
    std::stable_sort(findings.begin(), findings.end(), [](const Finding& a, const Finding& b) {
        const bool ab = a.type == FindingType::Bookmark, bb = b.type == FindingType::Bookmark;
        return ab != bb ? bb : a.id < b.id;
    });
    report.findings = findings;
    report.category = studyCRads(findings);
    report.coverage = ReadingCoverage::read(studyDir);
    report.created = utcNow();
    const SceneMarks saved = views.marks();
    for (const Finding& f : report.findings) {
        SceneMarks marks;
        marks.marks.push_back({vec(f.positionMm), 0.5 * f.sizeMm, f.id, false});
        if (f.ruler)
            marks.rulers.push_back({vec(f.ruler->aMm), vec(f.ruler->bMm), true});
        views.setMarks(marks);
        FindingSnapshots shots;
        shots.endoscopic = burnt(views.renderView(viewOf(study, f), ViewType::Endoscopic,
                                                  kEndoscopicSide, kEndoscopicSide));
        marks.focusMm = vec(f.positionMm);
        shots.axial = burnt(views.renderSliceThrough(SliceKind::Axial, vec(f.positionMm),
                                                     kSliceFovMm, kSliceSide, marks));
        shots.coronal = burnt(views.renderSliceThrough(SliceKind::Coronal, vec(f.positionMm),
                                                       kSliceFovMm, kSliceSide, marks));
        shots.sagittal = burnt(views.renderSliceThrough(SliceKind::Sagittal, vec(f.positionMm),
                                                        kSliceFovMm, kSliceSide, marks));
        report.images.push_back(std::move(shots));
    }
    views.setMarks(saved);
    return report;
}

} // namespace wvc
