#pragma once
/// @file TestFrames.h
/// @brief Images the codec tests run on: synthetic rendering-like frames at the two frame
/// sizes, plus every PNG in tests/data/frames/ (real rendered frames) when that folder exists.

#include <cstddef>

#include "wvc/core/RgbImage.h"

#include <string>
#include <vector>

namespace wvc::test {

/// @brief A test image and where it came from (for failure messages).
struct NamedFrame {
    std::string name;
    RgbImage image;
};

/// Synthetic 480x576 and 240x288 frames (two seeds each) and the real frames, if any.
const std::vector<NamedFrame>& codecTestFrames();
/// Only the real rendered frames of tests/data/frames/ (empty when there are none).
const std::vector<NamedFrame>& realRenderedFrames();
/// A fresh scratch folder under WVC_TEST_TMP (or /tmp) for this test.
std::string scratchFolder(const std::string& name);

} // namespace wvc::test
