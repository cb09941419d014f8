#pragma once
/// @file RenderTestSupport.h
/// @brief Shared helpers of the rendering tests: the small phantom study of the ctest fixture
/// `small_study`, baseline comparison, PSNR, tile extraction.

#include "wvc/core/Overlay.h"
#include "wvc/core/RgbImage.h"
#include "wvc/study/Study.h"

#include <memory>
#include <string>

namespace wvc::test {

/// @brief Test helpers for rendered images and the shared small phantom study.
class RenderTestSupport {
public:
    /// Folder of the small phantom study prepared by the `small_study` fixture
    /// (<build>/test-data/small-study), from WVC_BIN_DIR.
    static std::string smallStudyDir();
    /// The small study, read once per process; null when the fixture did not make it.
    static std::shared_ptr<const Study> smallStudy();
    /// A fresh scratch folder under WVC_TEST_TMP (or /tmp) named after `name`.
    static std::string scratchDir(const std::string& name);

    /// PSNR in dB over all channels (99 for identical images, 0 for a size mismatch).
    static double psnr(const RgbImage& a, const RgbImage& b);
    /// The pixels of `rect` of `image`.
    static RgbImage crop(const RgbImage& image, const OverlayClip& rect);
    /// Box-filters `image` down by an integer factor.
    static RgbImage downsample(const RgbImage& image, int factor);

    /// Compares `image` with tests/render/baselines/<name>.png; with WVC_UPDATE_BASELINES=1
    /// writes it there instead. Returns an empty string when it matches (PSNR >= minPsnr),
    /// otherwise a message; a copy of the image goes to the scratch folder for inspection.
    static std::string checkBaseline(const std::string& name, const RgbImage& image,
                                     double minPsnr);
};

} // namespace wvc::test
