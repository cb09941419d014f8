#pragma once
/// @file FrameSaver.h
/// @brief Writes displayed frames, overlays drawn in (antialiased), as PNG files.

#include "wvc/client/DecodedFrame.h"

#include <string>

namespace wvc {

/// @brief Saves frames as DIR/frame-NNNNNN.png (the frame index), each written atomically,
/// with the overlays drawn in (what the viewer shows) or without (the decoded image alone).
class FrameSaver {
public:
    /// Creates `dir` if needed; throws IoError when it cannot.
    FrameSaver(std::string dir, bool drawOverlays);
    /// Throws IoError when the file cannot be written.
    void save(const DecodedFrame& frame) const;

private:
    std::string dir_;
    bool drawOverlays_;
};

} // namespace wvc
