#pragma once
/// @file RenderWorker.h
/// @brief The one place where frames are rendered: owns the FrameSource (and so the OpenGL
/// context) and runs render tasks one at a time on its thread. Either its own thread, or the
/// thread of an existing QObject (the workstation's UI thread, sharing its context), where
/// tasks interleave with that thread's other events.

#include "wvc/core/FrameSource.h"

#include <exception>
#include <functional>
#include <memory>
#include <optional>

class QObject;
class QThread;

namespace wvc {

/// @brief Executes render tasks on the thread that owns the FrameSource.
class RenderWorker {
public:
    using Factory = std::function<std::unique_ptr<FrameSource>()>;
    using Task = std::function<void(FrameSource&)>;

    /// Starts a dedicated render thread and calls `factory` on it (blocking until done).
    /// Rethrows what the factory throws.
    explicit RenderWorker(Factory factory);
    /// Runs on the thread of `context` (which must outlive the worker); `factory` is called
    /// there. Tasks are queued events of that thread, so its event loop stays responsive.
    RenderWorker(QObject* context, Factory factory);
    /// Destroys the FrameSource on its thread; pending tasks are dropped.
    ~RenderWorker();
    RenderWorker(const RenderWorker&) = delete;
    RenderWorker& operator=(const RenderWorker&) = delete;

    /// Queues a task; tasks run in the order posted, one at a time. Thread-safe.
    void post(Task task);
    /// The FrameSource's camera count, read once at start.
    int cameraCount() const { return cameraCount_; }
    /// The FrameSource's fly-through stops, read once at start.
    const CenterlineStops& stops() const { return stops_; }
    /// True when the worker runs its own thread.
    bool ownsThread() const { return ownThread_ != nullptr; }
    /// FrameSource::missedRegionView, called on the caller's thread (the FrameSource says
    /// it is thread-safe); nothing once the source is gone.
    std::optional<NavigationState> missedRegionView(const NavigationState& from) const;

private:
    void createSource(Factory& factory);
    void runBlocking(const std::function<void()>& fn);
    std::unique_ptr<QThread> ownThread_;
    QObject* anchor_ = nullptr; ///< lives in the render thread; receives the task events
    std::unique_ptr<FrameSource> source_;
    /// What queued tasks see; cleared on the render thread before the source goes away.
    struct Live {
        FrameSource* source = nullptr;
    };
    std::shared_ptr<Live> live_ = std::make_shared<Live>();
    int cameraCount_ = 0;
    CenterlineStops stops_;
};

} // namespace wvc
