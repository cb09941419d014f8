/// @file FrameDecoder.cxx
#include "wvc/client/FrameDecoder.h"

#include "FrameDecodeWorker.h"
#include "wvc/codecs/ImageCodec.h"
#include "wvc/codecs/OverlayCodec.h"
#include "wvc/core/Error.h"

#include <QPointer>

#include <chrono>
#include <thread>

namespace wvc {

DecodedFrame FrameDecodeWorker::decode(const protocol::Frame& frame) {
    DecodedFrame out;
    out.info = frame;
    out.info.image.clear();
    out.info.vector.clear();
    out.imageBytes = frame.image.size();
    out.vectorBytes = frame.vector.size();
    const auto t0 = std::chrono::steady_clock::now();
    try {
        const auto id = codecIdFromWire(frame.codec);
        if (!id)
            throw ProtocolError("unknown codec " + std::to_string(frame.codec));
        const FrameLayout layout(frame.size, frame.mainView);
        if (frame.width != layout.width() || frame.height != layout.height())
            throw ProtocolError("frame of " + std::to_string(frame.width) + "x" +
                                std::to_string(frame.height) + " does not match its size");
        auto& codec = codecs_[static_cast<int>(*id)];
        if (!codec)
            codec = makeCodec(*id);
        out.image =
            codec->decode(frame.image.data(), frame.image.size(), frame.width, frame.height);
        if (!frame.vector.empty())
            out.overlays = decodeOverlays(frame.vector.data(), frame.vector.size());
    } catch (const Error& e) {
        out.error = e.what();
    }
    out.decodeMs =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    return out;
}

FrameDecoder::FrameDecoder(QObject* receiver)
    : receiver_(receiver), worker_(new FrameDecodeWorker) {
    worker_->moveToThread(&thread_);
    QObject::connect(&thread_, &QThread::finished, worker_, &QObject::deleteLater);
    thread_.setObjectName("wvc-decode");
    thread_.start();
}

FrameDecoder::~FrameDecoder() {
    thread_.quit();
    thread_.wait();
}

void FrameDecoder::submit(std::shared_ptr<protocol::Frame> frame, Callback done) {
    QPointer<QObject> receiver(receiver_);
    FrameDecodeWorker* worker = worker_;
    const int deviceMs = deviceFrameMs_;
    QMetaObject::invokeMethod(
        worker_,
        [worker, receiver, deviceMs, frame = std::move(frame), done = std::move(done)]() {
            const auto start = std::chrono::steady_clock::now();
            auto decoded = std::make_shared<const DecodedFrame>(worker->decode(*frame));
            if (deviceMs > 0) // a slower device: the frame is done when its time is up
                std::this_thread::sleep_until(start + std::chrono::milliseconds(deviceMs));
            if (receiver)
                QMetaObject::invokeMethod(
                    receiver.data(), [done, decoded]() { done(decoded); }, Qt::QueuedConnection);
        },
        Qt::QueuedConnection);
}

DecodedFrame FrameDecoder::decodeNow(const protocol::Frame& frame) {
    FrameDecodeWorker worker;
    return worker.decode(frame);
}

} // namespace wvc
