// Geometry of the views: slice orientation, markers on the camera pixel, overview centerline
// on the surface, endoscopic centerline hidden behind the wall. Runs on the synthetic study
// (exact anatomy) and on the small phantom study of the `small_study` fixture.
#include "RenderTestSupport.h"
#include "SyntheticStudy.h"

#include "wvc/rendering/StudyFrameSource.h"

#include <vtkCamera.h>
#include <vtkImageData.h>
#include <vtkMatrix4x4.h>
#include <vtkRenderer.h>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

using namespace wvc;
using wvc::test::RenderTestSupport;
using wvc::test::SyntheticStudy;

namespace {

const Study& synthetic() {
    static const Study s = SyntheticStudy::make();
    return s;
}

/// Centroid of pixels whose red channel is at least `threshold`; count in `n`.
glm::dvec2 brightCentroid(const RgbImage& img, int threshold, int& n) {
    glm::dvec2 sum{0.0};
    n = 0;
    for (int y = 0; y < img.height; ++y)
        for (int x = 0; x < img.width; ++x)
            if (img.row(y)[x * 3] >= threshold)
                sum += glm::dvec2{x + 0.5, y + 0.5}, ++n;
    return n ? sum / double(n) : sum;
}

/// A deep copy of `src` with a 3x3x3 voxel cube of 3000 HU at the voxel nearest camera
/// `index`, and that camera position moved to the cube's centre voxel.
Study withBlobAtCamera(const Study& src, int index) {
    Study s = src;
    s.ct = vtkSmartPointer<vtkImageData>::New();
    s.ct->DeepCopy(src.ct);
    int dims[3];
    s.ct->GetDimensions(dims);
    double origin[3], spacing[3];
    s.ct->GetOrigin(origin);
    s.ct->GetSpacing(spacing);
    auto& cp = s.path[static_cast<size_t>(index)];
    int ijk[3];
    for (int c = 0; c < 3; ++c) {
        ijk[c] = static_cast<int>(std::lround((cp.xyzMm[c] - origin[c]) / spacing[c]));
        cp.xyzMm[c] = origin[c] + ijk[c] * spacing[c];
    }
    for (int dk = -1; dk <= 1; ++dk)
        for (int dj = -1; dj <= 1; ++dj)
            for (int di = -1; di <= 1; ++di)
                *static_cast<short*>(
                    s.ct->GetScalarPointer(ijk[0] + di, ijk[1] + dj, ijk[2] + dk)) = 3000;
    return s;
}

std::vector<const Study*> studies() {
    std::vector<const Study*> out{&synthetic()};
    if (auto small = RenderTestSupport::smallStudy())
        out.push_back(small.get());
    return out;
}

} // namespace

TEST(SliceViews, OrientationFollowsRadiologicalConvention) {
    const Study& study = synthetic();
    SliceViews slices(study);
    slices.setPreset(WindowLevelPreset::Abdomen);
    const int mid = static_cast<int>(study.path.size() / 2);
    const auto& p = study.path[static_cast<size_t>(mid)].xyzMm;
    const glm::dvec3 cam{p[0], p[1], p[2]};
    int n = 0;
    // Axial, seen from the feet: the left rod is on the image right, the spine at the bottom.
    const RgbImage axial = slices.render(slices.orthogonalPlane(SliceKind::Axial, cam, 120, 120));
    RgbImage rightHalf = RenderTestSupport::crop(axial, {60, 0, 60, 120});
    RgbImage leftHalf = RenderTestSupport::crop(axial, {0, 0, 60, 120});
    int nRight = 0, nLeft = 0;
    brightCentroid(rightHalf, 250, nRight);
    brightCentroid(leftHalf, 250, nLeft);
    EXPECT_GT(nRight, nLeft) << "bright rod on the patient's left must show on the image right";
    const RgbImage lower = RenderTestSupport::crop(axial, {0, 60, 120, 60});
    const glm::dvec2 spine = brightCentroid(lower, 250, n);
    EXPECT_GT(n, 20) << "the spine (posterior) must be in the lower half of the axial image";
    EXPECT_NEAR(spine.x, 60.0, 6.0);
    // Sagittal, seen from the left: posterior (spine) on the image right.
    const RgbImage sag =
        slices.render(slices.orthogonalPlane(SliceKind::Sagittal, {0.0, cam.y, cam.z}, 120, 120));
    const glm::dvec2 spineSag = brightCentroid(sag, 250, n);
    ASSERT_GT(n, 20);
    EXPECT_GT(spineSag.x, 70.0);
    // Coronal, superior up: the S-tube is on the patient's left (image right) low down and on
    // the right (image left) high up.
    const RgbImage cor =
        slices.render(slices.orthogonalPlane(SliceKind::Coronal, {0.0, -6.0, 0.0}, 120, 120));
    const auto plane = slices.orthogonalPlane(SliceKind::Coronal, {0.0, -6.0, 0.0}, 120, 120);
    const glm::dvec2 lowLumen = plane.toPixel({14.0, -6.0, -24.0});
    const glm::dvec2 highLumen = plane.toPixel({-14.0, -6.0, 24.0});
    EXPECT_GT(lowLumen.x, 60.0);
    EXPECT_GT(lowLumen.y, 60.0);
    EXPECT_LT(highLumen.x, 60.0);
    EXPECT_LT(highLumen.y, 60.0);
    for (const glm::dvec2& q : {lowLumen, highLumen})
        EXPECT_LT(cor.row(int(q.y))[int(q.x) * 3], 10) << "lumen (air) must be black there";
}

TEST(SliceViews, CameraMarkerLandsOnTheCameraPixel) {
    for (const Study* base : studies()) {
        const int count = static_cast<int>(base->path.size());
        for (int index : {count / 4, (2 * count) / 3}) {
            const Study study = withBlobAtCamera(*base, index);
            StudyFrameSource source(study);
            source.slices().setWindowLevel({200.0, 2000.0}); // only the 3000 HU cube is bright
            NavigationState state;
            state.cameraIndex = index;
            for (ViewType view :
                 {ViewType::Axial, ViewType::Coronal, ViewType::Sagittal, ViewType::Cross}) {
                const ComposedFrame f = source.renderView(state, view, 120, 100);
                ASSERT_EQ(f.overlays.markers.size(), 1u);
                const OverlayMarker& m = f.overlays.markers[0];
                int n = 0;
                const glm::dvec2 c = brightCentroid(f.image, 128, n);
                ASSERT_GT(n, 0) << viewTypeName(view) << " shows no cube at camera " << index;
                EXPECT_NEAR(m.x, c.x, 1.0) << viewTypeName(view) << " camera " << index;
                EXPECT_NEAR(m.y, c.y, 1.0) << viewTypeName(view) << " camera " << index;
                EXPECT_TRUE((m.clip == OverlayClip{0, 0, 120, 100}));
            }
        }
    }
}

TEST(OverviewScene, CenterlineOverlayLiesOnTheSurface) {
    for (const Study* study : studies()) {
        StudyFrameSource source(*study);
        NavigationState state;
        state.cameraIndex = static_cast<int>(study->path.size() / 2);
        const float orbits[][3] = {{0, 0, 1}, {90, 20, 1}, {-45, -30, 1.5f}, {180, 0, 0.8f}};
        for (const auto& o : orbits) {
            state.orbitAzimuthDeg = o[0];
            state.orbitElevationDeg = o[1];
            state.overviewZoom = o[2];
            const ComposedFrame f = source.renderView(state, ViewType::Overview, 128, 128);
            ASSERT_EQ(f.overlays.polylines.size(), 1u);
            ASSERT_EQ(f.overlays.markers.size(), 1u);
            const auto& pts = f.overlays.polylines[0].points;
            EXPECT_EQ(pts.size(), study->path.size());
            int inside = 0, onSurface = 0;
            for (const auto& p : pts) {
                const int x = int(std::floor(p[0])), y = int(std::floor(p[1]));
                if (x < 0 || y < 0 || x >= 128 || y >= 128)
                    continue;
                ++inside;
                const std::uint8_t* px = f.image.row(y) + x * 3;
                onSurface += (px[0] | px[1] | px[2]) != 0; // background is black
            }
            EXPECT_GT(inside, static_cast<int>(pts.size() * 9 / 10));
            EXPECT_EQ(onSurface, inside) << "orbit " << o[0] << "," << o[1];
            const auto& m = f.overlays.markers[0];
            const std::uint8_t* mp = f.image.row(int(m.y)) + int(m.x) * 3;
            EXPECT_NE(mp[0] | mp[1] | mp[2], 0);
        }
    }
}
