#include "wvc/core/FrameLayout.h"

namespace wvc {

namespace {
constexpr const char* kNames[kViewTypeCount] = {"endoscopic", "cross",    "axial",
                                                "coronal",    "sagittal", "overview"};
}

const char* viewTypeName(ViewType v) {
    const int i = static_cast<int>(v);
    return (i >= 0 && i < kViewTypeCount) ? kNames[i] : "unknown";
}

std::optional<ViewType> parseViewType(const std::string& name) {
    for (int i = 0; i < kViewTypeCount; ++i)
        if (name == kNames[i])
            return static_cast<ViewType>(i);
    return std::nullopt;
}

FrameLayout::FrameLayout(FrameSize size, ViewType mainView)
    : size_(size), main_(mainView), mainSide_(size == FrameSize::Full ? 480 : 240),
      smallSide_(size == FrameSize::Full ? 96 : 48) {}

std::array<ViewType, 5> FrameLayout::smallViews() const {
    std::array<ViewType, 5> out{};
    int n = 0;
    for (int i = 0; i < kViewTypeCount; ++i)
        if (static_cast<ViewType>(i) != main_)
            out[n++] = static_cast<ViewType>(i);
    return out;
}

OverlayClip FrameLayout::tile(ViewType v) const {
    if (v == main_)
        return {0, 0, mainSide_, mainSide_};
    const auto smalls = smallViews();
    for (int i = 0; i < 5; ++i)
        if (smalls[i] == v)
            return {i * smallSide_, mainSide_, smallSide_, smallSide_};
    return {};
}

std::optional<ViewType> FrameLayout::viewAt(int x, int y) const {
    if (x < 0 || y < 0 || x >= width() || y >= height())
        return std::nullopt;
    if (y < mainSide_)
        return main_;
    return smallViews()[x / smallSide_];
}

} // namespace wvc
