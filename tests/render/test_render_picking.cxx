// 2D/3D correlation on the medium phantom (1.4 mm voxels) with its known polyps: a click at the
// pixel where a polyp's tip projects finds, from the depth the mapper wrote, a point on the polyp's
// surface; slices centred on it put it at their centre; the reader's marks become overlay
// vectors in every view of a composed frame.
#include "RenderTestSupport.h"

#include "wvc/rendering/EndoscopicCamera.h"
#include "wvc/rendering/StudyFrameSource.h"
#include "wvc/study/StudyFolder.h"

#include <nlohmann/json.hpp>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

using namespace wvc;
using wvc::test::RenderTestSupport;

namespace {

struct TruthPolyp {
    glm::dvec3 centre;
    double radius;
    std::string segment;
};

std::filesystem::path testData() {
    return std::filesystem::path(RenderTestSupport::smallStudyDir()).parent_path();
}

/// The medium phantom study of the `medium_study` fixture, read once.
std::shared_ptr<const Study> mediumStudy() {
    static const std::shared_ptr<const Study> study =
        StudyFolder::exists((testData() / "medium-study").string())
            ? std::make_shared<const Study>(
                  StudyFolder::read((testData() / "medium-study").string()))
            : nullptr;
    return study;
}

std::vector<TruthPolyp> truthPolyps() {
    const std::filesystem::path truth = testData() / "medium" / "ct.truth.json";
    std::ifstream in(truth);
    const nlohmann::json j = nlohmann::json::parse(in);
    std::vector<TruthPolyp> out;
    for (const auto& p : j["polyps"])
        out.push_back({{p["center_mm"][0], p["center_mm"][1], p["center_mm"][2]},
                       0.5 * p["diameter_mm"].get<double>(),
                       p["segment"]});
    return out;
}

glm::dvec3 pathPoint(const Study& s, int i) {
    const auto& p = s.path[std::size_t(i)].xyzMm;
    return {p[0], p[1], p[2]};
}

bool inLumen(const Study& s, const glm::dvec3& p) {
    const auto& info = s.info;
    int ijk[3];
    for (int c = 0; c < 3; ++c) {
        ijk[c] = int(std::lround((p[c] - info.originMm[c]) / info.spacingMm[c]));
        if (ijk[c] < 0 || ijk[c] >= info.dims[c])
            return false;
    }
    return *static_cast<unsigned char*>(s.lumen->GetScalarPointer(ijk)) != 0;
}

/// A camera on the centerline from which the polyp's tip is in clear sight: the line from
/// the eye to the tip runs through the lumen. -1 when none within 40 positions.
int clearViewpoint(const Study& s, const TruthPolyp& polyp) {
    int nearest = 0;
    for (int i = 1; i < int(s.path.size()); ++i)
        if (glm::distance(pathPoint(s, i), polyp.centre) <
            glm::distance(pathPoint(s, nearest), polyp.centre))
            nearest = i;
    for (int offset : {-12, 12, -8, 8, -16, 16, -20, 20, -6, 6, -25, 25, -30, 30, -40, 40}) {
        const int i = nearest + offset;
        if (i < 0 || i >= int(s.path.size()) || s.path[std::size_t(i)].radiusMm <= 0)
            continue;
        const glm::dvec3 eye = pathPoint(s, i);
        const glm::dvec3 tip = polyp.centre + polyp.radius * glm::normalize(eye - polyp.centre);
        const double len = glm::distance(eye, tip);
        if (len < 6.0)
            continue;
        bool clear = true;
        for (double t = 0.0; t < len - 3.0 && clear; t += 0.5)
            clear = inLumen(s, eye + (tip - eye) * (t / len));
        if (clear)
            return i;
    }
    return -1;
}

} // namespace

TEST(Picking, ClickOnAPolypTipFindsItsSurface) {
    const auto study = mediumStudy();
    ASSERT_TRUE(study) << "the medium_study fixture is missing";
    StudyFrameSource source(*study);
    const EndoscopicCamera camera(study->path);
    int checked = 0;
    for (const TruthPolyp& polyp : truthPolyps()) {
        const int viewpoint = clearViewpoint(*study, polyp);
        if (viewpoint < 0)
            continue;
        // Aimed at the centre, the centre and the tip nearest the eye project to the middle
        // pixel of the view.
        const NavigationState state = camera.aimAt(NavigationState{}, viewpoint, polyp.centre);
        const CameraPose pose = camera.pose(state);
        const glm::dvec3 view = glm::normalize(pose.focal - pose.eye);
        ASSERT_GT(glm::dot(view, glm::normalize(polyp.centre - pose.eye)), 0.999);
        constexpr int kSide = 400;
        const auto hit = source.pickWall(state, kSide, kSide, {kSide / 2.0, kSide / 2.0});
        ASSERT_TRUE(hit.has_value()) << polyp.segment;
        const double fromSurface = std::abs(glm::distance(*hit, polyp.centre) - polyp.radius);
        EXPECT_LE(fromSurface, 1.5) << polyp.segment << " polyp, camera " << viewpoint;
        std::printf("%s polyp (%.0f mm): picked %.2f mm from its surface, %.1f mm from the eye "
                    "(tip at %.1f mm)\n",
                    polyp.segment.c_str(), 2 * polyp.radius, fromSurface,
                    glm::distance(*hit, pose.eye),
                    glm::distance(polyp.centre, pose.eye) - polyp.radius);
        // Slices centred on the point show it at their centre.
        for (SliceKind kind : {SliceKind::Axial, SliceKind::Coronal, SliceKind::Sagittal}) {
            const SlicePlane plane = source.slices().planeThrough(kind, *hit, 120.0, 321, 321);
            const glm::dvec2 at = plane.toPixel(*hit);
            EXPECT_NEAR(at.x, 160.5, 1e-6);
            EXPECT_NEAR(at.y, 160.5, 1e-6);
            EXPECT_NEAR(glm::dot(*hit - plane.origin, plane.normal()), 0.0, 1e-6);
        }
        ++checked;
    }
    EXPECT_GE(checked, 3) << "too few polyps in clear sight of the centerline";
}

TEST(Picking, MissesOutsideTheViewAndLooksIntoTheLumen) {
    const auto study = mediumStudy();
    ASSERT_TRUE(study);
    StudyFrameSource source(*study);
    EXPECT_FALSE(source.pickWall(NavigationState{}, 200, 200, {-1.0, 5.0}).has_value());
    NavigationState s;
    s.cameraIndex = int(study->path.size()) / 2;
    const auto hit = source.pickWall(s, 200, 200, {100.0, 100.0});
    ASSERT_TRUE(hit.has_value());
    // The wall ahead is outside the lumen or on its border.
    EXPECT_GT(glm::distance(*hit, pathPoint(*study, s.cameraIndex)), 1.0);
}

TEST(Marks, EveryViewOfAComposedFrameDrawsTheFindingAsVectors) {
    const auto study = mediumStudy();
    ASSERT_TRUE(study);
    StudyFrameSource source(*study);
    const EndoscopicCamera camera(study->path);
    const TruthPolyp polyp = truthPolyps().front();
    const int viewpoint = clearViewpoint(*study, polyp);
    ASSERT_GE(viewpoint, 0);
    NavigationState state = camera.aimAt(NavigationState{}, viewpoint, polyp.centre);
    const ComposedFrame plain = source.render(state, FrameSize::Full, ViewType::Endoscopic);
    SceneMarks marks;
    marks.marks.push_back({polyp.centre, polyp.radius, 7, false});
    source.setMarks(marks);
    const ComposedFrame marked = source.render(state, FrameSize::Full, ViewType::Endoscopic);
    EXPECT_TRUE(marked.image == plain.image); // vectors only, nothing burnt in
    const FrameLayout layout(FrameSize::Full, ViewType::Endoscopic);
    int circles[kViewTypeCount] = {};
    for (const OverlayMarker& m : marked.overlays.markers)
        if (m.shape == OverlayMarker::Shape::Circle && m.color == SceneMarkColors::kFinding)
            for (int v = 0; v < kViewTypeCount; ++v)
                if (m.clip == layout.tile(ViewType(v)))
                    ++circles[v];
    EXPECT_EQ(circles[int(ViewType::Endoscopic)], 1);
    EXPECT_EQ(circles[int(ViewType::Overview)], 1);
    // The camera is away from the polyp, so the slices through it need not show it; the
    // label's strokes come with each circle.
    EXPECT_GT(marked.overlays.polylines.size(), plain.overlays.polylines.size());
    const ComposedFrame axial =
        source.renderSliceThrough(SliceKind::Axial, polyp.centre, 100.0, 256, marks);
    ASSERT_FALSE(axial.overlays.markers.empty());
    EXPECT_NEAR(axial.overlays.markers.front().x, 128.0, 0.01);
    EXPECT_NEAR(axial.overlays.markers.front().y, 128.0, 0.01);
}
