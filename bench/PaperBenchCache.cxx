/// @file PaperBenchCache.cxx
#include "PaperBenchCache.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <thread>

namespace wvc::bench {

CachedFrameSource::CachedFrameSource(std::unique_ptr<FrameSource> inner, int samples)
    : inner_(std::move(inner)), samples_(std::max(1, samples)) {}

double CachedFrameSource::paperRenderFps(ViewType view, FrameSize size) {
    // Table 4, "with distance field": 240x288 then 480x576.
    if (view == ViewType::Endoscopic)
        return size == FrameSize::Half ? 42.8 : 21.1;
    return 64.0;
}

int CachedFrameSource::sampleOf(int cameraIndex) const {
    const int count = inner_->cameraCount();
    if (samples_ == 1 || count <= 1)
        return 0;
    const double t = double(std::clamp(cameraIndex, 0, count - 1)) / (count - 1);
    return static_cast<int>(std::lround(t * (samples_ - 1)));
}

const ComposedFrame& CachedFrameSource::frameAt(int cameraIndex, FrameSize size, ViewType view) {
    const int sample = sampleOf(cameraIndex);
    const Key key{sample, int(size), int(view)};
    auto it = cache_.find(key);
    if (it != cache_.end())
        return it->second;
    NavigationState s;
    const int count = inner_->cameraCount();
    s.cameraIndex =
        samples_ == 1
            ? 0
            : static_cast<int>(std::lround(double(sample) * (count - 1) / (samples_ - 1)));
    return cache_.emplace(key, inner_->render(s, size, view)).first->second;
}

void CachedFrameSource::prefill(FrameSize size, ViewType view) {
    const int count = inner_->cameraCount();
    for (int i = 0; i < samples_; ++i)
        frameAt(samples_ == 1 ? 0 : i * (count - 1) / (samples_ - 1), size, view);
}

double CachedFrameSource::liveRenderMs(FrameSize size, ViewType view) const {
    double sum = 0;
    int n = 0;
    for (const auto& [key, frame] : cache_)
        if (std::get<1>(key) == int(size) && std::get<2>(key) == int(view)) {
            sum += frame.renderMs + frame.composeMs;
            ++n;
        }
    return n ? sum / n : 0.0;
}

ComposedFrame CachedFrameSource::render(const NavigationState& state, FrameSize size,
                                        ViewType view) {
    if (live_)
        return inner_->render(state, size, view);
    ComposedFrame frame = frameAt(state.cameraIndex, size, view);
    frame.composeMs = 0;
    frame.renderMs = 0;
    if (modelTime_) {
        const double ms = 1000.0 / paperRenderFps(view, size);
        std::this_thread::sleep_for(std::chrono::microseconds(static_cast<long>(ms * 1000)));
        frame.renderMs = ms;
    }
    return frame;
}

} // namespace wvc::bench
