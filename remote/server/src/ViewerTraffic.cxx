#include "ViewerTraffic.h"

#include "wvc/server/ViewerStatus.h"

#include <algorithm>

namespace wvc {

namespace {
const auto kWindow = std::chrono::duration_cast<ViewerTraffic::Clock::duration>(
    std::chrono::duration<double>(ViewerStatus::kRateWindowSeconds));
/// A rate over less than this is not shown larger than frames / this.
constexpr double kShortestSpanSeconds = 0.5;
/// Frame times kept for the rate at most (bounds memory at any frame rate).
constexpr std::size_t kMaxWindowSamples = 4096;
} // namespace

void ViewerTraffic::record(int width, int height, std::size_t bytes, Clock::time_point at) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (frames_ == 0)
        first_ = at;
    ++frames_;
    width_ = width;
    height_ = height;
    recent_.push_back(Sample{at, bytes});
    while (recent_.size() > static_cast<std::size_t>(ViewerStatus::kRecentFrames))
        recent_.pop_front();
    window_.push_back(at);
    while (window_.size() > kMaxWindowSamples || (at - window_.front()) > kWindow)
        window_.pop_front();
}

ViewerTraffic::Summary ViewerTraffic::summary(Clock::time_point now) const {
    std::lock_guard<std::mutex> lock(mutex_);
    Summary s;
    s.frames = frames_;
    s.width = width_;
    s.height = height_;
    if (frames_ == 0)
        return s;
    const auto inWindow = std::count_if(window_.begin(), window_.end(),
                                        [&](Clock::time_point t) { return now - t <= kWindow; });
    const double sinceFirst = std::chrono::duration<double>(now - first_).count();
    const double span =
        std::max(kShortestSpanSeconds, std::min(ViewerStatus::kRateWindowSeconds, sinceFirst));
    s.framesPerSecond = static_cast<double>(inWindow) / span;
    double bytes = 0.0;
    for (const Sample& sample : recent_)
        bytes += static_cast<double>(sample.bytes);
    s.bytesPerFrame = bytes / static_cast<double>(recent_.size());
    return s;
}

} // namespace wvc
