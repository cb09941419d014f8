#pragma once
/// @file PaperBenchCache.h
/// @brief CachedFrameSource: renders each needed frame once (live, StudyFrameSource) and
/// replays it through the real server path, sleeping a modelled render time.

#include "wvc/core/FrameSource.h"

#include <map>
#include <memory>
#include <mutex>
#include <tuple>

namespace wvc::bench {

/// @brief Replay source for experiments 1-4. Frames are keyed by (sample position, size,
/// main view): the centerline is sampled at `samples` evenly spaced camera positions and a
/// state is served the frame of its nearest sample (look-around and zoom ignored), so the
/// bytes and content per frame are real rendered frames while only `samples` x sizes x views
/// renders are needed. In replay, render() sleeps the modelled render time (the paper's
/// Table 4 rate with the distance field for the main view at that size) and reports it as
/// renderMs. In live mode every call renders.
class CachedFrameSource : public FrameSource {
public:
    CachedFrameSource(std::unique_ptr<FrameSource> inner, int samples);
    int cameraCount() const override { return inner_->cameraCount(); }
    std::vector<bool> cameraStops() const override { return inner_->cameraStops(); }
    ComposedFrame render(const NavigationState& state, FrameSize size, ViewType mainView) override;

    /// Renders (if missing) the frame of every sample for this size and main view.
    void prefill(FrameSize size, ViewType mainView);
    /// A cached frame, rendering it if missing (the sample nearest `cameraIndex`).
    const ComposedFrame& frameAt(int cameraIndex, FrameSize size, ViewType mainView);
    void setLive(bool live) { live_ = live; }
    void setModelRenderTime(bool on) { modelTime_ = on; }
    FrameSource& inner() { return *inner_; }
    int samples() const { return samples_; }
    /// Mean live render time (ms) of the cached frames for this size and main view.
    double liveRenderMs(FrameSize size, ViewType mainView) const;

    /// The paper's rendering rate (Table 4, with the distance field) for a view and size.
    static double paperRenderFps(ViewType view, FrameSize size);

private:
    using Key = std::tuple<int, int, int>;
    int sampleOf(int cameraIndex) const;
    std::unique_ptr<FrameSource> inner_;
    int samples_;
    bool live_ = false, modelTime_ = true;
    std::map<Key, ComposedFrame> cache_;
};

} // namespace wvc::bench
