#pragma once
/// @file HeadlessOptions.h
/// @brief The command line of `wvc-client --headless ...`.

#include "wvc/client/ViewerSettings.h"
#include "wvc/protocol/Messages.h"

#include <string>
#include <vector>

namespace wvc {

/// @brief What the scripted client connects to and does, in this order: one refresh, then
/// the drag (if any), then playing N frames (pausing once after K of them if asked), then
/// goodbye.
struct HeadlessOptions {
    ViewerSettings settings;
    int playFrames = 0;  ///< --play N
    int pauseAfter = -1; ///< --pause-after K: pause once after K play frames shown
    std::vector<protocol::PenPosition> drag; ///< --drag x1,y1;x2,y2;...
    bool zoomDrag = false;                   ///< --zoom-drag: the drag zooms instead of rotating
    std::string saveFramesDir;               ///< --save-frames DIR: shown frames, overlays drawn in
    std::string savePlainDir;    ///< --save-plain-frames DIR: decoded images, no overlays
    std::string savePayloadsDir; ///< --save-payloads DIR: image payloads as received
    std::string statsPath;       ///< --stats FILE.json
    bool help = false;           ///< -h/--help: the usage was printed
};

/// Usage text for --help.
const char* headlessUsage();
/// Parses argv (after the program name); throws InputError with a one-line reason. Prints the
/// usage and sets `help` for -h/--help.
HeadlessOptions parseHeadlessOptions(const std::vector<std::string>& args);

} // namespace wvc
