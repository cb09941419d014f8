#pragma once
/// @file ViewerBookmark.h
/// @brief A view a handheld viewer flagged for review (the Bookmark command): which viewer,
/// which frame, and the navigation state that frame showed.

#include "wvc/core/NavigationState.h"

#include <cstdint>
#include <string>

namespace wvc {

/// @brief What StreamServer hands to ServerConfig::onBookmark.
struct ViewerBookmark {
    std::uint32_t clientId = 0;
    std::uint32_t frameIndex = 0; ///< the frame on the viewer's screen
    bool exact = true;            ///< false: the frame was unknown, `state` is the last sent
    NavigationState state;        ///< what that frame showed
    std::string note;             ///< the viewer's words (may be empty)
};

} // namespace wvc
