/// @file test_mapper_render.cxx
/// @brief The distance-field mapper in the endoscopic scene: skipping changes nothing, it
/// agrees with VTK's stock GPU mapper, its depth hides the centerline behind a fold, one frame
/// matches a baseline PNG, and it survives resizes and study changes.

#include "MapperTestSupport.h"
#include "TubeStudy.h"

#include "wvc/rendering/DistanceFieldRayCastMapper.h"
#include "wvc/rendering/EndoscopicScene.h"
#include "wvc/rendering/NavigationMarkColors.h"

#include <vtkMatrix4x4.h>
#include <vtkRenderer.h>
#include <vtkVolume.h>

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>

using namespace wvc;
using namespace wvc::test;

namespace {

constexpr int kSide = 160;
/// The mapper is tested on the CT as given (the wall smoothing off), except where a test says.
constexpr auto kWvc = EndoscopicScene::MapperKind::Wvc;
constexpr auto kRaw = WallSmoothingPreset::Off;

/// Writes `f` to /tmp/mapper-look/NAME.png when WVC_MAPPER_LOOK is set (for eyeballing).
void look(const std::string& name, const RgbFrame& f) {
    if (!std::getenv("WVC_MAPPER_LOOK"))
        return;
    std::filesystem::create_directories("/tmp/mapper-look");
    writePng("/tmp/mapper-look/" + name + ".png", f);
}

double hitFraction(const RgbFrame& f) {
    const auto mask = hitMask(f);
    return double(std::count(mask.begin(), mask.end(), true)) / double(mask.size());
}

const Study& tube() {
    static const Study study = makeTubeStudy();
    return study;
}

NavigationState at(int index) {
    NavigationState s;
    s.cameraIndex = index;
    return s;
}

} // namespace

// For every wall smoothing preset: the filtered CT keeps the lumen two voxels and more from the
// wall transparent (WallSmoothing::kClampedDistance), so skipping stays as exact as on the raw
// CT (worst frames 59-63 dB here, the raw CT 59.6 dB).
TEST(MapperRender, SkippingDoesNotChangeTheImageOverAFlyThrough) {
    EndoscopicScene scene(tube(), kWvc, kRaw);
    OffscreenView view(scene.renderer(), kSide, kSide);
    auto errors = vtkSmartPointer<ErrorCounter>::New();
    errors->watch(scene.volume()->GetMapper());
    const int frames = 20;
    const int count = static_cast<int>(tube().path.size());
    for (int p = 0; p < kWallSmoothingPresetCount; ++p) {
        const auto preset = static_cast<WallSmoothingPreset>(p);
        scene.setWallSmoothing(preset);
        double worst = 99.0;
        for (int f = 0; f < frames; ++f) {
            NavigationState s = at(2 + f * (count * 3 / 4) / frames); // the end looks out
            s.yawDeg = float(f % 5) * 6.0f - 12.0f;                   // look around a little
            scene.setNavigation(s);
            scene.setSkipping(true);
            const RgbFrame skipped = view.render();
            scene.setSkipping(false);
            const RgbFrame full = view.render();
            if (f == 0 || f == 10) {
                look("skip-" + std::to_string(f), skipped);
                look("noskip-" + std::to_string(f), full);
            }
            EXPECT_GT(hitFraction(full), 0.9)
                << "frame " << f << ": inside the tube the wall fills the view";
            const double psnr = psnrRgb(skipped, full);
            worst = std::min(worst, psnr);
            EXPECT_GE(psnr, 40.0) << "frame " << f << ", " << wallSmoothingPresetName(preset);
        }
        std::cout << "worst PSNR skip vs no-skip over " << frames << " frames, wall smoothing "
                  << wallSmoothingPresetName(preset) << ": " << worst << " dB\n";
    }
    EXPECT_EQ(errors->count, 0) << errors->last;
}

// Threshold: the gradient texture holds the CT's central differences quantised to 4 HU, so a
// shaded sample's gradient moves by at most 2 HU per component and its normal by well under a
// degree at the wall; on the full phantom the two agree to 49.7 dB at worst over 600 frames.
// 45 dB still fails a texture that is misaligned by a voxel or has an axis swapped (< 30 dB).
TEST(MapperRender, GradientTextureShadesAsDifferencesOnTheFly) {
    EndoscopicScene scene(tube(), kWvc, kRaw);
    OffscreenView view(scene.renderer(), kSide, kSide);
    auto* mapper = DistanceFieldRayCastMapper::SafeDownCast(scene.volume()->GetMapper());
    ASSERT_NE(mapper, nullptr);
    auto errors = vtkSmartPointer<ErrorCounter>::New();
    errors->watch(mapper);
    const int count = static_cast<int>(tube().path.size());
    for (int f = 0; f < 6; ++f) {
        NavigationState s = at(2 + f * (count / 2) / 6);
        s.pitchDeg = float(f % 3) * 10.0f - 10.0f;
        scene.setNavigation(s);
        mapper->GradientTextureOn();
        const RgbFrame textured = view.render();
        mapper->GradientTextureOff();
        const RgbFrame onTheFly = view.render();
        EXPECT_GT(hitFraction(onTheFly), 0.9) << "frame " << f;
        EXPECT_GE(psnrRgb(textured, onTheFly), 45.0) << "frame " << f;
    }
    EXPECT_EQ(errors->count, 0) << errors->last;
}

// Threshold: the two mappers share the transfer function, property and sample distance, but
// differ in details that move the shading of every wall pixel by a few grey levels: VTK
// classifies through its own 1D tables, computes gradients in texture space and starts each
// ray on its own sample grid, so the iso-surface shifts by up to half a step. The wall
// geometry (where rays hit) must agree almost everywhere (>= 95% of pixels, the issue's
// figure); the colours must agree to a mean absolute difference of at most 12 grey levels
// (about 5% of the range) and PSNR >= 25 dB, far below what a misplaced camera, wrong
// matrices or a wrong transfer function give (those differences measure 40+ levels).
TEST(MapperRender, AgreesWithVtkStockGpuMapper) {
    EndoscopicScene wvcScene(tube(), kWvc, kRaw);
    EndoscopicScene vtkScene(tube(), EndoscopicScene::MapperKind::VtkStock, kRaw);
    OffscreenView wvcView(wvcScene.renderer(), kSide, kSide);
    OffscreenView vtkView(vtkScene.renderer(), kSide, kSide);
    const int count = static_cast<int>(tube().path.size());
    for (int index : {5, count / 3, 2 * count / 3}) {
        wvcScene.setNavigation(at(index));
        vtkScene.setNavigation(at(index));
        const RgbFrame a = wvcView.render();
        const RgbFrame b = vtkView.render();
        look("wvc-" + std::to_string(index), a);
        look("vtk-" + std::to_string(index), b);
        const double agreement = maskAgreement(hitMask(a), hitMask(b));
        const double mad = meanAbsDiff(a, b);
        const double psnr = psnrRgb(a, b);
        std::cout << "camera " << index << ": hit mask agreement " << agreement
                  << ", mean abs diff " << mad << ", PSNR " << psnr << " dB\n";
        EXPECT_GE(agreement, 0.95) << "camera " << index;
        EXPECT_LE(mad, 12.0) << "camera " << index;
        EXPECT_GE(psnr, 25.0) << "camera " << index;
    }
}

namespace {

/// A straight tube with a half-moon fold 20 mm ahead of the camera covering the lumen above
/// y = -2.5 mm; `withFold` false removes it (everything else equal).
Study foldStudy(bool withFold) {
    TubeSpec spec;
    spec.bendAmplitude = 0.0;
    spec.ringFoldZ.clear();
    if (withFold)
        spec.halfMoonFoldZ = {80.0};
    return makeTubeStudy(spec);
}

bool centerlineNear(const RgbFrame& f, int x, int y, int radius) {
    for (int dy = -radius; dy <= radius; ++dy)
        for (int dx = -radius; dx <= radius; ++dx) {
            const int px = x + dx, py = y + dy;
            if (px < 0 || py < 0 || px >= f.width || py >= f.height)
                continue;
            const std::uint8_t* c = f.at(px, py);
            constexpr OverlayColor k = NavigationMarkColors::kCenterline;
            if (std::abs(c[0] - k.r) < 60 && std::abs(c[1] - k.g) < 60 &&
                std::abs(c[2] - k.b) < 60) // the centerline's colour, unlit
                return true;
        }
    return false;
}

/// Pixel (top row 0) where `world` projects in `renderer` of a `side` x `side` view.
std::array<int, 2> project(vtkRenderer* renderer, const std::array<double, 3>& world, int side) {
    renderer->SetWorldPoint(world[0], world[1], world[2], 1.0);
    renderer->WorldToDisplay();
    const double* d = renderer->GetDisplayPoint();
    return {int(std::lround(d[0])), side - 1 - int(std::lround(d[1]))};
}

} // namespace

TEST(MapperRender, CenterlineBehindAFoldIsHiddenByTheDepthOfTheWall) {
    // Camera 5 mm below the axis, 20 mm before the fold, looking along the tube: sight lines
    // to the centerline 3..10 mm beyond the fold cross the fold plane above y = -2.5 mm, so
    // the fold hides them; centerline points before the fold stay visible.
    const int side = 200;
    CameraPose pose;
    pose.eye = {0.0, -5.0, 60.0};
    pose.focal = {0.0, -5.0, 70.0};
    pose.up = {0.0, 1.0, 0.0};
    pose.viewAngleDeg = 70.0;
    for (bool withFold : {false, true}) {
        const Study study = foldStudy(withFold);
        EndoscopicScene scene(study, kWvc, kRaw);
        scene.setCenterlineVisible(true);
        scene.setPose(pose);
        OffscreenView view(scene.renderer(), side, side);
        const RgbFrame f = view.render();
        look(withFold ? "fold-with" : "fold-without", f);
        for (double z : {83.0, 86.0, 90.0}) {
            const auto px = project(scene.renderer(), {0.0, 0.0, z}, side);
            EXPECT_EQ(centerlineNear(f, px[0], px[1], 1), !withFold)
                << "centerline at z = " << z << " (pixel " << px[0] << "," << px[1] << ") "
                << (withFold ? "shows through the fold" : "missing without the fold");
        }
        for (double z : {68.0, 72.0}) { // between the camera and the fold
            const auto px = project(scene.renderer(), {0.0, 0.0, z}, side);
            EXPECT_TRUE(centerlineNear(f, px[0], px[1], 1))
                << "centerline in front of the fold hidden at z = " << z;
        }
    }
}

// Threshold: the baseline is this code's own output on llvmpipe; a rerun on the same
// software gives identical pixels, another GL driver may round interpolation and pow()
// differently, which moves wall shading by a grey level or two. PSNR >= 35 dB (mean squared
// error below about 20 levels^2) admits that and fails on any change of geometry, camera,
// transfer function or shading (those measure far below 30 dB).
TEST(MapperRender, FrameMatchesTheBaselinePng) {
    EndoscopicScene scene(tube(), kWvc, kRaw);
    OffscreenView view(scene.renderer(), kSide, kSide);
    NavigationState s = at(30);
    s.yawDeg = 10.0f;
    scene.setNavigation(s);
    const RgbFrame f = view.render();
    const char* source = std::getenv("WVC_SOURCE_DIR");
    ASSERT_NE(source, nullptr) << "WVC_SOURCE_DIR is not set (run through ctest)";
    const std::string baseline =
        std::string(source) + "/tests/mapper/baselines/endoscopic_tube_30.png";
    if (std::getenv("WVC_UPDATE_BASELINES")) {
        writePng(baseline, f);
        GTEST_SKIP() << "baseline written: " << baseline;
    }
    const RgbFrame expected = readPng(baseline);
    ASSERT_EQ(expected.width, kSide)
        << "missing baseline " << baseline << " (create it with WVC_UPDATE_BASELINES=1)";
    ASSERT_EQ(expected.height, kSide);
    const double psnr = psnrRgb(f, expected);
    std::cout << "PSNR against the baseline: " << psnr << " dB\n";
    EXPECT_GE(psnr, 35.0);
}

TEST(MapperRender, SurvivesResizesAndStudyChanges) {
    const Study& a = tube();
    TubeSpec other;
    other.radius = 9.0;
    other.dims[0] = other.dims[1] = 60;
    other.origin[0] = other.origin[1] = -30.0;
    other.ringFoldZ = {70.0};
    const Study b = makeTubeStudy(other);

    EndoscopicScene scene(a, kWvc, kRaw);
    auto* mapper = DistanceFieldRayCastMapper::SafeDownCast(scene.volume()->GetMapper());
    ASSERT_NE(mapper, nullptr);
    auto errors = vtkSmartPointer<ErrorCounter>::New();
    errors->watch(mapper);
    OffscreenView view(scene.renderer(), kSide, kSide);
    scene.setNavigation(at(40));
    const RgbFrame small = view.render();
    view.resize(220, 180);
    const RgbFrame resized = view.render();
    ASSERT_EQ(resized.width, 220);
    ASSERT_EQ(resized.height, 180);
    {
        EndoscopicScene fresh(a, kWvc, kRaw); // the same frame from a window created at that size
        fresh.setNavigation(at(40));
        OffscreenView freshView(fresh.renderer(), 220, 180);
        EXPECT_GE(psnrRgb(resized, freshView.render()), 60.0);
    }
    EXPECT_GT(hitFraction(small), 0.9);

    // Study change: new CT and distance field on the same mapper and window.
    mapper->SetInputData(b.ct);
    mapper->SetDistanceField(b.distance);
    const RgbFrame changed = view.render();
    EndoscopicScene reference(b, kWvc, kRaw);
    reference.setNavigation(at(40));
    OffscreenView referenceView(reference.renderer(), 220, 180);
    const RgbFrame expected = referenceView.render();
    EXPECT_GE(psnrRgb(changed, expected), 60.0) << "the old study's textures were kept";
    EXPECT_LT(psnrRgb(changed, resized), 30.0) << "the study change made no difference";
    EXPECT_EQ(errors->count, 0) << errors->last;

    // A distance field on another grid is refused with an error; rendering goes on unskipped.
    mapper->SetDistanceField(a.distance);
    const RgbFrame unskipped = view.render();
    EXPECT_GE(errors->count, 1);
    EXPECT_GE(psnrRgb(unskipped, expected), 40.0);
}

TEST(MapperRender, HonoursTheVolumeMatrix) {
    // Moving and turning the volume and the camera together leaves the image unchanged.
    EndoscopicScene scene(tube(), kWvc, kRaw);
    OffscreenView view(scene.renderer(), kSide, kSide);
    const CameraPose pose = scene.pose(at(25));
    scene.setPose(pose);
    const RgbFrame before = view.render();
    vtkVolume* volume = scene.volume();
    volume->SetOrigin(pose.eye.x, pose.eye.y, pose.eye.z);
    volume->RotateWXYZ(90.0, 0.0, 0.0, 1.0);
    volume->SetPosition(7.0, -3.0, 5.0);
    vtkMatrix4x4* m = volume->GetMatrix();
    auto moved = [m](const glm::dvec3& p) {
        const double in[4] = {p.x, p.y, p.z, 1.0};
        double out[4];
        m->MultiplyPoint(in, out);
        return glm::dvec3(out[0], out[1], out[2]);
    };
    CameraPose turned = pose;
    turned.eye = moved(pose.eye);
    turned.focal = moved(pose.focal);
    turned.up = moved(pose.eye + pose.up) - turned.eye;
    scene.setPose(turned);
    const RgbFrame after = view.render();
    EXPECT_GE(psnrRgb(before, after), 40.0);
    volume->SetPosition(27.0, -3.0, 5.0); // the camera now sits in tissue beside the tube
    EXPECT_LT(psnrRgb(before, view.render()), 20.0);
}
