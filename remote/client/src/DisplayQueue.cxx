/// @file DisplayQueue.cxx
#include "wvc/client/DisplayQueue.h"

namespace wvc {

DisplayQueue::DisplayQueue(QObject* parent) : QObject(parent) {
    timer_.setSingleShot(true);
    connect(&timer_, &QTimer::timeout, this, &DisplayQueue::showNext);
}

void DisplayQueue::push(DecodedFramePtr frame) {
    queue_.push_back(std::move(frame));
    schedule();
}

int DisplayQueue::dropPending() {
    const int n = static_cast<int>(queue_.size());
    queue_.clear();
    timer_.stop();
    return n;
}

void DisplayQueue::schedule() {
    if (queue_.empty() || timer_.isActive())
        return;
    qint64 wait = 0;
    if (current_ && sinceLastShown_.isValid())
        wait = std::max<qint64>(0, intervalMs_ - sinceLastShown_.elapsed());
    timer_.start(static_cast<int>(wait));
}

void DisplayQueue::showNext() {
    if (queue_.empty())
        return;
    current_ = std::move(queue_.front());
    queue_.pop_front();
    sinceLastShown_.start();
    emit frameShown(current_);
    schedule();
}

} // namespace wvc
