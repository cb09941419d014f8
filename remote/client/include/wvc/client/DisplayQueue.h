#pragma once
/// @file DisplayQueue.h
/// @brief Decoded frames waiting to be shown, released one by one at a steady pace.

#include "wvc/client/DecodedFrame.h"

#include <QElapsedTimer>
#include <QObject>
#include <QTimer>

#include <deque>

namespace wvc {

/// @brief FIFO of decoded frames. Each frame is shown (frameShown) no sooner than
/// `intervalMs` after the previous one, so a series that arrives in a burst is still shown
/// frame by frame at an even rate. dropPending() discards frames not shown yet (pause).
class DisplayQueue : public QObject {
    Q_OBJECT
public:
    explicit DisplayQueue(QObject* parent = nullptr);
    void setIntervalMs(int ms) { intervalMs_ = std::max(0, ms); }
    void push(DecodedFramePtr frame);
    /// Discards every frame not shown yet; returns how many.
    int dropPending();
    int pending() const { return static_cast<int>(queue_.size()); }
    /// The frame on screen, if any.
    const DecodedFramePtr& current() const { return current_; }

signals:
    void frameShown(wvc::DecodedFramePtr frame);

private:
    void schedule();
    void showNext();
    std::deque<DecodedFramePtr> queue_;
    DecodedFramePtr current_;
    QTimer timer_;
    QElapsedTimer sinceLastShown_;
    int intervalMs_ = 0;
};

} // namespace wvc
