#include "wvc/server/RenderWorker.h"

#include "wvc/core/Error.h"

#include <QMetaObject>
#include <QObject>
#include <QThread>

#include <atomic>

namespace wvc {

RenderWorker::RenderWorker(Factory factory) : ownThread_(std::make_unique<QThread>()) {
    ownThread_->setObjectName("wvc-render");
    ownThread_->start();
    anchor_ = new QObject;
    anchor_->moveToThread(ownThread_.get());
    try {
        createSource(factory);
    } catch (...) {
        ownThread_->quit();
        ownThread_->wait();
        delete anchor_;
        throw;
    }
}

RenderWorker::RenderWorker(QObject* context, Factory factory) {
    if (!context)
        throw InputError("RenderWorker: no context object given");
    anchor_ = new QObject;
    if (context->thread() != QThread::currentThread())
        anchor_->moveToThread(context->thread());
    try {
        createSource(factory);
    } catch (...) {
        anchor_->deleteLater();
        throw;
    }
}

RenderWorker::~RenderWorker() {
    runBlocking([this] {
        live_->source = nullptr; // tasks still queued become no-ops
        source_.reset();
    });
    if (ownThread_) {
        ownThread_->quit();
        ownThread_->wait();
        delete anchor_; // its thread has stopped
    } else if (anchor_->thread() == QThread::currentThread()) {
        delete anchor_;
    } else {
        anchor_->deleteLater();
    }
}

void RenderWorker::runBlocking(const std::function<void()>& fn) {
    if (anchor_->thread() == QThread::currentThread()) {
        fn();
        return;
    }
    // Qt's blocking queued call already orders fn's writes before the return; the atomic
    // says so to ThreadSanitizer too, which cannot see into an uninstrumented Qt.
    std::atomic<bool> done{false};
    QMetaObject::invokeMethod(
        anchor_,
        [&] {
            fn();
            done.store(true, std::memory_order_release);
        },
        Qt::BlockingQueuedConnection);
    (void)done.load(std::memory_order_acquire);
}

void RenderWorker::createSource(Factory& factory) {
    std::exception_ptr failure;
    runBlocking([&] {
        try {
            source_ = factory();
            if (!source_)
                throw RenderingError("RenderWorker: the frame source factory returned nothing");
            cameraCount_ = source_->cameraCount();
            std::vector<bool> stops = source_->cameraStops();
            stops_ = stops.size() == static_cast<std::size_t>(cameraCount_)
                         ? CenterlineStops(std::move(stops))
                         : CenterlineStops(cameraCount_);
            live_->source = source_.get();
        } catch (...) {
            failure = std::current_exception();
        }
    });
    if (failure)
        std::rethrow_exception(failure);
}

std::optional<NavigationState> RenderWorker::missedRegionView(const NavigationState& from) const {
    FrameSource* source = live_->source;
    return source ? source->missedRegionView(from) : std::nullopt;
}

void RenderWorker::post(Task task) {
    QMetaObject::invokeMethod(
        anchor_,
        [live = live_, task = std::move(task)] {
            if (live->source)
                task(*live->source);
        },
        Qt::QueuedConnection);
}

} // namespace wvc
