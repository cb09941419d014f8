/// @file test_mapper_phantom.cxx
/// @brief The distance-field mapper on a study prepared by the real programs (wvc-phantom
/// --size small, then wvc-prepare; a ctest fixture makes it): skipping changes nothing over a
/// 20-frame fly-through, and the wvc mapper and VTK's stock GPU mapper show the same scene.

#include "MapperTestSupport.h"

#include "wvc/rendering/EndoscopicScene.h"
#include "wvc/study/StudyFolder.h"

#include <gtest/gtest.h>

#include <cstdlib>

using namespace wvc;
using namespace wvc::test;

namespace {

constexpr int kSide = 160;

const Study& phantom() {
    static const Study study = StudyFolder::read(std::getenv("WVC_MAPPER_PHANTOM_STUDY"));
    return study;
}

class MapperPhantom : public ::testing::Test {
protected:
    void SetUp() override {
        if (!std::getenv("WVC_MAPPER_PHANTOM_STUDY"))
            GTEST_SKIP() << "WVC_MAPPER_PHANTOM_STUDY is not set (ctest's fixture sets it)";
    }
};

NavigationState at(int index) {
    NavigationState s;
    s.cameraIndex = index;
    return s;
}

} // namespace

TEST_F(MapperPhantom, SkippingDoesNotChangeTheImageOverAFlyThrough) {
    EndoscopicScene scene(phantom());
    OffscreenView view(scene.renderer(), kSide, kSide);
    const int count = static_cast<int>(phantom().path.size());
    for (int f = 0; f < 20; ++f) {
        scene.setNavigation(at(f * (count - 1) / 20));
        scene.setSkipping(true);
        const RgbFrame skipped = view.render();
        scene.setSkipping(false);
        const RgbFrame full = view.render();
        EXPECT_GE(psnrRgb(skipped, full), 40.0) << "frame " << f;
    }
}

// Thresholds as in test_mapper_render.cxx (AgreesWithVtkStockGpuMapper): same transfer
// function, property, display CT and sample distance; the mappers differ only in gradient
// and sampling details, which move wall shading by a few grey levels.
TEST_F(MapperPhantom, AgreesWithVtkStockGpuMapper) {
    EndoscopicScene wvcScene(phantom(), EndoscopicScene::MapperKind::Wvc);
    EndoscopicScene vtkScene(phantom(), EndoscopicScene::MapperKind::VtkStock);
    OffscreenView wvcView(wvcScene.renderer(), kSide, kSide);
    OffscreenView vtkView(vtkScene.renderer(), kSide, kSide);
    const int count = static_cast<int>(phantom().path.size());
    for (int index : {count / 10, count / 2, 9 * count / 10}) {
        wvcScene.setNavigation(at(index));
        vtkScene.setNavigation(at(index));
        const RgbFrame a = wvcView.render();
        const RgbFrame b = vtkView.render();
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
