#pragma once
/// @file FrameDecoder.h
/// @brief Decodes frames off the UI thread, in arrival order, and hands each result back on
/// the thread of a receiver object.

#include "wvc/client/DecodedFrame.h"

#include <QObject>
#include <QThread>

#include <functional>
#include <memory>

namespace wvc {

class FrameDecodeWorker;

/// @brief Owns one decode thread with one codec object per codec id (TurboJPEG handles and
/// buffers are reused). submit() never blocks; results come back in submission order.
class FrameDecoder {
public:
    using Callback = std::function<void(DecodedFramePtr)>;
    /// Results are delivered as queued calls on `receiver`'s thread; none after `receiver`
    /// or this object is destroyed.
    explicit FrameDecoder(QObject* receiver);
    ~FrameDecoder();
    FrameDecoder(const FrameDecoder&) = delete;
    FrameDecoder& operator=(const FrameDecoder&) = delete;

    void submit(std::shared_ptr<protocol::Frame> frame, Callback done);
    /// Each frame takes at least `ms` on the decode thread from now on (ViewerSettings::
    /// deviceFrameMs); its decodeMs stays the real decoding time.
    void setDeviceFrameMs(int ms) { deviceFrameMs_ = ms; }
    /// Decodes on the calling thread (tests, tools).
    static DecodedFrame decodeNow(const protocol::Frame& frame);

private:
    QObject* receiver_;
    int deviceFrameMs_ = 0;
    QThread thread_;
    FrameDecodeWorker* worker_;
};

} // namespace wvc
