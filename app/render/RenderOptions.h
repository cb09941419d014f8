#pragma once
/// @file RenderOptions.h
/// @brief The command line of wvc-render.

#include "wvc/core/FrameLayout.h"
#include "wvc/rendering/WallSmoothing.h"

#include <optional>
#include <string>
#include <vector>

namespace wvc {

/// @brief Parsed `wvc-render` arguments; parse() throws InputError with one sentence.
struct RenderOptions {
    std::string studyDir;
    std::string outDir;
    bool composed = false; ///< --view composed
    ViewType view = ViewType::Endoscopic;
    ViewType mainView = ViewType::Endoscopic;
    FrameSize frameSize = FrameSize::Full;
    int width = 0, height = 0;        ///< single views
    int firstFrame = 0, endFrame = 0; ///< camera positions [first, end)
    bool overlay = false;
    bool skipping = true;
    bool vtkMapper = false;
    int direction = 1;
    /// --wall-smoothing: the endoscopic view's wall smoothing (default standard).
    WallSmoothingPreset wallSmoothing = WallSmoothingPreset::Standard;
    bool help = false; ///< -h/--help: parse() printed the usage

    static RenderOptions parse(const std::vector<std::string>& args);
    static const char* usage();
};

} // namespace wvc
