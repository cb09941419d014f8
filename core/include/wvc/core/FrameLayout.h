#pragma once
/// @file FrameLayout.h
/// @brief The composed frame of paper Fig. 3a: one main view above a row of five small views.
/// Shared by the server (composing) and the client (tapping a small view).

#include "wvc/core/Overlay.h"

#include <array>
#include <cstdint>
#include <optional>
#include <string>

namespace wvc {

/// @brief The six view types, in the paper's order (Fig. 3b-g).
enum class ViewType : std::uint8_t {
    Endoscopic = 0,
    Cross = 1,
    Axial = 2,
    Coronal = 3,
    Sagittal = 4,
    Overview = 5
};
constexpr int kViewTypeCount = 6;

/// Lower-case name as used on command lines ("endoscopic", "cross", ...).
const char* viewTypeName(ViewType v);
/// Parses a name written by viewTypeName; empty when unknown.
std::optional<ViewType> parseViewType(const std::string& name);

/// @brief Full 480x576 (VGA handheld) or half 240x288 (QVGA).
enum class FrameSize : std::uint8_t { Full = 0, Half = 1 };

/// @brief Where each view sits in a composed frame for a given size and main view.
class FrameLayout {
public:
    FrameLayout(FrameSize size, ViewType mainView);

    FrameSize size() const { return size_; }
    ViewType mainView() const { return main_; }
    int width() const { return mainSide_; }               ///< 480 or 240
    int height() const { return mainSide_ + smallSide_; } ///< 576 or 288
    int mainSide() const { return mainSide_; }
    int smallSide() const { return smallSide_; }

    /// Tile of a view: the main tile or one of the five small ones.
    OverlayClip tile(ViewType v) const;
    /// The small views, left to right: the other five in the paper's order.
    std::array<ViewType, 5> smallViews() const;
    /// The view under frame pixel (x, y), if any.
    std::optional<ViewType> viewAt(int x, int y) const;

private:
    FrameSize size_;
    ViewType main_;
    int mainSide_;
    int smallSide_;
};

} // namespace wvc
