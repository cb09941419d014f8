#include "wvc/workstation/NavigationController.h"

#include <QTimer>

#include <algorithm>
#include <cmath>

namespace wvc {

NavigationController::NavigationController(QObject* parent)
    : QObject(parent), timer_(new QTimer(this)) {
    timer_->setTimerType(Qt::PreciseTimer);
    connect(timer_, &QTimer::timeout, this, &NavigationController::advance);
}

void NavigationController::reset(int cameraCount) {
    reset(CenterlineStops(cameraCount));
}

void NavigationController::reset(const CenterlineStops& stops) {
    setPlaying(false);
    stops_ = stops;
    state_ = NavigationState{};
    emit stateChanged(state_);
}

bool NavigationController::isPlaying() const {
    return timer_->isActive();
}

void NavigationController::setState(const NavigationState& state) {
    commit(state);
}

void NavigationController::setPlaying(bool playing) {
    if (playing == isPlaying() || (playing && stops_.cameraCount() < 2))
        return;
    if (playing)
        timer_->start(static_cast<int>(std::lround(1000.0 / framesPerSecond_)));
    else
        timer_->stop();
    emit playingChanged(playing);
}

void NavigationController::setSpeed(double framesPerSecond) {
    framesPerSecond_ = std::clamp(framesPerSecond, 0.5, 60.0);
    if (isPlaying())
        timer_->setInterval(static_cast<int>(std::lround(1000.0 / framesPerSecond_)));
}

void NavigationController::advance() {
    NavigationState next = state_;
    if (!stepAlongCenterline(next, stops_)) {
        setPlaying(false);
        return;
    }
    const int passed = std::abs(next.cameraIndex - state_.cameraIndex) - 1;
    commit(next);
    if (passed > 0)
        emit passedOver(passed);
}

void NavigationController::step(int steps) {
    NavigationState next = state_;
    const int direction = steps < 0 ? -state_.direction : state_.direction;
    int passed = 0;
    for (int i = 0; i < std::abs(steps); ++i) {
        const int camera = stops_.nextStop(next.cameraIndex, direction);
        if (camera < 0)
            break;
        passed += std::abs(camera - next.cameraIndex) - 1;
        next.cameraIndex = camera;
    }
    commit(next);
    if (passed > 0)
        emit passedOver(passed);
}

void NavigationController::jumpTo(int cameraIndex) {
    NavigationState next = state_;
    jumpToCamera(next, cameraIndex, stops_.cameraCount());
    commit(next);
}

void NavigationController::setForward(bool forward) {
    NavigationState next = state_;
    next.direction = forward ? 1 : -1;
    commit(next);
}

void NavigationController::flip() {
    NavigationState next = state_;
    next.flipped = !next.flipped;
    commit(next);
}

void NavigationController::rotate(float dx, float dy, int viewSide, bool overview) {
    NavigationState next = state_;
    applyRotateDrag(next, overview, dx, dy, viewSide);
    commit(next);
}

void NavigationController::zoom(float dy, int viewSide, bool overview) {
    NavigationState next = state_;
    applyZoomDrag(next, overview, dy, viewSide);
    commit(next);
}

void NavigationController::resetView() {
    NavigationState next;
    next.cameraIndex = state_.cameraIndex;
    next.direction = state_.direction;
    commit(next);
}

void NavigationController::commit(const NavigationState& next) {
    if (next == state_)
        return;
    state_ = next;
    emit stateChanged(state_);
}

} // namespace wvc
