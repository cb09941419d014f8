// Baseline images of every view and of the composed frame at both sizes, on the small
// phantom study. Threshold: PSNR >= 35 dB over all channels. Images are deterministic on one
// machine (llvmpipe gives bit-identical frames); 35 dB (RMS error under 4.5 grey levels)
// leaves room for another OpenGL implementation's rounding in interpolation and shading,
// while a moved view, a flipped slice or a changed transfer function drops far below it
// (under 20 dB in practice).
#include "RenderTestSupport.h"

#include "wvc/rendering/StudyFrameSource.h"

#include <gtest/gtest.h>

using namespace wvc;
using wvc::test::RenderTestSupport;

namespace {
constexpr double kMinPsnrDb = 35.0;

class Baselines : public ::testing::Test {
protected:
    void SetUp() override {
        study_ = RenderTestSupport::smallStudy();
        if (!study_)
            GTEST_SKIP() << "small phantom study missing (" << RenderTestSupport::smallStudyDir()
                         << "): run the small_study fixture (wvc-phantom, wvc-prepare)";
        source_ = std::make_unique<StudyFrameSource>(*study_);
        state_.cameraIndex = static_cast<int>(study_->path.size() / 3);
    }
    std::shared_ptr<const Study> study_;
    std::unique_ptr<StudyFrameSource> source_;
    NavigationState state_;
};
} // namespace

TEST_F(Baselines, EveryViewMatchesItsBaseline) {
    for (int v = 0; v < kViewTypeCount; ++v) {
        const ViewType view = static_cast<ViewType>(v);
        const ComposedFrame f = source_->renderView(state_, view, 128, 128);
        const std::string msg = RenderTestSupport::checkBaseline(
            std::string("view_") + viewTypeName(view), f.image, kMinPsnrDb);
        EXPECT_TRUE(msg.empty()) << msg;
    }
}

TEST_F(Baselines, ComposedFramesMatchTheirBaselines) {
    const ComposedFrame full = source_->render(state_, FrameSize::Full, ViewType::Endoscopic);
    std::string msg =
        RenderTestSupport::checkBaseline("composed_full_endoscopic", full.image, kMinPsnrDb);
    EXPECT_TRUE(msg.empty()) << msg;
    const ComposedFrame half = source_->render(state_, FrameSize::Half, ViewType::Cross);
    msg = RenderTestSupport::checkBaseline("composed_half_cross", half.image, kMinPsnrDb);
    EXPECT_TRUE(msg.empty()) << msg;
}
