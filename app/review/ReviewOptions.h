#pragma once
/// @file ReviewOptions.h
/// @brief The command line of wvc-review.

#include <string>

namespace wvc {

/// @brief `wvc-review STUDY [--directions forward|both] [--missed] [--size WxH] [--fov DEG]
/// -o OUT`.
struct ReviewOptions {
    std::string studyDir;
    std::string outDir;
    bool bothDirections = true; ///< --directions both (default) or forward
    bool missed = false;        ///< --missed: then every missed region
    int width = 480;            ///< --size, the endoscopic view
    int height = 480;
    float fovDeg = 70.0f; ///< --fov, the endoscopic view angle (20..120)
    bool help = false;    ///< --help was given (the usage is printed)

    static const char* usage();
    /// Throws InputError with one sentence for any mistake.
    static ReviewOptions parse(int argc, char** argv);
};

} // namespace wvc
