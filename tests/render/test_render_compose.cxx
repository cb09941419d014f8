// The composed frame: endoscopic centerline overlay hidden behind the wall (z-buffer), tiles
// moving with the main view as FrameLayout says, overlays clipped to their tiles, no overlay
// burnt into the image.
#include "RenderTestSupport.h"
#include "SyntheticStudy.h"

#include "wvc/rendering/StudyFrameSource.h"

#include <vtkCamera.h>
#include <vtkImageData.h>
#include <vtkMatrix4x4.h>
#include <vtkRenderer.h>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <utility>
#include <vector>

using namespace wvc;
using wvc::test::RenderTestSupport;
using wvc::test::SyntheticStudy;

namespace {

const Study& synthetic() {
    static const Study s = SyntheticStudy::make();
    return s;
}

std::vector<const Study*> studies() {
    std::vector<const Study*> out{&synthetic()};
    if (auto small = RenderTestSupport::smallStudy())
        out.push_back(small.get());
    return out;
}

/// Trilinear CT value (HU) at a world point; -1000 outside the volume.
double sampleCt(vtkImageData* ct, const glm::dvec3& p) {
    double origin[3], spacing[3];
    int dims[3];
    ct->GetOrigin(origin);
    ct->GetSpacing(spacing);
    ct->GetDimensions(dims);
    double f[3];
    int i0[3];
    for (int c = 0; c < 3; ++c) {
        const double u = (p[c] - origin[c]) / spacing[c];
        if (u < 0 || u > dims[c] - 1)
            return -1000.0;
        i0[c] = std::min(static_cast<int>(u), dims[c] - 2);
        f[c] = u - i0[c];
    }
    double v = 0;
    for (int k = 0; k < 2; ++k)
        for (int j = 0; j < 2; ++j)
            for (int i = 0; i < 2; ++i) {
                const double w =
                    (i ? f[0] : 1 - f[0]) * (j ? f[1] : 1 - f[1]) * (k ? f[2] : 1 - f[2]);
                v +=
                    w * *static_cast<short*>(ct->GetScalarPointer(i0[0] + i, i0[1] + j, i0[2] + k));
            }
    return v;
}

enum class Sight { Clear, Blocked, Unsure };

/// Whether the straight segment eye -> point stays in air (clear) or crosses at least 2 mm
/// of opaque tissue (blocked, above -250 HU where the transfer function is opaque).
Sight sightLine(vtkImageData* ct, const glm::dvec3& eye, const glm::dvec3& p) {
    const double len = glm::length(p - eye);
    double opaqueRun = 0.0, maxHu = -2000.0;
    bool blocked = false;
    for (double t = 0.0; t <= len; t += 0.25) {
        const double hu = sampleCt(ct, eye + (p - eye) * (t / len));
        maxHu = std::max(maxHu, hu);
        opaqueRun = hu > -250.0 ? opaqueRun + 0.25 : 0.0;
        blocked = blocked || opaqueRun >= 2.0;
    }
    if (blocked)
        return Sight::Blocked;
    return maxHu < -800.0 ? Sight::Clear : Sight::Unsure;
}

glm::dvec2 projectWith(vtkCamera* cam, const glm::dvec3& p, int w, int h, double* clipW) {
    vtkMatrix4x4* m = cam->GetCompositeProjectionTransformMatrix(double(w) / h, -1, 1);
    const double in[4] = {p.x, p.y, p.z, 1.0};
    double out[4];
    m->MultiplyPoint(in, out);
    *clipW = out[3];
    return {(out[0] / out[3] + 1) * 0.5 * w, (1 - out[1] / out[3]) * 0.5 * h};
}

glm::dvec3 pathAt(const Study& s, int i) {
    const auto& p = s.path[static_cast<size_t>(i)].xyzMm;
    return {p[0], p[1], p[2]};
}

/// Camera positions a little before the `n` sharpest bends of the path (the direction 15 mm
/// behind vs 15 mm ahead), at least 40 mm apart: there the wall hides part of the centerline.
std::vector<int> posesBeforeBends(const Study& s, int n) {
    const int count = static_cast<int>(s.path.size());
    std::vector<std::pair<double, int>> turns;
    const int span = 15; // about 15 mm at 1 mm steps
    for (int i = span; i + span < count; ++i) {
        const glm::dvec3 a = glm::normalize(pathAt(s, i) - pathAt(s, i - span));
        const glm::dvec3 b = glm::normalize(pathAt(s, i + span) - pathAt(s, i));
        turns.push_back({-glm::dot(a, b), i});
    }
    std::sort(turns.begin(), turns.end());
    std::vector<int> poses;
    for (const auto& t : turns) {
        const int cam = std::max(0, t.second - 2 * span);
        bool far = true;
        for (int p : poses)
            far = far && std::abs(p - cam) >= 40;
        if (far)
            poses.push_back(cam);
        if (static_cast<int>(poses.size()) == n)
            break;
    }
    return poses;
}

} // namespace

TEST(EndoscopicOverlay, CenterlineIsHiddenWhereTheWallIsInFront) {
    constexpr int kSide = 128;
    using Kind = StudyFrameSource::MapperKind;
    for (const auto& [study, kind] :
         {std::pair{studies().front(), Kind::Wvc}, std::pair{studies().back(), Kind::Wvc},
          std::pair{studies().back(), Kind::VtkStock}}) {
        StudyFrameSource source(*study, kind);
        const int count = static_cast<int>(study->path.size());
        int blockedSeen = 0, clearSeen = 0, clearDrawn = 0;
        for (int index : posesBeforeBends(*study, 5)) {
            NavigationState state;
            state.cameraIndex = index;
            const ComposedFrame f = source.renderView(state, ViewType::Endoscopic, kSide, kSide);
            vtkCamera* cam = source.endoscopic().renderer()->GetActiveCamera();
            double pos[3];
            cam->GetPosition(pos);
            const glm::dvec3 eye{pos[0], pos[1], pos[2]};
            for (int i = 0; i < count; ++i) {
                const auto& xyz = study->path[static_cast<size_t>(i)].xyzMm;
                const glm::dvec3 p{xyz[0], xyz[1], xyz[2]};
                double w = 0;
                const glm::dvec2 px = projectWith(cam, p, kSide, kSide, &w);
                if (w <= 2.0 || px.x < 2 || px.y < 2 || px.x > kSide - 2 || px.y > kSide - 2)
                    continue; // behind, too close, or at the border
                bool drawn = false;
                for (const auto& line : f.overlays.polylines)
                    for (const auto& q : line.points)
                        drawn =
                            drawn || (std::abs(q[0] - px.x) < 1e-3 && std::abs(q[1] - px.y) < 1e-3);
                const Sight s = sightLine(study->ct, eye, p);
                if (s == Sight::Blocked) {
                    ++blockedSeen;
                    EXPECT_FALSE(drawn)
                        << "camera " << index << ": point " << i << " behind the wall is drawn";
                } else if (s == Sight::Clear) {
                    ++clearSeen;
                    clearDrawn += drawn;
                }
            }
        }
        std::cout << (kind == Kind::Wvc ? "wvc" : "vtk")
                  << " mapper, centerline points: " << blockedSeen << " behind the wall, "
                  << clearSeen << " in clear sight (" << clearDrawn << " drawn)\n";
        EXPECT_GE(blockedSeen, 5) << "the poses must look at some hidden centerline";
        ASSERT_GE(clearSeen, 10);
        EXPECT_GE(clearDrawn, clearSeen * 9 / 10) << "visible centerline points are missing";
    }
}

TEST(ComposedFrame, TilesFollowTheMainView) {
    const Study& study = *studies().back();
    StudyFrameSource source(study);
    NavigationState state;
    state.cameraIndex = static_cast<int>(study.path.size() / 3);
    for (FrameSize size : {FrameSize::Full, FrameSize::Half}) {
        const ComposedFrame a = source.render(state, size, ViewType::Endoscopic);
        const ComposedFrame b = source.render(state, size, ViewType::Axial);
        const FrameLayout la(size, ViewType::Endoscopic), lb(size, ViewType::Axial);
        ASSERT_EQ(a.image.width, la.width());
        ASSERT_EQ(a.image.height, la.height());
        EXPECT_GT(a.renderMs, 0.0);
        for (int v = 0; v < kViewTypeCount; ++v) {
            const ViewType view = static_cast<ViewType>(v);
            const RgbImage ta = RenderTestSupport::crop(a.image, la.tile(view));
            const RgbImage tb = RenderTestSupport::crop(b.image, lb.tile(view));
            if (ta.width == tb.width) { // small in both frames: same content, maybe moved
                EXPECT_GE(RenderTestSupport::psnr(ta, tb), 50.0) << viewTypeName(view);
            }
            // Each tile shows its own view: it matches that view rendered alone.
            const int side = la.tile(view).width;
            const RgbImage alone = source.renderView(state, view, side, side).image;
            EXPECT_GE(RenderTestSupport::psnr(ta, alone), 50.0) << viewTypeName(view);
        }
        // The axial image moved from a small tile into the main one: its downsampled main
        // tile resembles the small one more than any other small tile.
        const int factor = lb.mainSide() / lb.smallSide();
        const RgbImage bigAxial = RenderTestSupport::downsample(
            RenderTestSupport::crop(b.image, lb.tile(ViewType::Axial)), factor);
        const double same = RenderTestSupport::psnr(
            bigAxial, RenderTestSupport::crop(a.image, la.tile(ViewType::Axial)));
        for (ViewType other : {ViewType::Cross, ViewType::Coronal, ViewType::Sagittal})
            EXPECT_GT(same, RenderTestSupport::psnr(
                                bigAxial, RenderTestSupport::crop(a.image, la.tile(other))));
    }
}

TEST(ComposedFrame, OverlaysAreClippedToTilesAndNotBurntIn) {
    const Study& study = *studies().back();
    StudyFrameSource source(study);
    NavigationState state;
    state.cameraIndex = static_cast<int>(study.path.size() / 2);
    for (ViewType main : {ViewType::Endoscopic, ViewType::Overview, ViewType::Sagittal}) {
        const ComposedFrame f = source.render(state, FrameSize::Full, main);
        const FrameLayout layout(FrameSize::Full, main);
        EXPECT_EQ(f.overlays.markers.size(), 5u) << "four slice markers and the overview's";
        for (const auto& m : f.overlays.markers) {
            const auto view = layout.viewAt(int(m.x), int(m.y));
            ASSERT_TRUE(view.has_value());
            EXPECT_TRUE(m.clip == layout.tile(*view));
        }
        bool endoscopicLine = false, overviewLine = false;
        for (const auto& line : f.overlays.polylines) {
            endoscopicLine = endoscopicLine || line.clip == layout.tile(ViewType::Endoscopic);
            overviewLine = overviewLine || line.clip == layout.tile(ViewType::Overview);
            EXPECT_TRUE(line.clip == layout.tile(ViewType::Endoscopic) ||
                        line.clip == layout.tile(ViewType::Overview));
        }
        EXPECT_TRUE(endoscopicLine);
        EXPECT_TRUE(overviewLine);
        // Slice tiles are grey: no coloured marker burnt into the image.
        for (ViewType v :
             {ViewType::Cross, ViewType::Axial, ViewType::Coronal, ViewType::Sagittal}) {
            const RgbImage tile = RenderTestSupport::crop(f.image, layout.tile(v));
            bool grey = true;
            for (size_t i = 0; i + 2 < tile.pixels.size(); i += 3)
                grey = grey && tile.pixels[i] == tile.pixels[i + 1] &&
                       tile.pixels[i] == tile.pixels[i + 2];
            EXPECT_TRUE(grey) << viewTypeName(v);
        }
    }
}
