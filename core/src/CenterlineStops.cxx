#include "wvc/core/CenterlineStops.h"

#include <algorithm>
#include <utility>

namespace wvc {

CenterlineStops::CenterlineStops(int cameraCount)
    : isStop_(static_cast<std::size_t>(std::max(0, cameraCount)), true) {}

CenterlineStops::CenterlineStops(std::vector<bool> isStop) : isStop_(std::move(isStop)) {
    if (std::none_of(isStop_.begin(), isStop_.end(), [](bool s) { return s; }))
        std::fill(isStop_.begin(), isStop_.end(), true);
}

bool CenterlineStops::isStop(int camera) const {
    return camera >= 0 && camera < cameraCount() && isStop_[static_cast<std::size_t>(camera)];
}

int CenterlineStops::nextStop(int camera, int direction) const {
    const int d = direction < 0 ? -1 : 1;
    for (int c = camera + d; c >= 0 && c < cameraCount(); c += d)
        if (isStop_[static_cast<std::size_t>(c)])
            return c;
    return -1;
}

int CenterlineStops::skippedCount() const {
    return static_cast<int>(std::count(isStop_.begin(), isStop_.end(), false));
}

} // namespace wvc
